#include <rampart/design/diagnosis.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <stdexcept>

#include <fmt/format.h>
#include <rampart/design/signal.h>
#include <rampart/engine/error.h>

namespace rampart::design {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double sample_interval(const ForceRecord& f) {
  return f.t_s.size() >= 2 ? (f.t_s.back() - f.t_s.front()) / static_cast<double>(f.t_s.size() - 1) : 0.0;
}

std::size_t smoothing_samples(const ForceRecord& f, const SummaryOptions& o) {
  const double dt = sample_interval(f);
  return dt > 0.0 ? static_cast<std::size_t>(std::max(1.0, std::round(o.smoothing_window_s / dt))) : 1;
}

double max_over(const std::vector<double>& t, const std::vector<double>& v, double from, double to) {
  double m = nan;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] > from && t[i] <= to) m = std::isnan(m) ? v[i] : std::max(m, v[i]);
  }
  return m;
}

double mean_or_nan(const std::vector<double>& t, const std::vector<double>& v, double from, double to) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] > from && t[i] <= to) s += v[i], ++n;
  }
  return n ? s / static_cast<double>(n) : nan;
}

double opt(const std::optional<double>& v) { return v ? *v : nan; }

// The probe's speed and grain count are read only where both hold a value at every sample time.
bool speed_columns_complete(const ProbeRecord& p) { return p.v_mps.size() == p.t_s.size() && p.n_particles.size() == p.t_s.size(); }

// The probe's mean speed while the surge rises at the barrier, from the arrival to the peak's
// time (the top's centroid), over the samples holding at least min_probe_particles grains. Why a
// feature: the speed before arrival is the front's, which basal friction slows about as much as
// air drag does; behind the front, drag slows the whole body while basal friction, once the flow
// is deep, hardly does. On flume-A, in σ of Rampart's 25 nominal runs (2.058 ± 0.017 m/s here;
// LIGGGHTS's seven packings 2.063 ± 0.006 m/s): Rampart's basal friction 0.6 moves the front's
// speed by −5.1σ and this one by +0.8σ, air drag ×1.4–1.8 by −4.3σ and −3.8σ; LIGGGHTS's basal
// friction 0.6 (four packings) by −4.5σ and +2.1σ.
double probe_rise_speed_mps(const ProbeRecord& p, double t_arrival_s, double t_peak_s, const FeatureOptions& o) {
  if (!std::isfinite(t_arrival_s) || !std::isfinite(t_peak_s) || !speed_columns_complete(p)) return nan;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.t_s.size(); ++i) {
    if (p.t_s[i] >= t_arrival_s && p.t_s[i] <= t_peak_s && p.n_particles[i] >= static_cast<double>(o.summary.min_probe_particles)) sum += p.v_mps[i], ++n;
  }
  return n ? sum / static_cast<double>(n) : nan;
}

// The time the flow stops at the probe: after the probe's top speed (over samples holding at least
// min_particles grains), the first time its mean speed falls below stop_fraction of that top,
// linearly interpolated between the samples around the crossing, or the first sample the box holds
// fewer grains (the flow has left it). NaN when it never stops within the record. Why a feature:
// the deposit grows upstream from the barrier as a bore, and how fast it reaches the probe tells
// the mechanisms that hold grains back apart from those that slow the whole flow — on flume-A
// LIGGGHTS's side-wall friction 0.5 stops the flow there 0.15 s later, its basal friction 0.6
// 0.025 s later (Rampart's five seeds scatter it by 0.006 s).
double probe_stop_time(const ProbeRecord& p, double stop_fraction, double min_particles) {
  if (!speed_columns_complete(p)) return nan;
  std::size_t top = p.t_s.size();
  for (std::size_t i = 0; i < p.t_s.size(); ++i) {
    if (p.n_particles[i] >= min_particles && (top == p.t_s.size() || p.v_mps[i] > p.v_mps[top])) top = i;
  }
  if (top == p.t_s.size() || !(p.v_mps[top] > 0.0)) return nan;
  const double v_stop = stop_fraction * p.v_mps[top];
  for (std::size_t i = top + 1; i < p.t_s.size(); ++i) {
    if (p.n_particles[i] < min_particles) return p.t_s[i];
    if (p.v_mps[i] < v_stop) {
      const double a = p.v_mps[i - 1], b = p.v_mps[i];
      return p.t_s[i - 1] + (p.t_s[i] - p.t_s[i - 1]) * (a - v_stop) / (a - b);
    }
  }
  return nan;
}

// The end of the post-peak decay window, where the surge ends too.
double decay_window_end_s(double t_peak_s, const FeatureOptions& o) { return t_peak_s + o.decay_delay_s + o.decay_window_s; }

// The surge of a record: its samples from the arrival to the end of the decay window.
std::pair<std::size_t, std::size_t> surge_samples(const ForceRecord& f, double t_arrival_s, double t_end_s) {
  const auto b = std::lower_bound(f.t_s.begin(), f.t_s.end(), t_arrival_s);
  const auto e = std::upper_bound(b, f.t_s.end(), t_end_s);
  return {static_cast<std::size_t>(b - f.t_s.begin()), static_cast<std::size_t>(e - f.t_s.begin())};
}

constexpr std::size_t min_surge_samples = 8;

// The total force's fluctuation from one sample to the next over the surge, as a standard
// deviation: √(Σ ΔF²/(2(n−1)) − σ_s²), the record's own white sensor noise σ_s (a first
// difference holds 2σ_s² of it) taken out. NaN without an arrival or with fewer than 8 samples.
// Why a feature: the grains' impacts on the wall make the load flicker, and how much is set by
// how much energy each collision keeps — on flume-A, ten Rampart seeds give 0.334 ± 0.010 N at
// restitution 0.5 and 0.285 ± 0.018 N at 0.2, LIGGGHTS's seven packings 0.335 ± 0.013 and
// 0.283 ± 0.010 N, while their 20 ms peaks move by less than their scatter. A wider size
// spread, which lowers the peak as restitution 0.2 does, leaves the flicker as it is (0.321 N at
// a half-width of 0.13, five seeds); rolling resistance, side-wall friction and cohesion, which
// slow the whole flow, lower both.
double surge_fluctuation_N(const ForceRecord& f, double t_arrival_s, double t_end_s, double sensor_noise_sd_N) {
  if (!std::isfinite(t_arrival_s) || !std::isfinite(t_end_s)) return nan;
  const auto [b, e] = surge_samples(f, t_arrival_s, t_end_s);
  if (e < b + min_surge_samples) return nan;
  double ss = 0.0;
  for (std::size_t i = b + 1; i < e; ++i) ss += (f.total_N[i] - f.total_N[i - 1]) * (f.total_N[i] - f.total_N[i - 1]);
  const double var = ss / (2.0 * static_cast<double>(e - b - 1)) - sensor_noise_sd_N * sensor_noise_sd_N;
  return std::sqrt(std::max(0.0, var));
}

}  // namespace

