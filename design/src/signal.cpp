#include <rampart/design/signal.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <rampart/engine/error.h>

namespace rampart::design {

namespace {

constexpr double mad_to_sd = 1.4826;  // 1/Φ⁻¹(3/4): a normal deviate's MAD in σ

// Neumaier's compensated sum: a running sum that adds and removes 10⁵ samples would otherwise
// drift by ~n·ε·|values|, visible when a large offset carries a small signal.
class CompensatedSum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    c_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + c_; }

 private:
  double sum_ = 0.0;
  double c_ = 0.0;
};

void require_non_empty(std::span<const double> values, const char* what) {
  if (values.empty()) throw InputError(fmt::format("{}: the series is empty; allowed: at least 1 sample", what));
}

void require_finite(std::span<const double> values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw InputError(fmt::format("{}: value [{}] is {}; allowed: finite numbers", what, i,
                                   format_value(values[i])));
    }
  }
}

void require_window(std::size_t window_samples, const char* what) {
  if (window_samples < 1) throw InputError(fmt::format("{}: window of 0 samples; allowed: >= 1", what));
}

void require_positive(double x, const char* what, const char* name, const char* unit) {
  if (!(std::isfinite(x) && x > 0.0)) {
    throw InputError(fmt::format("{}: {} {}{}; allowed: > 0", what, name, format_value(x), unit));
  }
}

// Checks what every time-series function needs: same length, non-empty, finite, strictly
// increasing time.
void require_time_series(std::span<const double> t_s, std::span<const double> values, const char* what) {
  if (t_s.size() != values.size()) {
    throw InputError(fmt::format("{}: {} times but {} values; allowed: one value per time", what, t_s.size(),
                                 values.size()));
  }
  require_non_empty(values, what);
  require_finite(t_s, what);
  require_finite(values, what);
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    if (!(t_s[i] > t_s[i - 1])) {
      throw InputError(fmt::format("{}: time [{}] = {} s is not after time [{}] = {} s; allowed: strictly "
                                   "increasing times",
                                   what, i, format_value(t_s[i]), i - 1, format_value(t_s[i - 1])));
    }
  }
}

void require_series(std::span<const double> values, const char* what) {
  require_non_empty(values, what);
  require_finite(values, what);
}

// The centred window of sample i, truncated to [0, n): i − ⌊w/2⌋ … i + ⌊(w−1)/2⌋.
std::size_t window_first(std::size_t i, std::size_t w) { return i >= w / 2 ? i - w / 2 : 0; }
std::size_t window_last(std::size_t i, std::size_t w, std::size_t n) { return std::min(n - 1, i + (w - 1) / 2); }

double median_of_sorted(const std::vector<double>& s) {
  const std::size_t m = s.size();
  return m % 2 == 1 ? s[m / 2] : 0.5 * (s[m / 2 - 1] + s[m / 2]);
}

// The k-th smallest (from 0) of |s_j − med| over a sorted window s, in O(log m): the deviations
// below med, read from p−1 down to 0, and those at or above it, read from p up, are two sorted
// sequences, so the k-th of their union is found by bisecting how many come from the first.
double kth_abs_deviation(const std::vector<double>& s, double med, std::size_t k) {
  const auto p = static_cast<std::size_t>(std::lower_bound(s.begin(), s.end(), med) - s.begin());
  const std::size_t na = p;
  const std::size_t nb = s.size() - p;
  auto a = [&](std::size_t i) { return med - s[p - 1 - i]; };
  auto b = [&](std::size_t j) { return s[p + j] - med; };
  std::size_t lo = k + 1 > nb ? k + 1 - nb : 0;
  std::size_t hi = std::min(k + 1, na);
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (b(k - mid) > a(mid)) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  const std::size_t j = k + 1 - lo;
  const double from_a = lo > 0 ? a(lo - 1) : -std::numeric_limits<double>::infinity();
  const double from_b = j > 0 ? b(j - 1) : -std::numeric_limits<double>::infinity();
  return std::max(from_a, from_b);
}

