#include <rampart/data/diagnosis_run.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <random>
#include <span>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <rampart/data/design_run.h>
#include <rampart/data/run_cache.h>
#include <rampart/data/scenario_run.h>
#include <rampart/design/signal.h>
#include <rampart/engine/error.h>
#include <rampart/engine/generation.h>

namespace rampart::data {

namespace {

// " J/m^3" after a number in a sentence; nothing for a dimensionless parameter (unit "-").
std::string unit_text(const std::string& unit) { return unit == "-" || unit.empty() ? std::string() : " " + unit; }

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// No feature left out of the fit's χ² (the jackknife leaves one out at a time).
constexpr std::size_t none_left_out = std::numeric_limits<std::size_t>::max();

struct RunSet {
  std::vector<design::RunRecord> records;
  std::vector<std::vector<design::Feature>> features;
  std::vector<std::vector<double>> totals;
  std::vector<std::vector<std::vector<double>>> cells;  // [run][cell][sample]
  std::vector<std::string> failed;  // per run: why it could not be run (empty: it ran)
};

// One run of the diagnosis: the scenario with a mechanism applied, a seed, and the label that
// names the change (the run cache's key with the scenario text, seed and build).
struct RunJob {
  Scenario scenario;
  std::uint64_t seed = 1;
  std::string label;
  double cost = 1.0;  // relative to the scenario's own run (the mechanism's cost factor)
  // A candidate's run (a mechanism applied by the diagnosis, not the scenario as given) that goes
  // unstable is run again at the engine's suggested time step (run_scenario_rerunning_unstable).
  bool retry_unstable = false;
  // A candidate run that stays unstable (in the screening, confirmation, refinement, ties or fit;
  // ensure's may_fail) leaves its value out instead of ending the diagnosis (in the verification
  // the value keeps the seeds that ran; a pair is not tried), with a warning: a re-probe of
  // polydispersity at w = 0.71 on flume-A (grains 0.29–1.71 d̄ of soft Hertz spheres,
  // E = 5 MPa) reached an overlap of 0.4 of the small grains' radius in the impact at 1.3e-5 s
  // and again at a quarter of that step — the model's softness, not the time step — and had ended
  // the diagnosis of a LIGGGHTS recording with a size spread of 0.5.
  bool may_fail = false;
};

// Reruns of an unstable candidate run at the suggested (halved) step: one, as an overlap limit
// that the softness sets is not cured by a smaller step and each rerun costs twice the last.
constexpr int max_unstable_reruns = 1;
// Pairs run (step 8): the next second candidate only when the one before was not kept.
constexpr std::size_t max_pair_trials = 2;

// The library a diagnosis uses: the scenario's (mechanism_library), narrowed to --mechanisms.
std::vector<Mechanism> library_for(const Scenario& sc, const DiagnosisOptions& o, std::vector<std::string>* notes) {
  auto lib = mechanism_library(sc, notes);
  if (!o.mechanisms.empty()) {
    for (const auto& m : o.mechanisms) {
      if (std::find(mechanism_names().begin(), mechanism_names().end(), m) == mechanism_names().end()) {
        throw InputError(fmt::format("--mechanisms {}: unknown mechanism; allowed: {}", m, fmt::join(mechanism_names(), ", ")));
      }
    }
    std::erase_if(lib, [&](const Mechanism& m) { return std::find(o.mechanisms.begin(), o.mechanisms.end(), m.name) == o.mechanisms.end(); });
  }
  return lib;
}

// The options as a diagnosis runs them. Quick keeps the ensemble: with 3 seeds the Student-t
// band is ~19σ wide and hides most mismatches (5 seeds: ~6.6σ); it saves the confirmation, fit
// and verification runs.
DiagnosisOptions as_run(DiagnosisOptions o) {
  if (o.quick) o.confirm_candidates = 0, o.fit_evaluations = 0, o.verify_seeds = 0;
  return o;
}

// A library entry's probe values: its probe, and the other side's for a parameter the scenario has.
std::vector<double> probe_values(const Mechanism& m) {
  std::vector<double> v{m.probe};
  if (std::isfinite(m.probe_other)) v.push_back(m.probe_other);
  return v;
}

// The runs a diagnosis plans before the recording adds any (the --budget-runs count):
// ensemble + one probe per library entry + confirmation and fit steps + verification (and its
// pairs), in scenario-run equivalents, the costliest candidate's factor for the later stages.
int planned_run_equivalents(const std::vector<Mechanism>& lib, const DiagnosisOptions& o) {
  double n = o.ensemble_seeds;
  double worst = 1.0;
  for (const auto& m : lib) n += m.cost_factor * o.signature_seeds, worst = std::max(worst, m.cost_factor);
  n += worst * ((o.confirm_candidates + o.fit_evaluations) * (o.signature_seeds + 1) + o.verify_seeds * (o.try_pairs ? 1 + static_cast<double>(max_pair_trials) : 1));
  return static_cast<int>(std::ceil(n));
}

// The label of a run with a mechanism applied (the run cache's key names the change by it).
std::string run_label(const Mechanism& m, double value) { return fmt::format("{} [{}] {} = {:.17g}", m.name, m.what, m.parameter, value); }
constexpr const char* ensemble_label = "as given";

// The run cache's key of a run: no thread count, as the engine's results do not depend on it
// (docs/engine.md).
std::string run_key(const std::string& build, const std::string& scenario_hash, const std::string& label, std::uint64_t seed) {
  return fmt::format("build {} | scenario {} | {} | seed {}", build, scenario_hash, label, seed);
}

// Where a recording's force and probe records end (with half a sample's slack), s.
struct Span {
  double force_s = 0.0, probes_s = 0.0;
};

struct Runner {
  JobRunner& runner;
  const DiagnosisOptions& options;
  double interval_s;
  design::FeatureOptions features;
  int& runs;
  int& reused;
  std::string scenario_hash;
  std::optional<RunCache> cache;
  std::string phase;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  std::vector<std::string> reruns{};  // a note for each candidate run taken again at a smaller step
  // Per stage, in the order first met: its fresh run-equivalents, cache hits and wall time — where
  // a diagnosis's cost went (a note at its end).
  struct StageCost {
    std::string phase;
    double fresh = 0.0;
    int hits = 0;
    double wall_s = 0.0;
  };
  std::vector<StageCost> stages{};
  // Each run's records are read up to the recording's ends (none given: whole).
  Span until{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};

  // `runs` counts scenario-run equivalents (each fresh run weighted by its cost), `reused` the
  // cache hits.
  RunSet run(const std::vector<RunJob>& jobs_in) {
    RunSet out;
    out.records.resize(jobs_in.size());
    out.failed.resize(jobs_in.size());
    std::mutex m;
    std::size_t done = 0, hits = 0;
    double fresh_cost = 0.0;
    const std::string build = cache ? RunCache::build_tag() : std::string();
    const auto key_of = [&](const RunJob& in) { return run_key(build, scenario_hash, in.label, in.seed); };
    const auto reruns_allowed = [](const RunJob& in) { return in.retry_unstable ? max_unstable_reruns : 0; };
    const auto progress = [&] {
      if (!options.progress) return;
      const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      options.progress(fmt::format("diagnose: {} {}/{} runs, {:.0f} s", phase, done, jobs_in.size(), w));
    };
    const auto fail = [&](std::size_t k, const std::string& message, bool hit) {
      std::lock_guard lock(m);
      out.failed[k] = fmt::format("diagnosis run {} (seed {}): {}", jobs_in[k].label, jobs_in[k].seed, message);
      ++done;
      hits += hit ? 1 : 0;
      fresh_cost += hit ? 0.0 : jobs_in[k].cost;
    };
    const auto finish = [&](std::size_t k, design::RunRecord rec, bool hit) {
      rec.force = design::resample_force(rec.force, interval_s);
      design::keep_until(rec, until.force_s, until.probes_s);
      std::lock_guard lock(m);
      out.records[k] = std::move(rec);
      ++done;
      hits += hit ? 1 : 0;
      fresh_cost += hit ? 0.0 : jobs_in[k].cost;
      progress();
    };
    // The runs the cache holds are read first, so that the job runner shares the cores among the
    // runs to be made only: a batch of one cached and two fresh runs would otherwise run one fresh
    // run beside the cached one's idle core, and the other after it (LocalJobRunner's tail).
    std::vector<std::size_t> fresh;
    for (std::size_t k = 0; k < jobs_in.size(); ++k) {
      const auto& in = jobs_in[k];
      if (cache) {
        const std::string key = key_of(in);
        if (auto rec = cache->load(key)) {
          finish(k, std::move(*rec), true);
          continue;
        }
        // A run that must not fail is made again, for the engine's own account of it.
        if (in.may_fail) {
          if (const auto message = cache->load_failure(key, reruns_allowed(in))) {
            fail(k, *message, true);
            continue;
          }
        }
      }
      fresh.push_back(k);
    }
    std::vector<Job> jobs;
    for (const std::size_t k : fresh) {
      jobs.push_back({fmt::format("{} {}", phase, k), [&, k](int threads) {
                        const auto& in = jobs_in[k];
                        RunControl c;
                        c.stop = options.stop;
                        const auto rerun = [&](const Instability& e) {
                          std::lock_guard lock(m);
                          reruns.push_back(fmt::format("{} (seed {}) went unstable at a time step of {:.4g} s and was run again at {:.3g} s",
                                                       in.label, in.seed, e.time_step_s, e.suggested_time_step_s));
                        };
                        std::optional<RunResult> ran;
                        try {
                          ran = run_scenario_rerunning_unstable(in.scenario, in.seed, threads, c, reruns_allowed(in), rerun);
                        } catch (const Instability& e) {
                          if (!in.may_fail) {
                            throw Instability(fmt::format("diagnosis run {} (seed {}): {}", in.label, in.seed, e.what()), e.time_step_s,
                                              e.suggested_time_step_s);
                          }
                          if (cache) cache->store_failure(key_of(in), reruns_allowed(in), e.what());
                          return fail(k, e.what(), false);
                        }
                        auto& r = *ran;
                        if (r.partial) throw InputError("diagnosis interrupted");
                        if (cache) cache->store(key_of(in), r.record);
                        finish(k, std::move(r.record), false);
                      },
                      jobs_in[k].cost});
    }
    const auto t_batch = std::chrono::steady_clock::now();
    runner.run_all(jobs);
    runs += static_cast<int>(std::ceil(fresh_cost - 1e-9));
    reused += static_cast<int>(hits);
    auto stage = std::find_if(stages.begin(), stages.end(), [&](const StageCost& c) { return c.phase == phase; });
    if (stage == stages.end()) stage = stages.insert(stages.end(), StageCost{phase});
    stage->fresh += fresh_cost, stage->hits += static_cast<int>(hits);
    stage->wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_batch).count();
    for (std::size_t k = 0; k < out.records.size(); ++k) {
      const auto& r = out.records[k];
      out.features.push_back(out.failed[k].empty() ? design::extract_features(r, features) : std::vector<design::Feature>{});
      out.totals.push_back(r.force.total_N);
      out.cells.push_back(r.force.cell_N);
    }
    return out;
  }
};

double chi2_of(const std::vector<design::FeatureDeviation>& d) {
  double s = 0.0;
  for (const auto& x : d) {
    if (std::isfinite(x.z)) s += x.z * x.z;
  }
  return s;
}

std::vector<double> column_means(const std::vector<std::vector<design::Feature>>& runs) {
  const auto st = design::feature_stats(runs);
  return st.mean;
}

std::string signed_percent(double observed, double predicted) {
  if (!std::isfinite(observed) || !std::isfinite(predicted) || predicted == 0.0) return "";
  return fmt::format(" ({:+.0f} %)", 100.0 * (observed - predicted) / std::abs(predicted));
}

}  // namespace

std::vector<std::pair<std::string, double>> named_chi2_terms(const Chi2Terms& terms, const std::vector<design::FeatureDeviation>& before) {
  std::vector<std::pair<std::string, double>> out{{chi2_history_label, terms.history}, {chi2_penalty_label, terms.scatter_penalty}};
  for (std::size_t i = 0; i < std::min(terms.feature.size(), before.size()); ++i) {
    if (std::isfinite(terms.feature[i])) out.emplace_back(before[i].name, terms.feature[i]);
  }
  return out;
}

DiagnosisPlan plan_diagnosis(const Scenario& sc, const DiagnosisOptions& o_in) {
  const DiagnosisOptions o = as_run(o_in);
  DiagnosisPlan plan;
  plan.library = library_for(sc, o, &plan.notes);
  plan.ensemble_seeds = o.ensemble_seeds;
  plan.ensemble_max_seeds = std::max(o.ensemble_max_seeds, o.ensemble_seeds);
  std::optional<RunCache> cache;  // a folder not made yet holds nothing, and a plan makes none
  if (o.run_cache && std::filesystem::is_directory(*o.run_cache)) cache.emplace(*o.run_cache);
  const std::string build = cache ? RunCache::build_tag() : std::string(), hash = fnv1a64_hex(sc.text);
  const auto cached = [&](const std::string& label, int seed_index) {
    return cache && cache->contains(run_key(build, hash, label, o.first_seed + static_cast<std::uint64_t>(seed_index)));
  };
  for (int k = 0; k < o.ensemble_seeds; ++k) plan.cached_ensemble += cached(ensemble_label, k) ? 1 : 0;
  for (const auto& m : plan.library) {
    for (const double x : probe_values(m)) {
      for (int k = 0; k < o.signature_seeds; ++k) {
        ++plan.probe_runs;
        plan.probe_run_equivalents += m.cost_factor;
        if (cached(run_label(m, x), k)) ++plan.cached_probes, plan.cached_probe_run_equivalents += m.cost_factor;
      }
    }
  }
  // The stages after the screening at a sphere candidate's cost (a run of the scenario each).
  plan.least_run_equivalents = static_cast<int>(std::ceil(plan.ensemble_seeds + plan.probe_run_equivalents +
                                                          (o.confirm_candidates + o.fit_evaluations) * (o.signature_seeds + 1) + o.verify_seeds));
  return plan;
}