std::vector<Feature> extract_features(const RunRecord& r, const FeatureOptions& o) {
  const RunSummary s = summarize(r, o.summary);
  const auto& f = r.force;
  const auto smooth = centred_moving_average(f.total_N, smoothing_samples(f, o.summary));
  const double t_end = f.t_s.empty() ? 0.0 : f.t_s.back();
  // The peak's time is its top's centroid, not the time of the 20 ms mean's maximum: on a flat
  // top the maximum jumps between the first impact and the pile-up behind it (flume-A at
  // particle friction 0.6, ten seeds: the maximum's time 1.047 ± 0.037 s, the top's centroid
  // 1.059 ± 0.026 s; at 0.4, 0.990 ± 0.033 against 0.978 ± 0.013 s — LIGGGHTS's seven packings
  // 0.961 ± 0.017 against 0.969 ± 0.008 s), and the rise time, the decay and the second peak,
  // measured from it, jumped with it.
  const bool has_top = !smooth.empty() && *std::max_element(smooth.begin(), smooth.end()) > 0.0;
  const double tp = has_top ? top_centroid_time(f.t_s, smooth, o.peak_top_fraction) : s.t_peak_smoothed_s;
  std::vector<Feature> out;
  const double ta = opt(s.t_arrival_s);
  out.push_back({"t_arrival_s", "s", ta});
  out.push_back({"t_rise_s", "s", std::isnan(ta) ? nan : tp - ta});
  // The one-sample peak is the largest of many 1 ms means, an extreme value: its seed scatter is
  // heavy-tailed and five seeds cannot measure it (Rampart's five gave 0.2 N on flume-A where
  // LIGGGHTS's seven give 0.87 N, and LIGGGHTS's no-effect recording peer-nominal lay +8.8σ
  // outside Rampart's band). It is compared and fitted; the 20 ms peak stands for the peak in the verdict.
  out.push_back({"F_peak_N", "N", s.F_peak_N, false});
  out.push_back({"F_peak_20ms_N", "N", s.F_peak_smoothed_N});
  out.push_back({"t_peak_s", "s", tp});
  const double decay = mean_or_nan(f.t_s, smooth, tp + o.decay_delay_s, decay_window_end_s(tp, o));
  out.push_back({"decay_ratio", "1", s.F_peak_smoothed_N > 0.0 ? decay / s.F_peak_smoothed_N : nan});
  out.push_back({"F_second_peak_N", "N", max_over(f.t_s, smooth, tp + o.second_peak_gap_s, t_end - o.summary.late_window_s)});
  out.push_back({"F_fluct_N", "N", surge_fluctuation_N(f, ta, decay_window_end_s(tp, o), o.sensor_noise_sd_N)});
  out.push_back({"F_late_N", "N", s.F_late_N});
  // The load distribution as one number, the height of action of the late load ΣF_i·h_i/ΣF_i:
  // the cells' shares are four correlated numbers that sum to one, and a top cell with 1 % of
  // the load is mostly noise. Where each cell departs is located by the residual windows.
  bool heights = s.F_late_cell_N.size() > 1;
  for (double h : f.cell_height_m) heights = heights && h > 0.0;
  out.push_back({"z_action_late_m", "m", heights && s.F_late_N > 0.0 ? s.M_base_late_Nm / s.F_late_N : nan});
  out.push_back({"h_deposit_m", "m", opt(s.h_deposit_m)});
  out.push_back({"m_retained_kg", "kg", opt(s.m_retained_kg)});
  out.push_back({"v_probe_mps", "m/s", opt(s.v_probe_mps)});
  out.push_back({"h_flow_m", "m", opt(s.h_flow_m)});
  out.push_back({"v_probe_rise_mps", "m/s", r.probes.empty() ? nan : probe_rise_speed_mps(r.probes.front(), ta, tp, o)});
  // The probe's flow height over the late window: the deposit's thickness upstream of the barrier,
  // which the deposit at the barrier does not give (on flume-A basal friction thins it there where
  // air drag thickens it, while both lower the flow's speed).
  // Their resolution: a height read off the top grain steps by a grain (d/√12, a uniform
  // quantisation's s.d.), a time read off samples by the sampling interval (Δt/√12) — where the
  // box is empty at the end in every seed (the tiny flume), the band has no scatter, and a
  // recording with a deposit there lay at 10¹⁰σ without it.
  double h_late = nan, t_stop = nan, dt_probe = 0.0;
  if (!r.probes.empty() && !r.probes.front().t_s.empty()) {
    const auto& p = r.probes.front();
    h_late = mean_or_nan(p.t_s, p.h_flow_m, p.t_s.back() - o.summary.late_window_s, p.t_s.back());
    t_stop = probe_stop_time(p, o.stop_fraction, static_cast<double>(o.summary.min_probe_particles));
    if (p.t_s.size() >= 2) dt_probe = (p.t_s.back() - p.t_s.front()) / static_cast<double>(p.t_s.size() - 1);
  }
  out.push_back({"h_probe_late_m", "m", h_late, true, o.grain_diameter_m / std::sqrt(12.0)});
  out.push_back({"t_probe_stop_s", "s", t_stop, true, dt_probe / std::sqrt(12.0)});
  return out;
}