double mad_of_sorted(const std::vector<double>& s, double med) {
  const std::size_t m = s.size();
  if (m % 2 == 1) return kth_abs_deviation(s, med, m / 2);
  return 0.5 * (kth_abs_deviation(s, med, m / 2 - 1) + kth_abs_deviation(s, med, m / 2));
}

double median_abs_deviation(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return mad_of_sorted(x, median_of_sorted(x));
}

struct Biquad {
  double b0, b1, b2, a1, a2;
};

// 2nd-order Butterworth low-pass by the bilinear transform with the cutoff prewarped
// (K = tan(π·f_c·Δt)), so the −3 dB point of one pass is exactly at f_c; the same coefficients
// as scipy.signal.butter(2, f_c/f_Nyquist).
Biquad butterworth2(double sample_interval_s, double cutoff_Hz) {
  const double k = std::tan(std::numbers::pi * cutoff_Hz * sample_interval_s);
  const double k2 = k * k;
  const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k2);
  const double b0 = k2 * norm;
  return {b0, 2.0 * b0, b0, 2.0 * (k2 - 1.0) * norm, (1.0 - std::numbers::sqrt2 * k + k2) * norm};
}

// One pass, direct form II transposed, started in the steady state of a constant input equal to
// the first sample (scipy.signal.lfilter_zi scaled by x[0]) so the pass begins without a step.
void filter_in_place(const Biquad& f, std::vector<double>& x) {
  const double gain = (f.b0 + f.b1 + f.b2) / (1.0 + f.a1 + f.a2);
  double z2 = (f.b2 - f.a2 * gain) * x.front();
  double z1 = (f.b1 - f.a1 * gain) * x.front() + z2;
  for (double& v : x) {
    const double in = v;
    const double out = f.b0 * in + z1;
    z1 = f.b1 * in - f.a1 * out + z2;
    z2 = f.b2 * in - f.a2 * out;
    v = out;
  }
}

}  // namespace

double median(std::span<const double> values) {
  require_series(values, "median");
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return median_of_sorted(sorted);
}

std::vector<double> centred_moving_average(std::span<const double> values, std::size_t window_samples) {
  constexpr const char* what = "centred moving average";
  require_series(values, what);
  require_window(window_samples, what);
  const std::size_t n = values.size();
  std::vector<double> out(n);
  CompensatedSum sum;
  std::size_t first = 0;     // oldest sample in the sum
  std::size_t next = 0;      // next sample to add
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = window_first(i, window_samples);
    const std::size_t hi = window_last(i, window_samples, n);
    for (; next <= hi; ++next) sum.add(values[next]);
    for (; first < lo; ++first) sum.add(-values[first]);
    out[i] = sum.value() / static_cast<double>(hi - lo + 1);
  }
  return out;
}

std::vector<WindowMean> window_means(std::span<const double> t_s, std::span<const double> values,
                                     double window_s, std::optional<double> t_origin_s) {
  constexpr const char* what = "window means";
  require_time_series(t_s, values, what);
  require_positive(window_s, what, "window", " s");
  const double origin = t_origin_s.value_or(t_s.front());
  if (!std::isfinite(origin)) {
    throw InputError(fmt::format("{}: time origin {} s; allowed: a finite time", what, format_value(origin)));
  }
  std::vector<WindowMean> out;
  std::size_t current = 0;
  bool open = false;
  CompensatedSum sum;
  auto close = [&] {
    if (open) out.back().mean = sum.value() / static_cast<double>(out.back().n);
  };
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (t_s[i] < origin) continue;
    // Decimal time stamps are not exact in binary (0.3/0.1 = 2.9999999999999996): a sample
    // within 1e-9 windows of a boundary belongs to the window that starts there.
    const double k_real = std::floor((t_s[i] - origin) / window_s + 1e-9);
    if (k_real > 1e15) {
      throw InputError(fmt::format("{}: window {} s is too short for a record {} s long; allowed: at most "
                                   "1e15 windows",
                                   what, format_value(window_s), format_value(t_s.back() - origin)));
    }
    const auto k = static_cast<std::size_t>(k_real);
    if (!open || k != current) {
      close();
      current = k;
      open = true;
      sum = CompensatedSum{};
      const double start = origin + static_cast<double>(k) * window_s;
      out.push_back({start, start + window_s, 0.0, 0});
    }
    sum.add(values[i]);
    ++out.back().n;
  }
  close();
  return out;
}

