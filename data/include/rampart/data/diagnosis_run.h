#pragma once
// The mismatch diagnosis (issue 7): a scenario and a recording → the noise band from an
// ensemble of seeds → where the recording leaves it (features, windows, cells) → which
// mechanism the scenario left out explains it, from signatures learnt on this very scenario →
// its parameter fitted with a bounded surrogate search → re-run and before/after. Every run is
// a job on the JobRunner; the numbers are design/diagnosis.h.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <rampart/data/job_runner.h>
#include <rampart/data/recording.h>
#include <rampart/data/scenario.h>
#include <rampart/design/diagnosis.h>

namespace rampart::data {

// A mechanism of the fixed vocabulary, as one parameter of the scenario: `apply` sets it on a
// copy of the scenario before the run, so it acts from insertion on, through settling.
struct Mechanism {
  std::string name;          // rolling_resistance, sidewall_friction, …
  std::string parameter, unit, what;
  double nominal = 0.0;      // the scenario's own value (0: off)
  double probe = 0.0;        // the value of the signature run
  double lo = 0.0, hi = 0.0; // bounds of the fit
  double cost_factor = 1.0;  // run cost relative to the scenario (clumps: several spheres a body)
  std::function<void(Scenario&, double)> apply;
  double probe_other = std::numeric_limits<double>::quiet_NaN();  // a second probe on the other side (two-sided parameters)
  bool discrete = false;     // only lo (off) or hi (on): a choice, not a fitted value (particle shape)
};

const std::vector<std::string>& mechanism_names();
// The library for this scenario (nominal and probe values from its own laws); mechanisms that
// cannot apply (polydispersity of a graded material) are left out with a note.
std::vector<Mechanism> mechanism_library(const Scenario& scenario, std::vector<std::string>* notes = nullptr);

struct DiagnosisOptions {
  int ensemble_seeds = 5;     // the noise band (issue: at least 5)
  int ensemble_max_seeds = 15; // extended by ensemble_seeds at a time while a feature is undecided (beyond 3σ, inside the t gate)
  int signature_seeds = 1;    // per candidate, paired with the first ensemble seeds
  int confirm_candidates = 3; // the best of the screening, each re-run at its estimate to rank them by real runs
  int confirm_tied = 3;       // more cheap candidates confirmed when their screening χ² is within 9 + 1 s.d. of the best's
  int reprobe_capped = 3;     // cheap signatures probed again at their 1.5-step cap when the screening reached it
  int replicate_seeds = 2;    // seeds at the probe of a cheap signature too weak beside one seed's noise for the deviation it could explain
  int running_seeds = 2;      // seeds at the probe of each cheap candidate the screening cannot rule out, weighed then by its own scatter
  int refine_steps = 1;       // search steps for each confirmed rival that removes at least half the best's misfit
  int refine_more_steps = 2;  // further steps, each only for a rival whose surrogate minimum lies below the leader's run
  int tie_seeds = 4;          // seeds at the standing values of the leader and of a contender within 2 s.d. of its χ²
  int fit_evaluations = 2;    // surrogate steps of the fit, each with signature_seeds + 1 seeds
  int verify_seeds = 5;       // the fitted model's ensemble
  bool try_pairs = true;      // a second mechanism when the first leaves features outside the band (verify_seeds runs)
  std::uint64_t first_seed = 1;
  double z_threshold = 3.0;   // a feature deviates when |z| ≥ this
  double window_s = 0.1;      // residual windows
  double window_threshold = 2.0;  // a window deviates when its RMS residual exceeds this × the band's
  bool quick = false;         // ensemble of 3, ranking only, no fit runs
  int budget_runs = 0;        // 0: as the options above; else the most runs (scenario-run equivalents)
  std::vector<std::string> mechanisms;  // empty: the whole library
  std::optional<std::filesystem::path> run_cache;  // a folder of runs shared between diagnoses (run_cache.h)
  // Pruned to this size when the diagnosis ends, least recently used first (RunCache::prune);
  // unset: never. About 0.2 MB a flume-A run.
  std::optional<std::uintmax_t> run_cache_max_bytes;
  std::function<void(const std::string&)> progress;
  const std::atomic<bool>* stop = nullptr;
};

// The terms of a misfit χ² (the confirmation's and the fit's, chi2_against in diagnosis_run.cpp)
// of a parameter value run with `seeds` seeds: what each compared feature, the scatter penalty
// and each window of the force history contribute. The terms sum to `total`.
struct Chi2Terms {
  double value = 0.0;
  int seeds = 0;
  double total = 0.0;
  std::vector<double> feature;          // per compared feature (DiagnosisResult::before's order); NaN: not compared
  double scatter_penalty = 0.0;         // Σ ln(v / v_ensemble) of the features the value makes scatter more
  double history = 0.0;                 // the force history's windows, summed
  std::vector<double> history_window;   // each window's r²/b², the first from 0 to window_s
  double window_s = 0.0;
};

// A Chi2Terms by name: the force history, the scatter penalty (named by the two labels below,
// which the report reads from diagnosis.json by the same names), then each compared feature (by
// `before`'s names; those not compared left out).
inline constexpr const char* chi2_history_label = "force history";
inline constexpr const char* chi2_penalty_label = "scatter penalty";
std::vector<std::pair<std::string, double>> named_chi2_terms(const Chi2Terms& terms, const std::vector<design::FeatureDeviation>& before);

struct CandidateResult {
  std::string mechanism, parameter, unit;
  std::string model;                 // the sub-model that stood for the mechanism (its description)
  double nominal = 0.0, probe = 0.0, lo = 0.0, hi = 0.0;
  std::vector<double> signature_z;   // feature change at the probe value, in σ of the comparison
  int signature_seeds = 0;           // the probe's seeds behind it, each paired with its ensemble twin
  design::SignatureFit fit;
  double parameter_estimate = 0.0;   // nominal + amplitude·(probe − nominal)
  double delta_chi2 = 0.0;           // chi²(none) − chi²(fit): 9 is a 3σ amplitude
  // Confirmation: the candidate re-run at its estimate (clamped to the bounds), its misfit
  // against the recording by the fit's χ² (features and force windows); unset when not confirmed.
  std::optional<double> confirmed_value, confirmed_chi2;
  std::optional<double> confirmed_chi2_sd;  // its noise from the seeds' scatter behind the means
  std::optional<Chi2Terms> confirmed_chi2_terms;  // the split of confirmed_chi2
  int confirmed_seeds = 0;
  int rank = 0;
};

struct FitPoint {
  double value = 0.0;
  double chi2 = 0.0;                 // over the features against the recording
  double rmse_N = 0.0;               // of F_total against the recording
  int seeds = 0;
};

struct DiagnosisResult {
  std::vector<std::string> feature_names, feature_units;
  double interval_s = 0.0;           // the common sampling of recording and runs
  double noise_sd_N = 0.0;           // the recording's sensor noise (before arrival)
  double time_shift_s = 0.0;         // recording(t) best matches the ensemble mean at t − shift
  double rmse_before_N = 0.0, rmse_before_aligned_N = 0.0, rmse_floor_N = 0.0, rmse_seed_N = 0.0;
  std::optional<double> rmse_after_N;
  std::vector<design::FeatureDeviation> before, after;
  // The force history as a whole (design::history_deviation_z): the recording's RMSE against
  // the ensemble mean, in s.d.s of the model's own seeds' scores above the floor; it gates like a
  // feature. `z_after` with the fitted model's mean (the same floor and s.d.).
  struct HistoryDeviation {
    double seed_score_sd_N = std::numeric_limits<double>::quiet_NaN();
    double z = std::numeric_limits<double>::quiet_NaN(), gate = std::numeric_limits<double>::quiet_NaN();
    double z_after = std::numeric_limits<double>::quiet_NaN();
    bool significant = false, significant_after = false;
  } history;
  std::vector<design::ResidualWindow> windows;
  std::vector<CandidateResult> candidates;  // ranked
  struct Selected {
    std::string mechanism, parameter, unit;
    double value = 0.0, lo = 0.0, hi = 0.0;  // fitted value and its interval (Δchi² = 1 of the surrogate)
    std::vector<FitPoint> evaluations;
  };
  std::optional<Selected> selected;
  // The second of a pair, kept when the fitted mechanism alone left features outside the band
  // and the pair's runs beat it (its value is the signature's estimate about the scenario, not
  // refitted; its interval the signature amplitude's ±1 s.d.).
  std::optional<Selected> paired;
  struct PairTrial {
    std::string mechanism, parameter;
    double value = 0.0;
    double chi2_pair = 0.0, chi2_single = 0.0;  // the fit's χ², verify_seeds seeds each
    double chi2_pair_sd = 0.0, chi2_single_sd = 0.0;  // their seeds' noise
    bool kept = false;
  };
  std::optional<PairTrial> pair_trial;
  std::string verdict;               // no-significant-mismatch | explained | unexplained
  std::optional<double> improvement; // share of the misfit above the floor removed
  bool improvement_significant = false;
  std::vector<std::string> unexplained_features;
  // Features the fitted model leaves beyond z_threshold but inside the Student-t gate of its
  // verification seeds (with five, 6.6σ): not outside the band, yet not back in it either.
  std::vector<std::string> undecided_features_after;
  // Other confirmed candidates the recording does not tell from the selected one (their best
  // confirmed χ² within Δχ² 9 of the best, or within 2 s.d. of the seeds' noise); named beside
  // the verdict, which they do not change.
  std::vector<std::string> rivals;
  std::string summary;               // one plain-language paragraph
  // Series on the common grid for the CSVs and the report.
  std::vector<double> t_s, recording_N, before_mean_N, after_mean_N;
  int ensemble_seeds = 0;            // the noise band's seeds, after any extension
  int runs = 0;                      // scenario runs made (cost-weighted)
  int runs_reused = 0;               // runs found in the run cache instead (not in `runs`)
  double chi2_nominal = 0.0;         // the fit's χ² of the scenario as it is
  double wall_s = 0.0;
  std::vector<std::string> notes, warnings;
};

DiagnosisResult run_diagnosis(const Scenario& scenario, const Recording& recording, JobRunner& runner,
                              const DiagnosisOptions& options = {});

// What a diagnosis of this scenario runs before the recording decides anything, and how much of
// it the run cache already holds (`rampart diagnose --dry-run`): the library (after
// --mechanisms), the ensemble's first seeds and every entry's first probe; and the least it runs
// in all, with the confirmation, fit and verification as planned at a sphere candidate's cost
// (a clump candidate's runs cost its factor each). The
// rules that add runs where the recording asks for them (a longer band, second probe seeds, ties,
// refinement, pairs) come on top: docs/diagnosis.md.
struct DiagnosisPlan {
  std::vector<Mechanism> library;
  std::vector<std::string> notes;  // mechanisms left out of the library, and why
  int ensemble_seeds = 0, ensemble_max_seeds = 0, cached_ensemble = 0;
  int probe_runs = 0, cached_probes = 0;
  double probe_run_equivalents = 0.0, cached_probe_run_equivalents = 0.0;  // weighted by each run's cost factor
  int least_run_equivalents = 0;
};
DiagnosisPlan plan_diagnosis(const Scenario& scenario, const DiagnosisOptions& options = {});

}  // namespace rampart::data