ForceRecord resample_force(const ForceRecord& f, double interval_s) {
  const double dt = sample_interval(f);
  if (f.t_s.size() < 2 || interval_s <= dt * (1.0 + 1e-9)) return f;
  ForceRecord out;
  out.cell_height_m = f.cell_height_m;
  out.cell_N.resize(f.cell_N.size());
  // A load-cell sample is the mean over the window ending at its time, so window k holds the
  // samples with k·w < t ≤ (k+1)·w (window_means of signal.h is [start, end): not this).
  const auto window_of = [&](double t) { return static_cast<long>(std::ceil(t / interval_s - 1e-9)) - 1; };
  const long first = window_of(f.t_s.front()), last = window_of(f.t_s.back());
  // Every window from the first to the last, so that sample k of the result is window k of the
  // run it is compared with: a window that holds no sample (a logger's jittered clock puts two
  // samples in one window and none in the next) takes the record interpolated at its end. Until
  // 2026-12-24 it was left out, and the tiny control recording with ±0.2 ms of jitter on its
  // 1 ms clock lost a quarter of its samples, slid 0.1 s against the runs and read `unexplained`.
  const auto resample = [&](const std::vector<double>& v, std::vector<double>& o) {
    std::size_t i = 0;
    for (long k = first; k <= last; ++k) {
      const double t_end = (static_cast<double>(k) + 1.0) * interval_s;
      double sum = 0.0;
      std::size_t n = 0;
      while (i < v.size() && window_of(f.t_s[i]) == k) sum += v[i], ++n, ++i;
      if (n > 0) {
        o.push_back(sum / static_cast<double>(n));
      } else {
        // i is the first sample after the window, i − 1 (at least one, the first window holds
        // the first sample) the last before it.
        const std::size_t b = std::min(i, v.size() - 1), a = b - 1;
        const double u = (t_end - f.t_s[a]) / (f.t_s[b] - f.t_s[a]);
        o.push_back(v[a] + std::clamp(u, 0.0, 1.0) * (v[b] - v[a]));
      }
    }
  };
  for (long k = first; k <= last; ++k) out.t_s.push_back((static_cast<double>(k) + 1.0) * interval_s);
  resample(f.total_N, out.total_N);
  for (std::size_t c = 0; c < f.cell_N.size(); ++c) resample(f.cell_N[c], out.cell_N[c]);
  return out;
}

double resolution_floor(double value) { return 1e-4 * std::abs(value) + 1e-12; }