std::vector<double> low_pass(std::span<const double> values, double sample_interval_s, double cutoff_Hz) {
  constexpr const char* what = "low-pass";
  require_series(values, what);
  require_positive(sample_interval_s, what, "sample interval", " s");
  const double nyquist_Hz = 0.5 / sample_interval_s;
  if (!(std::isfinite(cutoff_Hz) && cutoff_Hz > 0.0 && cutoff_Hz < nyquist_Hz)) {
    throw InputError(fmt::format("{}: cutoff {} Hz; allowed: 0 < cutoff < {} Hz (the Nyquist frequency of "
                                 "a {} s sample interval)",
                                 what, format_value(cutoff_Hz), format_value(nyquist_Hz),
                                 format_value(sample_interval_s)));
  }
  const Biquad f = butterworth2(sample_interval_s, cutoff_Hz);
  const std::size_t n = values.size();
  // scipy.signal.filtfilt's default padding, 3·max(len(a), len(b)) = 9 samples for a biquad:
  // an odd reflection continues the end's value and slope, so the filter sees no jump there.
  const std::size_t pad = std::min<std::size_t>(9, n - 1);
  std::vector<double> x;
  x.reserve(n + 2 * pad);
  for (std::size_t k = pad; k >= 1; --k) x.push_back(2.0 * values.front() - values[k]);
  x.insert(x.end(), values.begin(), values.end());
  for (std::size_t k = 1; k <= pad; ++k) x.push_back(2.0 * values.back() - values[n - 1 - k]);
  filter_in_place(f, x);
  std::reverse(x.begin(), x.end());
  filter_in_place(f, x);
  std::reverse(x.begin(), x.end());
  return {x.begin() + static_cast<std::ptrdiff_t>(pad), x.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

// Hampel (1974, J. Am. Stat. Assoc. 69(346) 383–393) for the median/MAD outlier rule, applied in
// a moving window as by Pearson (2002, IEEE Trans. Control Syst. Technol. 10(1) 55–63). The
// window is kept sorted, so each step is one insertion and one removal and the MAD is a
// selection in O(log w).
OutlierCleaning remove_outliers_mad(std::span<const double> values, std::size_t window_samples, double n_mad) {
  constexpr const char* what = "Hampel filter";
  require_series(values, what);
  require_window(window_samples, what);
  require_positive(n_mad, what, "n_mad", "");
  const std::size_t n = values.size();
  OutlierCleaning out{{values.begin(), values.end()}, {}};
  std::vector<double> sorted;
  sorted.reserve(std::min(n, window_samples));
  std::size_t first = 0;
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = window_first(i, window_samples);
    const std::size_t hi = window_last(i, window_samples, n);
    for (; next <= hi; ++next) {
      sorted.insert(std::upper_bound(sorted.begin(), sorted.end(), values[next]), values[next]);
    }
    for (; first < lo; ++first) sorted.erase(std::lower_bound(sorted.begin(), sorted.end(), values[first]));
    const double med = median_of_sorted(sorted);
    const double mad = mad_of_sorted(sorted, med);
    if (std::abs(values[i] - med) > n_mad * mad_to_sd * mad) {
      out.values[i] = med;
      out.replaced.push_back(i);
    }
  }
  return out;
}

std::optional<GaussianTrend> gaussian_trend(std::span<const double> t_s, std::span<const double> values,
                                            std::size_t window_samples, double n_mad) {
  constexpr const char* what = "Gaussian trend";
  require_time_series(t_s, values, what);
  require_window(window_samples, what);
  if (values.size() < 4) throw InputError(fmt::format("{}: needs at least 4 samples (has {})", what, values.size()));
  const auto cleaned = remove_outliers_mad(values, window_samples, n_mad);
  std::vector<double> t, y;
  t.reserve(values.size());
  y.reserve(values.size());
  for (std::size_t i = 0, r = 0; i < values.size(); ++i) {
    if (r < cleaned.replaced.size() && cleaned.replaced[r] == i) {
      ++r;
      continue;
    }
    t.push_back(t_s[i]);
    y.push_back(values[i]);
  }
  // Start: the peak of the smoothed record and the time it takes to fall to 1/e of it.
  const auto smooth = centred_moving_average(values, window_samples);
  const auto top = static_cast<std::size_t>(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
  if (!(smooth[top] > 0.0)) return std::nullopt;
  std::size_t lo = top, hi = top;
  while (lo > 0 && smooth[lo] > smooth[top] / std::numbers::e) --lo;
  while (hi + 1 < smooth.size() && smooth[hi] > smooth[top] / std::numbers::e) ++hi;
  double p[3] = {smooth[top], t_s[top], std::max(0.5 * (t_s[hi] - t_s[lo]), t_s[1] - t_s[0])};
  const auto sse_at = [&](const double* q) {
    double s = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double u = (t[i] - q[1]) / q[2];
      const double r = y[i] - q[0] * std::exp(-u * u);
      s += r * r;
    }
    return s;
  };
  double sse = sse_at(p);
  double lambda = 1e-3;
  for (int it = 1; it <= 200; ++it) {
    // Normal equations JᵀJ·δ = Jᵀr of the three parameters, damped on the diagonal.
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double u = (t[i] - p[1]) / p[2];
      const double g = std::exp(-u * u);
      const Eigen::Vector3d j{g, p[0] * g * 2.0 * u / p[2], p[0] * g * 2.0 * u * u / p[2]};
      jtj += j * j.transpose();
      jtr += j * (y[i] - p[0] * g);
    }
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::Matrix3d a = jtj;
      a.diagonal() *= 1.0 + lambda;
      const Eigen::Vector3d step = a.ldlt().solve(jtr);
      const double q[3] = {p[0] + step[0], p[1] + step[1], std::abs(p[2] + step[2])};
      const double sse_new = q[2] > 0.0 ? sse_at(q) : std::numeric_limits<double>::infinity();
      if (sse_new < sse) {
        const bool done = sse - sse_new <= 1e-12 * sse;
        std::copy(q, q + 3, p);
        sse = sse_new;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        if (done) lambda = 0.0;
        break;
      }
      lambda *= 10.0;
    }
    if (!improved || lambda == 0.0) {
      // No step lowers the misfit any more: a minimum (or a record no Gaussian can follow).
      // A maximum outside the record (a force still rising at its end) is no peak of it.
      if (!(p[0] > 0.0) || p[1] < t_s.front() || p[1] > t_s.back()) return std::nullopt;
      return GaussianTrend{p[0], p[1], p[2], std::sqrt(sse / static_cast<double>(t.size())), cleaned.replaced.size(), it};
    }
  }
  return std::nullopt;
}