DiagnosisResult run_diagnosis(const Scenario& sc, const Recording& rec_in, JobRunner& runner, const DiagnosisOptions& o_in) {
  DiagnosisOptions o = as_run(o_in);
  if (o.ensemble_seeds < 2) throw InputError(fmt::format("ensemble of {} seeds: allowed: at least 2 (the issue asks for 5)", o.ensemble_seeds));
  const auto t0 = std::chrono::steady_clock::now();
  DiagnosisResult out;
  const int cells = sc.barrier.load_cells;
  // One grid: the coarser of the recording's and the load cells' sampling.
  out.interval_s = std::max(rec_in.interval_s, 1.0 / sc.load_cell_rate_Hz);
  design::RunRecord rec = rec_in.record;
  rec.force = design::resample_force(rec.force, out.interval_s);
  rec.slope_deg = sc.slope_deg.value_or(0.0);
  rec.g_mps2 = sc.g_mps2;
  rec.barrier_width_m = sc.barrier.width_m;
  if (!rec.probes.empty() && !sc.probes.empty()) rec.probes[0].length_m = sc.probes[0].x_max_m - sc.probes[0].x_min_m;
  // One span for the recording and the runs, so that the late window, the second peak's search
  // and the probe's stop are read at the same times in both: the shorter one sets it, for the
  // force and the probe each (a flow-height gauge may have recorded only the approach).
  Span span;
  {
    const double slack_s = 0.5 * out.interval_s, duration_s = sc.duration_s;
    const auto end_of = [](const std::vector<double>& t) { return t.empty() ? 0.0 : t.back(); };
    const double force_end_s = end_of(rec.force.t_s);
    const bool probe = !rec.probes.empty() && !rec.probes[0].t_s.empty();
    const double probe_end_s = probe ? end_of(rec.probes[0].t_s) : duration_s;
    // The recording's probe samples are 10 ms apart or so: half its own step is its slack.
    const double probe_slack_s = probe && rec.probes[0].t_s.size() >= 2 ? 0.5 * (probe_end_s - rec.probes[0].t_s.front()) /
                                                                              static_cast<double>(rec.probes[0].t_s.size() - 1)
                                                                        : slack_s;
    const auto say = [&](const char* what, double end_s, double sl) {
      if (end_s > duration_s + sl) {
        out.warnings.push_back(fmt::format("the recording's {} runs to {:.4g} s after the gate's opening, past the scenario's duration_s of "
                                           "{:.4g} s: it is compared over the first {:.4g} s only; set [run] duration_s to {:.4g} to use all of it",
                                           what, end_s, duration_s, duration_s, end_s));
      } else if (end_s < duration_s - sl) {
        out.warnings.push_back(fmt::format("the recording's {} ends {:.4g} s after the gate's opening, before the scenario's duration_s of "
                                           "{:.4g} s: every run's is read up to {:.4g} s as well (its late window the recording's); the "
                                           "deposit is each run's at its end",
                                           what, end_s, duration_s, end_s));
      }
    };
    say("force record", force_end_s, slack_s);
    if (probe) say("probe record", probe_end_s, probe_slack_s);
    // Runs end at duration_s: where the recording goes on, the span leaves them whole.
    span = {std::min(force_end_s, duration_s) + slack_s, std::min(probe_end_s, duration_s) + probe_slack_s};
    design::keep_until(rec, span.force_s, span.probes_s);
  }
  std::vector<std::string> lib_notes;
  auto lib = library_for(sc, o, &lib_notes);
  for (auto& n : lib_notes) out.notes.push_back(n);
  if (sc.time_step_s > 0.0) {  // an explicit step: every run of the diagnosis takes it
    const auto sim = engine::Simulation::create(build_simulation_spec(sc, sc.seed, 1));
    if (const auto w = time_step_warning(sim.time_step_s(), sim.recommended_time_step_s())) out.warnings.push_back("scenario: " + *w);
  }
  const auto planned = [&] { return planned_run_equivalents(lib, o); };
  if (o.budget_runs > 0) {
    while (planned() > o.budget_runs && (o.try_pairs || o.fit_evaluations > 1 || o.verify_seeds > 3 || o.confirm_candidates > 1)) {
      if (o.try_pairs) o.try_pairs = false;
      else if (o.verify_seeds > 3) --o.verify_seeds;
      else if (o.fit_evaluations > 1) --o.fit_evaluations;
      else --o.confirm_candidates;
    }
    if (planned() > o.budget_runs) {
      throw InputError(fmt::format("--budget-runs {}: this diagnosis needs at least {} runs ({} ensemble seeds, {} candidates); allowed: "
                                   "a larger budget, --quick, or fewer --mechanisms",
                                   o.budget_runs, planned(), o.ensemble_seeds, lib.size()));
    }
  }

  // The extension of an undecided band spends only what the budget leaves.
  if (o.budget_runs > 0) o.ensemble_max_seeds = std::min(o.ensemble_max_seeds, o.ensemble_seeds + std::max(0, o.budget_runs - planned()));
  o.ensemble_max_seeds = std::max(o.ensemble_max_seeds, o.ensemble_seeds);

  design::FeatureOptions fo;
  fo.summary = summary_options(sc);
  fo.grain_diameter_m = engine::mass_median_diameter_m(sc.size);
  // The arrival is read at a threshold well above the recording's noise, for every record alike
  // (issue 7's "a threshold well above the noise"): where the scenario's own (flume-A: 1 N, the
  // peer's rule) or, without one, the general rule's share of the recording's smoothed peak is not
  // 5σ of it, 5σ is. Why: peer-control with 1 N of white noise on its total "arrived" at 0.005 s,
  // left its noise unmeasured (no quiet samples before that), and was diagnosed as particle
  // friction, `unexplained`, the history at +18 s.d. of its floor. (Without a given threshold each
  // record would take its own, the noise-free runs a lower one than the recording.)
  {
    // A load cell's zero offset first (design::remove_zero_offset): a run reads exactly 0 before
    // the flow arrives.
    const double offset_N = design::remove_zero_offset(rec.force, design::quiet_start(rec.force, fo.summary).until_s);
    if (offset_N != 0.0) {
      out.warnings.push_back(fmt::format("the recording's total reads {:.3g} N before the flow arrives, where every run reads 0: taken as the "
                                         "load cells' zero offset and taken off (each cell its own)",
                                         offset_N));
    }
    const auto quiet = design::quiet_start(rec.force, fo.summary);  // again: the tare moves the crossing
    const double noise_N = design::sensor_noise_sd(rec.force, quiet.until_s);
    const double well_above_N = design::ArrivalThresholdOptions{}.noise_multiple * noise_N;
    if (quiet.threshold_N > 0.0 && well_above_N > quiet.threshold_N) {
      out.warnings.push_back(fmt::format("the recording's noise ({:.3g} N, s.d.) is too large for the arrival threshold of {:.3g} N ({}): the "
                                         "arrival of every record, the runs' and the recording's, is read at {:.3g} N (5 s.d.) instead",
                                         noise_N, quiet.threshold_N,
                                         fo.summary.arrival_threshold_N ? "the scenario's" : "the general rule's share of the peak", well_above_N));
      fo.summary.arrival_threshold_N = well_above_N;
    }
  }
  Runner run{runner, o, out.interval_s, fo, out.runs, out.runs_reused, fnv1a64_hex(sc.text), std::nullopt, "ensemble"};
  if (o.run_cache) {
    run.cache.emplace(*o.run_cache);
    out.notes.push_back(fmt::format("run cache: {} (runs kept there and reused by any diagnosis of this scenario text with this build)",
                                    o.run_cache->string()));
  }
  run.until = span;

  // 1. The noise band: the scenario as it is, several seeds.
  RunSet ens;
  design::FeatureStats stats;
  std::vector<design::Feature> rec_features;
  std::vector<double> sens;
  const auto extend_ensemble = [&](int seeds) {
    std::vector<RunJob> jobs;
    for (auto k = static_cast<int>(ens.records.size()); k < seeds; ++k) {
      jobs.push_back({sc, o.first_seed + static_cast<std::uint64_t>(k), ensemble_label});
    }
    RunSet more = run.run(jobs);
    for (auto& r : more.records) ens.records.push_back(std::move(r));
    for (auto& f : more.features) ens.features.push_back(std::move(f));
    for (auto& t : more.totals) ens.totals.push_back(std::move(t));
    for (auto& c : more.cells) ens.cells.push_back(std::move(c));
    // The recording's cells are the scenario's: their heights come from the runs.
    if (rec_in.has_cells && !ens.records.empty()) rec.force.cell_height_m = ens.records.front().force.cell_height_m;
    stats = design::feature_stats(ens.features);
    rec_features = design::extract_features(rec, fo);
    double t_quiet = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < stats.names.size(); ++i) {
      if (stats.names[i] == "t_arrival_s" && std::isfinite(stats.mean[i])) t_quiet = std::min(t_quiet, stats.mean[i] - 0.05);
    }
    if (std::isfinite(rec_features[0].value)) t_quiet = std::min(t_quiet, rec_features[0].value - 0.05);
    out.noise_sd_N = design::sensor_noise_sd(rec.force, std::isfinite(t_quiet) ? t_quiet : 0.0);
    // Read again with the noise known: the fluctuation over the surge has it taken out (the runs
    // carry none). No other feature depends on it.
    auto fo_recording = fo;
    fo_recording.sensor_noise_sd_N = out.noise_sd_N;
    rec_features = design::extract_features(rec, fo_recording);
    sens = design::sensor_sigma(rec_features, rec.force, out.noise_sd_N, fo);
    for (std::size_t i = 0; i < rec_features.size() && i < sens.size(); ++i) {
      if (rec_features[i].name == "h_deposit_m") sens[i] = std::hypot(sens[i], rec_in.h_deposit_sd_m);
      if (rec_features[i].name == "m_retained_kg") sens[i] = std::hypot(sens[i], rec_in.m_retained_sd_kg);
    }
    out.before = design::compare_features(rec_features, stats, sens, o.z_threshold);
  };
  extend_ensemble(o.ensemble_seeds);
  // Sequential band: a gating feature beyond the normal 3σ but short of the Student-t gate is
  // undecided — the band from five seeds is too uncertain to call it either way (the tiny flume's
  // side-wall friction of 1.0 left 3.5–5.8σ on a feature in each of six recordings, under the
  // 6.6σ gate). More seeds narrow the gate (10: 4.1σ, 15: 3.6σ) until the feature passes it,
  // falls back under 3σ, or the most seeds are run. A clear case costs nothing more.
  // The force history as a whole gates like a feature (design::history_deviation_z), on the
  // ensemble's own seeds' scores. The RMSE before and the floor are the ones reported (step 3).
  const auto update_history = [&] {
    const auto mean = design::mean_series(ens.totals);
    const std::size_t m = std::min(rec.force.total_N.size(), mean.size());
    out.rmse_before_N = design::rmse(std::span(rec.force.total_N).first(m), std::span(mean).first(m));
    out.rmse_seed_N = design::leave_one_out_rmse(ens.totals);
    out.rmse_floor_N = std::sqrt(out.rmse_seed_N * out.rmse_seed_N + out.noise_sd_N * out.noise_sd_N);
    auto& h = out.history;
    h.seed_score_sd_N = design::leave_one_out_rmse_sd(ens.totals);
    h.z = design::history_deviation_z(out.rmse_before_N, out.rmse_floor_N, h.seed_score_sd_N);
    h.gate = design::student_t_threshold(o.z_threshold, static_cast<double>(ens.records.size()) - 1.0);
    h.significant = std::isfinite(h.z) && h.z >= h.gate;
  };
  update_history();
  const auto undecided = [&] {
    bool beyond_normal = std::isfinite(out.history.z) && out.history.z >= o.z_threshold;
    if (out.history.significant) return false;
    for (const auto& d : out.before) {
      if (d.significant) return false;
      if (d.gates && std::isfinite(d.z) && std::abs(d.z) >= o.z_threshold) beyond_normal = true;
    }
    return beyond_normal;
  };
  while (static_cast<int>(ens.records.size()) < o.ensemble_max_seeds && undecided()) {
    const int had = static_cast<int>(ens.records.size());
    const int to = std::min(o.ensemble_max_seeds, had + o.ensemble_seeds);
    const design::FeatureDeviation* largest = nullptr;
    for (const auto& d : out.before) {
      if (d.gates && std::isfinite(d.z) && (!largest || std::abs(d.z) > std::abs(largest->z))) largest = &d;
    }
    const bool by_history = !largest || (std::isfinite(out.history.z) && out.history.z > std::abs(largest->z));
    out.notes.push_back(fmt::format("undecided with {} seeds: {} at {:+.2f}σ lies beyond {:g}σ but inside the Student-t gate of {:.3g}σ; "
                                    "the ensemble is extended to {} seeds (--max-seeds {})",
                                    had, by_history ? std::string("the force history's RMSE") : largest->name,
                                    by_history ? out.history.z : largest->z, o.z_threshold,
                                    design::student_t_threshold(o.z_threshold, had - 1.0), to, o.ensemble_max_seeds));
    extend_ensemble(to);
    update_history();
  }
  out.ensemble_seeds = static_cast<int>(ens.records.size());
  out.feature_names = stats.names;
  out.feature_units = stats.units;
  if (out.noise_sd_N == 0.0) out.notes.push_back("sensor noise: fewer than 8 samples before the flow arrives; taken as 0");
  // A load cell that reads one value throughout (a dead channel, a cable off) where the runs load
  // it: said, for its share of the load and its windows are then a fault of the record, which no
  // mechanism explains. Only a warning — the cell is compared as recorded.
  if (rec_in.has_cells && !ens.cells.empty()) {
    for (std::size_t c = 0; c < rec.force.cell_N.size(); ++c) {
      const auto& x = rec.force.cell_N[c];
      if (x.empty()) continue;
      const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
      double runs_peak_N = 0.0;
      for (const auto& run_cells : ens.cells) {
        if (c < run_cells.size() && !run_cells[c].empty()) runs_peak_N += *std::max_element(run_cells[c].begin(), run_cells[c].end());
      }
      runs_peak_N /= static_cast<double>(ens.cells.size());
      if (*hi - *lo <= 6.0 * out.noise_sd_N && runs_peak_N > 10.0 * std::max(out.noise_sd_N, 1e-9)) {
        out.warnings.push_back(fmt::format("load cell {} reads {:.3g}–{:.3g} N throughout, where the runs load it up to {:.3g} N on average: a "
                                           "dead channel? Its load and its share are compared as recorded",
                                           c + 1, *lo, *hi, runs_peak_N));
      }
    }
  }

  const auto mean_before = design::mean_series(ens.totals);
  const std::size_t n = std::min(rec.force.total_N.size(), mean_before.size());
  out.t_s.assign(rec.force.t_s.begin(), rec.force.t_s.begin() + static_cast<std::ptrdiff_t>(n));
  out.recording_N.assign(rec.force.total_N.begin(), rec.force.total_N.begin() + static_cast<std::ptrdiff_t>(n));
  out.before_mean_N.assign(mean_before.begin(), mean_before.begin() + static_cast<std::ptrdiff_t>(n));
  // Wide enough for the physical delays seen (LIGGGHTS recordings of flume-A with cohesion,
  // cdt rolling resistance or side-wall friction align best 0.18–0.21 s later), so that the
  // bound's warning is left to a clock that did not start at the opening.
  constexpr double max_time_shift_s = 0.3;
  out.time_shift_s = design::best_time_shift_s(out.recording_N, out.before_mean_N, out.interval_s, max_time_shift_s);
  if (std::abs(out.time_shift_s) > max_time_shift_s - 0.5 * out.interval_s) {
    out.warnings.push_back(fmt::format(
        "the recording aligns best with the ensemble mean at the bound of the search, {:+.3g} s: its force comes {} than the "
        "model's by that much or more. If the recording's clock did not start when the gate opened, give the opening's time with "
        "--gate-time (the features take t = 0 as the opening); otherwise the {} is part of the mismatch",
        out.time_shift_s, out.time_shift_s > 0 ? "later" : "earlier", out.time_shift_s > 0 ? "delay" : "lead"));
  }
  if (rec_in.files.gate_time_s != 0.0) {
    out.notes.push_back(fmt::format("recording: t = 0 is the gate's opening at {} s of the recording's clock (--gate-time); the samples "
                                    "before it were dropped",
                                    rec_in.files.gate_time_s));
  }
  {
    const auto k = static_cast<std::ptrdiff_t>(std::llround(out.time_shift_s / out.interval_s));
    std::vector<double> a, b;
    for (std::ptrdiff_t i = std::max<std::ptrdiff_t>(0, k); i < static_cast<std::ptrdiff_t>(n) + std::min<std::ptrdiff_t>(0, k); ++i) {
      a.push_back(out.recording_N[static_cast<std::size_t>(i)]);
      b.push_back(out.before_mean_N[static_cast<std::size_t>(i - k)]);
    }
    out.rmse_before_aligned_N = design::rmse(a, b);
  }
  const auto locate = [&] {
    std::vector<design::Channel> channels{{"total", out.recording_N, ens.totals}};
    if (rec_in.has_cells) {
      for (int c = 0; c < cells; ++c) {
        design::Channel ch{fmt::format("cell{}", c + 1), rec.force.cell_N[static_cast<std::size_t>(c)], {}};
        for (const auto& run_cells : ens.cells) ch.seeds.push_back(run_cells[static_cast<std::size_t>(c)]);
        channels.push_back(std::move(ch));
      }
    }
    out.windows = design::locate_windows(out.t_s, channels, o.window_s, out.noise_sd_N, o.window_threshold);
  };
  locate();

  std::vector<const design::FeatureDeviation*> significant;
  const auto find_significant = [&] {
    significant.clear();
    for (const auto& d : out.before) {
      if (d.significant) significant.push_back(&d);
    }
    std::sort(significant.begin(), significant.end(), [](auto* a, auto* b) { return std::abs(a->z) > std::abs(b->z); });
  };
  find_significant();
  // Every χ² a point was scored with (chi2_at), split into its terms: a candidate's confirmed χ²
  // is reported with the split that gave it, so that a reader sees which features or which part
  // of the force history decided between candidates.
  std::vector<Chi2Terms> scored;
  const auto terms_of = [&](const CandidateResult& c) -> std::optional<Chi2Terms> {
    std::optional<Chi2Terms> found;
    if (!c.confirmed_chi2 || !c.confirmed_value) return found;
    for (const auto& t : scored) {
      if (t.value == *c.confirmed_value && t.total == *c.confirmed_chi2) found = t;
    }
    return found;
  };
  const auto finish = [&] {
    for (auto& c : out.candidates) c.confirmed_chi2_terms = terms_of(c);
    for (const auto& r : run.reruns) out.notes.push_back("unstable run: " + r);
    if (run.cache && o.run_cache_max_bytes) {
      const auto p = run.cache->prune(*o.run_cache_max_bytes);
      constexpr double mb = 1e6;  // SI megabytes, as --run-cache-max-mb
      out.notes.push_back(fmt::format("run cache: {} entries, {:.1f} MB against a cap of {:.4g} MB{}", p.entries - p.removed,
                                      static_cast<double>(p.bytes_after) / mb, static_cast<double>(*o.run_cache_max_bytes) / mb,
                                      p.removed ? fmt::format("; {} least recently used removed ({:.1f} MB)", p.removed,
                                                              static_cast<double>(p.bytes_before - p.bytes_after) / mb)
                                                : std::string()));
    }
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<std::string> cost;
    for (const auto& c : run.stages) cost.push_back(fmt::format("{} {:.3g} fresh + {} cached ({:.0f} s)", c.phase, c.fresh, c.hits, c.wall_s));
    out.notes.push_back(fmt::format("runs by stage, in run-equivalents: {}; {:.0f} s in all", fmt::join(cost, ", "), out.wall_s));
    return out;
  };
  const auto where_text = [&] {
    std::vector<std::string> parts;
    if (out.history.significant) {
      parts.push_back(fmt::format("the force history as a whole (RMSE {:.3g} N against the ensemble mean, a floor of {:.3g} N: {:+.1f} s.d. "
                                  "of the model's own seeds' scores)",
                                  out.rmse_before_N, out.rmse_floor_N, out.history.z));
    }
    for (std::size_t i = 0; i < std::min<std::size_t>(3, significant.size()); ++i) {
      const auto* d = significant[i];
      parts.push_back(fmt::format("{} {} than simulated ({:.4g} vs {:.4g} {}{}, {:+.1f}σ)", d->name, d->z > 0 ? "higher" : "lower",
                                  d->observed, d->predicted, d->unit, signed_percent(d->observed, d->predicted), d->z));
    }
    std::vector<std::string> w;
    for (const auto& x : out.windows) {
      if (x.significant && x.channel == "total") w.push_back(fmt::format("{:.1f}–{:.1f} s", x.t_from_s, x.t_to_s));
    }
    std::string s = fmt::format("{}", fmt::join(parts, "; "));
    if (!w.empty()) s += fmt::format("; the total force leaves the noise band in {} window(s) ({}{})", w.size(),
                                     fmt::join(std::vector<std::string>(w.begin(), w.begin() + std::min<std::ptrdiff_t>(4, static_cast<std::ptrdiff_t>(w.size()))), ", "),
                                     w.size() > 4 ? ", …" : "");
    return s;
  };
  if (significant.empty() && !out.history.significant) {
    out.verdict = "no-significant-mismatch";
    // Said with the threshold the comparison used: a scatter from k seeds is itself uncertain,
    // so a feature counts only beyond Student's t of the same tail probability (compare_features).
    const design::FeatureDeviation* largest = nullptr;
    std::vector<std::string> beyond_no_gate;
    const double t_gate = design::student_t_threshold(o.z_threshold, out.ensemble_seeds - 1.0);
    for (const auto& d : out.before) {
      if (!std::isfinite(d.z)) continue;
      if (!d.gates) {
        if (std::abs(d.z) >= t_gate) beyond_no_gate.push_back(fmt::format("{} at {:+.2f}σ", d.name, d.z));
        continue;
      }
      if (!largest || std::abs(d.z) > std::abs(largest->z)) largest = &d;
    }
    std::string largest_text = largest ? fmt::format("; the largest deviation is {} at {:+.2f}σ", largest->name, largest->z) : std::string();
    if (!beyond_no_gate.empty()) {
      largest_text += fmt::format(" (beyond the threshold but not gating, as extreme values whose scatter the seeds cannot measure: {})",
                                  fmt::join(beyond_no_gate, ", "));
    }
    out.summary = fmt::format(
        "No significant mismatch: no feature of the recording leaves the {}-seed ensemble's band by the {:g}σ tail probability "
        "(|z| ≥ {:.3g} under Student's t with {} degrees of freedom, as the seeds' scatter is estimated from {} runs; σ combines "
        "that scatter and the recording's sensor noise of {:.3g} N){}. The force history's RMSE against the ensemble mean is {:.3g} N "
        "against a floor of {:.3g} N (one seed against the others, with the sensor noise){}, inside the same gate. Nothing was fitted.",
        out.ensemble_seeds, o.z_threshold, t_gate, out.ensemble_seeds - 1,
        out.ensemble_seeds, out.noise_sd_N, largest_text, out.rmse_before_N, out.rmse_floor_N,
        std::isfinite(out.history.z) ? fmt::format(", {:+.2f} s.d. of the seeds' own scores", out.history.z) : std::string());
    return finish();
  }

  // Timing alone (design::timing_only_mismatch): the record is the runs' load, later or earlier.
  // No mechanism is tried — each changes the load's shape as well.
  {
    const double aligned_z = design::history_deviation_z(out.rmse_before_aligned_N, out.rmse_floor_N, out.history.seed_score_sd_N);
    if (design::timing_only_mismatch(out.history.significant, aligned_z, out.history.gate, out.time_shift_s, out.before)) {
      out.verdict = "unexplained";
      std::vector<std::string> moved;
      for (const auto* d : significant) {
        out.unexplained_features.push_back(d->name);
        moved.push_back(fmt::format("{} {:+.1f}σ", d->name, d->z));
      }
      const double shift = out.time_shift_s;
      out.warnings.push_back(fmt::format("the recording matches the runs {:.3g} s {} (aligned RMSE {:.3g} N against a floor of {:.3g} N): "
                                         "a timing offset, not a mechanism; {}",
                                         std::abs(shift), shift > 0 ? "later" : "earlier", out.rmse_before_aligned_N, out.rmse_floor_N,
                                         shift > 0 ? fmt::format("if its clock started before the gate opened, give --gate-time {:.3g}", shift)
                                                   : std::string("its clock may have started after the gate opened")));
      out.summary = fmt::format(
          "Where: {}. The mismatch is one of timing alone: shifted by {:+.3g} s the recording's force history lies at the floor "
          "(RMSE {:.3g} N against {:.3g} N; {:.3g} N as recorded), and only instants counted from the gate's opening deviate ({}); "
          "every amount — peak, late load, deposit, probe speed and depth — is inside the band. A mechanism the scenario left out "
          "would change the load's shape as well, so none was tried. {}",
          where_text(), shift, out.rmse_before_aligned_N, out.rmse_floor_N, out.rmse_before_N, fmt::join(moved, ", "),
          shift > 0 ? fmt::format("If the recording's clock started before the gate opened, give the opening's time with --gate-time "
                                  "{:.3g}; if it did not, the release came {:.3g} s later than the scenario's (its gate_open_s, or a "
                                  "gate that opens slowly).",
                                  shift, shift)
                    : fmt::format("The recording's load comes {:.3g} s early: a clock started after the gate opened (the record's "
                                  "first samples lost), or a release earlier than the scenario's.",
                                  -shift));
      return finish();
    }
  }

  // The fit's misfit of a parameter value run with k seeds: the features' χ² against the
  // recording, each σ² = s²·(1 + 1/k) + sensor² (one record about a k-seed mean), plus the force
  // history's χ² over the residual windows against the ensemble's band — the whole recording
  // counts. Confirmation and fit rank by it.
  struct Point {
    double p;
    std::vector<std::vector<design::Feature>> features;
    std::vector<std::vector<double>> totals;
    std::string failed = {};  // why a run here could not be made (RunJob::may_fail): not asked again
  };
  // The seeds' scatter of the force history at each instant, about their mean (n samples, or
  // fewer where the mean is shorter).
  const auto instant_variance = [n](const std::vector<std::vector<double>>& totals, const std::vector<double>& mean) {
    std::vector<double> v(std::min(n, mean.size()), 0.0);
    for (std::size_t t = 0; t < v.size(); ++t) {
      for (const auto& tot : totals) v[t] += (tot[t] - mean[t]) * (tot[t] - mean[t]);
      v[t] /= static_cast<double>(totals.size() - 1);
    }
    return v;
  };
  std::vector<double> var_t = instant_variance(ens.totals, out.before_mean_N);
  // The noise of a mean of a few seeds of a mechanism that makes the runs scatter more than the
  // ensemble does (cohesion at 43 000 J/m³ scattered the deposit of two seeds by 2.7 %, the
  // ensemble by 1 %): each feature's and each instant's seed scatter, where larger than the band's.
  struct MeanNoise {
    std::vector<double> feature_sd, var_t;
  };
  // The residual windows of the force history: sample t is in window w when
  // w·window_s < t_s ≤ (w+1)·window_s (the first sample, at 0, in none).
  std::vector<int> window_of(n, -1);
  std::size_t windows = 0;
  for (double from = 0.0; from < out.t_s.back(); from += o.window_s, ++windows) {
    for (std::size_t t = 0; t < n; ++t) {
      if (out.t_s[t] > from && out.t_s[t] <= from + o.window_s) window_of[t] = static_cast<int>(windows);
    }
  }
  // The seed scatter of each compared feature in a set of runs' stats (0 where they have none).
  const auto sd_of_compared = [&](const design::FeatureStats& st) {
    std::vector<double> sd(out.before.size(), 0.0);
    for (std::size_t i = 0; i < out.before.size(); ++i) {
      const auto it = std::find(st.names.begin(), st.names.end(), out.before[i].name);
      if (it != st.names.end()) sd[i] = st.sd[static_cast<std::size_t>(it - st.names.begin())];
    }
    return sd;
  };
  // The ensemble seeds' window means about their mean: how the noise of a mean's misfit links
  // from window to window (design::window_seed_stats).
  design::WindowSeedStats window_seeds;
  {
    std::vector<std::vector<double>> seed_means(ens.totals.size(), std::vector<double>(windows, 0.0));
    std::vector<int> count(windows, 0);
    for (std::size_t t = 0; t < std::min(n, out.before_mean_N.size()); ++t) {
      if (window_of[t] >= 0) ++count[static_cast<std::size_t>(window_of[t])];
    }
    for (std::size_t s = 0; s < ens.totals.size(); ++s) {
      for (std::size_t t = 0; t < std::min({n, out.before_mean_N.size(), ens.totals[s].size()}); ++t) {
        if (window_of[t] < 0) continue;
        const auto w = static_cast<std::size_t>(window_of[t]);
        seed_means[s][w] += (ens.totals[s][t] - out.before_mean_N[t]) / count[w];
      }
    }
    window_seeds = design::window_seed_stats(seed_means);
  }
  std::vector<double> sd_f = sd_of_compared(stats);  // the ensemble's
  // The ensemble seeds' correlation between the compared features: the impact's features (the
  // rise time, the peak time, the second peak; ρ 0.7–0.9 over flume-A's ten seeds) move together
  // from seed to seed, so the noise of a mean's misfit on them adds up where their residuals lie
  // as a seed's draw would put them, and cancels where they lie against it (chi2_against's variance).
  std::vector<std::vector<double>> feature_rho;
  {
    std::vector<std::vector<double>> seed_values(ens.features.size(), std::vector<double>(out.before.size(), nan));
    for (std::size_t s = 0; s < ens.features.size(); ++s) {
      for (std::size_t i = 0; i < out.before.size(); ++i) {
        for (const auto& f : ens.features[s]) {
          if (f.name == out.before[i].name) seed_values[s][i] = f.value;
        }
      }
    }
    feature_rho = design::feature_seed_correlation(seed_values);
  }
  // Features the scenario as given leaves without seed scatter — the retained mass, when every
  // grain stays behind the barrier in every run — would be weighed at their resolution floor
  // everywhere. Where a mechanism makes them scatter (random grain sizes: 8000 uniform sizes of
  // w ≈ 0.4 scatter the mass by 1.3 %, and a LIGGGHTS recording of five sizes scored χ² 30 000 at
  // 0.412 on its two seeds' mean mass; grains over the barrier at a low basal friction), the
  // value's own scatter stands in for the ensemble's (own_scatter below).
  std::vector<char> scatter_free(out.before.size(), 0);
  for (std::size_t i = 0; i < out.before.size(); ++i) {
    scatter_free[i] = !(sd_f[i] > design::resolution_floor(out.before[i].predicted));
  }
  // `means` the features' means over k seeds, `series` the mean force history; `left_out` a
  // feature's index, or means.size() for the force history, that does not count (the jackknife
  // of the fit), or none.
  // `target_features` and `target_N` are what is fitted: the recording, or (the interval's
  // recording-draw term) a run taken as the recording.
  // `variance`, when given, receives the sampling variance of the χ² from the noise of the k-seed
  // means: a term r²/v whose mean carries a share q = (s²/k)/v of v scatters by
  // 4·(r²/v − q)·q + 2q² (the window's noise taken as one offset, as the bootstrap below does:
  // the larger bound), the features' noise linked as the seeds link them (feature_rho), the
  // windows' from one to the next. The fit's interval uses it (design::misfit_minimum).
  // `own_sd` (per compared feature, NaN where unknown; may be empty): the evaluated value's own
  // seed scatter (own_scatter), where larger than the ensemble's.
  // A feature's term then carries ln(v / v_ensemble) too: −2 ln of the normal likelihood is
  // Σ r²/v + ln v, and with a variance that grows with the value a χ² alone would fall wherever
  // the runs scatter more — a mechanism that makes the flow more chaotic would explain any
  // deviation by widening its own band. Measured from the ensemble's variance, the term is 0 where
  // the scatter is the ensemble's, so those χ² are as before. The scatter-free features carry no
  // such term: their ensemble variance is the reading floor, and the ratio would measure the floor.
  const auto sd_for = [&](std::size_t i, const std::vector<double>& own_sd) {
    const bool own = i < own_sd.size() && std::isfinite(own_sd[i]);
    return own ? std::max(sd_f[i], own_sd[i]) : sd_f[i];
  };
  const auto chi2_against = [&](const std::vector<double>& target_features, const std::vector<double>& target_N,
                                const std::vector<double>& means, const std::vector<double>& series, double k,
                                const std::vector<double>& own_sd, std::size_t left_out, double* variance = nullptr,
                                const MeanNoise* mean_noise = nullptr, Chi2Terms* terms = nullptr) {
    double s = 0.0, var = 0.0;
    // Each feature term's noise 4·(r²/v − q)·q + 2q² splits as the windows' below: the part that
    // moves with the mean's offset (signed as the residual), linked between features as the
    // ensemble's seeds link them (feature_rho), and 2q².
    std::vector<double> feature_linked(means.size(), 0.0), feature_own(means.size(), 0.0);
    const auto add = [&](std::size_t i, double term, double q, double residual) {
      s += term;
      feature_linked[i] = (residual < 0.0 ? -2.0 : 2.0) * std::sqrt(std::max(0.0, term - q) * q);
      feature_own[i] = 2.0 * q * q;
    };
    if (terms) {
      *terms = {};
      terms->feature.assign(means.size(), nan);
      terms->window_s = o.window_s;
    }
    for (std::size_t i = 0; i < means.size(); ++i) {
      if (i == left_out || !std::isfinite(out.before[i].z) || !std::isfinite(means[i]) || !std::isfinite(target_features[i])) continue;
      const double sd = sd_for(i, own_sd);
      const double floor = std::max(design::resolution_floor(means[i]), rec_features[i].resolution);
      const auto variance_at = [&](double s_i) { return std::max(s_i * s_i * (1.0 + 1.0 / k) + sens[i] * sens[i], floor * floor); };
      const double v = variance_at(sd);
      double sm = sd;  // the scatter of the seeds behind the mean
      if (mean_noise && i < mean_noise->feature_sd.size() && std::isfinite(mean_noise->feature_sd[i])) sm = std::max(sd, mean_noise->feature_sd[i]);
      const double term = (target_features[i] - means[i]) * (target_features[i] - means[i]) / v;
      add(i, term, sm * sm / k / v, target_features[i] - means[i]);
      const double penalty = !scatter_free[i] && sd > sd_f[i] ? std::log(v / variance_at(sd_f[i])) : 0.0;
      s += penalty;
      if (terms) terms->feature[i] = term, terms->scatter_penalty += penalty;
    }
    var += design::correlated_noise_variance(feature_linked, feature_rho, feature_own);
    if (left_out != means.size()) {
      std::vector<double> r2(windows, 0.0), b2(windows, 0.0), m2(windows, 0.0), r1(windows, 0.0);
      for (std::size_t t = 0; t < std::min({n, series.size(), target_N.size()}); ++t) {
        if (window_of[t] < 0) continue;
        const auto w = static_cast<std::size_t>(window_of[t]);
        r1[w] += target_N[t] - series[t];
        r2[w] += (target_N[t] - series[t]) * (target_N[t] - series[t]);
        b2[w] += var_t[t] * (1.0 + 1.0 / k) + out.noise_sd_N * out.noise_sd_N;
        m2[w] += (mean_noise && t < mean_noise->var_t.size() ? std::max(var_t[t], mean_noise->var_t[t]) : var_t[t]) / k;
      }
      // The windows' share of the variance: each term's noise 4·(r²/b² − q)·q + 2q² splits into
      // the part that moves with the mean's offset (signed as the window's residual), linked from
      // window to window as the ensemble's seeds are (design::chained_noise_variance), and 2q².
      std::vector<double> linked(windows, 0.0), own(windows, 0.0);
      for (std::size_t w = 0; w < windows; ++w) {
        if (!(b2[w] > 0.0)) continue;
        const double term = r2[w] / b2[w], q = m2[w] / b2[w];
        s += term;
        linked[w] = (r1[w] < 0.0 ? -2.0 : 2.0) * std::sqrt(std::max(0.0, term - q) * q);
        own[w] = 2.0 * q * q;
        if (terms) terms->history_window.push_back(term), terms->history += term;
      }
      var += design::chained_noise_variance(linked, window_seeds.rho, own);
    }
    if (terms) terms->total = s;
    if (variance) *variance = var;
    return s;
  };
  std::vector<double> rec_values;
  for (const auto& f : rec_features) rec_values.push_back(f.value);
  const auto chi2_without = [&](const design::Evaluation& e, std::size_t left_out, double* variance = nullptr) {
    return chi2_against(rec_values, out.recording_N, e.feature_means, e.series, e.seeds, e.feature_sd, left_out, variance);
  };
  const auto chi2_of_means = [&](const design::Evaluation& e) { return design::MisfitValue{chi2_without(e, none_left_out)}; };
  // A point's χ² with `own_sd` its scatter (own_scatter, or its seeds' for a point of its own).
  // A value the engine could not run on every seed (Point::failed) explains nothing.
  const auto chi2_at = [&](const Point& p, std::vector<double> own_sd) {
    if (!p.failed.empty()) return std::numeric_limits<double>::infinity();
    Chi2Terms terms;
    const double chi2 = chi2_against(rec_values, out.recording_N, column_means(p.features), design::mean_series(p.totals),
                                     static_cast<double>(p.features.size()), own_sd, none_left_out, nullptr, nullptr, &terms);
    terms.value = p.p, terms.seeds = static_cast<int>(p.features.size());
    scored.push_back(std::move(terms));
    return chi2;
  };
  out.chi2_nominal = chi2_at(Point{0.0, ens.features, ens.totals}, {});

  // Every run made, per library entry and value, seeds counted up from first_seed: a request for
  // more seeds at a value runs only the missing ones, and all requests of a stage run as one batch.
  std::vector<std::vector<Point>> points(lib.size());
  for (std::size_t m = 0; m < lib.size(); ++m) points[m].push_back({lib[m].nominal, ens.features, ens.totals});
  const auto same_value = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a)); };
  struct Request {
    std::size_t mechanism;
    double value;
    int seeds;
  };
  // keep_seeds_that_ran (the verification): a seed that could not be run is named, and the value
  // keeps the seeds that ran instead of being left out.
  const auto ensure = [&](const std::vector<Request>& requests, bool may_fail = false, bool keep_seeds_that_ran = false) {
    std::vector<RunJob> batch;
    std::vector<std::pair<std::size_t, std::size_t>> where;  // (mechanism, point) of each job
    for (const auto& q : requests) {
      auto& list = points[q.mechanism];
      std::size_t i = 0;
      while (i < list.size() && !same_value(list[i].p, q.value)) ++i;
      if (i == list.size()) list.push_back({q.value, {}, {}});
      if (!list[i].failed.empty()) continue;
      int queued = 0;
      for (const auto& w : where) queued += w == std::pair{q.mechanism, i} ? 1 : 0;
      for (int k = static_cast<int>(list[i].features.size()) + queued; k < q.seeds; ++k) {
        Scenario s = sc;
        const auto& mech = lib[q.mechanism];
        mech.apply(s, q.value);
        batch.push_back({std::move(s), o.first_seed + static_cast<std::uint64_t>(k),
                         run_label(mech, q.value), mech.cost_factor, true,
                         may_fail});
        where.push_back({q.mechanism, i});
      }
    }
    if (batch.empty()) return;
    const RunSet r = run.run(batch);
    for (std::size_t j = 0; j < batch.size(); ++j) {
      auto& pt = points[where[j].first][where[j].second];
      if (!r.failed[j].empty()) {
        if (keep_seeds_that_ran) {
          out.warnings.push_back(fmt::format("{} at {:.4g}: a verification run could not be made, and the fitted model is verified on the "
                                             "seeds that ran: {}", lib[where[j].first].name, pt.p, r.failed[j]));
          continue;
        }
        if (pt.failed.empty()) {
          out.warnings.push_back(fmt::format("{} at {:.4g} left out (of the screening, and as a value to confirm or refine): a run there "
                                             "could not be made: {}", lib[where[j].first].name, pt.p, r.failed[j]));
        }
        pt.failed = r.failed[j];
        continue;
      }
      pt.features.push_back(r.features[j]);
      pt.totals.push_back(r.totals[j]);
    }
  };
  const auto point_of = [&](std::size_t m, double x) -> const Point& {
    for (const auto& p : points[m]) {
      if (same_value(p.p, x)) return p;
    }
    throw std::logic_error("diagnosis: no runs at the requested value");
  };
  // The seeds' scatter of each compared feature in a set of runs (NaN with fewer than two).
  const auto seed_scatter = [&](const std::vector<std::vector<design::Feature>>& features) {
    if (features.size() < 2) return std::vector<double>(out.before.size(), nan);
    return sd_of_compared(design::feature_stats(features));
  };
  // The standard deviation of a point's χ² from the noise of its seeds' means: chi2_against's
  // variance with the point's own seed scatter where it exceeds the ensemble's (two seeds or
  // more; with fewer, the ensemble's).
  const auto chi2_sd_at = [&](const Point& p, std::vector<double> own_sd) {
    if (!p.failed.empty()) return 0.0;
    const auto mean = design::mean_series(p.totals);
    MeanNoise noise;
    if (p.features.size() >= 2) noise.feature_sd = seed_scatter(p.features), noise.var_t = instant_variance(p.totals, mean);
    double var = 0.0;
    chi2_against(rec_values, out.recording_N, column_means(p.features), mean, static_cast<double>(p.features.size()), own_sd,
                 none_left_out, &var, &noise);
    return std::sqrt(var);
  };
  // Each feature's scatter at value x of mechanism m (design::scatter_grown_from, over the
  // mechanism's values run with two seeds or more, grown from the ensemble's; from none for the
  // scatter-free features); NaN where no such value was run: the ensemble's stands.
  // Why every feature (since 2026-12-24; the scatter-free ones only before): on LIGGGHTS's
  // side-wall friction 0.5 the fit's two-seed values scored χ² 54, 73, 25 and 57 at 0.54, 0.61,
  // 0.65 and 0.68 — the deposit at the probe and its stop time, weighed at the ensemble's scatter,
  // scatter 2.5–3.2 times as much there, and the fit took the luckiest pair of seeds (0.655).
  const auto own_scatter = [&](std::size_t m, double x) {
    std::vector<std::vector<design::ScatterSample>> samples(out.before.size());
    for (const auto& p : points[m]) {
      if (p.features.size() < 2 || !p.failed.empty() || same_value(p.p, lib[m].nominal)) continue;
      const auto s = seed_scatter(p.features);
      for (std::size_t i = 0; i < s.size(); ++i) samples[i].push_back({p.p, s[i], static_cast<int>(p.features.size())});
    }
    std::vector<double> sd(out.before.size(), nan);
    for (std::size_t i = 0; i < sd.size(); ++i) {
      sd[i] = design::scatter_grown_from(samples[i], lib[m].nominal, x, scatter_free[i] ? 0.0 : sd_f[i]);
    }
    return sd;
  };

  // 2. Signatures: each mechanism at its probe value (both sides of the scenario's value for a
  // parameter it already has), seeds paired with the ensemble's, so the difference is the
  // mechanism's and not the seeds'. (Against the ensemble mean instead, which the cached runs
  // favour on noise, it was tried and not kept: docs/diagnosis.md.)
  run.phase = "signatures";
  std::vector<double> dz, sigma;
  for (const auto& d : out.before) dz.push_back(d.z), sigma.push_back(d.sigma);
  struct Variant {
    std::size_t mechanism;
    double probe;
  };
  std::vector<Variant> variants;
  for (std::size_t m = 0; m < lib.size(); ++m) {
    for (const double x : probe_values(lib[m])) variants.push_back({m, x});
  }
  // A probe the engine cannot run (RunJob::may_fail) is left out with a warning; the rest go on.
  const auto drop_unrun = [&](std::vector<Variant>& vs) {
    std::erase_if(vs, [&](const Variant& v) {
      const Point& pt = point_of(v.mechanism, v.probe);
      return pt.features.empty() || !pt.failed.empty();
    });
  };
  {
    std::vector<Request> rq;
    for (const auto& v : variants) rq.push_back({v.mechanism, v.probe, o.signature_seeds});
    ensure(rq, true);
    drop_unrun(variants);
  }
  // The best variant of each mechanism name (a name may have several sub-models) and its entry.
  std::map<std::string, std::pair<std::size_t, CandidateResult>> best_variant;
  const auto screen = [&](const Variant& v) {
    const auto& mech = lib[v.mechanism];
    CandidateResult c;
    c.mechanism = mech.name, c.parameter = mech.parameter, c.unit = mech.unit;
    c.nominal = mech.nominal, c.probe = v.probe, c.lo = mech.lo, c.hi = mech.hi;
    const Point& pt = point_of(v.mechanism, v.probe);
    // Every seed run at the probe, each paired with its ensemble twin (a weak signature may have
    // more than signature_seeds, below).
    std::vector<double> S(dz.size(), 0.0);
    const std::size_t seeds = std::min(pt.features.size(), ens.features.size());
    for (std::size_t k = 0; k < seeds; ++k) {
      const auto& fc = pt.features[k];
      const auto& fn = ens.features[k];
      for (std::size_t i = 0; i < S.size(); ++i) S[i] += (fc[i].value - fn[i].value) / static_cast<double>(seeds);
    }
    for (std::size_t i = 0; i < S.size(); ++i) c.signature_z.push_back(sigma[i] > 0.0 ? S[i] / sigma[i] : nan);
    c.signature_seeds = static_cast<int>(seeds);
    // The amplitude runs from the scenario's value towards this probe only (a = 1 at the probe),
    // up to the cap of design::signature_amplitude_cap: the other side has its own probe.
    const double step = c.probe - c.nominal;
    const double cap = design::signature_amplitude_cap(c.nominal, c.probe, c.lo, c.hi, mech.discrete);
    // Measured with two seeds or more, the probe's own scatter weighs its residual
    // (design::fit_signature_grown): the recording, drawn from the mechanism at that value,
    // scatters as the runs there do. Why: on a LIGGGHTS recording of particle friction 0.6 (0.4 in
    // flume-A, packing 101) the one probe seed at 0.6 read the impact's features 3.7–5.7σ off in
    // the ensemble's σ, where Rampart's own seeds at 0.6 scatter the 1 ms peak 0.60 N against
    // 0.34 N; it screened fourth at χ² 107 with an estimate of 0.594, never confirmed, and
    // polydispersity was fitted.
    if (pt.features.size() >= 2) {
      const auto own = own_scatter(v.mechanism, v.probe);
      const double n_ens = static_cast<double>(ens.features.size());
      std::vector<double> growth(dz.size(), 0.0);
      std::vector<char> penalised(dz.size(), 0);
      for (std::size_t i = 0; i < growth.size(); ++i) {
        penalised[i] = !scatter_free[i];
        if (std::isfinite(own[i]) && sigma[i] > 0.0) {
          growth[i] = std::max(0.0, own[i] * own[i] - sd_f[i] * sd_f[i]) * (1.0 + 1.0 / n_ens) / (sigma[i] * sigma[i]);
        }
      }
      c.fit = design::fit_signature_grown(dz, c.signature_z, growth, penalised, 0.0, cap, 1);
    } else {
      c.fit = design::fit_signature(dz, c.signature_z, 0.0, cap, 1);
    }
    c.parameter_estimate = c.nominal + c.fit.amplitude * step;
    if (mech.discrete) c.parameter_estimate = c.fit.amplitude >= 0.5 ? c.probe : c.nominal;
    c.delta_chi2 = c.fit.chi2_none - c.fit.chi2;
    c.model = mech.what;
    return c;
  };
  const auto keep_if_better = [&](const Variant& v, CandidateResult c) {
    const std::string name = c.mechanism;  // the key before c is moved
    const auto it = best_variant.find(name);
    if (it == best_variant.end() || c.fit.aic < it->second.second.fit.aic) best_variant[name] = {v.mechanism, std::move(c)};
  };
  for (const auto& v : variants) keep_if_better(v, screen(v));
  std::vector<Variant> screened = variants;  // every probe screened, the re-probes below included
  // Runs further probes with the signature's seeds and screens them beside the others (the
  // better signature of a mechanism by the information criterion stands); `note` says why.
  const auto probe_further = [&](std::vector<Variant> more, std::string note) {
    std::vector<Request> rq;
    for (const auto& v : more) rq.push_back({v.mechanism, v.probe, o.signature_seeds});
    ensure(rq, true);
    drop_unrun(more);
    for (const auto& v : more) keep_if_better(v, screen(v));
    screened.insert(screened.end(), more.begin(), more.end());
    out.notes.push_back(std::move(note));
  };
  // A signature that wants more than 1.5 probe steps is not screened but bounded: beyond its
  // probe the response need not be linear, and its χ² at the cap says little about the value the
  // recording asks for. Such a cheap, continuous candidate (an effect of 3σ or more) is probed
  // once more at the cap, the first probe's step and a half, and screened from there too; the
  // better of its two signatures by the information criterion stands. Why: a LIGGGHTS recording
  // with particle friction 0.8 (0.4 in flume-A) screened its probe at 0.6 up to the cap 0.7 at
  // χ² 295 and ranked sixth, cohesion was fitted — yet two Rampart seeds at 0.8 reproduce that
  // recording (20 ms peak 8.39–8.46 N against 8.26 N, deposit 0.140–0.141 m against 0.138 m, the
  // peak read late on the plateau at 1.08–1.18 s against 1.12 s), where at 0.6 the front's spike
  // still tops the plateau. Not under a run budget, as the confirmation's ties.
  // At most `reprobe_capped` of them, the best by their χ² at the cap: on the LIGGGHTS peer
  // recordings four or five reached it, most far behind the best.
  if (o.budget_runs == 0 && o.reprobe_capped > 0) {
    std::vector<std::pair<double, Variant>> capped;
    for (const auto& [name, entry] : best_variant) {
      const auto& mech = lib[entry.first];
      const auto& c = entry.second;
      if (mech.discrete || mech.cost_factor >= 2.0 || c.delta_chi2 < 9.0) continue;
      if (const auto at = design::reprobe_value(c.nominal, c.probe, c.lo, c.hi, c.fit.amplitude)) capped.push_back({c.fit.chi2, {entry.first, *at}});
    }
    std::stable_sort(capped.begin(), capped.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Variant> further;
    for (std::size_t k = 0; k < capped.size() && static_cast<int>(k) < o.reprobe_capped; ++k) further.push_back(capped[k].second);
    if (!further.empty()) {
      std::vector<std::string> what;
      for (const auto& v : further) what.push_back(fmt::format("{} at {:.4g}", lib[v.mechanism].name, v.probe));
      probe_further(further, fmt::format("signatures: probed again at the cap of 1.5 probe steps, which the first probe's screening "
                                         "reached: {}",
                                         fmt::join(what, ", ")));
    }
  }
  // A probe that crossed a threshold the recording did not (design::signature_threshold_features:
  // grains over the barrier where the recording kept every one) cannot be scaled down to it: the
  // crossing moves the other features too (basal friction 0.2 on flume-A: the second peak +20σ,
  // the late force −12σ as the mass leaves). Where the screening put such a cheap, continuous
  // candidate at less than half its step, it is probed once more at half the step and screened
  // from there too (the better signature by the information criterion stands). The runs do not
  // depend on the recording, so the run cache serves them to every recording of the scenario.
  // Not under a run budget.
  if (o.budget_runs == 0) {
    std::vector<Variant> halves;
    std::vector<std::string> what;
    for (const auto& v : screened) {
      const auto& mech = lib[v.mechanism];
      if (mech.discrete || mech.cost_factor >= 2.0) continue;
      const CandidateResult c = screen(v);
      const auto crossed = design::signature_threshold_features(c.signature_z, dz, scatter_free, o.z_threshold);
      if (crossed.empty()) continue;
      if (c.fit.amplitude >= 0.5) continue;  // the recording reaches past half the step: the threshold does not stand in its way
      const double half = c.nominal + 0.5 * (c.probe - c.nominal);
      bool known = false;
      for (const auto& w : screened) known = known || (w.mechanism == v.mechanism && std::abs(w.probe - half) <= 1e-12 * std::max(1.0, std::abs(half)));
      if (known) continue;
      halves.push_back({v.mechanism, half});
      what.push_back(fmt::format("{} at {:.4g} ({} at {:.4g}: {:+.1f}σ)", mech.name, half, out.before[crossed.front()].name, c.probe,
                                 c.signature_z[crossed.front()]));
    }
    if (!halves.empty()) {
      probe_further(halves, fmt::format("signatures: probed again at half the step, where the probe crossed a threshold the recording "
                                        "did not: {}",
                                        fmt::join(what, ", ")));
    }
  }
  // A weak signature beside its seeds' noise (design::signature_needs_replicate) is measured
  // again with replicate_seeds seeds before the ranking: one seed of basal friction 0.6 read the
  // deposit +3.0σ (three more: −1.8, −1.2, +0.4σ) and screened the LIGGGHTS recording of basal
  // friction 0.6 to 0.46 and sixth, never run. The noise of a paired difference is taken as of
  // independent seeds, 2·s²/k (pairing buys little: step 2's note in docs/diagnosis.md). Cheap,
  // continuous candidates only; not under a run budget.
  if (o.budget_runs == 0 && o.replicate_seeds > o.signature_seeds) {
    std::vector<Variant> weak;
    std::vector<std::string> what;
    for (const auto& v : screened) {
      const auto& mech = lib[v.mechanism];
      if (mech.discrete || mech.cost_factor >= 2.0) continue;
      const CandidateResult c = screen(v);
      const int k = c.signature_seeds;
      if (k == 0 || k >= o.replicate_seeds) continue;
      std::vector<double> noise_var(sigma.size(), nan);
      for (std::size_t i = 0; i < sigma.size(); ++i) {
        if (sigma[i] > 0.0) noise_var[i] = 2.0 * sd_f[i] * sd_f[i] / static_cast<double>(k) / (sigma[i] * sigma[i]);
      }
      if (design::signature_needs_replicate(c.signature_z, noise_var, dz, design::signature_amplitude_cap(c.nominal, c.probe, c.lo, c.hi))) {
        weak.push_back(v);
        what.push_back(fmt::format("{} at {:.4g}", mech.name, v.probe));
      }
    }
    if (!weak.empty()) {
      std::vector<Request> rq;
      for (const auto& v : weak) rq.push_back({v.mechanism, v.probe, o.replicate_seeds});
      ensure(rq, true);
      drop_unrun(screened);
      best_variant.clear();
      for (const auto& v : screened) keep_if_better(v, screen(v));
      out.notes.push_back(fmt::format("signatures: weak beside their probe seeds' noise where they could explain the deviation, measured with {} seeds: {}",
                                      o.replicate_seeds, fmt::join(what, ", ")));
    }
  }
  // Every cheap candidate the screening cannot rule out — within 9 of the best plus three s.d. of
  // their screenings' noise (design::screening_out_of_reach), an effect of 3σ or more — is probed
  // with running_seeds seeds, so its signature is a mean of paired seeds and its residual is
  // weighed by its own scatter (screen, above), as the confirmation weighs it. The nominal band
  // alone ranks a mechanism that makes the impact more chaotic by its one seed's draw. Not under a
  // run budget, nor in a quick answer.
  if (o.budget_runs == 0 && !o.quick && o.running_seeds > o.signature_seeds) {
    // Per library entry — a name's sub-models each (the tiny flume's concealed cdt rolling
    // resistance screens behind epsd2) — its better probe by the information criterion.
    std::map<std::size_t, CandidateResult> per_entry;
    for (const auto& v : screened) {
      CandidateResult c = screen(v);
      const auto it = per_entry.find(v.mechanism);
      if (it == per_entry.end() || c.fit.aic < it->second.fit.aic) per_entry[v.mechanism] = std::move(c);
    }
    double best_chi2 = std::numeric_limits<double>::infinity();
    for (const auto& [m, c] : per_entry) {
      if (c.delta_chi2 >= 9.0) best_chi2 = std::min(best_chi2, c.fit.chi2);
    }
    std::vector<Request> rq;
    std::vector<std::string> what;
    for (const auto& [m, c] : per_entry) {
      const auto& mech = lib[m];
      if (mech.cost_factor >= 2.0 || c.delta_chi2 < 9.0 || c.signature_seeds >= o.running_seeds) continue;
      if (design::screening_out_of_reach(c.fit.chi2, best_chi2, 3.0)) continue;
      rq.push_back({m, c.probe, o.running_seeds});
      const bool sub_models = std::count_if(lib.begin(), lib.end(), [&](const Mechanism& e) { return e.name == mech.name; }) > 1;
      what.push_back(sub_models ? fmt::format("{} ({}) at {:.4g} (χ² {:.4g})", mech.name, mech.what, c.probe, c.fit.chi2)
                                : fmt::format("{} at {:.4g} (χ² {:.4g})", mech.name, c.probe, c.fit.chi2));
    }
    if (!rq.empty()) {
      ensure(rq, true);
      drop_unrun(screened);
      best_variant.clear();
      for (const auto& v : screened) keep_if_better(v, screen(v));
      out.notes.push_back(fmt::format("signatures: not ruled out by the screening (within 9 of the best, χ² {:.4g}, plus three s.d. of "
                                      "their noise), measured with {} seeds and weighed by their own scatter: {}",
                                      best_chi2, o.running_seeds, fmt::join(what, ", ")));
    }
  }
  std::vector<std::size_t> order;  // library entries, best first
  for (const auto& [name, entry] : best_variant) {
    order.push_back(entry.first);
    out.candidates.push_back(entry.second);
  }
  // Ranks by a key; ties keep the present order.
  const auto rank_by = [&](const std::function<double(const CandidateResult&)>& key) {
    std::vector<std::size_t> idx(order.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return key(out.candidates[a]) < key(out.candidates[b]); });
    std::vector<CandidateResult> ranked;
    std::vector<std::size_t> ranked_order;
    for (std::size_t r = 0; r < idx.size(); ++r) {
      ranked.push_back(out.candidates[idx[r]]);
      ranked.back().rank = static_cast<int>(r + 1);
      ranked_order.push_back(order[idx[r]]);
    }
    out.candidates = std::move(ranked);
    order = std::move(ranked_order);
  };
  rank_by([](const CandidateResult& c) { return c.fit.aic; });
  const double chi2_none = chi2_of(out.before);
  // A candidate explains the deviation when its amplitude is at least 3σ from zero (Δχ² ≥ 9)
  // and it beats doing nothing by the information criterion.
  bool explains = !out.candidates.empty() && out.candidates.front().delta_chi2 >= 9.0 && out.candidates.front().fit.aic < chi2_none;

  // The fit's search, for any candidate m (the best one's fit in step 3, the refinement in 2c).
  // Its surrogate (design::interpolated_misfit): peer-02 showed why not a parabola through χ²,
  // which fell 80-fold from μ = 0 to 0.5 and rose sixfold to 1.0; the parabola's vertex lay at
  // 0.75, between two values each ten times worse than 0.5.
  const auto evaluations_of = [&](std::size_t m) {
    std::vector<design::Evaluation> ev;
    for (const auto& p : points[m]) {
      if (!p.features.empty() && p.failed.empty()) {
        ev.push_back({p.p, column_means(p.features), design::mean_series(p.totals), static_cast<double>(p.features.size()), own_scatter(m, p.p)});
      }
    }
    return ev;
  };
  const auto surrogate_of = [&](std::size_t m, std::size_t left_out = none_left_out) {
    return design::interpolated_misfit(evaluations_of(m), [&](const design::Evaluation& at) {
      double var = 0.0;
      const double c = chi2_without(at, left_out, &var);
      return design::MisfitValue{c, std::sqrt(var)};
    });
  };
  const double nu = std::max(1.0, static_cast<double>(out.before.size()) + out.t_s.back() / o.window_s - 1.0);
  // The next value to run (design::next_search_value). Why it brackets: peer-01's runs at 0, 0.25
  // and 0.257 left the response between 0 and 0.25 to a straight line, and the fit stopped at
  // 0.254; a LIGGGHTS recording with basal friction 0.25 (0.4 in the scenario) had a run at 0.2
  // whose retained mass fell 84σ (grains overtopping the barrier, none at 0.25), and the surrogate's
  // minimum crept from 0.385 to 0.367 to 0.352 (χ² 351 against 470), the fit's two steps spent.
  const auto next_value_of = [&](std::size_t m) -> std::optional<double> {
    const Mechanism& mech = lib[m];
    std::vector<double> xs;
    for (const auto& p : points[m]) xs.push_back(p.p);
    return design::next_search_value(std::move(xs), design::misfit_minimum(surrogate_of(m), nu, mech.lo, mech.hi), mech.lo, mech.hi);
  };

  // 2b. Confirmation: a signature is linear and measured at one value, so two mechanisms can
  // screen alike and differ once run. The best few (each at least a 3σ screening effect) are
  // re-run at their estimates with signature_seeds + 1 seeds and ranked again by the fit's χ²
  // plus two per parameter (AIC), so the ranking stands on real runs; the winner's runs are the
  // fit's first evaluation.
  if (explains && !o.quick && o.confirm_candidates > 0) {
    run.phase = "confirm";
    // A candidate costing this many scenario runs a seed or more (the clumps) is confirmed last.
    const auto costly = [&](std::size_t r) { return lib[order[r]].cost_factor >= 2.0; };
    std::vector<std::size_t> chosen;  // the ranks to confirm, each at its value
    std::vector<double> chosen_value;
    const auto choose = [&](std::size_t r) {
      const auto& mech = lib[order[r]];
      double x = std::clamp(out.candidates[r].parameter_estimate, mech.lo, mech.hi);
      // An estimate within 1 % of the range of a value already run is that value: its seeds add up.
      for (const auto& p : points[order[r]]) {
        if (std::abs(p.p - x) < 0.01 * (mech.hi - mech.lo)) x = p.p;
      }
      // Particle shape screened at less than half the clumps' effect rounds to spheres: that is
      // the scenario as it is, already run, and no candidate (the LIGGGHTS side-wall recording).
      if (same_value(x, mech.nominal)) return false;
      chosen.push_back(r);
      chosen_value.push_back(x);
      return true;
    };
    for (std::size_t r = 0; r < out.candidates.size() && chosen.size() < static_cast<std::size_t>(o.confirm_candidates); ++r) {
      if (out.candidates[r].delta_chi2 >= 9.0) choose(r);
    }
    // The screening's χ² is a linear prediction from one probe seed, with its own noise: the top
    // few by rank may leave out the true one. Candidates within 9 of the best plus one s.d. of
    // the two screenings' noise are not told apart by it (a LIGGGHTS recording with sjkr cohesion
    // moved only the deposit and the late load's height: five candidates lay within Δχ² 6.4,
    // cohesion fifth; one with restitution 0.2 screened restitution sixth at χ² 19.1 against air
    // drag's 5.1, Δχ² 13.9 inside that noise's s.d. of 18.7, and air drag was fitted). Those are
    // confirmed as well — up to `confirm_tied` more cheap ones, in rank order, not when a run
    // budget is set — so real runs rank them.
    if (!chosen.empty() && o.budget_runs == 0) {
      const double best_screen = out.candidates[chosen.front()].fit.chi2;
      std::vector<std::string> tied;
      for (std::size_t r = chosen.back() + 1; r < out.candidates.size() && static_cast<int>(tied.size()) < o.confirm_tied; ++r) {
        const auto& c = out.candidates[r];
        if (c.delta_chi2 < 9.0 || design::screening_out_of_reach(c.fit.chi2, best_screen, 1.0) || costly(r) || !choose(r)) continue;
        tied.push_back(fmt::format("{} (χ² {:.4g})", c.mechanism, c.fit.chi2));
      }
      if (!tied.empty()) {
        out.notes.push_back(fmt::format("confirmation: the screening does not tell {} from the best (χ² {:.4g}) by 9 plus one s.d. of "
                                        "their screenings' noise; confirmed as well",
                                        fmt::join(tied, ", "), best_screen));
      }
    }
    // A confirmation adds at least one seed the screening did not score: an estimate at a probe
    // run with two seeds (step 4's second seed) would otherwise be confirmed on the very runs it
    // was screened on, and one unlucky pair of seeds would decide both. (LIGGGHTS's particle
    // friction 0.6, packing 101: its two probe seeds read the 1 ms peak +2.3 standard errors above
    // ten seeds of the scenario at 0.6, and its confirmation was those two seeds again.)
    std::vector<std::string> fresh_seed;  // the values screened on as many seeds as a confirmation has
    const auto seeds_to_confirm = [&](std::size_t m, double x) {
      int have = 0;
      for (const auto& p : points[m]) {
        if (same_value(p.p, x)) have = static_cast<int>(p.features.size());
      }
      if (have >= o.signature_seeds + 1) fresh_seed.push_back(fmt::format("{} [{}] at {:.4g} ({} → {})", lib[m].name, lib[m].what, x, have, have + 1));
      return design::confirmation_seeds(o.signature_seeds, have);
    };
    const auto confirm = [&](const std::vector<std::size_t>& which) {
      std::vector<Request> rq;
      for (const auto k : which) rq.push_back({order[chosen[k]], chosen_value[k], seeds_to_confirm(order[chosen[k]], chosen_value[k])});
      ensure(rq, true);  // a value that cannot be run scores χ² = ∞ (chi2_at): not confirmed as explaining
      // An estimate the engine cannot run is confirmed at the candidate's screened probe instead,
      // which ran (a linear signature overshoots a response that grows faster: polydispersity
      // with the count kept adds mass as 1 + w², and a LIGGGHTS spread of 0.5 screened to
      // w = 0.71, which failed, from probes at 0.5 and 0.6, which ran).
      rq.clear();
      for (const auto k : which) {
        const auto& c = out.candidates[chosen[k]];
        if (point_of(order[chosen[k]], chosen_value[k]).failed.empty() || same_value(c.probe, chosen_value[k])) continue;
        out.notes.push_back(fmt::format("confirmation: {} could not be run at its estimate {:.4g}; confirmed at its probe {:.4g} instead",
                                        c.mechanism, chosen_value[k], c.probe));
        chosen_value[k] = c.probe;
        rq.push_back({order[chosen[k]], chosen_value[k], seeds_to_confirm(order[chosen[k]], chosen_value[k])});
      }
      ensure(rq, true);
      for (const auto k : which) {
        auto& c = out.candidates[chosen[k]];
        const Point& pt = point_of(order[chosen[k]], chosen_value[k]);
        c.confirmed_value = chosen_value[k];
        c.confirmed_chi2 = chi2_at(pt, own_scatter(order[chosen[k]], pt.p));
        c.confirmed_seeds = static_cast<int>(pt.features.size());
      }
    };
    // A costly candidate (clumps: several run-equivalents a seed) is confirmed after the others,
    // and only while its screening could still match the best of them that explains.
    std::vector<std::size_t> cheap, dear;
    for (std::size_t k = 0; k < chosen.size(); ++k) (costly(chosen[k]) ? dear : cheap).push_back(k);
    confirm(cheap);
    // A name with two sub-models (rolling resistance: cdt and epsd2) is ranked by the better of
    // their screenings, yet where the two screen within 9 plus one s.d. of their noise the linear
    // screening does not tell which one the recording holds. The other is confirmed too, at its
    // own estimate, and the better confirmed stands for the name. Why: a LIGGGHTS recording of
    // flume-A at 35° with cdt rolling resistance 0.15 screened epsd2 first for the name; epsd2,
    // confirmed at 0.155 and refined to 0.096, scored χ² 183 against the clumps' 87, and the
    // clumps were fitted — while Rampart with cdt 0.15 leaves that recording inside its band
    // (every feature within 1.4σ). Cheap sub-models only; not under a run budget.
    if (o.budget_runs == 0) {
      struct Sibling {
        std::size_t rank, entry;
        CandidateResult screened;
        double value;  // its best run's value, with `chi2` there (the confirmation's estimate first)
        double chi2 = std::numeric_limits<double>::infinity(), confirmed_at = 0.0, confirmed_chi2 = 0.0;
        int seeds = 0, steps = 0;
      };
      std::vector<Sibling> siblings;
      for (const auto k : cheap) {
        const std::size_t r = chosen[k];
        const auto& c = out.candidates[r];
        std::optional<std::pair<std::size_t, CandidateResult>> other;
        for (const auto& v : screened) {
          if (v.mechanism == order[r] || lib[v.mechanism].name != c.mechanism || lib[v.mechanism].discrete || lib[v.mechanism].cost_factor >= 2.0) continue;
          CandidateResult s = screen(v);
          if (!other || s.fit.aic < other->second.fit.aic) other = std::pair{v.mechanism, std::move(s)};
        }
        if (!other || other->second.delta_chi2 < 9.0 || design::screening_out_of_reach(other->second.fit.chi2, c.fit.chi2, 1.0)) continue;
        const auto& mech = lib[other->first];
        double x = std::clamp(other->second.parameter_estimate, mech.lo, mech.hi);
        for (const auto& p : points[other->first]) {
          if (std::abs(p.p - x) < 0.01 * (mech.hi - mech.lo)) x = p.p;
        }
        if (same_value(x, mech.nominal)) continue;
        siblings.push_back({r, other->first, std::move(other->second), x, std::numeric_limits<double>::infinity(), 0.0, 0.0, 0, 0});
      }
      if (!siblings.empty()) {
        std::vector<Request> rq;
        for (const auto& s : siblings) rq.push_back({s.entry, s.value, seeds_to_confirm(s.entry, s.value)});
        ensure(rq, true);
        // Scored as the refinement scores (2c): the best of its runs with signature_seeds + 1
        // seeds or more; and, as there, searched while not better than the one ranked — the
        // refinement's steps, then more while its surrogate's minimum lies below that one's χ².
        const auto best_run = [&](Sibling& s) {
          for (const auto& p : points[s.entry]) {
            if (static_cast<int>(p.features.size()) <= o.signature_seeds || same_value(p.p, lib[s.entry].nominal)) continue;
            const double chi2 = chi2_at(p, own_scatter(s.entry, p.p));
            if (chi2 < s.chi2) s.chi2 = chi2, s.value = p.p, s.seeds = static_cast<int>(p.features.size());
          }
        };
        for (auto& s : siblings) {
          const Point& pt = point_of(s.entry, s.value);
          s.confirmed_at = s.value, s.confirmed_chi2 = chi2_at(pt, own_scatter(s.entry, pt.p));
          best_run(s);
        }
        const auto standing_chi2 = [&](const Sibling& s) { return out.candidates[s.rank].confirmed_chi2.value_or(std::numeric_limits<double>::infinity()); };
        for (int step = 0; step < o.refine_steps + o.refine_more_steps; ++step) {
          rq.clear();
          for (auto& s : siblings) {
            if (s.chi2 < standing_chi2(s)) continue;
            if (step >= o.refine_steps &&
                !(design::misfit_minimum(surrogate_of(s.entry), nu, lib[s.entry].lo, lib[s.entry].hi).chi2 < standing_chi2(s))) {
              continue;
            }
            if (const auto x = next_value_of(s.entry)) rq.push_back({s.entry, *x, o.signature_seeds + 1}), ++s.steps;
          }
          if (rq.empty()) break;
          ensure(rq, true);  // a value that cannot be run scores χ² = ∞ (chi2_at)
          for (auto& s : siblings) best_run(s);
        }
        for (auto& s : siblings) {
          auto& c = out.candidates[s.rank];
          const bool better = s.chi2 < standing_chi2(s);
          out.notes.push_back(fmt::format(
              "confirmation: {}'s other sub-model ({}) screens within 9 plus one s.d. of the noise of the one ranked (χ² {:.4g} against "
              "{:.4g}); confirmed as well: χ² {:.4g} at {:.4g}{}, against {:.4g} at {:.4g}{}",
              c.mechanism, lib[s.entry].what, s.screened.fit.chi2, c.fit.chi2, s.confirmed_chi2, s.confirmed_at,
              s.steps > 0 ? fmt::format(" → {:.4g} at {:.4g} ({} search {})", s.chi2, s.value, s.steps, s.steps == 1 ? "step" : "steps") : std::string(),
              standing_chi2(s), c.confirmed_value.value_or(c.nominal), better ? "; it stands for the name" : ""));
          if (!better) continue;
          const int rank = c.rank;
          c = std::move(s.screened);
          c.rank = rank;
          c.confirmed_value = s.value;
          c.confirmed_chi2 = s.chi2;
          c.confirmed_seeds = s.seeds;
          order[s.rank] = s.entry;
        }
      }
    }
    const CandidateResult* best_cheap = nullptr;
    for (const auto k : cheap) {
      const auto& c = out.candidates[chosen[k]];
      if (*c.confirmed_chi2 + 2.0 <= out.chi2_nominal - 9.0 && (!best_cheap || *c.confirmed_chi2 < *best_cheap->confirmed_chi2)) best_cheap = &c;
    }
    std::vector<std::size_t> still_open;
    for (const auto k : dear) {
      const auto& c = out.candidates[chosen[k]];
      if (best_cheap && design::screening_out_of_reach(c.fit.chi2, best_cheap->fit.chi2)) {
        out.notes.push_back(fmt::format("confirmation: {} not re-run (it costs {:.3g} runs a seed): its screening χ² {:.4g} stays more than "
                                        "9 above {}'s {:.4g} (confirmed at {:.4g}) even 3 s.d. down",
                                        c.mechanism, lib[order[chosen[k]]].cost_factor, c.fit.chi2, best_cheap->mechanism,
                                        best_cheap->fit.chi2, *best_cheap->confirmed_chi2));
      } else {
        still_open.push_back(k);
      }
    }
    confirm(still_open);
    if (!fresh_seed.empty()) {
      out.notes.push_back(fmt::format("confirmation: values the screening scored on as many seeds as a confirmation has get one more, "
                                      "so that no confirmation rests on the screening's runs alone: {}",
                                      fmt::join(fresh_seed, ", ")));
    }
    // Rank r's runs at its confirmed value, and the noise of its confirmed χ² there (chi2_sd_at).
    const auto standing = [&](std::size_t r) -> const Point& { return point_of(order[r], *out.candidates[r].confirmed_value); };
    const auto noise_of = [&](std::size_t r) { return chi2_sd_at(standing(r), own_scatter(order[r], standing(r).p)); };
    // 2c. Refinement: a confirmed value is the linear screening's estimate, and where the response
    // is not linear it lies off the candidate's own minimum, so the ranking would set one candidate
    // near its best against another far from it (a LIGGGHTS recording with sjkr cohesion 25 000
    // J/m³: cohesion confirmed at its estimate 17 650 scored χ² 69, particle friction 27 near its
    // minimum, and particle friction was fitted). Every continuous, cheap candidate whose
    // confirmed run removes at least half as much misfit as the best confirmed one takes
    // `refine_steps` steps of the fit's search, each with signature_seeds + 1 seeds, and is scored
    // by the best of its runs with that many seeds. The best one's steps are the fit's first.
    if (o.refine_steps > 0 && o.budget_runs == 0) {
      double best_confirmed = std::numeric_limits<double>::infinity();
      for (const auto r : chosen) best_confirmed = std::min(best_confirmed, out.candidates[r].confirmed_chi2.value_or(best_confirmed));
      const double removed_best = out.chi2_nominal - best_confirmed;
      // The contenders, discrete and costly ones included: a clump run at its one value competes
      // with a continuous candidate one step into its search. Only the continuous, cheap ones run.
      std::vector<std::size_t> contenders, race;  // ranks
      for (const auto r : chosen) {
        const auto& c = out.candidates[r];
        if (!c.confirmed_chi2 || out.chi2_nominal - *c.confirmed_chi2 < std::max(9.0, 0.5 * removed_best)) continue;
        contenders.push_back(r);
        if (!lib[order[r]].discrete && !costly(r)) race.push_back(r);
      }
      // Each candidate is scored by the best of its runs with signature_seeds + 1 seeds or more.
      const auto score_runs = [&](std::size_t r) {
        auto& c = out.candidates[r];
        for (const auto& p : points[order[r]]) {
          if (static_cast<int>(p.features.size()) <= o.signature_seeds || same_value(p.p, c.nominal)) continue;
          const double chi2 = chi2_at(p, own_scatter(order[r], p.p));
          if (chi2 < *c.confirmed_chi2) {
            c.confirmed_chi2 = chi2, c.confirmed_value = p.p;
            c.confirmed_seeds = static_cast<int>(p.features.size());
          }
        }
      };
      if (contenders.size() >= 2 && !race.empty()) {
        run.phase = "refine";
        std::vector<double> was_value, was_chi2;
        std::vector<int> steps(race.size(), 0);
        for (const auto r : race) was_value.push_back(*out.candidates[r].confirmed_value), was_chi2.push_back(*out.candidates[r].confirmed_chi2);
        // `refine_steps` steps for every one in the race; then more, up to `refine_more_steps`,
        // only for one its surrogate says could still overtake the leader. The LIGGGHTS recording
        // with rolling resistance cdt 0.15: the one step went golden-section to 0.1215 (the
        // surrogate's 0.157 lay in an untrusted gap), and the clumps' single run (χ² 127) led
        // while the surrogate put rolling resistance below it; a second step reached χ² 55.
        for (int step = 0; step < o.refine_steps + o.refine_more_steps; ++step) {
          double leader = std::numeric_limits<double>::infinity();
          for (const auto r : contenders) leader = std::min(leader, *out.candidates[r].confirmed_chi2);
          std::vector<Request> rq;
          for (std::size_t k = 0; k < race.size(); ++k) {
            const auto r = race[k];
            if (step >= o.refine_steps) {
              const double own = *out.candidates[r].confirmed_chi2;
              if (own <= leader) continue;
              const auto mm = design::misfit_minimum(surrogate_of(order[r]), nu, lib[order[r]].lo, lib[order[r]].hi);
              if (!(mm.chi2 < leader)) continue;
            }
            if (const auto x = next_value_of(order[r])) rq.push_back({order[r], *x, o.signature_seeds + 1}), ++steps[k];
          }
          if (rq.empty()) break;
          ensure(rq, true);  // a value that cannot be run scores χ² = ∞ (chi2_at)
          for (const auto r : race) score_runs(r);
        }
        std::vector<std::string> moved;
        for (std::size_t k = 0; k < race.size(); ++k) {
          const auto& c = out.candidates[race[k]];
          moved.push_back(fmt::format("{} χ² {:.4g} at {:.4g} → {:.4g} at {:.4g} ({} {})", c.mechanism, was_chi2[k], was_value[k],
                                      *c.confirmed_chi2, *c.confirmed_value, steps[k], steps[k] == 1 ? "step" : "steps"));
        }
        out.notes.push_back(fmt::format("refinement: {} confirmed candidates each remove at least half the best's misfit; the fit's "
                                        "search before ranking (more steps while the surrogate puts one below the leader): {}",
                                        contenders.size(), fmt::join(moved, "; ")));
      }
      // 2d. Ties: a confirmed χ² of signature_seeds + 1 seeds carries those seeds' noise, the
      // more where the mechanism makes the runs scatter. A LIGGGHTS recording with sjkr cohesion
      // 50 000 J/m³: cohesion screened best (χ² 16.7 against particle friction's 114), its two
      // seeds at 43 100 scored 76.9 (their deposits 2.7 % apart, the ensemble's scatter 1 %),
      // particle friction's two at 0.978 scored 48.5, and particle friction was fitted. A cheap
      // contender whose χ² lies within 2 s.d. of the difference from the leader's is not told
      // from it by those seeds: both get seeds up to `tie_seeds` at their standing values and
      // are scored there, on those seeds alone (the best of several few-seed values is biased low).
      if (o.tie_seeds > o.signature_seeds + 1 && contenders.size() >= 2) {
        const auto sd_of = [&](std::size_t r) { return *(out.candidates[r].confirmed_chi2_sd = noise_of(r)); };
        std::size_t lead = contenders.front();
        for (const auto r : contenders) {
          if (*out.candidates[r].confirmed_chi2 < *out.candidates[lead].confirmed_chi2) lead = r;
        }
        const double lead_chi2 = *out.candidates[lead].confirmed_chi2, lead_sd = sd_of(lead);
        std::vector<std::size_t> tied;
        std::vector<std::string> before;
        for (const auto r : contenders) {
          if (r == lead || costly(r)) continue;
          const double sd = sd_of(r);
          if (design::chi2_within_noise(lead_chi2, lead_sd, *out.candidates[r].confirmed_chi2, sd, 0.0)) {
            tied.push_back(r);
            before.push_back(fmt::format("{} {:.4g} ± {:.3g}", out.candidates[r].mechanism, *out.candidates[r].confirmed_chi2, sd));
          }
        }
        if (!tied.empty()) {
          run.phase = "ties";
          if (!costly(lead)) tied.insert(tied.begin(), lead);
          std::vector<Request> rq;
          for (const auto r : tied) rq.push_back({order[r], standing(r).p, o.tie_seeds});
          ensure(rq, true);  // a value that cannot be run scores χ² = ∞ (chi2_at)
          std::vector<std::string> after;
          for (const auto r : tied) {
            auto& c = out.candidates[r];
            const Point& pt = standing(r);
            c.confirmed_chi2 = chi2_at(pt, own_scatter(order[r], pt.p));
            c.confirmed_chi2_sd = noise_of(r);
            c.confirmed_seeds = static_cast<int>(pt.features.size());
            after.push_back(fmt::format("{} {:.4g} at {:.4g}", c.mechanism, *c.confirmed_chi2, pt.p));
          }
          out.notes.push_back(fmt::format("ties: within 2 s.d. of the difference from the leader, {} ({:.4g} ± {:.3g}): {}; with {} seeds each: {}",
                                          out.candidates[lead].mechanism, lead_chi2, lead_sd,
                                          fmt::join(before, ", "), o.tie_seeds, fmt::join(after, ", ")));
        }
      }
    }
    // Each confirmed χ²'s noise, for the rivals below (the ties' contenders have theirs).
    for (std::size_t r = 0; r < out.candidates.size(); ++r) {
      if (out.candidates[r].confirmed_value && !out.candidates[r].confirmed_chi2_sd) out.candidates[r].confirmed_chi2_sd = noise_of(r);
    }
    rank_by([](const CandidateResult& c) {
      return c.confirmed_chi2 ? *c.confirmed_chi2 + 2.0 : std::numeric_limits<double>::infinity();
    });
    // Explained only if a confirmed run beats the scenario as it is by a 3σ margin.
    const auto& top = out.candidates.front();
    if (!top.confirmed_chi2 || *top.confirmed_chi2 + 2.0 > out.chi2_nominal - 9.0) {
      explains = false;
      out.notes.push_back(fmt::format("confirmation: the best candidate re-run at its estimate has χ² {:.4g} against {:.4g} for the "
                                      "scenario as it is; the screening's promise did not hold",
                                      top.confirmed_chi2.value_or(nan), out.chi2_nominal));
    }
  }
  if (!explains) {
    // A mismatch that no candidate explains rests on the deviations alone, with no mechanism's
    // signature behind them; one lone feature beyond its own gate is then what the largest of the
    // m features compared reaches by chance about m times as often as one feature does. The LIGGGHTS
    // control of packing 104 (no concealed effect): F_peak_20ms_N at +3.77σ beyond the 15-seed gate
    // of 3.64σ, no candidate reducing χ² by more than 4 — `unexplained`. So a lone deviation counts
    // only beyond the family-wise gate (design::family_wise_t_threshold: 5.1σ for 16 features and
    // 15 seeds), and is undecided inside it while the band can grow, as in step 1.
    // The best candidate's χ² reduction: from its confirmed re-run where there is one, else the screening's.
    const auto best_reduction = [&] {
      if (out.candidates.empty()) return 0.0;
      const auto& top = out.candidates.front();
      return top.confirmed_chi2 ? out.chi2_nominal - *top.confirmed_chi2 : top.delta_chi2;
    };
    const auto gating_features = [&] {
      int m = 0;
      for (const auto& d : out.before) m += d.gates && std::isfinite(d.z) ? 1 : 0;
      return m;
    };
    const auto family_gate = [&] {
      return design::family_wise_t_threshold(o.z_threshold, gating_features(), static_cast<double>(ens.records.size()) - 1.0);
    };
    const auto lone = [&]() -> const design::FeatureDeviation* {
      if (out.history.significant || significant.size() != 1) return nullptr;
      return std::abs(significant.front()->z) < family_gate() ? significant.front() : nullptr;
    };
    if (const auto* first = lone()) {
      const std::string was = fmt::format("{} at {:+.2f}σ (its gate {:.3g}σ, the family-wise {:.3g}σ, {} seeds)", first->name, first->z,
                                          design::student_t_threshold(o.z_threshold, static_cast<double>(ens.records.size()) - 1.0),
                                          family_gate(), ens.records.size());
      const int had = static_cast<int>(ens.records.size());
      run.phase = "ensemble";
      while (static_cast<int>(ens.records.size()) < o.ensemble_max_seeds && lone()) {
        extend_ensemble(std::min(o.ensemble_max_seeds, static_cast<int>(ens.records.size()) + o.ensemble_seeds));
        update_history();
        find_significant();
      }
      const int now = static_cast<int>(ens.records.size());
      if (now > had) {
        out.ensemble_seeds = now;
        const auto mean = design::mean_series(ens.totals);
        const std::size_t m = std::min(rec.force.total_N.size(), mean.size());
        out.t_s.assign(rec.force.t_s.begin(), rec.force.t_s.begin() + static_cast<std::ptrdiff_t>(m));
        out.recording_N.assign(rec.force.total_N.begin(), rec.force.total_N.begin() + static_cast<std::ptrdiff_t>(m));
        out.before_mean_N.assign(mean.begin(), mean.begin() + static_cast<std::ptrdiff_t>(m));
        locate();
        out.notes.push_back(fmt::format("a lone deviation no candidate explains, {}, is undecided inside the family-wise gate: the "
                                        "ensemble is extended from {} to {} seeds (--max-seeds {})",
                                        was, had, now, o.ensemble_max_seeds));
      }
      const auto* still = lone();
      if (still || (significant.empty() && !out.history.significant)) {
        const auto& best = out.candidates;
        const std::string best_text =
            best.empty() ? std::string("no candidate was screened")
                         : fmt::format("no candidate explains it (the best, {}, reduces χ² by only {:.3g}; 9 would be a 3σ effect)",
                                       best.front().mechanism, best_reduction());
        if (still) {
          out.warnings.push_back(fmt::format("{} lies at {:+.2f}σ, beyond its own gate but inside the family-wise one: taken as chance "
                                             "among {} features; if it matters, test it with more seeds (--max-seeds)",
                                             still->name, still->z, gating_features()));
        }
        out.verdict = "no-significant-mismatch";
        out.summary = fmt::format(
            "No significant mismatch: {} {}. {}The force history's RMSE against the ensemble mean is {:.3g} N against a floor of "
            "{:.3g} N, inside its gate. Nothing was fitted.",
            still ? fmt::format("one feature alone, {}, lies beyond its own gate ({:+.2f}σ against {:.3g}σ under Student's t with {} "
                                "degrees of freedom) but inside the {:.3g}σ that the largest of the {} features compared reaches by "
                                "chance with the same {:g}σ tail probability (Šidák's correction), and",
                                still->name, still->z, design::student_t_threshold(o.z_threshold, now - 1.0), now - 1, family_gate(),
                                gating_features(), o.z_threshold)
                  : fmt::format("{}; with {} seeds no feature leaves the band, and", was, now),
            best_text,
            still ? "A deviation a mechanism's signature accounts for counts at its own gate; one that none accounts for must pass "
                    "the family-wise gate. "
                  : std::string(),
            out.rmse_before_N, out.rmse_floor_N);
        return finish();
      }
    }
    out.verdict = "unexplained";
    for (const auto* d : significant) out.unexplained_features.push_back(d->name);
    const double reduction = best_reduction();
    out.summary = fmt::format("The recording departs from the simulation: {}. No candidate mechanism explains it: the best, {}, {}. "
                              "Features left unexplained: {}.",
                              where_text(), out.candidates.empty() ? "none" : out.candidates.front().mechanism,
                              std::isfinite(reduction) ? fmt::format("reduces χ² by only {:.3g} (9 would be a 3σ effect)", reduction)
                                                       : std::string("could not be run where the screening put it (see the warnings)"),
                              fmt::join(out.unexplained_features, ", "));
    return finish();
  }

  // 3. Fit the best candidate's parameter: a bounded 1-D search on the χ² of the features and
  // the force history against the recording, starting from every run made so far (the
  // scenario's value, the probes, the confirmation); each step runs the minimum of a surrogate
  // interpolated between the values run, or steps outward while the misfit falls.
  const std::size_t best_index = order.front();
  const Mechanism& best = lib[best_index];
  const auto& cand = out.candidates.front();
  DiagnosisResult::Selected sel;
  sel.mechanism = best.name, sel.parameter = best.parameter, sel.unit = best.unit;
  const auto& pts = points[best_index];
  const auto evaluations = [&] { return evaluations_of(best_index); };
  const auto surrogate = [&](std::size_t left_out = none_left_out) { return surrogate_of(best_index, left_out); };
  const auto next_value = [&] { return next_value_of(best_index); };
  const double tol = 0.01 * (best.hi - best.lo);
  run.phase = "fit";
  std::optional<double> next = std::clamp(cand.parameter_estimate, best.lo, best.hi);
  for (const auto& p : pts) {
    if (next && std::abs(p.p - *next) < tol) next = next_value();
  }
  // A discrete mechanism has nothing to fit: its value is the one confirmed.
  for (int e = 0; e < o.fit_evaluations && next && !best.discrete; ++e) {
    ensure({{best_index, *next, o.signature_seeds + 1}}, true);  // a value that cannot be run is left out of the surrogate
    next = next_value();
  }
  for (const auto& p : pts) {
    if (!p.failed.empty()) continue;
    FitPoint fp;
    fp.value = p.p;
    fp.chi2 = chi2_at(p, own_scatter(best_index, p.p));
    fp.rmse_N = design::rmse(out.recording_N, design::mean_series(p.totals));
    fp.seeds = static_cast<int>(p.features.size());
    sel.evaluations.push_back(fp);
  }
  // The fitted value: the surrogate's minimum, with its interval (design::misfit_minimum).
  const auto fit_samples = surrogate();
  const auto fit = design::misfit_minimum(fit_samples, nu, best.lo, best.hi);
  sel.value = fit.value, sel.lo = fit.lo, sel.hi = fit.hi;
  if (best.discrete) {
    // Spheres or clumps: the surrogate's grid between the two (0.9375 = 60/64) is no value of its
    // own; it would be verified afresh, five seeds at 5.5 runs each, as if it were.
    sel.value = sel.lo = sel.hi = cand.confirmed_value.value_or(cand.parameter_estimate);
  } else {
    // What the values' own seed noise added to the Δχ² interval (tiny flume, side-wall friction
    // 1.0: one- and two-seed values at 0.35–0.5 with χ² 20–23, each ±5, closed an interval at
    // 0.47 that the recording could not close).
    auto noiseless = fit_samples;
    for (auto& g : noiseless) g.chi2_sd = 0.0;
    const auto bare = design::misfit_minimum(noiseless, nu, best.lo, best.hi);
    if (bare.lo != fit.lo || bare.hi != fit.hi) {
      out.notes.push_back(fmt::format("the values run carry their seeds' noise (χ² {:.3g} ± {:.2g} at the minimum): a value is outside the "
                                      "interval only beyond Δχ² plus the noise of its difference from the minimum, {:.4g}–{:.4g} "
                                      "instead of {:.4g}–{:.4g}",
                                      fit.chi2, fit.chi2_sd,
                                      fit.lo, fit.hi, bare.lo, bare.hi));
    }
    if (fit.at_end) {
      out.notes.push_back(fmt::format("the misfit still falls towards the last value run ({:.4g}): the fitted value is that value, its "
                                      "interval open to the bound",
                                      sel.value));
    }
  }
  // The Δχ² interval measures the noise only. How far the value rests on single features is
  // measured by fitting again with each feature (and the force history as one) left out: the
  // jackknife standard error of those values, √((m−1)/m·Σ(θ₋f − θ̄)²), is added in quadrature
  // to each side. Features that disagree — a model that differs from the recording's in form,
  // not only by its parameter — widen the interval.
  // Each side of the interval, unless it is open to the bound, widened by sd in quadrature.
  // A spread of rounding size (1e-16 where every refit lands on one value run) is no spread.
  const double negligible_sd = 1e-9 * (best.hi - best.lo);
  double added_variance = 0.0;  // of the terms widen() has added
  const auto widen = [&](double sd) {
    if (sel.lo > best.lo) sel.lo = std::max(best.lo, sel.value - std::hypot(sel.value - sel.lo, sd));
    if (sel.hi < best.hi) sel.hi = std::min(best.hi, sel.value + std::hypot(sel.hi - sel.value, sd));
    added_variance += sd * sd;
  };
  if (!best.discrete && pts.size() >= 2) {
    std::vector<double> theta;
    for (std::size_t f = 0; f <= out.before.size(); ++f) {
      if (f < out.before.size() && !std::isfinite(out.before[f].z)) continue;
      theta.push_back(design::misfit_minimum(surrogate(f), nu - 1.0, best.lo, best.hi).value);
    }
    const double m = static_cast<double>(theta.size());
    const double mean = std::accumulate(theta.begin(), theta.end(), 0.0) / m;
    double ss = 0.0;
    for (double t : theta) ss += (t - mean) * (t - mean);
    const double se = m > 1.0 ? std::sqrt((m - 1.0) / m * ss) : 0.0;
    if (se > negligible_sd) {
      widen(se);
      out.notes.push_back(fmt::format("jackknife over {} features and the force history: leaving one out moves the fitted value by a "
                                      "standard error of {:.3g}{}, added in quadrature to the Δχ² interval",
                                      theta.size() - 1, se, unit_text(best.unit)));
    }
  }
  // The values run carry their own seeds' noise, which the Δχ² interval does not see: two
  // values run close together with a seed or two each can give the surrogate a steep, spurious
  // curvature between them (peer-01: 0.2534–0.2549 between runs at 0.25 and 0.257). A parametric
  // bootstrap redraws every evaluation — each feature mean by N(0, s_f²/k), the force history by
  // one N(0, 1)·√(var_t/k) offset per residual window (the seeds' scatter is correlated in time,
  // within a window and from one to the next)
  // — refits, and adds the standard deviation of the refitted values in quadrature to each side.
  // A fixed generator seed keeps the diagnosis deterministic.
  if (!best.discrete && pts.size() >= 2) {
    const auto base = evaluations();
    std::mt19937_64 rng(0x5eed5eedULL);
    std::normal_distribution<double> normal(0.0, 1.0);
    constexpr int draws = 100;
    std::vector<double> theta;
    std::vector<double> z(windows);
    for (int d = 0; d < draws; ++d) {
      auto ev = base;
      for (auto& e : ev) {
        for (std::size_t f = 0; f < e.feature_means.size() && f < sd_f.size(); ++f) {
          const double draw = normal(rng);
          if (std::isfinite(e.feature_means[f])) e.feature_means[f] += draw * sd_for(f, e.feature_sd) / std::sqrt(e.seeds);
        }
        // Linked from window to window as the ensemble's seeds are (design::window_seed_stats).
        for (std::size_t w = 0; w < z.size(); ++w) {
          const double rho = w > 0 && w < window_seeds.rho.size() ? window_seeds.rho[w] : 0.0;
          z[w] = (w > 0 ? rho * z[w - 1] : 0.0) + std::sqrt(1.0 - rho * rho) * normal(rng);
        }
        for (std::size_t t = 0; t < std::min(e.series.size(), n); ++t) {
          if (window_of[t] >= 0) e.series[t] += z[static_cast<std::size_t>(window_of[t])] * std::sqrt(var_t[t] / e.seeds);
        }
      }
      theta.push_back(design::misfit_minimum(design::interpolated_misfit(std::move(ev), chi2_of_means), nu, best.lo, best.hi).value);
    }
    const double sd = band_of(theta).sd;
    if (sd > negligible_sd) {
      widen(sd);
      out.notes.push_back(fmt::format("bootstrap over the runs' seeds ({} redraws of every value run): the fitted value scatters by "
                                      "{:.3g}{} (s.d.), added in quadrature to the interval",
                                      draws, sd, unit_text(best.unit)));
    }
  }
  // An evaluated value within a quarter of the interval of the minimum is as good a fit as the
  // data can tell: it is taken, and its runs count towards the verification.
  const Point* near = nullptr;
  for (const auto& p : pts) {
    if (static_cast<int>(p.features.size()) > o.signature_seeds && std::abs(p.p - sel.value) <= 0.25 * (sel.hi - sel.lo) &&
        (!near || std::abs(p.p - sel.value) < std::abs(near->p - sel.value))) {
      near = &p;
    }
  }
  if (near && !same_value(near->p, sel.value) && !same_value(near->p, best.nominal)) {
    out.notes.push_back(fmt::format("the fitted value is the evaluated {:.4g}, within a quarter of the interval of the surrogate's "
                                    "minimum at {:.4g}: its runs are reused",
                                    near->p, sel.value));
    sel.value = near->p;
  }
  if (std::abs(sel.value - best.nominal) < tol) {
    out.warnings.push_back(fmt::format("the fit came back to the scenario's own value of {} ({}): the signature's direction did not hold "
                                       "up in the runs", best.parameter, best.nominal));
  }

  // 4. Verify: the fitted model with the ensemble's seeds, reusing the runs already at that value.
  if (o.verify_seeds > 0) {
    run.phase = "verify";
    // A candidate's run that stays unstable here ends no diagnosis: on a LIGGGHTS control recording
    // whose clock started 0.3 s early, polydispersity was fitted at w = 0.6 and the fifth
    // verification seed reached the overlap limit in the impact, twice, after four had run.
    ensure({{best_index, sel.value, o.verify_seeds}}, true, true);
  }
  std::vector<std::vector<design::Feature>> after_features;
  std::vector<std::vector<double>> after_totals;
  for (const auto& p : pts) {
    if (same_value(p.p, sel.value)) after_features = p.features, after_totals = p.totals;
  }
  // The recording is one draw of the chaos as well: another seed of the same truth would be fitted
  // elsewhere (the tiny test flume's concealed rolling resistance of 0.3, six recordings: fitted
  // 0.15–0.33, with intervals that held 0.3 in three). Each verification run in turn is taken
  // as the recording, the fitted value's mean without it, and fitted by the same surrogate and
  // χ²; the standard deviation of those values is added in quadrature, like the terms above.
  // (The runs carry no sensor noise; the recording's is in every σ already.)
  if (!best.discrete && after_features.size() >= 3 && pts.size() >= 2) {
    const auto base = evaluations();
    std::vector<double> theta;
    for (std::size_t s = 0; s < after_features.size(); ++s) {
      auto ev = base;
      for (auto& e : ev) {
        if (!same_value(e.value, sel.value)) continue;
        auto others = after_features;
        others.erase(others.begin() + static_cast<std::ptrdiff_t>(s));
        e = {e.value, column_means(others), design::mean_series(after_totals, s), static_cast<double>(others.size()), e.feature_sd};
      }
      std::vector<double> target;
      for (const auto& f : after_features[s]) target.push_back(f.value);
      const auto& target_N = after_totals[s];
      const auto g = design::interpolated_misfit(std::move(ev), [&](const design::Evaluation& at) {
        return design::MisfitValue{chi2_against(target, target_N, at.feature_means, at.series, at.seeds, at.feature_sd, none_left_out)};
      });
      theta.push_back(design::misfit_minimum(g, nu, best.lo, best.hi).value);
    }
    const Band spread = band_of(theta);
    if (spread.sd > negligible_sd) {
      widen(spread.sd);
      out.notes.push_back(fmt::format("the recording's own draw: each of the {} verification runs fitted as if it were the recording "
                                      "gives values from {:.4g} to {:.4g} (s.d. {:.3g}{}), added in quadrature to the interval",
                                      theta.size(), spread.min, spread.max, spread.sd, unit_text(best.unit)));
    }
  }
  // The band's scatter was measured at the scenario's own value; where the fit lands the chaos can
  // be larger (the tiny test flume with rolling resistance fitted at 0.25–0.37: t_arrival
  // scattered 3–5 times, the late force 2.3–2.8 times the ensemble's), and a χ² weighted by the
  // smaller scatter is too sharp, its interval too narrow. With three or more verification seeds
  // at the fitted value, each feature's and each instant's scatter is the larger of the two; the
  // Δχ² interval is taken again with it, and the terms above are added to it as before. Only here:
  // the other steps keep the ensemble's scatter, grown with the value (own_scatter).
  if (!best.discrete && after_features.size() >= 3 && pts.size() >= 2) {
    auto sd_wider = seed_scatter(after_features);  // three seeds or more here
    std::vector<std::string> larger;
    for (std::size_t i = 0; i < sd_wider.size(); ++i) {
      if (!std::isfinite(sd_wider[i]) || sd_wider[i] <= sd_f[i]) {
        sd_wider[i] = sd_f[i];
        continue;
      }
      if (sd_f[i] <= 0.0) larger.push_back(fmt::format("{} (none in the ensemble)", out.before[i].name));
      else if (sd_wider[i] > 1.5 * sd_f[i]) larger.push_back(fmt::format("{} ×{:.2g}", out.before[i].name, sd_wider[i] / sd_f[i]));
    }
    auto var_wider = var_t;
    const auto var_at_fit = instant_variance(after_totals, design::mean_series(after_totals));
    double var_before = 0.0, var_after = 0.0;
    for (std::size_t t = 0; t < var_at_fit.size(); ++t) {
      var_before += var_t[t];
      var_wider[t] = std::max(var_t[t], var_at_fit[t]);
      var_after += var_wider[t];
    }
    if (var_before > 0.0 && var_after > 1.5 * 1.5 * var_before) larger.push_back(fmt::format("the force history ×{:.2g}", std::sqrt(var_after / var_before)));
    // The χ² reads sd_f and var_t: the wider ones stand in for this one surrogate.
    std::swap(sd_f, sd_wider), std::swap(var_t, var_wider);
    const auto again = design::misfit_minimum(surrogate(), nu, best.lo, best.hi);
    std::swap(sd_f, sd_wider), std::swap(var_t, var_wider);
    const double extra = std::sqrt(added_variance);
    const double lo = again.lo > best.lo ? std::max(best.lo, sel.value - std::hypot(std::max(0.0, again.value - again.lo), extra)) : best.lo;
    const double hi = again.hi < best.hi ? std::min(best.hi, sel.value + std::hypot(std::max(0.0, again.hi - again.value), extra)) : best.hi;
    if (lo < sel.lo || hi > sel.hi) {
      out.notes.push_back(fmt::format("the seeds scatter more at the fitted value than at the scenario's ({} the ensemble's, s.d.; "
                                      "{} verification seeds): with that scatter the interval is {:.4g}–{:.4g} instead of {:.4g}–{:.4g}",
                                      larger.empty() ? std::string("by less than ×1.5 each") : fmt::format("{}", fmt::join(larger, ", ")),
                                      after_features.size(), std::min(lo, sel.lo), std::max(hi, sel.hi), sel.lo, sel.hi));
      sel.lo = std::min(lo, sel.lo), sel.hi = std::max(hi, sel.hi);
    }
  }
  out.selected = sel;
  if (after_features.size() >= 2) {
    const auto st_after = design::feature_stats(after_features);
    out.after = design::compare_features(rec_features, st_after, sens, o.z_threshold);
  }
  const std::string fitted = fmt::format("Fitted: {} = {:.4g}{} (interval {:.4g}–{:.4g}; the scenario had {:.4g})", best.parameter,
                                         sel.value, unit_text(best.unit), sel.lo, sel.hi, best.nominal);
  const std::string what = fmt::format("What was left out: {} ({}), ranked first of {} candidates (Δχ² = {:.3g} against doing nothing)",
                                       best.name, best.what, out.candidates.size(), cand.delta_chi2);
  if (o.quick || after_totals.empty()) {
    // Quick: the ranking and the estimate come from the signatures alone — a probe run that
    // happens to sit at the estimate is one seed, not a verification.
    // Unverified for want of runs is not shown to explain anything; quick is unverified by choice.
    out.verdict = o.quick ? "explained" : "unexplained";
    out.warnings.push_back(o.quick ? "quick: the fitted model was not re-run, so the improvement is not shown; run without --quick to verify"
                                   : "the fitted model could not be run at its value (the warnings above), so the improvement is not shown");
    out.summary = fmt::format("Where: {}. {}. {}, from the signatures and probe runs only{}.", where_text(), what, fitted,
                              o.quick ? " (quick)" : " (not verified: no run at the fitted value could be made)");
    // The screening's χ² is a prediction from one probe seed: the candidates it cannot rule out
    // even 3 s.d. down are named (the full diagnosis runs those within one s.d.), for a quick
    // answer is most often wrong among them (docs/diagnosis.md: on a LIGGGHTS cohesion recording the quick
    // first was particle shape, with cohesion, found by the full diagnosis, within reach).
    if (o.quick) {
      const auto lead = std::find_if(out.candidates.begin(), out.candidates.end(), [&](const auto& c) { return c.mechanism == best.name; });
      std::vector<std::string> contenders;
      for (const auto& c : out.candidates) {
        if (c.mechanism == best.name || c.delta_chi2 < 9.0 || design::screening_out_of_reach(c.fit.chi2, lead->fit.chi2)) continue;
        contenders.push_back(fmt::format("{} (screening χ² {:.3g})", c.mechanism, c.fit.chi2));
        out.rivals.push_back(c.mechanism);
      }
      if (!contenders.empty()) {
        out.summary += fmt::format(" Caution: the screening cannot rule out {} against {} (χ² {:.3g}): within its noise of one probe "
                                   "seed; run without --quick to confirm them with runs.",
                                   fmt::join(contenders, ", "), best.name, lead->fit.chi2);
        out.notes.push_back(fmt::format("quick: candidates within the screening's noise of the first: {}", fmt::join(contenders, ", ")));
      }
    }
    return finish();
  }
  // 5. A pair, only when the fitted mechanism alone leaves features outside the band: the second
  // is the candidate whose signature best explains what is left (the residual in the before
  // comparison's σ, the signature learnt about the scenario as it is: superposition assumed),
  // at least a 3σ effect; it is run with the first at its fitted value and kept only if the
  // pair's χ² beats the single mechanism's by the 3σ margin plus two for its parameter.
  const auto residual_features = [&] {
    bool any = false;
    for (const auto& d : out.after) any = any || d.significant;
    return any;
  };
  if (o.try_pairs && o.verify_seeds >= 2 && residual_features()) {
    std::vector<std::string> left;
    for (const auto& d : out.after) {
      if (d.significant) left.push_back(fmt::format("{} {:+.1f}σ", d.name, d.z));
    }
    out.notes.push_back(fmt::format("pair: {} alone at {:.4g} leaves {} outside the band", best.name, sel.value, fmt::join(left, ", ")));
    std::vector<double> dz_after;
    for (std::size_t i = 0; i < out.after.size(); ++i) {
      const double pred = out.after[i].predicted;
      dz_after.push_back(sigma[i] > 0.0 && std::isfinite(pred) && std::isfinite(rec_features[i].value)
                             ? (rec_features[i].value - pred) / sigma[i]
                             : nan);
    }
    // Every other candidate whose signature explains the residual (Δχ² ≥ 9), best first by AIC;
    // the next is run only when the one before was not kept: the superposed signature is a
    // guess beyond the runs it was learnt from (on the tiny flume's rolling + basal recording
    // the first, cohesion at its cap, made the pair χ² 1602 against 591 alone).
    std::vector<std::pair<std::size_t, design::SignatureFit>> seconds;
    for (std::size_t r = 0; r < out.candidates.size(); ++r) {
      const auto& c = out.candidates[r];
      if (c.mechanism == best.name) continue;
      const auto& mech = lib[order[r]];
      const auto f = design::fit_signature(dz_after, c.signature_z, 0.0, design::signature_amplitude_cap(c.nominal, c.probe, c.lo, c.hi, mech.discrete), 1);
      if (mech.discrete && f.amplitude < 0.5) continue;
      if (f.chi2_none - f.chi2 >= 9.0) seconds.push_back({r, f});
    }
    std::stable_sort(seconds.begin(), seconds.end(), [](const auto& a, const auto& b) { return a.second.aic < b.second.aic; });
    if (seconds.size() > max_pair_trials) seconds.resize(max_pair_trials);
    // The single mechanism is scored on the same seeds as the pair, each with its own runs' seed
    // scatter: the same estimator on both sides. (The single's grown scatter model, against the
    // pair's raw five-seed scatter, weighed the two by different rules: a smooth pooled σ on one
    // side, a noisy one clipped at the ensemble's — biased upwards, and its ln v term with it —
    // on the other.)
    const std::size_t paired = std::min(after_features.size(), static_cast<std::size_t>(o.verify_seeds));
    const Point single{sel.value, {after_features.begin(), after_features.begin() + static_cast<std::ptrdiff_t>(paired)},
                       {after_totals.begin(), after_totals.begin() + static_cast<std::ptrdiff_t>(paired)}};
    const double chi2_single = seconds.empty() ? 0.0 : chi2_at(single, seed_scatter(single.features));
    const double chi2_single_sd = seconds.empty() ? 0.0 : chi2_sd_at(single, seed_scatter(single.features));
    for (const auto& [second, second_fit] : seconds) {
      const auto& c2 = out.candidates[second];
      const Mechanism& m2 = lib[order[second]];
      const double step = c2.probe - c2.nominal;
      const double v2 = m2.discrete ? c2.probe : std::clamp(c2.nominal + second_fit.amplitude * step, m2.lo, m2.hi);
      run.phase = "pair";
      std::vector<RunJob> pj;
      for (int k = 0; k < o.verify_seeds; ++k) {
        Scenario s = sc;
        best.apply(s, sel.value);
        m2.apply(s, v2);
        pj.push_back({std::move(s), o.first_seed + static_cast<std::uint64_t>(k),
                      fmt::format("{} [{}] {} = {:.17g} + {} [{}] {} = {:.17g}", best.name, best.what, best.parameter, sel.value, m2.name,
                                  m2.what, m2.parameter, v2),
                      std::max(best.cost_factor, m2.cost_factor), true, true});
      }
      const RunSet pr = run.run(pj);
      if (const auto f = std::find_if(pr.failed.begin(), pr.failed.end(), [](const std::string& why) { return !why.empty(); });
          f != pr.failed.end()) {
        out.warnings.push_back(fmt::format("the pair {} + {} = {:.4g} was not tried: a run could not be made: {}", best.name, m2.name, v2, *f));
        continue;
      }
      DiagnosisResult::PairTrial trial;
      trial.mechanism = m2.name, trial.parameter = m2.parameter, trial.value = v2;
      const Point pair{v2, pr.features, pr.totals};
      trial.chi2_pair = chi2_at(pair, seed_scatter(pr.features));
      trial.chi2_pair_sd = chi2_sd_at(pair, seed_scatter(pr.features));
      trial.chi2_single = chi2_single;
      trial.chi2_single_sd = chi2_single_sd;
      // Kept only beyond the seeds' noise too (design::chi2_within_noise, as the ties of step
      // 5): a second mechanism is one more claim about the recording. Why: LIGGGHTS's peer-01
      // (rolling resistance alone) fitted at 0.1877 left its probe speed at −6.9σ, just past
      // the 6.6σ gate, and cohesion 12 600 J/m³ was kept with it on χ² 55.7 ± 10 against
      // 75.3 ± 15 alone. The margin of 9 is the rule's before the noise was counted.
      trial.kept = !design::chi2_within_noise(trial.chi2_pair + 2.0, trial.chi2_pair_sd, trial.chi2_single, trial.chi2_single_sd, 9.0);
      out.pair_trial = trial;
      if (trial.kept) {
        DiagnosisResult::Selected p2;
        p2.mechanism = m2.name, p2.parameter = m2.parameter, p2.unit = m2.unit, p2.value = v2;
        const double d = m2.discrete ? 0.0 : second_fit.amplitude_sd * std::abs(step);
        p2.lo = std::max(m2.lo, v2 - d), p2.hi = std::min(m2.hi, v2 + d);
        out.paired = p2;
        after_features = pr.features, after_totals = pr.totals;
        out.after = design::compare_features(rec_features, design::feature_stats(after_features), sens, o.z_threshold);
        break;
      }
      out.notes.push_back(fmt::format("pair tried: {} with {} = {:.4g} gave χ² {:.4g} ± {:.2g} against {:.4g} ± {:.2g} for {} alone; not kept",
                                      best.name, m2.parameter, v2, trial.chi2_pair, trial.chi2_pair_sd, trial.chi2_single,
                                      trial.chi2_single_sd, best.name));
    }
    if (seconds.empty()) {
      out.notes.push_back("pair: features remain outside the band, but no second candidate's signature explains them (Δχ² < 9)");
    }
  }
  const auto mean_after = design::mean_series(after_totals);
  out.after_mean_N.assign(mean_after.begin(), mean_after.begin() + static_cast<std::ptrdiff_t>(std::min(n, mean_after.size())));
  out.rmse_after_N = design::rmse(out.recording_N, out.after_mean_N);
  const double excess_before = out.rmse_before_N * out.rmse_before_N - out.rmse_floor_N * out.rmse_floor_N;
  const double excess_after = *out.rmse_after_N * *out.rmse_after_N - out.rmse_floor_N * out.rmse_floor_N;
  if (excess_before > 0.0) out.improvement = 1.0 - excess_after / excess_before;
  // Significant: at least half the misfit above the floor removed (the issue's test asks three
  // quarters), and fewer features outside the band than before — where there was a misfit above
  // the floor to remove: a force history that scored no worse than the model's own seeds do
  // against the mean of the others (the floor + 2 s.d. of those scores) holds no evidence either
  // way, and the share is then noise over noise (a LIGGGHTS recording with basal friction 0.55:
  // RMSE 0.480 N before against a floor of 0.478 N, "1122 % removed").
  const double seed_score_sd = out.history.seed_score_sd_N;  // the ensemble's, from its last extension
  const double at_floor_N = out.rmse_floor_N + 2.0 * seed_score_sd;
  const bool history_at_floor = std::isfinite(seed_score_sd) && out.rmse_before_N <= at_floor_N;
  std::size_t sig_after = 0;
  for (const auto& d : out.after) sig_after += d.significant ? 1 : 0;
  // The force history counts as one more item outside the band, before and after.
  out.history.z_after = design::history_deviation_z(*out.rmse_after_N, out.rmse_floor_N, out.history.seed_score_sd_N);
  out.history.significant_after = !out.after.empty() && std::isfinite(out.history.z_after) && out.history.z_after >= out.history.gate;
  sig_after += out.history.significant_after ? 1 : 0;
  const std::size_t sig_before = significant.size() + (out.history.significant ? 1 : 0);
  std::size_t newly_significant = out.history.significant_after && !out.history.significant ? 1 : 0;
  for (const auto& d : out.after) {
    const auto was = std::find_if(out.before.begin(), out.before.end(), [&](const auto& b) { return b.name == d.name; });
    if (d.significant && (was == out.before.end() || !was->significant)) ++newly_significant;
  }
  const design::FitVerdict verdict =
      design::fit_verdict({out.improvement, history_at_floor, sig_before, sig_after, !out.after.empty(), newly_significant});
  out.improvement_significant = verdict.history_improved;
  out.verdict = verdict.explained ? "explained" : "unexplained";
  for (const auto& d : out.after) {
    if (d.significant) out.unexplained_features.push_back(d.name);
  }
  if (out.history.significant_after) out.unexplained_features.push_back("force_history");
  // Beyond 3σ but inside the gate of the verification's seeds: the summary must not call these
  // back inside 3σ (a LIGGGHTS recording of flume-A at 35° with side-wall friction 0.3, fitted
  // 0.43, left the deposit at +5.9σ, which read "features still outside 3σ: none").
  std::vector<std::string> undecided_after;
  for (const auto& d : out.after) {
    if (d.gates && !d.significant && std::abs(d.z) >= o.z_threshold) {
      out.undecided_features_after.push_back(d.name);
      undecided_after.push_back(fmt::format("{} {:+.1f}σ", d.name, d.z));
    }
  }
  const std::string undecided_text =
      undecided_after.empty() ? std::string()
                              : fmt::format(" (beyond {:g}σ but inside the Student-t gate of the {} verification seeds, {:.2f}σ: {})", o.z_threshold,
                                            after_features.size(),
                                            design::student_t_threshold(o.z_threshold, static_cast<double>(after_features.size()) - 1.0),
                                            fmt::join(undecided_after, ", "));
  out.summary = fmt::format(
      "Where: {}. {}. {}. Fit: the RMSE of the total force against the recording went from {:.3g} N to {:.3g} N with a floor of {:.3g} "
      "N, {} of the misfit above the floor removed{}; features still outside the band: {}{}.",
      where_text(), what,
      out.paired ? fmt::format("{}. With it, as a pair: {} ({} = {:.4g} {}, interval {:.4g}–{:.4g}, the signature's estimate)", fitted,
                               out.paired->mechanism, out.paired->parameter, out.paired->value, out.paired->unit, out.paired->lo, out.paired->hi)
                 : fitted,
      out.rmse_before_N, *out.rmse_after_N, out.rmse_floor_N,
      !out.improvement ? std::string("none")
      : history_at_floor ? fmt::format("{:.0f} % (a share of a misfit within the floor's noise)", 100.0 * *out.improvement)
                         : fmt::format("{:.0f} %", 100.0 * *out.improvement),
      out.improvement_significant ? " (significant)" : " (not significant)",
      out.unexplained_features.empty() ? std::string("none") : fmt::format("{}", fmt::join(out.unexplained_features, ", ")), undecided_text);
  // Rivals: other candidates whose best confirmation or refinement run came within Δχ² 9 (3σ) of
  // the best one's, or within 2 s.d. of the difference where the seeds' noise is larger: the
  // recording does not tell them from the one fitted.
  std::vector<std::string> rivals;
  // Where a rival's confirmed χ² exceeds the best one's most, term by term (Chi2Terms, by name;
  // a difference of 1 or less is none): what a test would have to measure better to tell them
  // apart.
  const auto differs_most = [&](const CandidateResult& rival, const CandidateResult& lead) {
    const auto a = terms_of(rival), b = terms_of(lead);
    if (!a || !b || &rival == &lead) return std::string();
    const auto term_a = named_chi2_terms(*a, out.before), term_b = named_chi2_terms(*b, out.before);
    std::vector<std::tuple<double, std::string, double, double>> worse;
    for (const auto& [name, value] : term_a) {
      const auto other = std::find_if(term_b.begin(), term_b.end(), [&](const auto& t) { return t.first == name; });
      if (other == term_b.end()) continue;
      if (value - other->second > 1.0) worse.emplace_back(value - other->second, name, value, other->second);
    }
    std::sort(worse.begin(), worse.end(), [](const auto& x, const auto& y) { return std::get<0>(x) > std::get<0>(y); });
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < std::min<std::size_t>(2, worse.size()); ++i) {
      parts.push_back(fmt::format("{} {:.3g} against {:.3g}", std::get<1>(worse[i]), std::get<2>(worse[i]), std::get<3>(worse[i])));
    }
    return parts.empty() ? std::string() : fmt::format("; worse than {} on {}", lead.mechanism, fmt::join(parts, " and "));
  };
  {
    const CandidateResult* best_confirmed = nullptr;
    for (const auto& c : out.candidates) {
      if (c.confirmed_chi2 && (!best_confirmed || *c.confirmed_chi2 < *best_confirmed->confirmed_chi2)) best_confirmed = &c;
    }
    for (const auto& c : out.candidates) {
      if (!c.confirmed_chi2 || c.mechanism == best.name) continue;
      if (design::chi2_within_noise(*best_confirmed->confirmed_chi2, best_confirmed->confirmed_chi2_sd.value_or(0.0), *c.confirmed_chi2,
                                    c.confirmed_chi2_sd.value_or(0.0), 9.0)) {
        rivals.push_back(fmt::format("{} (confirmed χ² {:.3g}{})", c.mechanism, *c.confirmed_chi2, differs_most(c, *best_confirmed)));
        out.rivals.push_back(c.mechanism);
      }
    }
  }
  // A mismatch in the features alone (a probe's velocity, the deposit) leaves the force history
  // at its floor, with no misfit there to remove: then the features decide (design::fit_verdict).
  // With so few features several mechanisms may fit about alike (the tiny flume's concealed basal
  // friction of 0.8 and restitution of 0.8 both showed only the probe velocity): the rivals are
  // named below, as on the history's way.
  if (verdict.route == design::FitVerdictRoute::features) {
    out.summary += fmt::format(
        " Every feature is back in the band after the fit. The force history was at its floor before it (RMSE {:.3g} N, within "
        "the {:.3g} N a seed of the model itself scores against the others at 2 s.d.), so it cannot show an improvement; the "
        "features decide: explained.",
        out.rmse_before_N, at_floor_N);
  } else if (!verdict.explained && !out.after.empty() && sig_after == 0 && sig_before > 0) {
    out.summary += fmt::format(
        " Every feature is back in the band after the fit, but the force history, which had a misfit above its floor, does not show "
        "the improvement (RMSE {:.3g} N before, {:.3g} N after, floor {:.3g} N), so the verdict stays unexplained.",
        out.rmse_before_N, *out.rmse_after_N, out.rmse_floor_N);
  }
  if (!rivals.empty()) {
    out.summary += fmt::format(" Caution: {} {} the recording about as well as {} (the best confirmed runs within Δχ² 9 of each "
                               "other, or within their seeds' noise); this recording does not tell them apart.",
                               fmt::join(rivals, ", "), rivals.size() == 1 ? "fits" : "fit", best.name);
    out.notes.push_back(fmt::format("rivals within Δχ² 9 (or 2 s.d. of the seeds' noise) of the best confirmed run: {}", fmt::join(rivals, ", ")));
  }
  return finish();
}

}  // namespace rampart::data