double scatter_grown_from(const std::vector<ScatterSample>& samples, double nominal, double x, double base_sd) {
  double num = 0.0, den = 0.0;
  for (const auto& s : samples) {
    const double dx = s.value - nominal;
    if (s.seeds < 2 || dx == 0.0 || !std::isfinite(s.sd)) continue;
    const double dof = static_cast<double>(s.seeds - 1);
    num += dof * (s.sd * s.sd - base_sd * base_sd), den += dof * dx * dx;
  }
  if (!(den > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double grown = std::max(0.0, num) / den * (x - nominal) * (x - nominal);
  return std::sqrt(base_sd * base_sd + grown);
}

namespace {

// How many of the record's samples lie before t_s (its times increase strictly).
std::size_t samples_before(const ForceRecord& rec, double t_s) {
  return static_cast<std::size_t>(std::lower_bound(rec.t_s.begin(), rec.t_s.end(), t_s) - rec.t_s.begin());
}

}  // namespace

double sensor_noise_sd(const ForceRecord& rec, double t_before_s) {
  const std::size_t n = samples_before(rec, t_before_s);
  return n < 8 ? 0.0 : first_difference_noise_sd(std::span(rec.total_N).first(n));
}

QuietStart quiet_start(const ForceRecord& rec, const SummaryOptions& o) {
  QuietStart q;
  if (rec.t_s.size() < 2) return q;
  const auto smooth = centred_moving_average(rec.total_N, smoothing_samples(rec, o));
  q.threshold_N = o.arrival_threshold_N.value_or(o.arrival_peak_fraction * *std::max_element(smooth.begin(), smooth.end()));
  const double first_2_percent = rec.t_s[std::max<std::size_t>(2, rec.t_s.size() / 50) - 1];
  const auto crossing = first_crossing(rec.t_s, smooth, q.threshold_N);
  q.until_s = crossing ? std::max(first_2_percent, crossing->t_s - 0.05) : rec.t_s.back();
  return q;
}

double remove_zero_offset(ForceRecord& rec, double t_before_s) {
  const std::size_t n = samples_before(rec, t_before_s);
  if (n < 8) return 0.0;
  const auto offset_of = [&](const std::vector<double>& x) {
    const auto quiet = std::span(x).first(n);
    const double baseline_N = median(quiet), se = 1.2533 * first_difference_noise_sd(quiet) / std::sqrt(static_cast<double>(n));
    return std::abs(baseline_N) > 5.0 * se ? baseline_N : 0.0;  // 5: a false tare once in ~2 million channels
  };
  const double total = offset_of(rec.total_N);
  for (double& v : rec.total_N) v -= total;
  for (auto& cell : rec.cell_N) {
    const double c = offset_of(cell);
    for (double& v : cell) v -= c;
  }
  return total;
}

namespace {

// Mean and sample standard deviation (n − 1); NaN mean when empty, NaN s.d. below two values.
std::pair<double, double> sample_mean_sd(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  m = v.empty() ? nan : m / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return {m, v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : nan};
}

}  // namespace

FeatureStats feature_stats(const std::vector<std::vector<Feature>>& runs) {
  FeatureStats st;
  if (runs.empty()) return st;
  const std::size_t k = runs.front().size();
  for (std::size_t i = 0; i < k; ++i) {
    st.names.push_back(runs.front()[i].name);
    st.units.push_back(runs.front()[i].unit);
    std::vector<double> v;
    for (const auto& r : runs) {
      if (r.size() != k || r[i].name != st.names.back()) throw std::logic_error("feature_stats: runs with different features");
      if (std::isfinite(r[i].value)) v.push_back(r[i].value);
    }
    const auto [m, sd] = sample_mean_sd(v);
    st.mean.push_back(m);
    st.sd.push_back(sd);
    st.n.push_back(v.size());
  }
  return st;
}

std::vector<double> sensor_sigma(const std::vector<Feature>& obs, const ForceRecord& rec, double noise, const FeatureOptions& o) {
  const double dt = sample_interval(rec);
  const double w = static_cast<double>(smoothing_samples(rec, o.summary));
  const auto value = [&](const char* name) {
    for (const auto& f : obs) {
      if (f.name == name) return f.value;
    }
    return nan;
  };
  const double n_late = dt > 0.0 ? std::max(1.0, o.summary.late_window_s / dt) : 1.0;
  const double n_decay = dt > 0.0 ? std::max(1.0, o.decay_window_s / dt) : 1.0;
  // The slope of the 20 ms mean at the arrival turns force noise into time noise.
  double slope = nan;
  const double ta = value("t_arrival_s");
  if (std::isfinite(ta) && rec.t_s.size() > 2) {
    const auto smooth = centred_moving_average(rec.total_N, static_cast<std::size_t>(w));
    const double a = mean_or_nan(rec.t_s, smooth, ta - 0.5 * o.summary.smoothing_window_s - dt, ta - 0.5 * o.summary.smoothing_window_s);
    const double b = mean_or_nan(rec.t_s, smooth, ta + 0.5 * o.summary.smoothing_window_s - dt, ta + 0.5 * o.summary.smoothing_window_s);
    slope = (b - a) / o.summary.smoothing_window_s;
  }
  std::vector<double> out;
  for (const auto& f : obs) {
    double s = 0.0;
    if (f.name == "F_peak_N") s = noise;
    else if (f.name == "F_peak_20ms_N" || f.name == "F_second_peak_N") s = noise / std::sqrt(w);
    else if (f.name == "F_late_N") s = noise / std::sqrt(n_late);
    else if (f.name == "decay_ratio") s = noise / std::sqrt(n_decay) / std::max(value("F_peak_20ms_N"), 1e-300);
    else if (f.name == "z_action_late_m") {
      const double h = rec.cell_height_m.empty() ? 0.0 : *std::max_element(rec.cell_height_m.begin(), rec.cell_height_m.end());
      s = h * noise / std::sqrt(n_late) / std::max(std::abs(value("F_late_N")), 1e-300);
    }
    else if (f.name == "t_arrival_s" || f.name == "t_rise_s") s = std::isfinite(slope) && slope > 0.0 ? noise / slope : 0.0;
    else if (f.name == "F_fluct_N" && std::isfinite(f.value) && noise > 0.0) {
      // What the noise leaves in √(mean ΔF²/2 − σ_s²) = φ: the sampling noise of the mean over
      // n differences, Var(ΔF²) ≈ 8σ_s²·mean(ΔF_flow²) + 8σ_s⁴ with mean(ΔF_flow²) = 2φ², and the
      // error of σ̂_s² itself, read from the n_q quiet samples by a median absolute deviation of
      // first differences (relative s.d. of σ̂² about √(8/n_q): the MAD's efficiency of 37 %,
      // and neighbouring differences sharing a sample).
      const auto [b, e] = surge_samples(rec, value("t_arrival_s"), decay_window_end_s(value("t_peak_s"), o));
      const double n = static_cast<double>(std::max<std::size_t>(e, b + 2) - b - 1);
      const double n_quiet = static_cast<double>(std::max<std::size_t>(samples_before(rec, value("t_arrival_s") - 0.05), 1));
      const double s2 = noise * noise, phi = f.value;
      const double sd_mean = std::sqrt((16.0 * s2 * phi * phi + 8.0 * s2 * s2) / n) / 2.0;  // of mean(ΔF²)/2
      const double sd_noise = s2 * std::sqrt(8.0 / n_quiet);
      // φ = √X: s.d. sd_X/(2φ), and no more than √sd_X where the noise leaves φ near 0.
      const double sd_x = std::hypot(sd_mean, sd_noise);
      s = std::min(sd_x / (2.0 * phi), std::sqrt(sd_x));
    }
    out.push_back(s);
  }
  return out;
}

namespace {

// Regularised incomplete beta I_x(a, b) by its continued fraction (Lentz's method), the
// standard route to Student's t distribution function.
double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double ln_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - incomplete_beta(b, a, 1.0 - x);
  const double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  d = 1.0 / (std::abs(d) < tiny ? tiny : d);
  double f = d;
  for (int m = 1; m < 300; ++m) {
    for (int step = 0; step < 2; ++step) {
      const double num = step == 0 ? m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m))
                                   : -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
      d = 1.0 + num * d;
      d = 1.0 / (std::abs(d) < tiny ? tiny : d);
      c = 1.0 + num / c;
      c = std::abs(c) < tiny ? tiny : c;
      f *= c * d;
    }
    if (std::abs(c * d - 1.0) < 1e-14) break;
  }
  return std::exp(ln_front) * f / a;
}

// P(|T| ≥ t) for Student's t with nu degrees of freedom.
double t_two_sided_tail(double t, double nu) { return incomplete_beta(0.5 * nu, 0.5, nu / (nu + t * t)); }

}  // namespace

namespace {

// The t with P(|T| ≥ t) = p, Student's t with dof degrees of freedom (bisection; t ≥ start).
double t_two_sided_quantile(double p, double dof, double start) {
  double lo = start, hi = start;
  while (t_two_sided_tail(hi, dof) > p) hi *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (t_two_sided_tail(mid, dof) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double student_t_threshold(double z, double dof) {
  if (!(dof >= 1.0)) return std::numeric_limits<double>::infinity();
  return t_two_sided_quantile(std::erfc(z / std::sqrt(2.0)), dof, z);
}

// Šidák's correction (Z. Šidák 1967, J. Am. Stat. Assoc. 62, 626–633, eq. 2.4): each of m
// independent tests at 1 − (1 − p)^(1/m) keeps the chance that any one passes by chance at p.
double family_wise_t_threshold(double z, int features, double dof) {
  if (!(dof >= 1.0)) return std::numeric_limits<double>::infinity();
  const double p = std::erfc(z / std::sqrt(2.0));
  const double each = features <= 1 ? p : -std::expm1(std::log1p(-p) / static_cast<double>(features));
  return t_two_sided_quantile(each, dof, z);
}

std::vector<FeatureDeviation> compare_features(const std::vector<Feature>& obs, const FeatureStats& ens,
                                               const std::vector<double>& sensor, double threshold) {
  std::vector<FeatureDeviation> out;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    FeatureDeviation d;
    d.name = obs[i].name;
    d.unit = obs[i].unit;
    d.observed = obs[i].value;
    const auto it = std::find(ens.names.begin(), ens.names.end(), d.name);
    if (it == ens.names.end()) continue;
    const std::size_t k = static_cast<std::size_t>(it - ens.names.begin());
    d.predicted = ens.mean[k];
    const double sd = ens.sd[k];
    const double n = static_cast<double>(ens.n[k]);
    if (!std::isfinite(d.observed) || !std::isfinite(d.predicted) || !std::isfinite(sd)) {
      d.sigma = d.z = nan;
      out.push_back(d);
      continue;
    }
    const double s2 = sd * sd * (1.0 + 1.0 / n) + (i < sensor.size() ? sensor[i] * sensor[i] : 0.0);
    d.sigma = std::max({std::sqrt(s2), resolution_floor(d.predicted), obs[i].resolution});
    d.z = (d.observed - d.predicted) / d.sigma;
    d.gates = obs[i].gates;
    d.significant = d.gates && std::abs(d.z) >= student_t_threshold(threshold, n - 1.0);
    out.push_back(d);
  }
  return out;
}

double rmse(std::span<const double> a, std::span<const double> b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n == 0) return nan;
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(n));
}

