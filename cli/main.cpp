// rampart: loads of dry granular flows on rigid barriers.
#include <cstdio>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <rampart/engine/error.h>

#include "cli_support.h"
#include "cmd_calibrate.h"
#include "cmd_design.h"
#include "cmd_diagnose.h"
#include "cmd_hand_check.h"
#include "cmd_report.h"
#include "cmd_segmented_wall.h"
#include "cmd_simulate.h"
#include "cmd_upscale.h"
#include "cmd_validate.h"

int main(int argc, char** argv) {
  using namespace rampart;
  cli::set_command_line(argc, argv);
  CLI::App app{"Rampart: loads of dry granular flows (rock avalanches, debris flows, granular landslides) "
               "on rigid protective barriers"};
  app.set_version_flag("--version", std::string("rampart ") + RAMPART_VERSION);
  app.require_subcommand(1);
  auto hand_check = cli::setup_hand_check(app);
  auto upscale = cli::setup_upscale(app);
  auto calibrate = cli::setup_calibrate(app);
  auto segmented = cli::setup_segmented_wall(app);
  auto simulate = cli::setup_simulate(app);
  cli::setup_scenarios(app);
  auto validate = cli::setup_validate(app);
  auto report = cli::setup_report(app);
  auto design = cli::setup_design(app);
  auto diagnose = cli::setup_diagnose(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "rampart: %s\n", e.what());
    return cli::input_error;
  }
  try {
    if (app.got_subcommand("hand-check")) return cli::run_hand_check(*hand_check);
    if (app.got_subcommand("upscale")) return cli::run_upscale(*upscale);
    if (app.got_subcommand("calibrate")) return cli::run_calibrate(*calibrate);
    if (app.got_subcommand("segmented-wall")) return cli::run_segmented_wall(*segmented);
    if (app.got_subcommand("simulate")) return cli::run_simulate(*simulate);
    if (app.got_subcommand("scenarios")) return cli::run_scenarios();
    if (app.got_subcommand("validate")) return cli::run_validate(*validate);
    if (app.got_subcommand("report")) return cli::run_report(*report);
    if (app.got_subcommand("design")) return cli::run_design(*design);
    if (app.got_subcommand("diagnose")) return cli::run_diagnose(*diagnose);
  } catch (const InputError& e) {
    std::fprintf(stderr, "rampart: error: %s\n", e.what());
    return cli::input_error;
  } catch (const IoError& e) {
    std::fprintf(stderr, "rampart: error: %s\n", e.what());
    return cli::io_error;
  } catch (const PhysicsError& e) {
    std::fprintf(stderr, "rampart: error: %s\n", e.what());
    return cli::physics_error;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rampart: internal error: %s\n", e.what());
    return cli::internal_error;
  }
  return cli::internal_error;
}