Peak find_peak(std::span<const double> t_s, std::span<const double> values) {
  require_time_series(t_s, values, "peak");
  const auto it = std::max_element(values.begin(), values.end());  // the first of equal maxima
  const auto i = static_cast<std::size_t>(it - values.begin());
  return {i, t_s[i], *it};
}

double top_centroid_time(std::span<const double> t_s, std::span<const double> values, double fraction) {
  constexpr const char* what = "top centroid";
  const Peak top = find_peak(t_s, values);
  if (!(fraction > 0.0 && fraction < 1.0)) {
    throw InputError(fmt::format("{}: fraction {}; allowed: 0 < fraction < 1", what, format_value(fraction)));
  }
  if (!(top.value > 0.0)) throw InputError(fmt::format("{}: maximum {}; allowed: above 0", what, format_value(top.value)));
  const double threshold = fraction * top.value;
  const std::size_t n = values.size();
  double weight = 0.0, moment = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double excess = values[i] - threshold;
    if (!(excess > 0.0)) continue;
    const double span = 0.5 * ((i + 1 < n ? t_s[i + 1] : t_s[i]) - (i > 0 ? t_s[i - 1] : t_s[i]));
    const double w = excess * (n > 1 ? span : 1.0);
    weight += w, moment += w * t_s[i];
  }
  return weight > 0.0 ? moment / weight : top.t_s;
}