std::vector<double> mean_series(const std::vector<std::vector<double>>& series, std::optional<std::size_t> leave_out) {
  std::size_t n = std::numeric_limits<std::size_t>::max();
  std::size_t count = 0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (leave_out && *leave_out == k) continue;
    n = std::min(n, series[k].size());
    ++count;
  }
  if (count == 0) return {};
  std::vector<double> m(n, 0.0);
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (leave_out && *leave_out == k) continue;
    for (std::size_t i = 0; i < n; ++i) m[i] += series[k][i] / static_cast<double>(count);
  }
  return m;
}

namespace {

// Each seed's RMSE against the mean of the others.
std::vector<double> leave_one_out_scores(const std::vector<std::vector<double>>& seeds) {
  std::vector<double> r;
  for (std::size_t k = 0; k < seeds.size(); ++k) r.push_back(rmse(seeds[k], mean_series(seeds, k)));
  return r;
}

}  // namespace

double leave_one_out_rmse(const std::vector<std::vector<double>>& seeds) {
  if (seeds.size() < 2) return nan;
  double s = 0.0;
  for (const double r : leave_one_out_scores(seeds)) s += r * r;
  return std::sqrt(s / static_cast<double>(seeds.size()));
}

double leave_one_out_rmse_sd(const std::vector<std::vector<double>>& seeds) {
  if (seeds.size() < 3) return nan;
  return sample_mean_sd(leave_one_out_scores(seeds)).second;
}

double best_time_shift_s(std::span<const double> rec, std::span<const double> model, double dt, double max_shift_s) {
  const int max_k = static_cast<int>(std::round(max_shift_s / dt));
  double best = std::numeric_limits<double>::infinity();
  int best_k = 0;
  const int n = static_cast<int>(std::min(rec.size(), model.size()));
  for (int k = -max_k; k <= max_k; ++k) {
    double s = 0.0;
    int m = 0;
    for (int i = std::max(0, k); i < std::min(n, n + k); ++i) {
      const double e = rec[static_cast<std::size_t>(i)] - model[static_cast<std::size_t>(i - k)];
      s += e * e;
      ++m;
    }
    if (m > n / 2 && s / m < best) best = s / m, best_k = k;
  }
  return best_k * dt;
}

std::vector<ResidualWindow> locate_windows(const std::vector<double>& t, const std::vector<Channel>& channels, double window_s,
                                           double noise, double threshold) {
  std::vector<ResidualWindow> out;
  if (t.empty()) return out;
  for (const auto& ch : channels) {
    const auto mean = mean_series(ch.seeds);
    const std::size_t n = std::min({t.size(), ch.recording.size(), mean.size()});
    const double ns = static_cast<double>(ch.seeds.size());
    for (double from = 0.0; from < t[n - 1]; from += window_s) {
      double sr = 0.0, sr2 = 0.0, sb2 = 0.0;
      std::size_t m = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (!(t[i] > from && t[i] <= from + window_s)) continue;
        const double r = ch.recording[i] - mean[i];
        double v = 0.0;
        for (const auto& s : ch.seeds) v += (s[i] - mean[i]) * (s[i] - mean[i]);
        v = ns > 1 ? v / (ns - 1.0) : 0.0;
        sr += r, sr2 += r * r, sb2 += v * (1.0 + 1.0 / ns) + noise * noise;
        ++m;
      }
      if (m == 0) continue;
      ResidualWindow w;
      w.channel = ch.name;
      w.t_from_s = from;
      w.t_to_s = from + window_s;
      w.mean_residual_N = sr / static_cast<double>(m);
      w.rms_residual_N = std::sqrt(sr2 / static_cast<double>(m));
      w.rms_band_N = std::sqrt(sb2 / static_cast<double>(m));
      w.significant = w.rms_residual_N > threshold * std::max(w.rms_band_N, 1e-12);
      out.push_back(w);
    }
  }
  return out;
}

SignatureFit fit_signature(const std::vector<double>& d, const std::vector<double>& s, double a_min, double a_max, int p) {
  SignatureFit f;
  double ds = 0.0, ss = 0.0, dd = 0.0;
  for (std::size_t i = 0; i < std::min(d.size(), s.size()); ++i) {
    if (!std::isfinite(d[i]) || !std::isfinite(s[i])) continue;
    ds += d[i] * s[i], ss += s[i] * s[i], dd += d[i] * d[i];
  }
  f.chi2_none = dd;
  f.amplitude = ss > 0.0 ? std::clamp(ds / ss, a_min, a_max) : 0.0;
  f.amplitude_sd = ss > 0.0 ? 1.0 / std::sqrt(ss) : std::numeric_limits<double>::infinity();
  f.chi2 = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double r = (i < s.size() && std::isfinite(d[i]) && std::isfinite(s[i])) ? d[i] - f.amplitude * s[i] : nan;
    f.residual_z.push_back(r);
    if (std::isfinite(r)) f.chi2 += r * r;
  }
  f.aic = f.chi2 + 2.0 * p;
  return f;
}

