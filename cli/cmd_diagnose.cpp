#include "cmd_diagnose.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <rampart/data/checks.h>
#include <rampart/data/diagnosis_run.h>
#include <rampart/data/job_runner.h>
#include <rampart/data/recording.h>
#include <rampart/data/scenario.h>
#include <rampart/engine/error.h>
#include <rampart/reports/diagnosis_output.h>
#include <rampart/reports/text_table.h>

#include "cli_support.h"

namespace rampart::cli {

std::shared_ptr<DiagnoseOptions> setup_diagnose(CLI::App& app) {
  auto o = std::make_shared<DiagnoseOptions>();
  auto* sub = app.add_subcommand("diagnose", "Locate where a simulation departs from a recording, name the physics left out, fit it, "
                                             "and show the fit improve");
  sub->add_option("SCENARIO", o->scenario, "Embedded scenario name or a scenario TOML file")->required();
  sub->add_option("RECORDING", o->recording, "Recorded force CSV: t_s and F_total_N and/or F_cell<k>_N, any sampling rate")->required();
  add_optional(*sub, "--probe", o->probe, "Recorded probe CSV: t_s,v_mean_mps,h_flow_m[,n_particles]");
  add_optional(*sub, "--observed", o->observed, "Observed deposit JSON: {\"deposit_height_m\": …, \"retained_mass_kg\": …}");
  add_optional(*sub, "--gate-time", o->gate_time_s, "Time in the recording's clock at which the gate opened, s (default 0: the record "
                                                     "starts at the opening, as the scenario's runs do); earlier samples are dropped");
  add_optional(*sub, "--out", o->out, "Output folder (default ./<recording stem>-diagnosis)");
  add_optional(*sub, "--budget-runs", o->budget_runs, "Most scenario runs to spend (default: as planned, about 25 for 9 candidates)");
  add_optional(*sub, "--seeds", o->seeds, "Seeds of the noise-band ensemble and of the verification (default 5)");
  add_optional(*sub, "--max-seeds", o->max_seeds, "Most ensemble seeds when a feature lies beyond 3σ but inside the gate of the seeds "
                                                  "run: the band is extended by --seeds at a time (default 15; = --seeds: never)");
  add_optional(*sub, "--signature-seeds", o->signature_seeds, "Seeds of each candidate's probe run (default 1); each adds a run per "
                                                              "candidate and steadies its signature by √seeds");
  add_optional(*sub, "--mechanisms", o->mechanisms, "Comma-separated candidates (default all): rolling_resistance, sidewall_friction, …");
  add_optional(*sub, "--run-cache", o->run_cache, "Folder of finished runs shared between diagnoses of one scenario (reused only by the "
                                                  "same build; default $RAMPART_RUN_CACHE, else $XDG_CACHE_HOME/rampart/runs or "
                                                  "~/.cache/rampart/runs)");
  add_optional(*sub, "--run-cache-max-mb", o->run_cache_max_mb, "Most megabytes the run cache keeps: when a diagnosis ends, the least "
                                                                "recently used runs beyond it are removed (default "
                                                                "$RAMPART_RUN_CACHE_MAX_MB, else 2000; a flume-A run is about 0.2 MB)");
  sub->add_flag("--no-run-cache", o->no_run_cache, "Run everything afresh and keep nothing (as RAMPART_RUN_CACHE=off)")
      ->excludes("--run-cache")
      ->excludes("--run-cache-max-mb");
  sub->add_option("--threads", o->threads, "Cores for the runs (0: all); results do not depend on it")->check(CLI::Range(0, 1024));
  sub->add_flag("--quick", o->quick, "A first answer: the ensemble and the signatures, candidates ranked, no confirmation, fit or verification runs");
  sub->add_flag("--quiet", o->quiet, "No progress line");
  sub->add_flag("--dry-run", o->dry_run, "Read the inputs and print the plan: candidates, the runs made whatever the recording, how "
                                         "many the run cache holds, and the cost; run nothing");
  sub->footer("\nWrites into the output folder: diagnosis.json (verdict, mismatch, candidates, selected, rmse_before_N, rmse_after_N,\n"
              "rmse_floor_N, improvement, summary), diagnosis-force.csv, diagnosis-features.csv, diagnosis-candidates.csv.\n"
              "Verdicts: no-significant-mismatch | explained | unexplained. Method: docs/diagnosis.md.\n");
  return o;
}

namespace {

// Where finished runs are kept: the option, else RAMPART_RUN_CACHE (a folder; "off" or empty:
// none), else the user's cache folder (XDG base directories). On by default because the ensemble
// and the signatures do not depend on the recording: a second recording of a scenario costs only
// its confirmation, fit and verification (docs/diagnosis.md, "Run cache"). A cached run is the
// run itself, keyed by the build, so it changes no result.
struct RunCacheChoice {
  std::optional<std::filesystem::path> folder;
  std::string source;  // how it was chosen, for messages
  bool asked = false;  // named by the user (an error if unusable) rather than the default (a warning)
};

RunCacheChoice choose_run_cache(const DiagnoseOptions& o) {
  if (o.no_run_cache) return {};
  if (o.run_cache) return {std::filesystem::path(*o.run_cache), "--run-cache", true};
  if (const char* env = std::getenv("RAMPART_RUN_CACHE")) {
    const std::string v = env;
    if (v.empty() || v == "off") return {};
    return {std::filesystem::path(v), "RAMPART_RUN_CACHE", true};
  }
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && std::filesystem::path(xdg).is_absolute()) return {std::filesystem::path(xdg) / "rampart" / "runs", "the default run cache", false};
  const char* home = std::getenv("HOME");
  if (home && *home) return {std::filesystem::path(home) / ".cache" / "rampart" / "runs", "the default run cache", false};
  return {};
}

// The run cache's cap: the option, else RAMPART_RUN_CACHE_MAX_MB, else 2000 MB (about 10 000 flume-A
// runs, some 200 diagnoses' fresh runs). A cap, because the cache is on by default and the runs of
// every older build stay there, never hit again.
std::uintmax_t run_cache_cap_bytes(const DiagnoseOptions& o) {
  constexpr double default_mb = 2000.0, max_mb = 1e9, mb = 1e6;  // SI megabytes
  const auto bytes = [&](double v) { return static_cast<std::uintmax_t>(std::llround(v * mb)); };
  if (o.run_cache_max_mb) {
    const double v = data::check_positive(*o.run_cache_max_mb, "--run-cache-max-mb", "MB");
    if (v > max_mb) throw InputError(fmt::format("--run-cache-max-mb {}: allowed: at most {:g} MB", v, max_mb));
    return bytes(v);
  }
  const char* env = std::getenv("RAMPART_RUN_CACHE_MAX_MB");
  if (!env || !*env) return bytes(default_mb);
  char* end = nullptr;
  const double v = std::strtod(env, &end);
  if (end == env || *end != '\0' || !std::isfinite(v) || v <= 0.0 || v > max_mb) {
    throw InputError(fmt::format("RAMPART_RUN_CACHE_MAX_MB = \"{}\": not a size in MB; allowed: a number above 0 and at most {:g} "
                                 "(megabytes), or unset for the default {:g}",
                                 env, max_mb, default_mb));
  }
  return bytes(v);
}

// --dry-run: what the diagnosis will run and cost, before a run is made. The runs of each stage
// go two at a time on two cores (one thread each), so the wall is the runs' cost over the cores.
int print_plan(const data::Scenario& sc, const data::DiagnosisOptions& opts, int cores) {
  const data::DiagnosisPlan plan = data::plan_diagnosis(sc, opts);
  const RunCost cost = estimate_run_cost(sc, sc.seed, 1);
  std::printf("%s: a diagnosis plan (nothing run)\n", sc.name.c_str());
  for (const auto& n : plan.notes) std::printf("  note: %s\n", n.c_str());
  reports::TextTable t({"candidate", "sub-model", "parameter", "scenario", "probe", "bounds", "cost of a run"});
  for (const auto& m : plan.library) {
    const std::string probe = std::isfinite(m.probe_other) ? fmt::format("{:.4g}, {:.4g}", m.probe, m.probe_other) : fmt::format("{:.4g}", m.probe);
    t.row({m.name, m.what, m.parameter + (m.unit == "-" ? "" : " (" + m.unit + ")"), fmt::format("{:.4g}", m.nominal), probe,
           m.discrete ? "off or on" : fmt::format("{:.4g} to {:.4g}", m.lo, m.hi), fmt::format("x{:.3g}", m.cost_factor)});
  }
  std::printf("%s", t.str().c_str());
  const double independent = plan.ensemble_seeds + plan.probe_run_equivalents;
  const double cached = plan.cached_ensemble + plan.cached_probe_run_equivalents;
  std::printf("runs whatever the recording: %d ensemble seeds (up to %d while a feature is undecided) and %d probe runs, %.3g "
              "run-equivalents; in the run cache: %d ensemble seeds and %d probe runs (%s)\n",
              plan.ensemble_seeds, plan.ensemble_max_seeds, plan.probe_runs, independent, plan.cached_ensemble, plan.cached_probes,
              opts.run_cache ? opts.run_cache->string().c_str() : "no run cache");
  std::printf("the least in all, with the confirmation, fit and verification as planned: %d run-equivalents (more where a clump "
              "candidate is confirmed); the rules that add runs where the recording asks (a longer band, second probe seeds, ties, "
              "refinement, pairs) took flume-A's LIGGGHTS recordings to 40-90 (docs/diagnosis.md)\n",
              plan.least_run_equivalents);
  const double per_run_s = cost.flow_s_one_thread;
  const double lanes = std::max(1, cores);
  std::printf("a run: %zu spheres, %.0f flow steps of %.3g s, about %s on one thread; the least in all about %s on %d cores%s\n",
              cost.spheres, cost.flow_steps, cost.dt_s, clock_text(per_run_s).c_str(),
              clock_text(plan.least_run_equivalents * per_run_s / lanes).c_str(), cores,
              cached > 0 ? fmt::format(", {} with the cached runs", clock_text(std::max(0.0, plan.least_run_equivalents - cached) * per_run_s / lanes)).c_str()
                         : "");
  return ok;
}

}  // namespace