std::optional<Crossing> first_crossing(std::span<const double> t_s, std::span<const double> values,
                                       double threshold) {
  constexpr const char* what = "first crossing";
  require_time_series(t_s, values, what);
  if (!std::isfinite(threshold)) {
    throw InputError(fmt::format("{}: threshold {}; allowed: a finite number", what, format_value(threshold)));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] > threshold) {
      Crossing c{i, t_s[i], t_s[i]};
      if (i > 0) {
        // values[i−1] ≤ threshold < values[i], so the fraction is in [0, 1).
        const double frac = (threshold - values[i - 1]) / (values[i] - values[i - 1]);
        c.t_interpolated_s = t_s[i - 1] + frac * (t_s[i] - t_s[i - 1]);
      }
      return c;
    }
  }
  return std::nullopt;
}

IntervalMean mean_over(std::span<const double> t_s, std::span<const double> values, double t_from_s,
                       double t_to_s) {
  constexpr const char* what = "mean over an interval";
  require_time_series(t_s, values, what);
  if (!(std::isfinite(t_from_s) && std::isfinite(t_to_s) && t_to_s > t_from_s)) {
    throw InputError(fmt::format("{}: interval ({} s, {} s]; allowed: finite times with end > start", what,
                                 format_value(t_from_s), format_value(t_to_s)));
  }
  const auto first = std::upper_bound(t_s.begin(), t_s.end(), t_from_s) - t_s.begin();
  const auto last = std::upper_bound(t_s.begin(), t_s.end(), t_to_s) - t_s.begin();
  if (last <= first) {
    throw InputError(fmt::format("{}: no sample in ({} s, {} s]; the record spans {} s to {} s", what,
                                 format_value(t_from_s), format_value(t_to_s), format_value(t_s.front()),
                                 format_value(t_s.back())));
  }
  CompensatedSum sum;
  for (auto i = first; i < last; ++i) sum.add(values[static_cast<std::size_t>(i)]);
  const auto count = static_cast<std::size_t>(last - first);
  return {sum.value() / static_cast<double>(count), count};
}

std::optional<Plateau> plateau(std::span<const double> t_s, std::span<const double> values, double window_s,
                               double tolerance, std::size_t sub_windows) {
  constexpr const char* what = "plateau";
  require_time_series(t_s, values, what);
  require_positive(window_s, what, "window", " s");
  require_positive(tolerance, what, "tolerance", "");
  if (sub_windows < 2) {
    throw InputError(fmt::format("{}: {} sub-windows; allowed: >= 2", what, sub_windows));
  }
  // Prefix sums make every part mean O(1) once its bounds are found by bisection. Long double
  // keeps the difference of two large prefixes accurate where long double is wider than double.
  const std::size_t n = values.size();
  std::vector<long double> prefix(n + 1, 0.0L);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + static_cast<long double>(values[i]);
  // Index of the first sample with t > x: a part (a, b] holds samples [after(a), after(b)).
  auto after = [&](double x) {
    return static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), x) - t_s.begin());
  };
  std::vector<double> part_means(sub_windows);
  for (std::size_t e = n; e-- > 0;) {
    const double t_end = t_s[e];
    const double t_start = t_end - window_s;
    if (t_start < t_s.front()) break;  // earlier ends would reach further outside the record
    bool every_part_has_samples = true;
    for (std::size_t k = 0; k < sub_windows && every_part_has_samples; ++k) {
      const double a = t_start + window_s * static_cast<double>(k) / static_cast<double>(sub_windows);
      const double b = k + 1 == sub_windows
                           ? t_end
                           : t_start + window_s * static_cast<double>(k + 1) / static_cast<double>(sub_windows);
      const std::size_t i0 = after(a);
      const std::size_t i1 = after(b);
      if (i1 <= i0) {
        every_part_has_samples = false;
      } else {
        part_means[k] = static_cast<double>((prefix[i1] - prefix[i0]) / static_cast<long double>(i1 - i0));
      }
    }
    if (!every_part_has_samples) continue;
    const std::size_t i0 = after(t_start);
    const std::size_t count = e + 1 - i0;
    const double mean = static_cast<double>((prefix[e + 1] - prefix[i0]) / static_cast<long double>(count));
    const auto [lo, hi] = std::minmax_element(part_means.begin(), part_means.end());
    const double spread = *hi - *lo;
    if (spread <= tolerance * std::abs(mean)) return Plateau{t_start, t_end, mean, spread, count};
  }
  return std::nullopt;
}