SignatureFit fit_signature_grown(const std::vector<double>& d, const std::vector<double>& s, const std::vector<double>& growth,
                                 const std::vector<char>& penalised, double a_min, double a_max, int p) {
  const std::size_t n = std::min(d.size(), s.size());
  const auto g = [&](std::size_t i) { return i < growth.size() && std::isfinite(growth[i]) ? std::max(0.0, growth[i]) : 0.0; };
  const auto used = [&](std::size_t i) { return std::isfinite(d[i]) && std::isfinite(s[i]); };
  const auto misfit = [&](double a) {
    double q = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!used(i)) continue;
      const double v = 1.0 + g(i) * a * a;
      q += (d[i] - a * s[i]) * (d[i] - a * s[i]) / v + (i < penalised.size() && penalised[i] ? std::log(v) : 0.0);
    }
    return q;
  };
  SignatureFit f = fit_signature(d, s, a_min, a_max, p);
  bool grows = false;
  for (std::size_t i = 0; i < n; ++i) grows = grows || (used(i) && g(i) > 0.0);
  if (!grows || !(a_max > a_min)) return f;
  // Every step's value and the golden section between the best step's neighbours: v_i(a) makes
  // the misfit a ratio of polynomials in a, which need not have one minimum on the whole range.
  constexpr int steps = 400;
  double best_a = a_min, best_q = misfit(a_min);
  for (int k = 1; k <= steps; ++k) {
    const double a = a_min + (a_max - a_min) * k / steps;
    if (const double q = misfit(a); q < best_q) best_a = a, best_q = q;
  }
  const double h = (a_max - a_min) / steps;
  double lo = std::max(a_min, best_a - h), hi = std::min(a_max, best_a + h);
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo), q1 = misfit(x1), q2 = misfit(x2);
  for (int it = 0; it < 60; ++it) {
    if (q1 < q2) hi = x2, x2 = x1, q2 = q1, x1 = hi - r * (hi - lo), q1 = misfit(x1);
    else lo = x1, x1 = x2, q1 = q2, x2 = lo + r * (hi - lo), q2 = misfit(x2);
  }
  const double a = q1 < q2 ? x1 : x2;
  if (std::min(q1, q2) < best_q) best_a = a, best_q = std::min(q1, q2);
  f.amplitude = best_a;
  f.chi2 = best_q;
  double ss = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (i < n && used(i)) {
      const double v = 1.0 + g(i) * best_a * best_a;
      f.residual_z[i] = (d[i] - best_a * s[i]) / std::sqrt(v);
      ss += s[i] * s[i] / v;
    }
  }
  f.amplitude_sd = ss > 0.0 ? 1.0 / std::sqrt(ss) : std::numeric_limits<double>::infinity();
  f.aic = f.chi2 + 2.0 * p;
  return f;
}

std::vector<MisfitSample> interpolated_misfit(std::vector<Evaluation> ev, const MisfitFunction& chi2, int steps) {
  std::sort(ev.begin(), ev.end(), [](const Evaluation& a, const Evaluation& b) { return a.value < b.value; });
  std::vector<MisfitSample> out;
  if (ev.size() == 1) {
    const MisfitValue v = chi2(ev[0]);
    out.push_back({ev[0].value, v.chi2, v.sd});
  }
  for (std::size_t i = 0; i + 1 < ev.size(); ++i) {
    const Evaluation &a = ev[i], &b = ev[i + 1];
    Evaluation at;
    at.feature_means.resize(std::min(a.feature_means.size(), b.feature_means.size()));
    at.series.resize(std::min(a.series.size(), b.series.size()));
    at.feature_sd.resize(std::min(a.feature_sd.size(), b.feature_sd.size()));
    for (int j = i == 0 ? 0 : 1; j <= steps; ++j) {
      const double t = static_cast<double>(j) / steps;
      const auto mix = [t](double x, double y) { return (1.0 - t) * x + t * y; };
      at.value = mix(a.value, b.value);
      for (std::size_t f = 0; f < at.feature_means.size(); ++f) at.feature_means[f] = mix(a.feature_means[f], b.feature_means[f]);
      for (std::size_t q = 0; q < at.series.size(); ++q) at.series[q] = mix(a.series[q], b.series[q]);
      for (std::size_t f = 0; f < at.feature_sd.size(); ++f) at.feature_sd[f] = mix(a.feature_sd[f], b.feature_sd[f]);  // NaN stays NaN
      at.seeds = 1.0 / ((1.0 - t) / a.seeds + t / b.seeds);
      const MisfitValue v = chi2(at);
      out.push_back({at.value, v.chi2, v.sd});
    }
  }
  return out;
}

MisfitMinimum misfit_minimum(const std::vector<MisfitSample>& g, double nu, double bound_lo, double bound_hi) {
  MisfitMinimum r;
  if (g.empty()) return r;
  std::size_t i = 0;
  for (std::size_t k = 1; k < g.size(); ++k) {
    if (g[k].chi2 < g[i].chi2) i = k;
  }
  r.value = g[i].value, r.chi2 = g[i].chi2, r.chi2_sd = g[i].chi2_sd;
  r.at_end = g.size() > 1 && (i == 0 || i + 1 == g.size());
  r.at_low_end = r.at_end && i == 0;
  const double delta = std::max(1.0, g[i].chi2 / std::max(1.0, nu));
  // excess(k) > 0: sample k is outside the interval.
  const auto excess = [&](std::size_t k) { return g[k].chi2 - g[i].chi2 - delta - std::hypot(g[k].chi2_sd, g[i].chi2_sd); };
  // Linear between the last sample inside and the first outside.
  const auto crossing = [&](std::size_t in, std::size_t out) {
    const double e0 = excess(in), e1 = excess(out);
    return g[in].value + (e1 > e0 ? -e0 / (e1 - e0) : 0.0) * (g[out].value - g[in].value);
  };
  std::size_t a = i, b = i;
  while (a > 0 && excess(a - 1) <= 0.0) --a;
  while (b + 1 < g.size() && excess(b + 1) <= 0.0) ++b;
  r.lo = a > 0 ? crossing(a, a - 1) : std::min(bound_lo, g.front().value);
  r.hi = b + 1 < g.size() ? crossing(b, b + 1) : std::max(bound_hi, g.back().value);
  return r;
}

