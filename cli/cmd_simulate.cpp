#include "cmd_simulate.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/data/checks.h>
#include <rampart/data/scenario.h>
#include <rampart/data/scenario_run.h>
#include <rampart/data/vtk_snapshot.h>
#include <rampart/engine/error.h>
#include <rampart/reports/simulation_output.h>
#include <rampart/reports/text_table.h>

#include "cli_support.h"

namespace rampart::cli {

std::shared_ptr<SimulateOptions> setup_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate", "Run a flume or slope scenario with the DEM engine and record load cells and probes");
  sub->add_option("SCENARIO", o->scenario, "Embedded scenario name (see `rampart scenarios`) or a scenario TOML file")->required();
  add_optional(*sub, "--out", o->out, "Output folder (default: ./<scenario>-seed<N>)");
  sub->add_option("--seed", o->seed, "Random seed (default: the scenario's [run] seed)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62))
      ->each([o](const std::string&) { o->seed_given = true; });
  sub->add_option("--threads", o->threads, "OpenMP threads (0: all cores; results are identical for any count)")
      ->check(CLI::Range(0, 1024));
  add_optional(*sub, "--duration", o->duration_s, "Simulate this many seconds after the gate opens instead of the scenario's");
  add_optional(*sub, "--snapshots", o->snapshot_interval_s, "Write VTK particle snapshots (.vtp + .pvd) every this many seconds");
  sub->add_flag("--quiet", o->quiet, "No progress line");
  sub->add_flag("--dry-run", o->dry_run, "Build the set-up, print particles, time step and the cost of the run, and stop");
  sub->footer(
      "\nWrites into the output folder: force.csv (t_s,F_total_N,F_cell1_N,...), probe-<name>.csv\n"
      "(t_s,v_mean_mps,h_flow_m,Fr,n_particles,mass_kg), summary.json and, with --snapshots,\n"
      "snapshots/particles.pvd. A run whose deposit comes to rest stops there and its records hold the values at\n"
      "rest to the duration (summary.json rest_from_s; [run] stop_at_rest = false runs to the end).\n"
      "Ctrl-C stops the run; what was simulated is written, marked partial.\n");
  return o;
}

int run_simulate(const SimulateOptions& o) {
  data::Scenario sc = data::load_scenario(o.scenario);
  std::vector<std::string> overrides;
  if (o.duration_s) {
    sc.duration_s = data::check_positive(*o.duration_s, "--duration", "s");
    overrides.push_back(fmt::format("--duration {}", sc.duration_s));
  }
  if (o.snapshot_interval_s) sc.snapshot_interval_s = data::check_positive(*o.snapshot_interval_s, "--snapshots", "s");
  const std::uint64_t seed = o.seed_given ? o.seed : sc.seed;
  if (o.dry_run) {
    const RunCost c = estimate_run_cost(sc, seed, o.threads);
    std::printf("%s: %zu spheres, time step %.3g s (the engine's automatic step: %.3g s)\n"
                "flow: %.0f steps = %.3g particle-steps; settling: at most %.0f steps (%.3g s)\n",
                sc.name.c_str(), c.spheres, c.dt_s, c.dt_recommended_s, c.flow_steps, c.flow_steps * static_cast<double>(c.spheres),
                c.settle_steps_max, sc.settle.max_time_s);
    if (const auto w = data::time_step_warning(c.dt_s, c.dt_recommended_s)) std::printf("warning: %s\n", w->c_str());
    std::printf("estimated wall time of the flow on this kind of machine: %s (1 thread), %s (2 threads)\n",
                clock_text(c.flow_s_one_thread).c_str(), clock_text(c.flow_s_two_threads).c_str());
    return ok;
  }
  const std::filesystem::path dir = o.out ? std::filesystem::path(*o.out) : std::filesystem::path(fmt::format("{}-seed{}", sc.name, seed));
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("--out {}: cannot create the folder: {}", dir.string(), ec.message()));

  const bool tty = !o.quiet && isatty(fileno(stderr));
  data::RunControl control;
  StopOnInterrupt interrupt;
  control.stop = interrupt.flag();
  if (tty) {
    control.progress = [](std::string_view phase, double t, double t_end, std::size_t n, double wall) {
      const double frac = t_end > 0 ? t / t_end : 0.0;
      const double eta = phase == "flow" && frac > 0 ? wall / frac * (1.0 - frac) : -1.0;
      std::fprintf(stderr, "\r%s t = %.3f s of %.3g s (%3.0f %%), %zu particles, %s elapsed, ETA %s   ",
                   std::string(phase).c_str(), t, t_end, 100.0 * frac, n, clock_text(wall).c_str(),
                   phase == "flow" ? clock_text(eta).c_str() : "after settling");
      std::fflush(stderr);
    };
  }
  std::vector<data::PvdEntry> pvd;
  if (sc.snapshot_interval_s > 0) {
    std::filesystem::create_directories(dir / "snapshots", ec);
    if (ec) throw IoError(fmt::format("{}: cannot create the folder: {}", (dir / "snapshots").string(), ec.message()));
    control.snapshot = [&](const engine::Simulation& sim, std::size_t k) {
      const std::string name = fmt::format("particles_{:06}.vtp", k);
      data::write_file_atomically(dir / "snapshots" / name, data::vtp_text(sim.particles()));
      pvd.push_back({sim.time_s(), name});
      data::write_file_atomically(dir / "snapshots" / "particles.pvd", data::pvd_text(pvd));  // complete after every snapshot
    };
  }
  const data::RunResult run = data::run_scenario(sc, seed, o.threads, control);
  if (tty) std::fprintf(stderr, "\n");

  reports::Provenance prov{command_line(), sc.name, sc.origin, reports::fnv1a64_hex(sc.text)};
  reports::RunOutputNotes notes{overrides, {}};
  if (sc.snapshot_interval_s > 0) notes.files.push_back("snapshots/particles.pvd");
  auto j = reports::write_simulation_outputs(dir, sc, run, prov, notes);
  const auto show = [&](const char* key) { return j[key].is_null() ? std::string("-") : reports::num(j[key].get<double>()); };
  reports::TextTable t({"quantity", "value"});
  for (const char* k : {"F_peak_N", "F_peak_smoothed_N", "t_peak_s", "t_arrival_s", "F_late_N", "h_deposit_m", "m_retained_kg",
                        "v_probe_mps", "h_flow_m", "Fr", "alpha", "K"}) {
    t.row({k, show(k)});
  }
  std::printf("%s: %s (seed %llu, %zu particles, %llu steps of %.3g s, %.1f s wall)\n%s", sc.name.c_str(),
              run.partial ? "PARTIAL" : "done", static_cast<unsigned long long>(seed), run.n_particles,
              static_cast<unsigned long long>(run.flow_steps), run.dt_s, run.wall_s, t.str().c_str());
  for (const auto& w : j["warnings"]) std::printf("warning: %s\n", w.get<std::string>().c_str());
  std::printf("wrote %s\n", (dir / "summary.json").string().c_str());
  return run.partial ? 130 : ok;
}

void setup_scenarios(CLI::App& app) { app.add_subcommand("scenarios", "List the embedded scenarios"); }

int run_scenarios() {
  reports::TextTable t({"name", "title"});
  for (const auto& name : data::embedded_scenario_names()) {
    const auto sc = data::load_scenario(name);
    t.row({name, sc.title + (sc.quick ? " [quick variant]" : "")});
  }
  std::printf("%s", t.str().c_str());
  return ok;
}

}  // namespace rampart::cli