int run_diagnose(const DiagnoseOptions& o) {
  const data::Scenario sc = data::load_scenario(o.scenario);
  data::RecordingFiles files{o.recording, {}, {}};
  if (o.probe) files.probe_csv = *o.probe;
  if (o.observed) files.observed_json = *o.observed;
  if (o.gate_time_s) files.gate_time_s = data::check_non_negative(*o.gate_time_s, "--gate-time", "s");
  const double probe_len = sc.probes.empty() ? 0.0 : sc.probes[0].x_max_m - sc.probes[0].x_min_m;
  const data::Recording rec = data::read_recording(files, sc.barrier.load_cells, probe_len);

  data::DiagnosisOptions opts;
  opts.quick = o.quick;
  if (o.seeds) {
    opts.ensemble_seeds = opts.verify_seeds =
        static_cast<int>(data::check_whole(*o.seeds, 2, 50, "--seeds", " (5 or more for a band worth the name)"));
  }
  if (o.max_seeds) {
    opts.ensemble_max_seeds = static_cast<int>(data::check_whole(*o.max_seeds, opts.ensemble_seeds, 100, "--max-seeds",
                                                                 " (at least --seeds)"));
  }
  if (o.signature_seeds) {
    opts.signature_seeds = static_cast<int>(data::check_whole(*o.signature_seeds, 1, opts.ensemble_seeds, "--signature-seeds",
                                                              " (at most --seeds: each probe seed is paired with an ensemble seed)"));
  }
  if (o.budget_runs) {
    opts.budget_runs = static_cast<int>(data::check_whole(*o.budget_runs, 1, std::nullopt, "--budget-runs"));
  }
  if (o.mechanisms) {
    std::stringstream ss(*o.mechanisms);
    for (std::string m; std::getline(ss, m, ',');) opts.mechanisms.push_back(m);
  }
  const RunCacheChoice cache = choose_run_cache(o);
  if (cache.folder) opts.run_cache_max_bytes = run_cache_cap_bytes(o);  // before the folder is made: a bad cap leaves nothing
  if (cache.folder && o.dry_run) {
    opts.run_cache = *cache.folder;  // only read: a plan makes no folder
  } else if (cache.folder) {
    std::error_code ec;
    std::filesystem::create_directories(*cache.folder, ec);
    if (ec || !std::filesystem::is_directory(*cache.folder)) {
      const std::string why = fmt::format("{} {}: cannot create the folder{}", cache.source, cache.folder->string(),
                                          ec ? ": " + ec.message() : std::string());
      if (cache.asked) throw IoError(why + "; allowed: a folder that can be created and written");
      std::fprintf(stderr, "rampart diagnose: warning: %s; the runs are made afresh and not kept (--run-cache DIR to choose one)\n", why.c_str());
    } else {
      opts.run_cache = *cache.folder;
    }
  }
  const int cores = cores_to_use(o.threads);
  if (o.dry_run) return print_plan(sc, opts, cores);
  data::LocalJobRunner runner(cores);
  StopOnInterrupt interrupt;
  opts.stop = interrupt.flag();
  ProgressLine progress(o.quiet);
  opts.progress = progress.callback();
  const auto r = data::run_diagnosis(sc, rec, runner, opts);
  progress.finish();
  const std::filesystem::path dir =
      o.out ? std::filesystem::path(*o.out) : std::filesystem::path(std::filesystem::path(o.recording).stem().string() + "-diagnosis");
  reports::Provenance prov{command_line(), sc.name, sc.origin, reports::fnv1a64_hex(sc.text)};
  reports::write_diagnosis_outputs(dir, r, prov, files);

  reports::TextTable t({"feature", "recording", "simulated", "z"});
  for (const auto& d : r.before) {
    t.row({d.name + (d.significant ? " *" : d.gates ? "" : " (no gate)"), reports::num(d.observed), reports::num(d.predicted),
           std::isfinite(d.z) ? fmt::format("{:+.1f}", d.z) : "-"});
  }
  std::printf("%s vs %s: %d runs (%d reused), %.0f s; sensor noise %.3g N, time shift %+.3f s\n%s", sc.name.c_str(), o.recording.c_str(), r.runs, r.runs_reused,
              r.wall_s, r.noise_sd_N, r.time_shift_s, t.str().c_str());
  if (!r.candidates.empty()) {
    reports::TextTable c({"rank", "mechanism", "estimate", "delta_chi2", "chi2 confirmed", "its largest terms"});
    for (const auto& x : r.candidates) {
      c.row({std::to_string(x.rank), x.mechanism, fmt::format("{} = {}", x.parameter, reports::num(x.parameter_estimate)),
             reports::num(x.delta_chi2), x.confirmed_chi2 ? reports::num(*x.confirmed_chi2) : "-",
             x.confirmed_chi2_terms ? reports::largest_chi2_terms(data::named_chi2_terms(*x.confirmed_chi2_terms, r.before)) : "-"});
    }
    std::printf("chi2 of the scenario as it is (fit measure): %s\n", reports::num(r.chi2_nominal).c_str());
    std::printf("%s", c.str().c_str());
  }
  if (r.pair_trial) {
    const auto& t = *r.pair_trial;
    std::printf("pair: %s %s = %s with %s %s (chi2 %s against %s alone)\n", t.mechanism.c_str(), t.parameter.c_str(),
                reports::num(t.value).c_str(), r.selected ? r.selected->mechanism.c_str() : "-", t.kept ? "kept" : "not kept",
                reports::num(t.chi2_pair).c_str(), reports::num(t.chi2_single).c_str());
  }
  std::printf("RMSE of F_total: before %.3g N, floor %.3g N%s\nverdict: %s\n%s\n", r.rmse_before_N, r.rmse_floor_N,
              r.rmse_after_N ? fmt::format(", after {:.3g} N", *r.rmse_after_N).c_str() : "", r.verdict.c_str(), r.summary.c_str());
  for (const auto& w : r.warnings) std::printf("warning: %s\n", w.c_str());
  std::printf("wrote %s\n", (dir / "diagnosis.json").string().c_str());
  return ok;
}

}  // namespace rampart::cli