std::optional<double> next_search_value(std::vector<double> xs, const MisfitMinimum& mm, double bound_lo, double bound_hi) {
  const double range = bound_hi - bound_lo;
  const double tol = 0.01 * range, tenth = 0.1 * range;
  constexpr double golden = 0.381966;  // (3 − √5)/2
  std::sort(xs.begin(), xs.end());
  double x = mm.value;
  if (mm.at_end && xs.size() >= 2) {
    // The misfit falls towards an end of what has been run: step outward by the last spacing,
    // and by at least a tenth of the range (two values close together give no direction).
    const double end = mm.at_low_end ? xs.front() : xs.back(), inner = mm.at_low_end ? xs[1] : xs[xs.size() - 2];
    const double step = std::max(std::abs(end - inner), tenth);
    x = std::clamp(end + (mm.at_low_end ? -step : step), bound_lo, bound_hi);
  } else {
    double below = bound_lo, above = bound_hi;
    bool at_run = false, run_below = false, run_above = false;
    for (double p : xs) {
      if (std::abs(p - x) < tol) at_run = true;
      if (p <= x - tol) below = std::max(below, p), run_below = true;
      if (p >= x + tol) above = std::min(above, p), run_above = true;
    }
    // How far the straight lines of the surrogate are trusted on each side of the minimum.
    const double trust_below = std::max(tol, std::min(tenth, 2.0 * (x - mm.lo)));
    const double trust_above = std::max(tol, std::min(tenth, 2.0 * (mm.hi - x)));
    const double gap_below = x - below, gap_above = above - x;
    if (at_run) {
      // Beyond the last run there is no surrogate: a run is needed there only when the interval
      // is open to the bound on that side, and it goes a tenth of the range out.
      const double edge = 1e-12 * range;
      const bool open_below = run_below ? gap_below > trust_below + tol : (mm.lo <= bound_lo + edge && gap_below > tol);
      const bool open_above = run_above ? gap_above > trust_above + tol : (mm.hi >= bound_hi - edge && gap_above > tol);
      if (!open_below && !open_above) return std::nullopt;
      const bool up = open_above && (!open_below || gap_above >= gap_below);
      const double step = up ? (run_above ? golden * gap_above : std::min(tenth, gap_above))
                             : (run_below ? golden * gap_below : std::min(tenth, gap_below));
      x = up ? x + step : x - step;
    } else {
      // Between two runs: trusted when the gap is narrow on the minimum's near side.
      const double gap = above - below;
      const bool near_above = gap_above < gap_below;
      const double trust = near_above ? trust_above : trust_below;
      if (run_below && run_above && gap > trust + tol && std::min(gap_above, gap_below) < golden * gap) {
        x = near_above ? above - golden * gap : below + golden * gap;
      }
    }
  }
  for (double p : xs) {
    if (std::abs(p - x) < tol) return std::nullopt;
  }
  return x;
}

double screening_chi2_sd(double chi2) { return 2.0 * std::sqrt(2.0 * std::max(0.0, chi2)); }

bool chi2_within_noise(double best, double best_sd, double other, double other_sd, double margin) {
  return other - best < std::max(margin, 2.0 * std::hypot(best_sd, other_sd));
}

bool screening_out_of_reach(double chi2, double chi2_best, double n_sd) {
  return chi2 - n_sd * (screening_chi2_sd(chi2) + screening_chi2_sd(chi2_best)) > chi2_best + 9.0;
}

double signature_amplitude_cap(double nominal, double probe, double lo, double hi, bool discrete) {
  if (discrete) return 1.0;
  const double step = probe - nominal;
  if (step == 0.0) return 0.0;
  return std::min(max_signature_extrapolation, ((step > 0 ? hi : lo) - nominal) / step);
}

bool signature_needs_replicate(const std::vector<double>& signature_z, const std::vector<double>& noise_var_z,
                               const std::vector<double>& deviation_z, double cap) {
  double s2 = 0.0, v = 0.0, d2 = 0.0;
  for (std::size_t i = 0; i < std::min({signature_z.size(), noise_var_z.size(), deviation_z.size()}); ++i) {
    if (!std::isfinite(signature_z[i]) || !std::isfinite(noise_var_z[i]) || !std::isfinite(deviation_z[i])) continue;
    s2 += signature_z[i] * signature_z[i], v += noise_var_z[i], d2 += deviation_z[i] * deviation_z[i];
  }
  if (d2 <= 0.0 || v <= 0.0) return false;
  return 9.0 * v >= s2 && cap * cap * s2 >= 0.25 * d2;
}

std::optional<double> reprobe_value(double nominal, double probe, double lo, double hi, double amplitude) {
  const double step = probe - nominal;
  if (step == 0.0) return std::nullopt;
  const double to_bound = ((step > 0 ? hi : lo) - nominal) / step;
  if (to_bound <= max_signature_extrapolation || amplitude < max_signature_extrapolation * (1.0 - 1e-9)) return std::nullopt;
  return nominal + max_signature_extrapolation * step;
}