// The noise from first differences is the finest-scale Haar wavelet estimate of Donoho &
// Johnstone (1994, Biometrika 81(3) 425–455): for white noise of deviation σ a difference has
// deviation √2·σ, and the MAD ignores the few large differences where the flow arrives.
double first_difference_noise_sd(std::span<const double> x) {
  std::vector<double> diff(x.size() - 1);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) diff[i] = x[i + 1] - x[i];
  return mad_to_sd * median_abs_deviation(std::move(diff)) / std::numbers::sqrt2;
}

ArrivalThreshold arrival_threshold(std::span<const double> before_N, std::span<const double> force_N,
                                   const ArrivalThresholdOptions& options) {
  constexpr const char* what = "arrival threshold";
  if (before_N.size() < 2) {
    throw InputError(fmt::format("{}: {} pre-impact samples; allowed: >= 2 (tens make a useful noise "
                                 "estimate)",
                                 what, before_N.size()));
  }
  require_finite(before_N, what);
  require_series(force_N, what);
  if (!(std::isfinite(options.noise_multiple) && options.noise_multiple >= 0.0)) {
    throw InputError(fmt::format("{}: noise multiple {}; allowed: >= 0", what, format_value(options.noise_multiple)));
  }
  if (!(std::isfinite(options.peak_fraction) && options.peak_fraction >= 0.0 && options.peak_fraction <= 1.0)) {
    throw InputError(fmt::format("{}: peak fraction {}; allowed: 0 to 1", what, format_value(options.peak_fraction)));
  }
  require_window(options.peak_smoothing_samples, what);
  ArrivalThreshold r;
  std::vector<double> sorted(before_N.begin(), before_N.end());
  std::sort(sorted.begin(), sorted.end());
  r.baseline_N = median_of_sorted(sorted);
  if (options.noise == NoiseEstimate::first_difference) {
    r.noise_sd_N = first_difference_noise_sd(before_N);
  } else {
    r.noise_sd_N = mad_to_sd * mad_of_sorted(sorted, r.baseline_N);
  }
  const auto smooth = centred_moving_average(force_N, options.peak_smoothing_samples);
  r.peak_N = *std::max_element(smooth.begin(), smooth.end());
  const double noise_term = options.noise_multiple * r.noise_sd_N;
  const double peak_term = options.peak_fraction * (r.peak_N - r.baseline_N);
  r.noise_governs = noise_term >= peak_term;
  r.threshold_N = r.baseline_N + std::max(noise_term, peak_term);
  return r;
}

double arrival_threshold_N(std::span<const double> before_N, std::span<const double> force_N,
                           const ArrivalThresholdOptions& options) {
  return arrival_threshold(before_N, force_N, options).threshold_N;
}

}  // namespace rampart::design
