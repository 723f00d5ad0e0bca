#pragma once
// The numbers of a mismatch diagnosis (issue 7), pure functions of records: the features read
// off a flume record, the ensemble statistics of simulated seeds, the comparison with a
// recording in units of the combined scatter, the RMSE floor, the time shift, the windows and
// load cells where the residual leaves the noise band, and the fit of a mechanism's signature
// to the observed deviation. The runs themselves are made by data/diagnosis_run.
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <rampart/design/run_record.h>

namespace rampart::design {

struct Feature {
  std::string name, unit;
  double value = 0.0;  // NaN when the record cannot give it (no probe, no deposit, no arrival)
  bool gates = true;   // false: compared, fitted and reported, but no verdict rests on it alone
  double resolution = 0.0;  // the finest difference the record can tell, in its unit: its σ is never below it
};

struct FeatureOptions {
  SummaryOptions summary;
  double peak_top_fraction = 0.9;   // t_peak: the centroid of the 20 ms mean above this share of its maximum
  double decay_delay_s = 0.1;       // post-peak decay: 20 ms mean over (t_peak + delay, t_peak + delay + window]
  double decay_window_s = 0.2;      //   over the smoothed peak
  double second_peak_gap_s = 0.15;  // a second peak: the largest 20 ms mean from t_peak + gap to the late window
  double stop_fraction = 0.1;       // the flow has stopped at the probe when its speed falls below this share of its top
  double grain_diameter_m = 0.0;    // the probe's heights are read off grains: their resolution (0: unknown)
  double sensor_noise_sd_N = 0.0;   // the record's own sensor noise (first-difference σ), taken out of F_fluct_N: 0 for a run
};

// arrival, rise time, 1-sample and 20 ms peaks and the peak time, post-peak decay, second peak,
// the force's sample-to-sample fluctuation over the surge, late force, height of action of the late load (needs the cells' heights), deposit height,
// retained mass, probe v and h_f before the impact, the probe's flow height over the late window
// (the deposit's thickness there once at rest) and the time the flow stops at the probe.
std::vector<Feature> extract_features(const RunRecord& record, const FeatureOptions& options = {});

// The force record as means over windows of interval_s from t = 0 (a load cell of that rate),
// so records of different rates compare on one grid. interval_s must not be finer than the
// record's own sampling (then it is returned unchanged).
ForceRecord resample_force(const ForceRecord& force, double interval_s);

// Robust σ of the recording's sensor noise from its samples before t_before_s (first
// differences, design/signal.h); 0 when fewer than 8 samples lie there.
double sensor_noise_sd(const ForceRecord& recording, double t_before_s);
// A record's quiet start, for sensor_noise_sd and remove_zero_offset before any run is made: it
// ends 0.05 s before the record's centred moving mean (options.smoothing_window_s) first exceeds
// the arrival threshold — the options' own, or without one the general rule's share of that
// mean's peak (options.arrival_peak_fraction) — and no earlier than the end of the record's
// first 2 % (the summary's own rule: a flow takes longer than that to reach any barrier in these
// tests). The mean's noise is √w smaller than a sample's, so a noisy record's first sample above
// the threshold is no arrival.
struct QuietStart {
  double until_s = 0.0;
  double threshold_N = 0.0;  // the threshold it was read against
};
QuietStart quiet_start(const ForceRecord& recording, const SummaryOptions& options);
// A load cell's zero offset: each channel's (the total's and every cell's) median over the samples
// before t_before_s, where a run's force is exactly zero, is taken off the channel when it lies
// beyond 5 standard errors of that median (1.2533·σ_noise/√n, σ_noise that channel's first-
// difference noise there). Returns the total's offset taken off, N (0: none). Why: a recording
// with a zero drift of 0.5 N reads as a late load and a deposit load 0.5 N high, which a
// mechanism is then fitted to (docs/diagnosis.md, step 1).
double remove_zero_offset(ForceRecord& recording, double t_before_s);

struct FeatureStats {
  std::vector<std::string> names, units;
  std::vector<double> mean, sd;    // over the runs that give the feature (NaN when none)
  std::vector<std::size_t> n;
};
FeatureStats feature_stats(const std::vector<std::vector<Feature>>& runs);

struct FeatureDeviation {
  std::string name, unit;
  double observed = 0.0, predicted = 0.0;
  double sigma = 0.0;       // √(s²·(1 + 1/n) + sensor²): scatter of one record about an n-seed mean
  double z = 0.0;           // (observed − predicted)/σ
  bool gates = true;        // the feature's Feature::gates
  bool significant = false; // gates and |z| ≥ threshold
};
// The sensor part of each feature's σ from the recording's noise σ_s: σ_s for the one-sample
// peak, σ_s/√w for 20 ms means (w samples), σ_s/√(samples in the window) for window means,
// σ_s/slope for the arrival, for the fluctuation the noise its correction leaves (design/src);
// 0 for deposit and probe features.
std::vector<double> sensor_sigma(const std::vector<Feature>& observed, const ForceRecord& recording, double noise_sd_N,
                                 const FeatureOptions& options);
// The two-sided quantile of Student's t with `dof` degrees of freedom for the tail probability
// that |z| ≥ z_normal has under a normal law (3 → p = 0.0027): a band estimated from n seeds is
// itself uncertain, so the deviation of one record from an n-seed mean must reach
// t_{n−1} rather than z (n = 5: 6.6 for 3σ; n = 20: 3.4).
double student_t_threshold(double z_normal, double dof);
// The same for the largest of `features` deviations: the gate that one of them passes by chance
// with the tail probability of z_normal alone (Šidák), e.g. 16 features, 15 seeds: 5.1 for 3σ.
double family_wise_t_threshold(double z_normal, int features, double dof);

// significant: |z| ≥ student_t_threshold(z_threshold, n − 1) of the feature's seed count n.
// The smallest σ a comparison uses: 0.01 % of the value. A feature every seed gives alike (all
// the mass retained) is still only as exact as the recording prints it.
double resolution_floor(double value);

// The seed scatter at value x of a mechanism's parameter, from the scatter s₀ at the scenario's own value x₀
// (the ensemble's; 0 for a feature without any, as the retained mass when no grain leaves the
// flume): s.d.² = s₀² + b²·(x − x₀)², with b² = max(0, Σ(n−1)(s² − s₀²)) / Σ(n−1)(x − x₀)² pooled
// over the values run with n ≥ 2 seeds — random sizes scatter a mass in proportion to their
// spread, and side-wall friction 0.65 on flume-A scattered the deposit at the probe 3.2 times, the
// time the flow stops there 2.5 times the ensemble's. The excess is pooled before it is clipped,
// so values whose two seeds happen to scatter less than s₀ count against those that scatter more.
// NaN when no such value was run.
struct ScatterSample {
  double value = 0.0, sd = 0.0;
  int seeds = 0;
};
double scatter_grown_from(const std::vector<ScatterSample>& samples, double nominal, double x, double base_sd = 0.0);

std::vector<FeatureDeviation> compare_features(const std::vector<Feature>& observed, const FeatureStats& ensemble,
                                               const std::vector<double>& sensor_sigma, double z_threshold = 3.0);

// Series helpers on one grid (common length).
double rmse(std::span<const double> a, std::span<const double> b);
std::vector<double> mean_series(const std::vector<std::vector<double>>& series, std::optional<std::size_t> leave_out = {});
// RMSE of one seed against the mean of the others, as an RMS over the seeds: what a perfect
// model scores against one record, before sensor noise.
double leave_one_out_rmse(const std::vector<std::vector<double>>& seeds);
// The sample s.d. of those per-seed scores: how far one draw of the model itself strays (NaN with
// fewer than three seeds).
double leave_one_out_rmse_sd(const std::vector<std::vector<double>>& seeds);
// The shift s (|s| ≤ max_shift_s, in samples of interval_s) minimising the RMSE of
// recording(t) against model(t − s) over their overlap: positive when the recording is late.
double best_time_shift_s(std::span<const double> recording, std::span<const double> model, double interval_s,
                         double max_shift_s);

struct ResidualWindow {
  std::string channel;          // "total", "cell1", …
  double t_from_s = 0.0, t_to_s = 0.0;
  double mean_residual_N = 0.0; // recording − ensemble mean: its sign is the direction
  double rms_residual_N = 0.0;
  double rms_band_N = 0.0;      // what the seeds' own scatter and the sensor give in this window
  bool significant = false;     // rms_residual > threshold · rms_band
};
// Residual of the recording against the ensemble mean in consecutive windows, per channel;
// channels[k] holds the recording's series and the seeds' series of one channel.
struct Channel {
  std::string name;
  std::vector<double> recording;
  std::vector<std::vector<double>> seeds;
};
std::vector<ResidualWindow> locate_windows(const std::vector<double>& t_s, const std::vector<Channel>& channels,
                                           double window_s, double noise_sd_N, double threshold = 3.0);

// A mechanism's signature — how the features move (paired by seed) when it is switched on at a
// probe value — fitted to the observed deviation: Δ_obs ≈ a·S in units of σ, a ∈ [a_min, a_max]
// (a = 1: the probe value). chi² of the residual over the significant-or-not features alike,
// AIC = chi² + 2·(parameters).
struct SignatureFit {
  double amplitude = 0.0, amplitude_sd = 0.0;
  double chi2 = 0.0, chi2_none = 0.0, aic = 0.0;
  std::vector<double> residual_z;  // per feature, after the fit
};
SignatureFit fit_signature(const std::vector<double>& deviation_z, const std::vector<double>& signature_z, double a_min,
                           double a_max, int parameters = 1);
// The same fit where the seeds scatter more with the mechanism switched on: feature i's variance,
// in units of its σ², grows as v_i(a) = 1 + growth_i·a² (design::scatter_grown_from's law, growth_i
// the excess at the probe, a = 1), and the misfit is −2 ln of the normal likelihood relative to
// the scenario's scatter, Σ (d_i − a·s_i)²/v_i + ln v_i — the log term over the `penalised`
// features only (as the fit's χ²: not the scatter-free ones) — so a band that widens does not
// explain a deviation for free. chi2 includes the log terms; residual_z is r_i/√v_i. Minimised
// over [a_min, a_max] on a grid of 400 steps, refined by golden section in the best step's
// neighbourhood. With every growth 0 it is fit_signature.
SignatureFit fit_signature_grown(const std::vector<double>& deviation_z, const std::vector<double>& signature_z,
                                 const std::vector<double>& growth, const std::vector<char>& penalised, double a_min, double a_max,
                                 int parameters = 1);

// The misfit between evaluated values of one parameter, from a surrogate: each evaluation's
// feature means, mean force history, feature scatter and seed count are taken linear in the
// parameter between neighbouring evaluations (1/seeds too) and scored by `chi2`. Features move
// smoothly with a parameter where χ² need not be a parabola. Evaluations in any order; nothing
// is extrapolated.
struct Evaluation {
  double value = 0.0;
  std::vector<double> feature_means, series;
  double seeds = 1.0;
  // The seeds' scatter (s.d.) of each feature at this value where the caller knows it (NaN where
  // not; empty: for none). Interpolated only where both neighbours give it.
  std::vector<double> feature_sd = {};
};
// A misfit and its sampling s.d.: the evaluations' means carry their seeds' noise, so the χ²
// computed from them scatters about its expectation (0 where the caller does not know it).
struct MisfitValue {
  double chi2 = 0.0, sd = 0.0;
  MisfitValue(double chi2_ = 0.0, double sd_ = 0.0) : chi2(chi2_), sd(sd_) {}  // implicit: a bare χ² is a misfit of unknown scatter
};
struct MisfitSample {
  double value = 0.0, chi2 = 0.0, chi2_sd = 0.0;
};
// `at`: an evaluation or a point interpolated between two (its value, means, series, seeds, scatter).
using MisfitFunction = std::function<MisfitValue(const Evaluation& at)>;
std::vector<MisfitSample> interpolated_misfit(std::vector<Evaluation> evaluations, const MisfitFunction& chi2, int steps = 64);

// The sampled misfit's minimum and its interval: where it stays within Δχ² = max(1, χ²_min/ν)
// of the minimum (ν the degrees of freedom; the scaling widens the interval when the model does
// not reach the noise floor), open to bound_lo/bound_hi on a side where it reaches the last
// sample. A sample is outside only when it exceeds that level by more than the noise of its
// difference from the minimum, √(sd² + sd_min²): a value run with a seed or two whose χ² is as
// high as the minimum's noise allows is not excluded. at_end: the minimum is the first or last
// sample (the misfit still falls that way).
struct MisfitMinimum {
  double value = 0.0, chi2 = 0.0, chi2_sd = 0.0, lo = 0.0, hi = 0.0;
  bool at_end = false, at_low_end = false;
};
MisfitMinimum misfit_minimum(const std::vector<MisfitSample>& samples, double nu, double bound_lo, double bound_hi);

// The next value a search of one parameter should run, given the values run so far and the
// surrogate's minimum over them; nothing when the minimum is pinned down (or is a value run).
// The surrogate is taken linear between runs, which a response that bends between them (a
// threshold) defeats: between a run and the minimum it is trusted only over a tenth of the
// bounds' range and twice the Δχ² half-width on that side. A minimum inside an untrusted gap
// that lies closer to a run than the golden-section step (0.382 of the gap) is replaced by that
// step, so the search brackets the minimum instead of creeping towards it; a minimum at a value
// run probes the wider untrusted gap beside it the same way; one at the end of the values run
// steps outward by the last spacing (at least a tenth of the range).
std::optional<double> next_search_value(std::vector<double> values_run, const MisfitMinimum& minimum, double bound_lo,
                                        double bound_hi);

// Whether a candidate's screening χ² is beyond reach of another's: more than 9 above it even
// `n_sd` s.d. down. A χ² predicted from one paired seed scatters by about 2·√(2χ²) (the sampling
// s.d. of a non-central χ², per term 4·z²·q, with the seed's noise q taken as 2 in σ² units);
// the two s.d.s are added rather than combined, so a rival is kept whenever in doubt. Three s.d.
// where nothing is run on it (a costly candidate left out, a quick answer's caution), one where
// the answer is to run the candidate (the confirmation's ties, capped in number).
double screening_chi2_sd(double chi2);
bool screening_out_of_reach(double chi2, double chi2_best, double n_sd = 3.0);

// Whether a run's χ² (other ± other_sd) is not told from the best one's (best ± best_sd): it lies
// less than max(margin, 2 s.d. of their difference) above it, the s.d.s of independent seeds
// combined in quadrature. The s.d.s come from the seeds' own scatter behind each mean.
bool chi2_within_noise(double best, double best_sd, double other, double other_sd, double margin);

// The seeds a confirmation runs at a value where the screening already ran `seeds_screened`:
// signature_seeds + 1, and always at least one the screening did not score, so that a value
// screened on as many seeds as a confirmation has is not confirmed on the same runs.
int confirmation_seeds(int signature_seeds, int seeds_screened);

// How far a signature measured at `probe` (from the scenario's `nominal`) is extrapolated, as
// its amplitude a (a = 1 at the probe): 1.5 probe steps — responses are not linear, and the
// confirmation and the fit explore beyond with runs — and never past the bound [lo, hi] on the
// probe's side. A discrete mechanism (probe or nothing) is capped at 1.
double signature_amplitude_cap(double nominal, double probe, double lo, double hi, bool discrete = false);
inline constexpr double max_signature_extrapolation = 1.5;
// Where to probe again when a continuous signature's fitted amplitude reached the 1.5-step cap
// (not the bound): nominal + 1.5·(probe − nominal). Nothing when the amplitude stayed below the
// cap, the bound is as near as the cap, or the probe is the nominal.
std::optional<double> reprobe_value(double nominal, double probe, double lo, double hi, double amplitude);
// Whether a signature measured with few seeds is too noisy for the deviation it could explain,
// so that another seed at its probe should be run before it is screened. `signature_z` is the
// probe's mean minus its paired ensemble seeds' mean in units of the band's σ, `noise_var_z`
// each feature's variance of that difference (2·s²/k over σ² for k independent pairs),
// `deviation_z` the recording's deviation, `cap` the amplitude's cap. Weak: the signature is
// less than 3σ of its own noise in the root sum of squares over the features, Σs² ≤ 9·Σv (the
// noise adds about a²·Σv to the screening's χ² at amplitude a and pulls the amplitude towards
// zero). Relevant: at its cap it could account for at least a quarter of the deviation's power,
// cap²·Σs² ≥ ¼·Σd² (a side-wall recording 35σ off leaves a weak friction signature irrelevant).
// Why: on flume-A one seed of basal friction 0.6 read the deposit +3.0σ, where three more seeds
// read −1.8, −1.2 and +0.4σ, and the screening put the LIGGGHTS recording of basal friction 0.6
// down to 0.46, sixth, never run — while five seeds of Rampart at 0.6 leave that recording inside
// their band (largest deviation 2.6σ).
bool signature_needs_replicate(const std::vector<double>& signature_z, const std::vector<double>& noise_var_z,
                               const std::vector<double>& deviation_z, double cap);

// How far the recording's force history lies from the ensemble mean beyond what the model's own
// seeds score: z = (RMSE − floor)/sd, `floor` the RMSE of one seed against the mean of the others
// with the sensor noise (the RMS over the seeds), `seed_score_sd` the s.d. of those per-seed
// scores (leave_one_out_rmse_sd). It gates like a feature, under Student's t with n − 1 degrees
// of freedom, on the high side only: a history closer to the mean than the seeds' own is no
// mismatch. NaN where the s.d. is not known (fewer than three seeds) or zero. Why: a LIGGGHTS
// recording of flume-A with particle friction 0.25 instead of 0.4 scored 0.739 N against a floor
// of 0.500 N (the model's five seeds' scores scatter by 0.034 N: z = 7.1), with 19 windows of the
// total and the cells outside the band and every gating feature under 3σ, and was passed as no
// mismatch.
double history_deviation_z(double rmse_N, double floor_N, double seed_score_sd_N);

// The seeds' window-to-window link in the force history: from their window means about their
// mean ([seed][window]), each window's variance of a seed's mean and its correlation with the
// window before, lowered by one standard error of Fisher's z (tanh(atanh ρ − 1/√(k − 3))) so that
// a few seeds' chance agreement is not taken for a link, and clipped to [0, 0.98]; 0 with fewer
// than four seeds, for the first window and where a window has no scatter. Where the seeds move
// together (the deposit at rest, whose load is one number for the whole plateau) the noise of a
// mean's misfit adds up window after window instead of averaging out (chained_noise_variance).
struct WindowSeedStats {
  std::vector<double> var_of_mean, rho;
};
WindowSeedStats window_seed_stats(const std::vector<std::vector<double>>& seed_window_means);

// A sample correlation of k seeds moved one standard error of Fisher's z towards 0,
// sign(r)·tanh(max(0, |atanh r| − 1/√(k − 3))), and clipped to [−0.98, 0.98], so that a few
// seeds' chance agreement is not taken for a link (Fisher 1921, z = atanh r with s.e. 1/√(k − 3));
// 0 with fewer than four seeds.
double lowered_correlation(double r, std::size_t k);

// The seeds' correlation between features, from their values ([seed][feature]), each pair over
// the seeds that give both, lowered (lowered_correlation); 1 on the diagonal, 0 between a feature
// and one without scatter (or with fewer than four seeds giving both).
std::vector<std::vector<double>> feature_seed_correlation(const std::vector<std::vector<double>>& seed_features);

// The variance of a sum of terms whose noise is linked through a correlation matrix:
// Σ_i Σ_j ρ_ij·l_i·l_j + Σ_i i_i, with l_i each term's linked noise (s.d., signed) and i_i its own.
// The double sum is taken as 0 where it comes out negative: a matrix of lowered correlations need
// not be positive semidefinite. The identity gives Σ l² + Σ i, terms independent.
double correlated_noise_variance(const std::vector<double>& linked_sd, const std::vector<std::vector<double>>& rho,
                                 const std::vector<double>& own_variance);

// The variance of a sum of terms whose noise is linked from one term to the next as a first-order
// Markov chain: Σ_w Σ_v ρ_wv·l_w·l_v + Σ_w i_w, with ρ_wv the product of the links between w and v
// (rho[w] links w to w − 1), l_w each term's linked noise (s.d., signed) and i_w its own.
double chained_noise_variance(const std::vector<double>& linked_sd, const std::vector<double>& rho, const std::vector<double>& own_variance);

// Whether a feature is an instant counted from the gate's opening (the arrival, the peak, the
// probe's stop), which a clock offset or a later release moves and nothing else changes; the
// durations and amounts stay (a rise time, a peak force).
bool is_instant_after_opening(std::string_view feature_name);

// A mismatch of timing alone (step 2 of docs/diagnosis.md): the force history leaves its band as
// recorded, but shifted by the best time shift it is back at the floor (its z no more than the
// gate); every significant feature is an instant after the opening, at least two are, and every
// instant the recording gives moved with the shift (the same sign, at least half of it), as a
// clock offset moves them all alike. Why: peer-control with its clock started 0.3 s early
// matched the runs 0.291 s later at an RMSE of 0.490 N against a floor of 0.498 N (2.66 N as
// recorded), its arrival, peak and probe stop 0.25–0.30 s late (+15σ to +73σ) and nothing else
// beyond 2.9σ — and was diagnosed as polydispersity with basal friction for 20 minutes. A
// mechanism changes the load's shape or its amounts too: over 116 stored diagnoses none met this,
// though several had only the probe's stop beyond the band, or the history at its floor once
// aligned (with the deposit or the late load's height out).
bool timing_only_mismatch(bool history_significant, double aligned_history_z, double history_gate, double time_shift_s,
                          const std::vector<FeatureDeviation>& features);

// Where a probe crossed a threshold the recording did not cross: a feature without seed scatter
// at the scenario's value (`scatter_free`: the retained mass when every grain stays behind the
// barrier) moved by z_threshold or more in the signature while the recording's deviation there
// stays under it. The linear signature then cannot scale down to the recording: the threshold
// lies somewhere between the scenario's value and the probe. Returns the features' indices (empty:
// none crossed). Why: on flume-A, basal friction at 0.2 (the scenario's 0.4) sends grains over the
// barrier (retained mass −84σ), and a LIGGGHTS recording of 0.3, 4 % faster at the probe (+5.3σ)
// with every grain retained, screened basal friction at an amplitude of 0.01: "no candidate
// explains it".
std::vector<std::size_t> signature_threshold_features(const std::vector<double>& signature_z, const std::vector<double>& deviation_z,
                                                      const std::vector<char>& scatter_free, double z_threshold);

// The verdict after the fit (step 7 of docs/diagnosis.md). Two ways lead to `explained`:
// the force history, where it had a misfit above its floor to remove (the RMSE before above the
// floor + 2 s.d. of the model's own seeds' scores against the others' mean), lost at least half
// of it with fewer features outside the band and none moved out of it that was inside before (a
// mechanism that brings some features back by pushing others out is contradicted by those: the
// tiny flume's concealed rolling resistance, not offered, read as cohesion 114 000 J/m³ that
// fixed the arrival and the peak time and put the 20 ms peak and the decay outside) — and a fit
// that leaves any outside must have removed three quarters of the misfit (the bar for a
// fitted model), not half: the same recording with rolling resistance not offered was fitted
// with particle friction 0.85, 56 % removed, its arrival still +18σ and the late force outside,
// five more features beyond 3σ, and read `explained`; or, where the history was at that floor and so
// holds no evidence either way, every feature that left the band before is back in it after.
// Anything else is `unexplained`. Rivals (other confirmed candidates the recording does not tell
// from the fitted one) do not change the verdict on either way — they are named beside it: two
// mechanisms that each bring every feature back both explain the recording, and the issue's
// `unexplained` ("no candidate explains this", with the features that stay unexplained) would
// then name no feature at all.
struct FitVerdictInput {
  std::optional<double> improvement;   // 1 − (rmse_after² − floor²)/(rmse_before² − floor²)
  bool history_at_floor = false;       // rmse_before ≤ floor + 2 s.d. of the seeds' own scores
  std::size_t significant_before = 0;  // features outside the band before the fit
  std::size_t significant_after = 0;   //   and after it (with the fitted mechanism's seeds)
  bool verified = false;               // the fitted mechanism was run again (the `after` features exist)
  std::size_t newly_significant = 0;   // outside the band after the fit, inside before (the history counts)
};
enum class FitVerdictRoute { none, history, features };
struct FitVerdict {
  bool explained = false;
  FitVerdictRoute route = FitVerdictRoute::none;
  bool history_improved = false;       // the first way (`improvement_significant` in the JSON)
};
FitVerdict fit_verdict(const FitVerdictInput& in);

}  // namespace rampart::design