double history_deviation_z(double rmse_N, double floor_N, double seed_score_sd_N) {
  if (!(seed_score_sd_N > 0.0) || !std::isfinite(seed_score_sd_N) || !std::isfinite(rmse_N) || !std::isfinite(floor_N)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return (rmse_N - floor_N) / seed_score_sd_N;
}

bool is_instant_after_opening(std::string_view feature_name) {
  return feature_name == "t_arrival_s" || feature_name == "t_peak_s" || feature_name == "t_probe_stop_s";
}

bool timing_only_mismatch(bool history_significant, double aligned_history_z, double history_gate, double time_shift_s,
                          const std::vector<FeatureDeviation>& features) {
  if (!history_significant || !std::isfinite(aligned_history_z) || !std::isfinite(history_gate) || aligned_history_z > history_gate ||
      time_shift_s == 0.0) {
    return false;
  }
  int significant_instants = 0;
  for (const auto& d : features) {
    const bool instant = is_instant_after_opening(d.name);
    if (d.significant && !instant) return false;
    if (!instant || !std::isfinite(d.observed) || !std::isfinite(d.predicted)) continue;
    if ((d.observed - d.predicted) / time_shift_s < 0.5) return false;  // against the shift, or less than half of it
    significant_instants += d.significant ? 1 : 0;
  }
  return significant_instants >= 2;
}

std::vector<std::size_t> signature_threshold_features(const std::vector<double>& signature_z, const std::vector<double>& deviation_z,
                                                      const std::vector<char>& scatter_free, double z_threshold) {
  std::vector<std::size_t> crossed;
  for (std::size_t i = 0; i < std::min({signature_z.size(), deviation_z.size(), scatter_free.size()}); ++i) {
    if (!scatter_free[i] || !std::isfinite(signature_z[i]) || !std::isfinite(deviation_z[i])) continue;
    if (std::abs(signature_z[i]) >= z_threshold && std::abs(deviation_z[i]) < z_threshold) crossed.push_back(i);
  }
  return crossed;
}

WindowSeedStats window_seed_stats(const std::vector<std::vector<double>>& seed_window_means) {
  WindowSeedStats out;
  const std::size_t k = seed_window_means.size();
  std::size_t windows = k ? seed_window_means[0].size() : 0;
  for (const auto& s : seed_window_means) windows = std::min(windows, s.size());
  out.var_of_mean.assign(windows, 0.0);
  out.rho.assign(windows, 0.0);
  if (k < 2) return out;
  std::vector<double> mean(windows, 0.0);
  for (const auto& s : seed_window_means) {
    for (std::size_t w = 0; w < windows; ++w) mean[w] += s[w] / static_cast<double>(k);
  }
  for (std::size_t w = 0; w < windows; ++w) {
    double v = 0.0, c = 0.0, v_before = 0.0;
    for (const auto& s : seed_window_means) {
      const double d = s[w] - mean[w];
      v += d * d;
      if (w > 0) c += d * (s[w - 1] - mean[w - 1]), v_before += (s[w - 1] - mean[w - 1]) * (s[w - 1] - mean[w - 1]);
    }
    out.var_of_mean[w] = v / static_cast<double>(k - 1);
    if (w == 0 || k < 4 || !(v > 0.0) || !(v_before > 0.0)) continue;
    out.rho[w] = std::max(0.0, lowered_correlation(c / std::sqrt(v * v_before), k));
  }
  return out;
}

int confirmation_seeds(int signature_seeds, int seeds_screened) { return std::max(signature_seeds + 1, seeds_screened + 1); }

double lowered_correlation(double r, std::size_t k) {
  if (k < 4 || !std::isfinite(r)) return 0.0;
  const double z = std::atanh(std::clamp(std::abs(r), 0.0, 0.999999)) - 1.0 / std::sqrt(static_cast<double>(k) - 3.0);
  return z > 0.0 ? std::copysign(std::min(std::tanh(z), 0.98), r) : 0.0;
}

std::vector<std::vector<double>> feature_seed_correlation(const std::vector<std::vector<double>>& seed_features) {
  std::size_t n = 0;
  for (const auto& s : seed_features) n = std::max(n, s.size());
  std::vector<std::vector<double>> rho(n, std::vector<double>(n, 0.0));
  const auto value = [&](std::size_t s, std::size_t i) { return i < seed_features[s].size() ? seed_features[s][i] : nan; };
  for (std::size_t i = 0; i < n; ++i) {
    rho[i][i] = 1.0;
    for (std::size_t j = 0; j < i; ++j) {
      std::vector<double> a, b;
      for (std::size_t s = 0; s < seed_features.size(); ++s) {
        if (std::isfinite(value(s, i)) && std::isfinite(value(s, j))) a.push_back(value(s, i)), b.push_back(value(s, j));
      }
      if (a.size() < 4) continue;
      const double ma = sample_mean_sd(a).first, mb = sample_mean_sd(b).first;
      double c = 0.0, va = 0.0, vb = 0.0;
      for (std::size_t s = 0; s < a.size(); ++s) c += (a[s] - ma) * (b[s] - mb), va += (a[s] - ma) * (a[s] - ma), vb += (b[s] - mb) * (b[s] - mb);
      if (!(va > 0.0) || !(vb > 0.0)) continue;
      rho[i][j] = rho[j][i] = lowered_correlation(c / std::sqrt(va * vb), a.size());
    }
  }
  return rho;
}

double correlated_noise_variance(const std::vector<double>& linked_sd, const std::vector<std::vector<double>>& rho,
                                 const std::vector<double>& own_variance) {
  double linked = 0.0, own = 0.0;
  for (std::size_t i = 0; i < linked_sd.size(); ++i) {
    for (std::size_t j = 0; j < linked_sd.size(); ++j) {
      const double r = i == j ? 1.0 : i < rho.size() && j < rho[i].size() ? rho[i][j] : 0.0;
      linked += r * linked_sd[i] * linked_sd[j];
    }
  }
  for (const double v : own_variance) own += v;
  return std::max(0.0, linked) + own;
}

double chained_noise_variance(const std::vector<double>& linked_sd, const std::vector<double>& rho, const std::vector<double>& own_variance) {
  double var = 0.0, carried = 0.0;  // carried: Σ_{v<w} ρ_vw·l_v
  for (std::size_t w = 0; w < linked_sd.size(); ++w) {
    const double link = w > 0 && w < rho.size() ? rho[w] : 0.0;
    carried = w > 0 ? link * (carried + linked_sd[w - 1]) : 0.0;
    var += linked_sd[w] * linked_sd[w] + 2.0 * linked_sd[w] * carried;
    if (w < own_variance.size()) var += own_variance[w];
  }
  return var;
}

FitVerdict fit_verdict(const FitVerdictInput& in) {
  FitVerdict v;
  v.history_improved = !in.history_at_floor && in.improvement && *in.improvement >= 0.5 &&
                       (!in.verified || (in.significant_after < in.significant_before && in.newly_significant == 0 &&
                                         (in.significant_after == 0 || *in.improvement >= 0.75)));
  if (v.history_improved) {
    v.explained = true, v.route = FitVerdictRoute::history;
  } else if (in.history_at_floor && in.verified && in.significant_before > 0 && in.significant_after == 0) {
    v.explained = true, v.route = FitVerdictRoute::features;
  }
  return v;
}

}  // namespace rampart::design
