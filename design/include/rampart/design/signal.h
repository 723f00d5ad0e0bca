#pragma once
// Processing of measured and simulated force histories before they are compared: smoothing,
// window means, zero-phase low-pass, outlier removal, and the few numbers read off a history
// (peak, arrival, mean over an interval, residual plateau). Pure functions of numbers.
//
// Two kinds of input: a uniformly sampled series (`values`, with a sample interval where time
// matters), or a time series (`t_s`, `values`) whose times must be finite and strictly
// increasing. Every value must be finite: a NaN would silently poison a running sum or median.
// Bad input throws rampart::InputError naming the function, the value and what is allowed.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace rampart::design {

// Centred moving mean over a window of w samples: output i is the mean of the samples
// i − ⌊w/2⌋ … i + ⌊(w−1)/2⌋, so an odd window is symmetric and an even one has one sample more
// before i than after (w = 20: i−10 … i+9, the SCENARIO "20-sample centred moving average").
// Near the ends the window is truncated to the samples that exist, so the output has the
// input's length and its ends are means of fewer samples. O(n); window_samples ≥ 1 (1 copies
// the input; a window longer than the series is allowed).
std::vector<double> centred_moving_average(std::span<const double> values, std::size_t window_samples);

// The median (the mean of the two middle values for an even count); at least one value.
double median(std::span<const double> values);

struct WindowMean {
  double t_start_s = 0.0;  // t_origin + k·window
  double t_end_s = 0.0;    // t_start + window, also for a last window the record ends inside
  double mean = 0.0;
  std::size_t n = 0;       // samples in [t_start, t_end); ≥ 1
};

// Means over consecutive, non-overlapping windows [t_origin + k·w, t_origin + (k+1)·w), k ≥ 0,
// the comparison of DEM and measured force of Montrasio & Valentino (0.1 s window means).
// t_origin defaults to the first sample; pass the same origin to two series to put them on one
// grid. Samples before t_origin are not counted. Windows holding no sample are left out, so
// the entries are in time order but not necessarily adjacent. window_s > 0.
std::vector<WindowMean> window_means(std::span<const double> t_s, std::span<const double> values,
                                     double window_s, std::optional<double> t_origin_s = std::nullopt);

// Zero-phase low-pass of a uniformly sampled series: a 2nd-order Butterworth biquad run forward
// then backward: no delay, and an amplitude gain |H|² = 1/(1 + (f_w/f_c,w)⁴), H the one-pass
// response and f_w = tan(π·f·Δt) the prewarped frequency, so −6 dB (½) at the cutoff and
// −80 dB a decade above it. Edges as scipy.signal.filtfilt's defaults:
// odd reflection about each end sample over min(9, n−1) samples, and each pass started in the
// steady state of its first sample. Needs 0 < cutoff_Hz < Nyquist = 1/(2·sample_interval_s).
std::vector<double> low_pass(std::span<const double> values, double sample_interval_s, double cutoff_Hz);

struct OutlierCleaning {
  std::vector<double> values;         // the input with each outlier replaced by its running median
  std::vector<std::size_t> replaced;  // indices of the replaced samples, ascending
};

// Hampel filter: running median m_i and MAD_i (median of |x − m_i|) over the same centred,
// end-truncated window as centred_moving_average; sample i is replaced by m_i when
// |x_i − m_i| > n_mad · 1.4826 · MAD_i (1.4826 makes the MAD the standard deviation of normal
// noise). Kontoe et al. 2024 clean their force records at 3 MADs. Where the window is more than
// half one value, MAD = 0 and any sample off that value is replaced. Medians of an even count
// are the mean of the two middle values. Medians and MADs are taken on the input, not on the
// partly cleaned series. window_samples ≥ 1, n_mad > 0.
OutlierCleaning remove_outliers_mad(std::span<const double> values, std::size_t window_samples,
                                    double n_mad = 3.0);

struct Peak {
  std::size_t index = 0;
  double t_s = 0.0;
  double value = 0.0;
};

// The largest value; of equal maxima, the first.
Peak find_peak(std::span<const double> t_s, std::span<const double> values);

// The time of a record's top: the centroid of its excess over `fraction` of its maximum,
// ∫ t·(x − f·x_max)₊ dt / ∫ (x − f·x_max)₊ dt (each sample weighted by half the span to its
// neighbours). Unlike the maximum's time it moves continuously when two humps of nearly equal
// height trade places: a hump that reaches the threshold enters with weight 0. 0 < fraction < 1,
// and the maximum above 0.
double top_centroid_time(std::span<const double> t_s, std::span<const double> values, double fraction);

struct Crossing {
  std::size_t index = 0;        // first sample with value > threshold
  double t_s = 0.0;             // its time
  double t_interpolated_s = 0.0;  // where the straight line from the sample before reaches the
                                  // threshold; t_s if index = 0
};

// The first sample strictly above threshold, or nothing if none is.
std::optional<Crossing> first_crossing(std::span<const double> t_s, std::span<const double> values,
                                       double threshold);

