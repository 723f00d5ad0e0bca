#include "cmd_design.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <thread>

#include <fmt/format.h>
#include <rampart/data/checks.h>
#include <rampart/data/design_case.h>
#include <rampart/data/design_run.h>
#include <rampart/data/job_runner.h>
#include <rampart/engine/error.h>
#include <rampart/engine/simulation.h>
#include <rampart/reports/design_output.h>
#include <rampart/reports/text_table.h>

#include "cli_support.h"
#include "cmd_report.h"

namespace rampart::cli {

namespace {

constexpr const char* default_case = "innsbruck-proto-40";


std::string band_text(const data::Band& b, double scale = 1.0) {
  return fmt::format("{} ({} … {})", reports::num(b.mean * scale), reports::num(b.min * scale), reports::num(b.max * scale));
}

}  // namespace

std::shared_ptr<DesignOptions> setup_design(CLI::App& app) {
  auto o = std::make_shared<DesignOptions>();
  auto* sub = app.add_subcommand("design", "Design loads of a prototype barrier case: analytical models backed by the reduced DEM, "
                                           "upscaled by λ (Froude similitude)");
  add_optional(*sub, "CASE", o->design_case, fmt::format("Design case TOML or embedded name (default {})", default_case));
  add_optional(*sub, "--out", o->out, "Output folder (default ./<case>-design)");
  add_optional(*sub, "--lambda", o->lambda, "Model scale λ = L_prototype/L_model (>= 1; 1 runs the prototype directly), or auto");
  add_optional(*sub, "--seeds", o->seeds, "Number of DEM seeds (default: the case's, 3)");
  add_optional(*sub, "--budget", o->budget, "Particle budget of the model (default: the case's)");
  add_optional(*sub, "--stiffness-rule", o->stiffness_rule, "cauchy (E* ÷ λ in the model) | measured (E* kept)");
  sub->add_option("--threads", o->threads, "Cores for the seeds (0: all); results do not depend on it")->check(CLI::Range(0, 1024));
  add_optional(*sub, "--report", o->report, "Also write the design report: this PDF and its CSVs beside it");
  sub->add_flag("--example", o->example, "Print a commented example design case (the embedded default) and stop");
  sub->add_flag("--check-routes", o->check_routes,
                 "Also run the prototype directly (λ = 1) with the same seeds and compare (doubles the cost)");
  sub->add_flag("--dry-run", o->dry_run, "Build the model, print its scale, particles and cost, and stop");
  sub->add_flag("--quiet", o->quiet, "No progress line");
  sub->footer(
      "\nWrites into the output folder: design.json, design-force.csv (prototype force-time of each seed and the band),\n"
      "design-seeds.csv, model-scenario.toml (rerun a seed with `rampart simulate`), seeds/seed-N/ (model-scale records).\n"
      "`rampart report DIR/design.json --out report.pdf` writes the report later. Key reference: docs/design.md.\n");
  return o;
}

int run_design(const DesignOptions& o) {
  if (o.example) {
    std::fwrite(data::example_design_case_text().data(), 1, data::example_design_case_text().size(), stdout);
    return ok;
  }
  if (o.report && std::filesystem::path(*o.report).extension() != ".pdf") {
    throw InputError(fmt::format("--report {}: allowed: a path ending in .pdf", *o.report));
  }
  data::DesignCase c = data::load_design_case(o.design_case.value_or(default_case));
  std::string lambda_note;
  if (o.lambda) {
    if (*o.lambda == "auto") {
      auto [lambda, why] = data::auto_lambda(c);
      c.lambda = lambda;
      lambda_note = why;
    } else {
      double v = 0.0;
      try {
        std::size_t used = 0;
        v = std::stod(*o.lambda, &used);
        if (used != o.lambda->size()) throw std::invalid_argument("trailing");
      } catch (const std::exception&) {
        throw InputError(fmt::format("--lambda {}: allowed: a number >= 1 or auto", *o.lambda));
      }
      data::set_lambda(c, v, "--lambda");
    }
  }
  if (o.seeds) {
    c.seeds = static_cast<int>(data::check_whole(*o.seeds, 1, 100, "--seeds"));
  }
  if (o.budget) data::set_particle_budget(c, *o.budget, "--budget");
  if (o.stiffness_rule) {
    if (*o.stiffness_rule == "cauchy") c.stiffness_rule = data::StiffnessRule::cauchy;
    else if (*o.stiffness_rule == "measured") c.stiffness_rule = data::StiffnessRule::measured;
    else throw InputError(fmt::format("--stiffness-rule {}: allowed: cauchy, measured", *o.stiffness_rule));
  }
  const int cores = cores_to_use(o.threads);
  data::LocalJobRunner runner(cores);

  if (o.dry_run) {
    const auto m = data::model_scenario(c);
    const auto sim = engine::Simulation::create(data::build_simulation_spec(m.scenario, c.first_seed, 1));
    const double n = static_cast<double>(sim.particles().size());
    const double steps = std::ceil(m.scenario.duration_s / sim.time_step_s()) + std::ceil(m.scenario.settle.max_time_s / sim.time_step_s());
    std::printf("%s at 1:%g: %zu spheres of %.4g m (coarse-graining %.3g), width factor %.4g, time step %.3g s\n"
                "per seed at most %.3g particle-steps (flow and the settling limit); %d seeds, %s\n",
                c.name.c_str(), c.lambda, sim.particles().size(), m.d_model_m, m.coarse_graining, m.width_factor, sim.time_step_s(),
                steps * n, c.seeds, data::threads_text(runner.threads_by_job(static_cast<std::size_t>(c.seeds))).c_str());
    if (!lambda_note.empty()) std::printf("%s\n", lambda_note.c_str());
    for (const auto& w : m.warnings) std::printf("warning: %s\n", w.c_str());
    return ok;
  }

  const std::filesystem::path dir = o.out ? std::filesystem::path(*o.out) : std::filesystem::path(c.name + "-design");
  data::DesignRunOptions opts;
  opts.cores = cores;
  opts.route_check = o.check_routes;
  StopOnInterrupt interrupt;
  opts.stop = interrupt.flag();
  ProgressLine progress(o.quiet);
  opts.progress = progress.callback();
  data::DesignRun r = data::run_design(c, runner, opts);
  progress.finish();
  if (!lambda_note.empty()) r.notes.insert(r.notes.begin(), "--lambda auto: " + lambda_note);

  reports::Provenance prov{command_line(), c.name, c.origin, reports::fnv1a64_hex(c.text)};
  const auto j = reports::write_design_outputs(dir, r, prov);

  reports::TextTable t({"prototype quantity", "DEM seed mean (min … max)"});
  t.row({"F_peak_N", band_text(r.F_peak_N)});
  t.row({"F_stat_N", band_text(r.F_stat_N)});
  t.row({"M_base_Nm", band_text(r.M_base_peak_Nm)});
  t.row({"v_mps", band_text(r.v_mps)});
  t.row({"h_flow_m", band_text(r.h_flow_m)});
  t.row({"h_deposit_m", band_text(r.h_deposit_m)});
  t.row({"alpha_dem", band_text(r.alpha_dem)});
  t.row({"K_dem (onr)", band_text(r.K_dem)});
  reports::TextTable a({"analytical model", "alpha", "F_peak_N", "ratio to DEM", "F_stat_N", "ratio to DEM"});
  for (const auto& m : r.analytical) {
    a.row({m.model, reports::num(m.result.alpha.alpha), reports::num(m.F_peak_N), reports::num(m.ratio_peak_to_dem),
           reports::num(m.F_stat_N), reports::num(m.ratio_stat_to_dem)});
  }
  std::printf("%s: 1:%g model, %zu particles, %d seeds, %.0f s wall%s\nFr = %.3g (model and prototype); impact flow from the %s\n%s%s",
              c.name.c_str(), c.lambda, r.runs.front().n_particles, c.seeds, r.wall_s, r.partial ? " (PARTIAL)" : "", r.Fr_prototype,
              r.impact_source.c_str(), t.str().c_str(), a.str().c_str());
  std::printf("design load %s N (%s), design base moment %s N*m (%s), rule %s, partial factor %g\n", reports::num(r.design_load_N).c_str(),
              r.design_load_basis.c_str(), reports::num(r.design_moment_Nm).c_str(), r.design_moment_basis.c_str(),
              std::string(data::to_string(c.rule)).c_str(), c.partial_factor);
  if (r.route_check) {
    std::printf("route check (prototype run directly, λ = 1): F_peak %s N, F_stat %s N; model/direct %.3f and %.3f: %s\n",
                band_text(r.route_check->F_peak_direct_N).c_str(), band_text(r.route_check->F_stat_direct_N).c_str(),
                r.route_check->ratio_peak, r.route_check->ratio_stat,
                r.route_check->agree_peak && r.route_check->agree_stat ? "agree within the seed band + 10 %" : "DIFFER");
  }
  for (const auto& w : r.warnings) std::printf("warning: %s\n", w.c_str());
  std::printf("wrote %s\n", (dir / "design.json").string().c_str());
  if (o.report) {
    nlohmann::json jj = nlohmann::json::parse(j.dump());
    write_report_and_say(jj, *o.report, std::nullopt, true, dir);
  }
  return r.partial ? 130 : ok;
}

}  // namespace rampart::cli