struct IntervalMean {
  double mean = 0.0;
  std::size_t n = 0;
};

// Mean of the samples with t_from_s < t ≤ t_to_s. Throws if t_to_s ≤ t_from_s or no sample
// falls in the interval.
IntervalMean mean_over(std::span<const double> t_s, std::span<const double> values, double t_from_s,
                       double t_to_s);

struct Plateau {
  double t_start_s = 0.0;  // the window is (t_start, t_end]
  double t_end_s = 0.0;    // a sample time
  double mean = 0.0;       // of the samples in the window
  double spread = 0.0;     // max − min of the sub-window means
  std::size_t n = 0;
};

// The latest steady stretch, e.g. the residual (static) force once a flow has come to rest.
// A candidate window (t_e − window_s, t_e] ends at a sample t_e with t_e − window_s ≥ t_0 (it
// lies inside the record). It is cut into `sub_windows` equal parts; it is a plateau when
// every part holds a sample and max − min of the part means ≤ tolerance · |window mean|.
// Part means rather than samples are compared so that noise which averages out does not count
// as variation, while a drift or a decay does. Candidates are tried from the last sample
// backward and the first plateau found is returned, or nothing. Relative tolerance: a window
// whose mean is 0 is a plateau only if it is exactly constant. window_s > 0, tolerance > 0,
// sub_windows ≥ 2. O(n·log n).
std::optional<Plateau> plateau(std::span<const double> t_s, std::span<const double> values, double window_s,
                               double tolerance, std::size_t sub_windows = 5);

struct GaussianTrend {
  double peak = 0.0;      // a: the trend's maximum, the values' unit
  double t_peak_s = 0.0;  // b
  double width_s = 0.0;   // c, of the form a·exp(−((t − b)/c)²)
  double rms_residual = 0.0;        // of the samples fitted
  std::size_t outliers_left_out = 0;
  int iterations = 0;
};

// The trend Kontoe et al. 2024 (§3.1) read impact forces from: the samples more than n_mad
// MADs from their running median (remove_outliers_mad, the same window) are left out, and a
// Gaussian a·exp(−((t − b)/c)²) is fitted to the rest by least squares; its maximum a is the
// "peak impact force" they compare with the measured peaks. (They fitted in MATLAB and name only
// "a Gaussian curve"; this is the one-term form of MATLAB's `gauss1`, without an offset.)
// Levenberg–Marquardt from the peak and the 1/e half-width of a centred moving mean over the same
// window. Nothing when the record has no positive peak, the fitted maximum lies outside the
// record, or the fit does not converge in 200 iterations. t_s strictly increasing, ≥ 4 samples;
// window_samples ≥ 1, n_mad > 0.
std::optional<GaussianTrend> gaussian_trend(std::span<const double> t_s, std::span<const double> values,
                                            std::size_t window_samples, double n_mad = 3.0);

enum class NoiseEstimate {
  first_difference,  // 1.4826·MAD(Δx)/√2: blind to an offset and to slow trends in the record
  level,             // 1.4826·MAD(x): for records whose noise is correlated from sample to sample
                     // (oversampled or already filtered), where differences underestimate it
};

// σ of white noise from a record's first differences, NoiseEstimate::first_difference (the
// estimator arrival_threshold and the diagnosis's sensor noise share); x needs ≥ 2 samples.
double first_difference_noise_sd(std::span<const double> x);

struct ArrivalThresholdOptions {
  double noise_multiple = 5.0;  // k: normal noise exceeds 5σ once in ~3.5 million samples
  double peak_fraction = 0.05;  // of the smoothed peak above the baseline
  std::size_t peak_smoothing_samples = 9;  // centred moving average before the peak is read, so a
                                           // single noisy sample does not set it
  NoiseEstimate noise = NoiseEstimate::first_difference;
};

struct ArrivalThreshold {
  double threshold_N = 0.0;  // baseline + max(k·σ, fraction·(peak − baseline))
  double baseline_N = 0.0;   // median of the pre-impact samples (a sensor's zero offset)
  double noise_sd_N = 0.0;   // σ, robust
  double peak_N = 0.0;       // maximum of the smoothed force
  bool noise_governs = false;  // k·σ ≥ fraction·(peak − baseline)
};

// A force level "well above the noise" for first_crossing: the larger of k noise standard
// deviations and a fraction of the peak, above the pre-impact baseline. The noise comes from
// `before_N` (the record before the flow arrives; ≥ 2 samples), the peak from `force_N` (the
// whole record, which may contain `before_N`). For a flume force peaking at 10 N with 0.05 N
// noise the defaults give 0.5 N (the peak term governs); with 0.5 N noise, 2.5 N.
ArrivalThreshold arrival_threshold(std::span<const double> before_N, std::span<const double> force_N,
                                   const ArrivalThresholdOptions& options = {});
double arrival_threshold_N(std::span<const double> before_N, std::span<const double> force_N,
                           const ArrivalThresholdOptions& options = {});

}  // namespace rampart::design
