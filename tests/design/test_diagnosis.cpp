#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include <rampart/design/diagnosis.h>

using namespace rampart;

namespace {

// A synthetic flume record: 0 until 0.5 s, a rise to a 10 N peak at 0.6 s, decay to 6 N.
design::RunRecord synthetic(double shift_s = 0.0, double noise = 0.0, unsigned seed = 1) {
  design::RunRecord r;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  r.force.cell_height_m = {0.025, 0.075};
  r.force.cell_N.resize(2);
  for (int i = 1; i <= 2000; ++i) {
    const double t = i * 0.001;
    const double u = t - shift_s;
    double f = 0.0;
    if (u > 0.5 && u <= 0.6) f = 100.0 * (u - 0.5);
    if (u > 0.6) f = 6.0 + 4.0 * std::exp(-(u - 0.6) / 0.1);
    f += noise * n(rng);
    r.force.t_s.push_back(t);
    r.force.total_N.push_back(f);
    r.force.cell_N[0].push_back(0.75 * f);
    r.force.cell_N[1].push_back(0.25 * f);
  }
  r.h_deposit_m = 0.1;
  return r;
}

double value(const std::vector<design::Feature>& f, const char* name) {
  for (const auto& x : f) {
    if (x.name == name) return x.value;
  }
  FAIL("no feature ", name);
  return 0.0;
}

}  // namespace

TEST_CASE("features of a record: arrival, rise, peaks, decay, late force and the cells' shares") {
  design::FeatureOptions o;
  o.summary.arrival_threshold_N = 1.05;
  o.summary.late_window_s = 0.3;
  const auto f = design::extract_features(synthetic(), o);
  CHECK(value(f, "t_arrival_s") == doctest::Approx(0.511));   // first sample above 1.05 N
  CHECK(value(f, "F_peak_N") == doctest::Approx(10.0).epsilon(1e-6));
  CHECK(value(f, "t_peak_s") == doctest::Approx(0.6).epsilon(0.02));
  CHECK(value(f, "t_rise_s") == doctest::Approx(0.6 - 0.511).epsilon(0.1));
  // 20 ms mean over (0.7, 0.9]: 6 + 4·e^(−(t−0.6)/0.1), over the smoothed peak just below 10.
  const double decay = 6.0 + 4.0 * 0.1 / 0.2 * (std::exp(-1.0) - std::exp(-3.0));
  CHECK(value(f, "decay_ratio") == doctest::Approx(decay / value(f, "F_peak_20ms_N")).epsilon(0.01));
  CHECK(value(f, "F_late_N") == doctest::Approx(6.0).epsilon(1e-3));
  // 3/4 of the load at 0.025 m, 1/4 at 0.075 m.
  CHECK(value(f, "z_action_late_m") == doctest::Approx(0.75 * 0.025 + 0.25 * 0.075));
  CHECK(value(f, "h_deposit_m") == doctest::Approx(0.1));
  CHECK(std::isnan(value(f, "v_probe_mps")));  // no probe
  CHECK(std::isnan(value(f, "v_probe_rise_mps")));
  CHECK(std::isnan(value(f, "h_probe_late_m")));
  CHECK(std::isnan(value(f, "t_probe_stop_s")));
}

TEST_CASE("the surge's fluctuation: the load's flicker from arrival to the end of the decay window, the sensor noise taken out") {
  // The synthetic record with a white flicker of 0.3 N (s.d.) from 0.5 s to 1.0 s (the surge:
  // arrival 0.511 s to t_peak + 0.1 + 0.2 s) and white sensor noise of 0.2 N throughout.
  auto r = synthetic(0.0, 0.2, 7);
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 0.3);
  for (std::size_t i = 0; i < r.force.t_s.size(); ++i) {
    if (r.force.t_s[i] > 0.5 && r.force.t_s[i] <= 1.0) r.force.total_N[i] += n(rng);
  }
  design::FeatureOptions o;
  o.summary.arrival_threshold_N = 1.05;
  o.summary.late_window_s = 0.3;
  const double raw = value(design::extract_features(r, o), "F_fluct_N");
  CHECK(raw == doctest::Approx(std::hypot(0.3, 0.2)).epsilon(0.08));  // the noise still in
  o.sensor_noise_sd_N = design::sensor_noise_sd(r.force, 0.45);
  CHECK(o.sensor_noise_sd_N == doctest::Approx(0.2).epsilon(0.1));
  const auto f = design::extract_features(r, o);
  const double fluct = value(f, "F_fluct_N");
  CHECK(fluct == doctest::Approx(0.3).epsilon(0.1));
  CHECK(fluct < raw);
  // Its sensor σ: what the correction leaves, a few hundredths here (400 differences, 0.2 N noise).
  const auto sens = design::sensor_sigma(f, r.force, o.sensor_noise_sd_N, o);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i].name != "F_fluct_N") continue;
    CHECK(sens[i] > 0.005);
    CHECK(sens[i] < 0.05);
  }
  // A run carries no noise and takes none out: the smooth record alone flickers only by its
  // ramp (0.1 N a sample over 89 of ~400 differences). No arrival: no value.
  auto o_run = o;
  o_run.sensor_noise_sd_N = 0.0;
  CHECK(value(design::extract_features(synthetic(), o_run), "F_fluct_N") == doctest::Approx(0.1 * std::sqrt(89.0 / 389.0 / 2.0)).epsilon(0.1));
  design::RunRecord quiet = synthetic();
  for (double& x : quiet.force.total_N) x = 0.0;
  CHECK(std::isnan(value(design::extract_features(quiet, o_run), "F_fluct_N")));
}

TEST_CASE("probe features: the deposit's thickness at the probe over the late window and the time the flow stops there") {
  auto r = synthetic();
  design::ProbeRecord p;
  p.name = "upstream";
  // 10 ms samples to 2 s: grains from 0.5 s, top speed 2 m/s at 0.6 s, slowing linearly to 0 at
  // 1.1 s, then at rest 0.05 m deep; a lone fast grain at 0.5 s is not the top (fewer than 5).
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.01 * i;
    p.t_s.push_back(t);
    p.n_particles.push_back(t < 0.5 ? 0.0 : t < 0.55 ? 1.0 : 50.0);
    p.v_mps.push_back(t < 0.5 ? 0.0 : t < 0.55 ? 5.0 : t <= 0.6 ? 2.0 : std::max(0.0, 2.0 * (1.1 - t) / 0.5));
    p.h_flow_m.push_back(t < 0.5 ? 0.0 : t < 1.1 ? 0.03 : 0.05);
    p.mass_kg.push_back(0.0);
  }
  r.probes.push_back(p);
  design::FeatureOptions o;
  o.summary.late_window_s = 0.3;
  o.grain_diameter_m = 0.005;
  auto f = design::extract_features(r, o);
  CHECK(value(f, "h_probe_late_m") == doctest::Approx(0.05));
  // The speed while the surge rises, from the arrival (0.511 s) to the peak's centroid: the
  // samples from 0.55 s at 2 m/s, and after 0.6 s slowing; the lone grain at 5 m/s is not read.
  const double ta = value(f, "t_arrival_s"), tp = value(f, "t_peak_s");
  REQUIRE(tp > 0.59);
  REQUIRE(tp < 0.62);
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.t_s.size(); ++i) {
    if (p.t_s[i] >= 0.55 && p.t_s[i] >= ta && p.t_s[i] <= tp) sum += p.v_mps[i], ++n;
  }
  REQUIRE(n >= 6);
  CHECK(value(f, "v_probe_rise_mps") == doctest::Approx(sum / n));
  CHECK(value(f, "v_probe_rise_mps") > 1.9);
  CHECK(value(f, "v_probe_rise_mps") <= 2.0);
  // Read off grains and 10 ms samples: never finer than d/√12 and Δt/√12.
  const auto resolution = [&](const char* name) {
    for (const auto& x : f) {
      if (x.name == name) return x.resolution;
    }
    return -1.0;
  };
  CHECK(resolution("h_probe_late_m") == doctest::Approx(0.005 / std::sqrt(12.0)));
  CHECK(resolution("t_probe_stop_s") == doctest::Approx(0.01 / std::sqrt(12.0)));
  CHECK(resolution("F_late_N") == 0.0);
  // A band without scatter (the box empty at the end in every seed) weighs a deposit there at
  // that resolution, not at 10¹⁰σ.
  design::FeatureStats empty;
  empty.names = {"h_probe_late_m"};
  empty.units = {"m"};
  empty.mean = {0.0};
  empty.sd = {0.0};
  empty.n = {5};
  std::vector<design::Feature> one;
  for (const auto& x : f) {
    if (x.name == "h_probe_late_m") one.push_back(x);
  }
  const auto dev = design::compare_features(one, empty, {0.0}, 3.0);
  REQUIRE(dev.size() == 1);
  CHECK(dev[0].z == doctest::Approx(0.05 / (0.005 / std::sqrt(12.0))));
  // 10 % of 2 m/s is reached at 1.1 − 0.05 = 1.05 s, between the samples at 1.05 and 1.06.
  CHECK(value(f, "t_probe_stop_s") == doctest::Approx(1.05).epsilon(1e-6));
  // A flow that leaves the box: the first sample with fewer than 5 grains.
  for (std::size_t i = 0; i < p.t_s.size(); ++i) {
    if (p.t_s[i] > 0.805) r.probes[0].n_particles[i] = 2.0;
  }
  f = design::extract_features(r, o);
  CHECK(value(f, "t_probe_stop_s") == doctest::Approx(0.81));
  // Still moving at the end: no stop.
  for (std::size_t i = 0; i < p.t_s.size(); ++i) r.probes[0].n_particles[i] = 50.0, r.probes[0].v_mps[i] = 1.0 + 0.001 * static_cast<double>(i);
  CHECK(std::isnan(value(design::extract_features(r, o), "t_probe_stop_s")));
}

TEST_CASE("resampling to a coarser load cell: window means on the grid from t = 0") {
  const auto r = synthetic();
  const auto c = design::resample_force(r.force, 0.004);
  REQUIRE(c.t_s.size() == 500);
  CHECK(c.t_s[0] == doctest::Approx(0.004));
  // Samples 0.001…0.004 belong to the first window (0, 0.004]; 0.401…0.404 to window 100.
  double m = 0.0;
  for (int i = 0; i < 4; ++i) m += r.force.total_N[static_cast<std::size_t>(400 + i)];
  CHECK(c.t_s[100] == doctest::Approx(0.404));
  CHECK(c.total_N[100] == doctest::Approx(m / 4.0).epsilon(1e-9));
  CHECK(c.cell_N[0][100] == doctest::Approx(0.75 * m / 4.0).epsilon(1e-9));
  // A finer interval leaves the record as it is.
  CHECK(design::resample_force(r.force, 0.0005).t_s.size() == 2000);
}

TEST_CASE("resampling a jittered clock: every window is kept, an empty one interpolated at its end") {
  // A 1 ms logger whose stamps wander by ±0.2 ms, put on a 1.003 ms grid (its median step):
  // some windows hold two samples and the next none.
  design::ForceRecord f;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-0.0002, 0.0002);
  for (int i = 1; i <= 1000; ++i) {
    f.t_s.push_back(0.001 * i + jitter(rng));
    f.total_N.push_back(2.0 * f.t_s.back());  // a ramp: interpolation is exact on it
  }
  f.cell_N = {f.total_N};
  const double w = 0.001003;
  const auto c = design::resample_force(f, w);
  const long first = static_cast<long>(std::ceil(f.t_s.front() / w - 1e-9)) - 1, last = static_cast<long>(std::ceil(f.t_s.back() / w - 1e-9)) - 1;
  REQUIRE(c.t_s.size() == static_cast<std::size_t>(last - first + 1));
  for (std::size_t k = 1; k < c.t_s.size(); ++k) CHECK(c.t_s[k] - c.t_s[k - 1] == doctest::Approx(w));
  // Each value lies within the window's span of the ramp (a mean of its samples, or the ramp at its end).
  for (std::size_t k = 0; k < c.t_s.size(); ++k) {
    CHECK(c.total_N[k] <= 2.0 * c.t_s[k] + 1e-9);
    CHECK(c.total_N[k] >= 2.0 * (c.t_s[k] - w) - 1e-9);
  }
  CHECK(c.cell_N[0] == c.total_N);
}

TEST_CASE("sensor noise from the quiet part of a record") {
  const auto r = synthetic(0.0, 0.05, 7);
  CHECK(design::sensor_noise_sd(r.force, 0.45) == doctest::Approx(0.05).epsilon(0.12));
  CHECK(design::sensor_noise_sd(r.force, 0.005) == 0.0);  // fewer than 8 samples
}

TEST_CASE("Student's t threshold: the band from a few seeds is itself uncertain") {
  // Two-sided 5 % (z = 1.96) with 10 degrees of freedom: t = 2.228 (any t table).
  CHECK(design::student_t_threshold(1.959964, 10.0) == doctest::Approx(2.228).epsilon(1e-3));
  CHECK(design::student_t_threshold(3.0, 1e6) == doctest::Approx(3.0).epsilon(1e-3));
  const double t4 = design::student_t_threshold(3.0, 4.0);
  CHECK(t4 > 6.0);
  CHECK(t4 < 7.2);
}

TEST_CASE("the family-wise gate: the largest of m deviations passes it by chance as one passes the plain gate") {
  // One feature: the plain gate.
  CHECK(design::family_wise_t_threshold(3.0, 1, 14.0) == doctest::Approx(design::student_t_threshold(3.0, 14.0)).epsilon(1e-12));
  // 20 tests at a family-wise 5 %: each at 1 − 0.95^(1/20) = 0.0025614 (Šidák), z = 3.016 (normal law).
  CHECK(design::family_wise_t_threshold(1.959964, 20, 1e7) == doctest::Approx(3.016).epsilon(1e-3));
  // 5 tests, family-wise 1 − 0.99^5 (z = 1.96851): each at 1 %, t_10 = 3.169 (any t table).
  CHECK(design::family_wise_t_threshold(1.968505, 5, 10.0) == doctest::Approx(3.169).epsilon(1e-3));
  // More features or fewer seeds ask more.
  CHECK(design::family_wise_t_threshold(3.0, 16, 14.0) > design::family_wise_t_threshold(3.0, 8, 14.0));
  CHECK(design::family_wise_t_threshold(3.0, 16, 4.0) > design::family_wise_t_threshold(3.0, 16, 14.0));
  CHECK(std::isinf(design::family_wise_t_threshold(3.0, 16, 0.0)));
}

TEST_CASE("comparing a recording with an ensemble: z in units of the combined scatter") {
  design::FeatureStats st;
  st.names = {"F_late_N", "h_deposit_m"};
  st.units = {"N", "m"};
  st.mean = {7.7, 0.17};
  st.sd = {0.16, 0.002};
  st.n = {101, 101};
  const std::vector<design::Feature> obs{{"F_late_N", "N", 7.8}, {"h_deposit_m", "m", 0.11}};
  const auto d = design::compare_features(obs, st, {0.01, 0.0});
  REQUIRE(d.size() == 2);
  const double s0 = std::sqrt(0.16 * 0.16 * (1.0 + 1.0 / 101.0) + 0.01 * 0.01);
  CHECK(d[0].sigma == doctest::Approx(s0));
  CHECK(d[0].z == doctest::Approx(0.1 / s0));
  CHECK_FALSE(d[0].significant);
  CHECK(d[1].z == doctest::Approx(-0.06 / (0.002 * std::sqrt(1.0 + 1.0 / 101.0))));
  CHECK(d[1].significant);
  // A feature that does not gate keeps its z but is never significant.
  const std::vector<design::Feature> extreme{{"F_late_N", "N", 9.0, false}, {"h_deposit_m", "m", 0.11}};
  const auto e = design::compare_features(extreme, st, {0.01, 0.0});
  CHECK(e[0].z > 7.0);
  CHECK_FALSE(e[0].gates);
  CHECK_FALSE(e[0].significant);
  CHECK(e[1].significant);
}

TEST_CASE("the one-sample peak is compared but does not gate; the 20 ms peak does") {
  const auto rec = synthetic();
  const auto f = design::extract_features(rec, {});
  for (const auto& x : f) {
    if (x.name == "F_peak_N") CHECK_FALSE(x.gates);
    if (x.name == "F_peak_20ms_N") CHECK(x.gates);
  }
}

TEST_CASE("RMSE floor, time shift, residual windows and the signature fit") {
  std::vector<std::vector<double>> seeds;
  for (unsigned k = 1; k <= 5; ++k) seeds.push_back(synthetic(0.0, 0.1, k).force.total_N);
  // One seed against the mean of four others with independent noise σ: √(σ² + σ²/4).
  CHECK(design::leave_one_out_rmse(seeds) == doctest::Approx(0.1 * std::sqrt(1.25)).epsilon(0.05));
  // Their spread: levels 0, 1, 2 score 1.5, 0 and 1.5 against the others' means; s.d. √0.75.
  const std::vector<std::vector<double>> levels{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {2.0, 2.0, 2.0}};
  CHECK(design::leave_one_out_rmse_sd(levels) == doctest::Approx(std::sqrt(0.75)));
  CHECK(std::isnan(design::leave_one_out_rmse_sd({levels[0], levels[1]})));
  const auto late = synthetic(0.012).force.total_N;
  const auto mean = design::mean_series(seeds);
  CHECK(design::best_time_shift_s(late, mean, 0.001, 0.1) == doctest::Approx(0.012));

  // A recording 1 N lower after 1.5 s: only those windows leave the band, in the right direction.
  auto rec = synthetic(0.0, 0.1, 99).force.total_N;
  for (std::size_t i = 1500; i < rec.size(); ++i) rec[i] -= 1.0;
  const auto t = synthetic().force.t_s;
  const auto w = design::locate_windows(t, {{"total", rec, seeds}}, 0.1, 0.1, 2.0);
  int flagged = 0;
  for (const auto& x : w) {
    if (x.significant) {
      ++flagged;
      CHECK(x.t_from_s >= 1.49);
      CHECK(x.mean_residual_N < -0.8);
    }
  }
  CHECK(flagged == 5);

  // Δ = 2·S plus nothing: amplitude 2; clamped at the bound 1.5 it leaves a residual.
  const std::vector<double> S{1.0, -2.0, 0.5};
  const std::vector<double> D{2.0, -4.0, 1.0};
  const auto f = design::fit_signature(D, S, 0.0, 10.0);
  CHECK(f.amplitude == doctest::Approx(2.0));
  CHECK(f.chi2 == doctest::Approx(0.0));
  CHECK(f.chi2_none == doctest::Approx(21.0));
  CHECK(f.aic == doctest::Approx(2.0));
  const auto g = design::fit_signature(D, S, 0.0, 1.5);
  CHECK(g.amplitude == 1.5);
  CHECK(g.chi2 == doctest::Approx(0.25 * 5.25));
}

TEST_CASE("a signature fitted with the probe's own scatter: the grown band weighs the residual, its log term keeps it honest") {
  const std::vector<double> S{1.0, -2.0, 0.5};
  const std::vector<double> D{2.5, -4.0, 1.0};
  const std::vector<char> all{1, 1, 1};
  // No growth: the plain fit, to the digit.
  const auto plain = design::fit_signature(D, S, 0.0, 10.0);
  const auto same = design::fit_signature_grown(D, S, {0.0, 0.0, 0.0}, all, 0.0, 10.0);
  CHECK(same.amplitude == plain.amplitude);
  CHECK(same.chi2 == plain.chi2);
  // The second feature is the probe's chaotic one (variance ×4 at the probe): the recording's
  // −5σ there costs less, and the misfit is the likelihood's, minimised over the range.
  const std::vector<double> d{2.0, -5.0}, s{2.0, 0.0}, growth{0.0, 3.0};
  const auto q = [&](double a, bool log_term) {
    const double v = 1.0 + 3.0 * a * a;
    return (2.0 - 2.0 * a) * (2.0 - 2.0 * a) + 25.0 / v + (log_term ? std::log(v) : 0.0);
  };
  const auto brute_minimum = [&](bool log_term) {
    std::pair<double, double> best{0.0, q(0.0, log_term)};
    for (int k = 1; k <= 100000; ++k) {
      const double a = 1.5 * k / 100000.0;
      if (q(a, log_term) < best.second) best = {a, q(a, log_term)};
    }
    return best;
  };
  const auto [brute_a, brute] = brute_minimum(true);
  const auto f = design::fit_signature_grown(d, s, growth, {1, 1}, 0.0, 1.5);
  CHECK(f.amplitude == doctest::Approx(brute_a).epsilon(1e-4));
  CHECK(f.chi2 == doctest::Approx(brute).epsilon(1e-9));
  CHECK(f.chi2 < design::fit_signature(d, s, 0.0, 1.5).chi2);  // 25 at a = 1 in the nominal band
  CHECK(f.aic == doctest::Approx(f.chi2 + 2.0));
  CHECK(f.residual_z[1] == doctest::Approx(-5.0 / std::sqrt(1.0 + 3.0 * f.amplitude * f.amplitude)));
  // Without the log term the wider band pays more: the amplitude runs further.
  const auto free_band = design::fit_signature_grown(d, s, growth, {1, 0}, 0.0, 1.5);
  const auto [free_a, free_chi2] = brute_minimum(false);
  CHECK(free_band.amplitude == doctest::Approx(free_a).epsilon(1e-4));
  CHECK(free_band.chi2 == doctest::Approx(free_chi2).epsilon(1e-9));
  CHECK(free_band.amplitude > f.amplitude + 0.01);
  CHECK(f.chi2 > free_band.chi2);
}

TEST_CASE("the fit's surrogate: features linear between evaluations, the minimum where they meet the recording") {
  // One feature saturating with the parameter, f(x) = 1 − exp(−x/0.2), σ = 0.01, recorded at
  // x = 0.5; evaluated at 0, 0.5, 0.72 and 1.0, as peer-02's side-wall friction fit was.
  const auto f = [](double x) { return 1.0 - std::exp(-x / 0.2); };
  const double observed = f(0.5), sd = 0.01;
  const design::MisfitFunction chi2 = [&](const design::Evaluation& at) {
    const auto& m = at.feature_means;
    return (m[0] - observed) * (m[0] - observed) / (sd * sd);
  };
  std::vector<design::Evaluation> ev;
  for (double x : {1.0, 0.0, 0.72, 0.5}) ev.push_back({x, {f(x)}, {}, 2.0});  // any order
  const auto g = design::interpolated_misfit(ev, chi2, 64);
  REQUIRE(g.size() == 3 * 64 + 1);
  CHECK(g.front().value == doctest::Approx(0.0));
  CHECK(g.back().value == doctest::Approx(1.0));
  const auto m = design::misfit_minimum(g, 10.0, 0.0, 1.5);
  CHECK(m.value == doctest::Approx(0.5));
  CHECK(m.chi2 == doctest::Approx(0.0).epsilon(1e-9));
  CHECK_FALSE(m.at_end);
  CHECK(m.lo < 0.5);
  CHECK(m.hi > 0.5);
  CHECK(m.hi - m.lo < 0.1);

  // Linear features: χ² = A·(x − x0)² exactly between the evaluations (a feature of slope 2
  // and σ = 0.1: A = 400, so Δχ² = 1 at x0 ± 0.05); the minimum between two evaluations.
  const design::MisfitFunction lin = [](const design::Evaluation& at) {
    const auto& m2 = at.feature_means;
    return (m2[0] - 2.0 * 0.3) * (m2[0] - 2.0 * 0.3) / 0.01;
  };
  const auto g2 = design::interpolated_misfit({{0.0, {0.0}, {}, 5.0}, {1.0, {2.0}, {}, 2.0}}, lin, 1000);
  const auto m2 = design::misfit_minimum(g2, 1.0, 0.0, 1.0);
  CHECK(m2.value == doctest::Approx(0.3).epsilon(1e-3));
  CHECK(m2.lo == doctest::Approx(0.25).epsilon(1e-3));
  CHECK(m2.hi == doctest::Approx(0.35).epsilon(1e-3));
  // χ²_min/ν above 1 widens the level: the interval scales with √(χ²_min/ν) when χ²_min > ν.
  const design::MisfitFunction offset = [&](const design::Evaluation& at) {
    return 40.0 + lin(at).chi2;
  };
  const auto m3 = design::misfit_minimum(design::interpolated_misfit({{0.0, {0.0}, {}, 5.0}, {1.0, {2.0}, {}, 2.0}}, offset, 1000), 10.0,
                                         0.0, 1.0);
  CHECK(m3.hi - m3.lo == doctest::Approx(0.2).epsilon(1e-2));

  // The misfit still falling at the last value run: at_end, the interval open to the bound.
  const auto m4 = design::misfit_minimum(design::interpolated_misfit({{0.0, {0.0}, {}, 5.0}, {0.2, {0.4}, {}, 2.0}}, lin, 100), 1.0, 0.0,
                                         1.5);
  CHECK(m4.at_end);
  CHECK_FALSE(m4.at_low_end);
  CHECK(m4.value == doctest::Approx(0.2));
  CHECK(m4.hi == doctest::Approx(1.5));
  // The values' own noise: the linear misfit with an s.d. of 3 at every sample. A value is outside
  // only beyond Δχ² = 1 plus √(3² + 3²): 400·(x − 0.3)² ≤ 1 + 3√2 gives 0.3 ± 0.1151.
  const design::MisfitFunction noisy = [&](const design::Evaluation& at) {
    return design::MisfitValue{lin(at).chi2, 3.0};
  };
  const auto m6 = design::misfit_minimum(design::interpolated_misfit({{0.0, {0.0}, {}, 5.0}, {1.0, {2.0}, {}, 2.0}}, noisy, 1000), 1.0,
                                         0.0, 1.0);
  CHECK(m6.value == doctest::Approx(0.3).epsilon(1e-3));
  CHECK(m6.chi2_sd == 3.0);
  CHECK(m6.lo == doctest::Approx(0.3 - std::sqrt((1.0 + 3.0 * std::sqrt(2.0)) / 400.0)).epsilon(1e-3));
  CHECK(m6.hi == doctest::Approx(0.3 + std::sqrt((1.0 + 3.0 * std::sqrt(2.0)) / 400.0)).epsilon(1e-3));
  // Noise that reaches the last value run opens the interval to the bound on that side.
  const auto m7 = design::misfit_minimum(design::interpolated_misfit({{0.0, {0.0}, {}, 5.0}, {0.4, {0.8}, {}, 2.0}}, noisy, 1000), 1.0,
                                         0.0, 1.5);
  CHECK_FALSE(m7.at_end);
  CHECK(m7.hi == doctest::Approx(1.5));
  CHECK(m7.lo < 0.2);
  // The seed count is interpolated as 1/k: halfway between 5 and 2 seeds, k = 1/(0.5/5 + 0.5/2).
  double seen_k = 0.0;
  const design::MisfitFunction seeds = [&](const design::Evaluation& at) {
    if (std::abs(at.feature_means[0] - 1.0) < 1e-12) seen_k = at.seeds;
    return 0.0;
  };
  design::interpolated_misfit({{0.0, {0.0}, {}, 5.0}, {1.0, {2.0}, {}, 2.0}}, seeds, 2);
  CHECK(seen_k == doctest::Approx(1.0 / (0.5 / 5.0 + 0.5 / 2.0)));
  // The features' scatter is interpolated like their means where both neighbours give it; a
  // scatter unknown on one side (NaN) stays unknown, and none given on one side gives none.
  std::vector<double> seen_sd, seen_value;
  const design::MisfitFunction scatter = [&](const design::Evaluation& at) {
    if (std::abs(at.feature_means[0] - 1.0) < 1e-12) seen_sd = at.feature_sd, seen_value = {at.value};
    return 0.0;
  };
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  design::interpolated_misfit({{0.0, {0.0, 0.0}, {}, 5.0, {0.0, unknown}}, {1.0, {2.0, 0.0}, {}, 2.0, {0.4, 1.0}}}, scatter, 2);
  REQUIRE(seen_sd.size() == 2);
  CHECK(seen_value[0] == doctest::Approx(0.5));
  CHECK(seen_sd[0] == doctest::Approx(0.2));
  CHECK(std::isnan(seen_sd[1]));
  design::interpolated_misfit({{0.0, {0.0}, {}, 5.0}, {1.0, {2.0}, {}, 2.0, {0.4}}}, scatter, 2);
  CHECK(seen_sd.empty());
}

TEST_CASE("chi2_within_noise: a gap inside 2 s.d. of the difference, or inside the margin, is a tie") {
  // A LIGGGHTS cohesion recording: particle friction's two seeds scored 48.5 ± 15.1, cohesion's
  // 76.9 ± 10.0; the gap of 28.4 lies inside 2·√(15.1² + 10²) = 36.2 (with four seeds each:
  // cohesion 45.5, particle friction 129.8).
  CHECK(design::chi2_within_noise(48.5, 15.1, 76.9, 10.0, 0.0));
  CHECK_FALSE(design::chi2_within_noise(48.5, 5.0, 76.9, 6.0, 0.0));  // 2·7.8 = 15.6 < 28.4
  CHECK(design::chi2_within_noise(48.5, 1.0, 56.0, 1.0, 9.0));        // inside the margin
  CHECK_FALSE(design::chi2_within_noise(48.5, 1.0, 58.0, 1.0, 9.0));
  CHECK(design::chi2_within_noise(48.5, 0.0, 40.0, 0.0, 0.0));        // below the best: a tie too
}

TEST_CASE("signature_needs_replicate: a weak signature is measured again only where it could matter") {
  // flume-A, LIGGGHTS basal friction 0.6: the one-seed signature of basal friction 0.6 (13
  // features, Σs² = 63) against a noise of about 1.8 σ² a feature (9·Σv ≈ 211 ≥ 63), a recording
  // with Σd² = 59 (its probe velocity −5.1σ, second peak −4.2σ): weak, and relevant at its cap 1.5.
  const std::vector<double> basal{1.4, -2.8, -0.6, 1.1, -2.2, 0.0, 2.9, 1.3, 1.0, 3.0, 0.0, -5.1, 0.2};
  const std::vector<double> noise(13, 1.8);
  const std::vector<double> d{1.6, 0.0, -2.6, -1.9, 0.4, 0.5, -4.2, -0.6, 0.3, 1.4, 0.0, -5.1, 0.8};
  CHECK(design::signature_needs_replicate(basal, noise, d, 1.5));
  // The same signature beside a side-wall recording 35σ off on the deposit: irrelevant.
  std::vector<double> sidewall = d;
  sidewall[9] = -35.0;
  CHECK_FALSE(design::signature_needs_replicate(basal, noise, sidewall, 1.5));
  // A strong signature (rolling resistance 0.25: Σs² ≈ 3950) is measured well enough by one seed;
  // the boundary is 3σ of the noise: Σs² = 9·Σv.
  const std::vector<double> rolling{14.2, 4.3, -10.9, -9.2, 7.4, 4.8, -13.3, -12.3, -21.3, -43.6, -1.2, -27.5, -2.8};
  CHECK_FALSE(design::signature_needs_replicate(rolling, noise, d, 1.5));
  const std::vector<double> one_feature{3.0}, unit_noise{1.0}, small_d{1.0};
  CHECK(design::signature_needs_replicate(one_feature, unit_noise, small_d, 1.0));
  CHECK_FALSE(design::signature_needs_replicate({3.01}, unit_noise, small_d, 1.0));
  // Features without a value do not count; no deviation, nothing to measure for.
  std::vector<double> gap = basal;
  gap[11] = std::nan("");
  CHECK(design::signature_needs_replicate(gap, noise, d, 1.5));
  CHECK_FALSE(design::signature_needs_replicate(basal, noise, std::vector<double>(13, 0.0), 1.5));
}

TEST_CASE("history_deviation_z: the force history's RMSE in s.d.s of the model's own seeds' scores above the floor") {
  // The LIGGGHTS particle-friction-0.25 recording: 0.739 N against a floor of 0.500 N, the five
  // seeds' scores scattering by 0.0336 N: 7.1 s.d., beyond the 6.62 gate of five seeds.
  CHECK(design::history_deviation_z(0.739, 0.500, 0.0336) == doctest::Approx(7.113).epsilon(0.001));
  // peer-control sat below its floor: negative, no mismatch on the high-side gate.
  CHECK(design::history_deviation_z(0.455, 0.482, 0.05) < 0.0);
  // Unknown scatter (fewer than three seeds) or none: no verdict from the history.
  CHECK(std::isnan(design::history_deviation_z(0.739, 0.5, std::nan(""))));
  CHECK(std::isnan(design::history_deviation_z(0.739, 0.5, 0.0)));
  // With real seeds: three records identical but for one offset seed; a recording far off.
  std::vector<std::vector<double>> seeds{{1.0, 2.0, 3.0}, {1.1, 2.1, 3.1}, {0.9, 1.9, 2.9}, {1.0, 2.2, 3.0}};
  const double floor = design::leave_one_out_rmse(seeds), sd = design::leave_one_out_rmse_sd(seeds);
  const std::vector<double> rec{2.0, 3.0, 4.0};
  const double z = design::history_deviation_z(design::rmse(rec, design::mean_series(seeds)), floor, sd);
  CHECK(z > design::student_t_threshold(3.0, 3.0));
  CHECK(design::history_deviation_z(design::rmse(seeds[0], design::mean_series(seeds)), floor, sd) < 3.0);
}

TEST_CASE("signature_threshold_features: a probe that crossed a threshold the recording did not") {
  // flume-A, basal friction at 0.2 against a LIGGGHTS recording of 0.3: the retained mass (index
  // 2 here, without seed scatter at the scenario's value) −83.7σ in the signature, 0 in the
  // recording; the probe velocity moves in both, but it scatters, so it is no threshold.
  const std::vector<double> signature{-3.8, 15.9, -83.7}, recording{-2.9, 5.3, 0.0};
  const std::vector<char> scatter_free{0, 0, 1};
  CHECK(design::signature_threshold_features(signature, recording, scatter_free, 3.0) == std::vector<std::size_t>{2});
  // The recording crossed it too (restitution 0.8: grains over the barrier, −6.2σ): nothing to
  // probe between.
  CHECK(design::signature_threshold_features(signature, {-2.9, 5.3, -6.2}, scatter_free, 3.0).empty());
  // The probe did not cross it, or the feature scatters, or a value is missing.
  CHECK(design::signature_threshold_features({-3.8, 15.9, -2.0}, recording, scatter_free, 3.0).empty());
  CHECK(design::signature_threshold_features(signature, recording, {0, 0, 0}, 3.0).empty());
  CHECK(design::signature_threshold_features({-3.8, 15.9, std::nan("")}, recording, scatter_free, 3.0).empty());
}

TEST_CASE("fit_verdict: the history decides where it had a misfit to remove, the features where it was at its floor") {
  using design::FitVerdictRoute;
  // A LIGGGHTS recording of peer-02's kind: 1.56 N before against a 0.5 N floor, 106 % removed,
  // three features outside the band before and none after.
  auto v = design::fit_verdict({1.06, false, 3, 0, true});
  CHECK(v.explained);
  CHECK(v.route == FitVerdictRoute::history);
  CHECK(v.history_improved);
  // Half removed is enough where every feature is back, three quarters where some stay outside;
  // never with as many outside as before.
  CHECK(design::fit_verdict({0.5, false, 2, 0, true}).explained);
  CHECK_FALSE(design::fit_verdict({0.56, false, 3, 2, true}).explained);
  CHECK(design::fit_verdict({0.75, false, 2, 1, true}).explained);
  CHECK_FALSE(design::fit_verdict({0.49, false, 2, 0, true}).explained);
  CHECK_FALSE(design::fit_verdict({0.9, false, 2, 2, true}).explained);
  // Fewer outside, but one pushed out that was inside before: contradicted.
  CHECK_FALSE(design::fit_verdict({0.9, false, 4, 3, true, 1}).explained);
  CHECK(design::fit_verdict({0.9, false, 4, 3, true, 0}).explained);
  // A history above its floor that the fit did not improve: every feature back is not enough.
  v = design::fit_verdict({0.1, false, 2, 0, true});
  CHECK_FALSE(v.explained);
  CHECK(v.route == FitVerdictRoute::none);
  // At the floor (basal friction 0.55: 0.480 N before against 0.478 N, "1122 %" removed) the
  // share is noise over noise and cannot explain; the features can, when every one is back.
  v = design::fit_verdict({11.22, true, 1, 0, true});
  CHECK(v.explained);
  CHECK(v.route == FitVerdictRoute::features);
  CHECK_FALSE(v.history_improved);
  CHECK_FALSE(design::fit_verdict({11.22, true, 2, 1, true}).explained);
  // Nothing outside before, nothing to explain; no verification run, no evidence from features.
  CHECK_FALSE(design::fit_verdict({std::nullopt, true, 0, 0, true}).explained);
  CHECK_FALSE(design::fit_verdict({std::nullopt, true, 2, 0, false}).explained);
  // Without verification runs the history's share alone decides (the quick path never gets here).
  CHECK(design::fit_verdict({0.8, false, 2, 0, false}).explained);
}

TEST_CASE("a costly candidate is left unconfirmed only when its screening is out of reach of the best") {
  // One paired seed: s.d. 2·√(2χ²); χ² 50 scatters by 20.
  CHECK(design::screening_chi2_sd(50.0) == doctest::Approx(20.0));
  CHECK(design::screening_chi2_sd(-1.0) == 0.0);
  // peer-02: particle shape 231.8 against side-wall friction's 24.9: 231.8 − 3·(43.1 + 14.1) = 60.2 > 33.9.
  CHECK(design::screening_out_of_reach(231.8, 24.9));
  // Cohesion at 190 against 180: well within the noise.
  CHECK_FALSE(design::screening_out_of_reach(190.0, 180.0));
  // Better than the best, or equal: never out of reach.
  CHECK_FALSE(design::screening_out_of_reach(10.0, 24.9));
  CHECK_FALSE(design::screening_out_of_reach(24.9, 24.9));
  // With the best at 0, out of reach once χ² − 6·√(2χ²) > 9, i.e. beyond √χ² = 3√2 + √27 ≈ 9.44.
  CHECK_FALSE(design::screening_out_of_reach(88.0, 0.0));
  CHECK(design::screening_out_of_reach(90.0, 0.0));
  // One s.d. (the confirmation's ties): a LIGGGHTS recording with restitution 0.2 screened
  // restitution at 19.06 against air drag's 5.13: 19.06 − (12.35 + 6.41) = 0.30 < 14.13, within.
  CHECK_FALSE(design::screening_out_of_reach(19.06, 5.13, 1.0));
  // peer-02's particle shape is out of reach at one s.d. as at three; so is 60 against 10
  // (60 − (21.9 + 8.9) = 29.2 > 19), which three s.d. keep.
  CHECK(design::screening_out_of_reach(231.8, 24.9, 1.0));
  CHECK(design::screening_out_of_reach(60.0, 10.0, 1.0));
  CHECK_FALSE(design::screening_out_of_reach(60.0, 10.0));
  // At zero s.d., the plain rule: more than 9 above.
  CHECK(design::screening_out_of_reach(9.5, 0.0, 0.0));
  CHECK_FALSE(design::screening_out_of_reach(8.5, 0.0, 0.0));
}

TEST_CASE("the search brackets a minimum the surrogate's straight lines would creep towards") {
  // A LIGGGHTS recording with basal friction 0.25 (0.4 in the scenario): the run at 0.2 lost
  // retained mass (a threshold), and the surrogate's minimum sat just below the best run.
  design::MisfitMinimum mm;
  mm.value = 0.367, mm.lo = 0.360, mm.hi = 0.372;
  const auto golden = design::next_search_value({0.6, 0.2, 0.385, 0.4}, mm, 0.0, 1.5);
  REQUIRE(golden.has_value());
  CHECK(*golden == doctest::Approx(0.385 - 0.381966 * 0.185).epsilon(1e-6));
  // A minimum well inside its gap is the surrogate's to run.
  mm.value = 0.30, mm.lo = 0.28, mm.hi = 0.32;
  CHECK(design::next_search_value({0.2, 0.385}, mm, 0.0, 1.5).value() == doctest::Approx(0.30));
  // A minimum near a run but with a narrow gap there (within twice the interval's half-width).
  mm.value = 0.365, mm.lo = 0.34, mm.hi = 0.39;
  CHECK(design::next_search_value({0.2, 0.34, 0.385}, mm, 0.0, 1.5).value() == doctest::Approx(0.365));
  // At a value run with runs close on both sides: pinned down.
  mm.value = 0.32, mm.lo = 0.30, mm.hi = 0.34;
  CHECK_FALSE(design::next_search_value({0.30, 0.32, 0.34}, mm, 0.0, 1.5).has_value());
  // At a value run with a wide gap below: the golden-section step into it.
  mm.value = 0.32, mm.lo = 0.31, mm.hi = 0.33;
  CHECK(design::next_search_value({0.0, 0.32, 0.335}, mm, 0.0, 1.5).value() == doctest::Approx(0.32 - 0.381966 * 0.32).epsilon(1e-6));
  // Beyond the last run only an interval open to the bound asks for a run: a tenth out.
  mm.value = 0.254, mm.lo = 0.25, mm.hi = 0.6;
  CHECK(design::next_search_value({0.25, 0.257}, mm, 0.0, 0.6).value() == doctest::Approx(0.314));
  mm.hi = 0.258;
  CHECK_FALSE(design::next_search_value({0.25, 0.257}, mm, 0.0, 0.6).has_value());
  // The misfit still falls at the last run: outward by the last spacing, at least a tenth.
  mm = {};
  mm.value = 0.25, mm.at_end = true;
  CHECK(design::next_search_value({0.0, 0.25}, mm, 0.0, 1.5).value() == doctest::Approx(0.5));
}

TEST_CASE("a feature without scatter at the scenario's value: its scatter grows with the departure, pooled over the values run") {
  // 0.2 with s.d. 0.1 and 0.4 with 0.2 (three seeds each): b² = (2·0.01 + 2·0.04)/(2·0.04 + 2·0.16)
  // = 0.25, so 0.15 at 0.3 and at −0.3 (either side); a one-seed value and the nominal itself
  // carry no scatter estimate.
  const std::vector<design::ScatterSample> runs = {{0.2, 0.1, 3}, {0.4, 0.2, 3}, {0.9, 5.0, 1}, {0.0, 7.0, 5}};
  CHECK(design::scatter_grown_from(runs, 0.0, 0.3) == doctest::Approx(0.15));
  CHECK(design::scatter_grown_from(runs, 0.0, -0.3) == doctest::Approx(0.15));
  CHECK(design::scatter_grown_from(runs, 0.0, 0.0) == 0.0);
  // Seeds weigh by their degrees of freedom: 0.2 with s.d. 0.1 over 5 seeds, 0.4 with 0 over 2.
  CHECK(design::scatter_grown_from({{0.2, 0.1, 5}, {0.4, 0.0, 2}}, 0.0, 1.0) == doctest::Approx(std::sqrt(0.04 / (0.16 + 0.16))));
  CHECK(std::isnan(design::scatter_grown_from({{0.9, 5.0, 1}}, 0.0, 0.5)));
  CHECK(std::isnan(design::scatter_grown_from({}, 0.0, 0.5)));
}

TEST_CASE("a feature's scatter grows from the ensemble's with the departure, the excess pooled before it is clipped") {
  // s₀ = 0.1; 0.2 and 0.4 scatter by √(0.02) and √(0.05) over three seeds each: excess 0.01 and
  // 0.04, b² = (2·0.01 + 2·0.04)/(2·0.04 + 2·0.16) = 0.25, so at 0.3 s.d.² = 0.01 + 0.25·0.09.
  const std::vector<design::ScatterSample> runs = {{0.2, std::sqrt(0.02), 3}, {0.4, std::sqrt(0.05), 3}};
  CHECK(design::scatter_grown_from(runs, 0.0, 0.3, 0.1) == doctest::Approx(std::sqrt(0.0325)));
  CHECK(design::scatter_grown_from(runs, 0.0, 0.0, 0.1) == doctest::Approx(0.1));
  // A value whose seeds scatter less than s₀ offsets one that scatters more: (4·(0.0025 − 0.01) +
  // 2·(0.02 − 0.01)) < 0, so no growth — s₀ itself, not NaN and not below it.
  CHECK(design::scatter_grown_from({{0.2, 0.05, 5}, {0.4, std::sqrt(0.02), 3}}, 0.0, 0.5, 0.1) == doctest::Approx(0.1));
  // One value alone that scatters less: still s₀.
  CHECK(design::scatter_grown_from({{0.2, 0.05, 5}}, 0.0, 0.5, 0.1) == doctest::Approx(0.1));
}

TEST_CASE("a signature is extrapolated 1.5 probe steps, and probed again where its screening reached that cap") {
  // Particle friction on flume-A: 0.4 in the scenario, probed at 0.6, bounds 0–1.5.
  CHECK(design::signature_amplitude_cap(0.4, 0.6, 0.0, 1.5) == doctest::Approx(1.5));
  CHECK(design::reprobe_value(0.4, 0.6, 0.0, 1.5, 1.5) == doctest::Approx(0.7));
  CHECK_FALSE(design::reprobe_value(0.4, 0.6, 0.0, 1.5, 1.2));  // below the cap: screened, not bounded
  // Downwards (restitution 0.5 probed at 0.25, bounds 0–1): the cap is 0.125.
  CHECK(design::reprobe_value(0.5, 0.25, 0.0, 1.0, 1.5) == doctest::Approx(0.125));
  // The bound nearer than the cap limits the amplitude instead, and nothing is probed again.
  CHECK(design::signature_amplitude_cap(0.4, 0.6, 0.0, 0.65) == doctest::Approx(1.25));
  CHECK_FALSE(design::reprobe_value(0.4, 0.6, 0.0, 0.65, 1.25));
  CHECK_FALSE(design::reprobe_value(0.4, 0.6, 0.0, 0.7, 1.5));  // the cap sits on the bound
  // A discrete mechanism is its probe or nothing; a probe at the nominal value has no step.
  CHECK(design::signature_amplitude_cap(0.0, 1.0, 0.0, 1.0, true) == 1.0);
  CHECK(design::signature_amplitude_cap(0.4, 0.4, 0.0, 1.5) == 0.0);
  CHECK_FALSE(design::reprobe_value(0.4, 0.4, 0.0, 1.5, 1.5));
}

TEST_CASE("timing_only_mismatch: a record that is the runs' load shifted in time, and nothing else") {
  // peer-control with its clock started 0.3 s early (docs/diagnosis.md, unstable runs): best
  // shift 0.291 s, aligned history z −0.2 against a gate of 6.62.
  const auto dev = [](std::string name, double observed, double predicted, double z, bool significant) {
    design::FeatureDeviation d;
    d.name = std::move(name), d.observed = observed, d.predicted = predicted, d.z = z, d.significant = significant;
    return d;
  };
  std::vector<design::FeatureDeviation> shifted{dev("t_arrival_s", 0.872, 0.586, 32.0, true), dev("t_rise_s", 0.379, 0.418, -1.9, false),
                                                dev("F_peak_20ms_N", 9.1, 9.0, 0.9, false), dev("t_peak_s", 1.251, 1.004, 14.9, true),
                                                dev("h_deposit_m", 0.172, 0.170, 2.8, false), dev("t_probe_stop_s", 1.533, 1.233, 72.5, true)};
  CHECK(design::timing_only_mismatch(true, -0.2, 6.62, 0.291, shifted));
  // Not when the aligned history is still off, nor when the history was inside its band anyway.
  CHECK_FALSE(design::timing_only_mismatch(true, 20.0, 6.62, 0.291, shifted));
  CHECK_FALSE(design::timing_only_mismatch(false, -0.2, 6.62, 0.291, shifted));
  // Not when an amount is out too (a mechanism changes the deposit, the late load's height …).
  auto with_amount = shifted;
  with_amount[4].significant = true;
  CHECK_FALSE(design::timing_only_mismatch(true, -0.2, 6.62, 0.291, with_amount));
  // Not when an instant moved against the shift or by less than half of it: a clock moves them all.
  auto against = shifted;
  against[3].observed = 0.95;
  CHECK_FALSE(design::timing_only_mismatch(true, -0.2, 6.62, 0.291, against));
  // Not on one instant alone (the probe's stop alone left the band on several recordings with a
  // concealed friction).
  auto one = shifted;
  one[0].significant = one[3].significant = false;
  CHECK_FALSE(design::timing_only_mismatch(true, -0.2, 6.62, 0.291, one));
  // Earlier as well as later.
  std::vector<design::FeatureDeviation> early{dev("t_arrival_s", 0.40, 0.586, -20.0, true), dev("t_peak_s", 0.82, 1.004, -9.0, true)};
  CHECK(design::timing_only_mismatch(true, 1.0, 6.62, -0.19, early));
  CHECK(design::is_instant_after_opening("t_probe_stop_s"));
  CHECK_FALSE(design::is_instant_after_opening("t_rise_s"));
}

TEST_CASE("quiet_start: the quiet start of a noisy record ends before its smoothed load rises, not at its first noisy sample") {
  design::ForceRecord rec;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 1; i <= 2500; ++i) {
    const double t = 0.001 * i;
    rec.t_s.push_back(t);
    rec.total_N.push_back((t > 0.6 ? 10.0 : 0.0) + noise(rng));  // 1 N of noise, a 10 N load from 0.6 s
  }
  design::SummaryOptions o;
  o.arrival_threshold_N = 1.0;
  // The first sample above 1 N comes within a few ms; the 20 ms mean crosses at the load.
  const auto quiet = design::quiet_start(rec, o);
  CHECK(quiet.threshold_N == 1.0);
  CHECK(quiet.until_s == doctest::Approx(0.55).epsilon(0.02));
  CHECK(design::sensor_noise_sd(rec, quiet.until_s) == doctest::Approx(1.0).epsilon(0.1));
  // Without a threshold of its own, the general rule's share of the smoothed peak (0.1 × ~10 N).
  o.arrival_threshold_N.reset();
  CHECK(design::quiet_start(rec, o).threshold_N == doctest::Approx(1.0).epsilon(0.1));
  CHECK(design::quiet_start(rec, o).until_s == doctest::Approx(0.55).epsilon(0.02));
  // Never less than the record's first 2 %: its noise is read there even if the mean rose at once.
  o.arrival_threshold_N = -5.0;
  CHECK(design::quiet_start(rec, o).until_s == doctest::Approx(0.050));
  // A record that never rises is quiet throughout.
  o.arrival_threshold_N = 100.0;
  CHECK(design::quiet_start(rec, o).until_s == doctest::Approx(2.5));
}

TEST_CASE("remove_zero_offset: a load cell's zero drift is taken off each channel; noise about zero is left alone") {
  design::ForceRecord rec;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  rec.cell_N.resize(2);
  for (int i = 1; i <= 2500; ++i) {
    const double t = 0.001 * i, load = t > 0.6 ? 4.0 : 0.0;
    rec.t_s.push_back(t);
    rec.cell_N[0].push_back(load + 0.3 + noise(rng));  // cell 1 drifted by 0.3 N
    rec.cell_N[1].push_back(load + noise(rng));        // cell 2 at zero
    rec.total_N.push_back(rec.cell_N[0].back() + rec.cell_N[1].back());
  }
  auto tared = rec;
  CHECK(design::remove_zero_offset(tared, 0.55) == doctest::Approx(0.3).epsilon(0.05));
  CHECK(tared.total_N.back() == doctest::Approx(rec.total_N.back() - 0.3).epsilon(0.01));
  CHECK(tared.cell_N[0].back() == doctest::Approx(rec.cell_N[0].back() - 0.3).epsilon(0.01));
  CHECK(tared.cell_N[1] == rec.cell_N[1]);  // within its own noise: untouched
  // Too few quiet samples to tell: nothing is taken off.
  auto short_quiet = rec;
  CHECK(design::remove_zero_offset(short_quiet, 0.005) == 0.0);
  CHECK(short_quiet.total_N == rec.total_N);
}

TEST_CASE("the history's windows: the seeds' window-to-window link, lowered by one standard error of Fisher's z") {
  // Five seeds that move together over three windows (ρ = 1 in the sample) and apart in a fourth.
  const std::vector<std::vector<double>> seeds = {
      {0.0, 1.0, 1.1, 0.3}, {0.0, -1.0, -1.1, 0.1}, {0.0, 0.5, 0.55, -0.4}, {0.0, -0.5, -0.55, 0.2}, {0.0, 0.0, 0.0, -0.2}};
  const auto s = design::window_seed_stats(seeds);
  REQUIRE(s.rho.size() == 4);
  CHECK(s.var_of_mean[0] == 0.0);
  CHECK(s.var_of_mean[1] == doctest::Approx(2.5 / 4.0));
  CHECK(s.rho[0] == 0.0);
  CHECK(s.rho[1] == 0.0);                    // no scatter in the window before
  CHECK(s.rho[2] == doctest::Approx(0.98));  // a sample ρ of 1: clipped
  // Window 3 against 2: the sample ρ about the means, lowered: tanh(atanh ρ − 1/√2).
  double m2 = 0, m3 = 0;
  for (const auto& x : seeds) m2 += x[2] / 5, m3 += x[3] / 5;
  double c = 0, v2 = 0, v3 = 0;
  for (const auto& x : seeds) c += (x[2] - m2) * (x[3] - m3), v2 += (x[2] - m2) * (x[2] - m2), v3 += (x[3] - m3) * (x[3] - m3);
  const double r = c / std::sqrt(v2 * v3);
  CHECK(s.rho[3] == doctest::Approx(std::clamp(std::tanh(std::atanh(r) - 1.0 / std::sqrt(2.0)), 0.0, 0.98)));
  // Three seeds say nothing about a link.
  CHECK(design::window_seed_stats({{0.0, 1.0, 1.0}, {0.0, -1.0, -1.0}, {0.0, 0.2, 0.2}}).rho[2] == 0.0);
}

TEST_CASE("a confirmation runs at least one seed the screening did not score") {
  CHECK(design::confirmation_seeds(1, 0) == 2);  // a new value: signature_seeds + 1
  CHECK(design::confirmation_seeds(1, 1) == 2);  // at a one-seed probe: one more, as before
  CHECK(design::confirmation_seeds(1, 2) == 3);  // at a probe with its second seed (step 4)
  CHECK(design::confirmation_seeds(2, 2) == 3);
}

TEST_CASE("a few seeds' correlation is lowered by one standard error of Fisher's z, sign kept") {
  CHECK(design::lowered_correlation(0.9, 3) == 0.0);  // three seeds say nothing
  CHECK(design::lowered_correlation(0.9, 7) == doctest::Approx(std::tanh(std::atanh(0.9) - 0.5)));
  CHECK(design::lowered_correlation(-0.9, 7) == doctest::Approx(-std::tanh(std::atanh(0.9) - 0.5)));
  CHECK(design::lowered_correlation(0.4, 7) == 0.0);  // atanh 0.4 = 0.42 < 1/√4
  CHECK(design::lowered_correlation(1.0, 100) == doctest::Approx(0.98));
  // Features over five seeds: the second is the first doubled (ρ 1, clipped), the third its
  // negative plus a little, the fourth has no scatter, the fifth is missing in one seed.
  const double n = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::vector<double>> seeds = {
      {1.0, 2.0, -1.1, 5.0, 0.3}, {-1.0, -2.0, 1.0, 5.0, n}, {0.5, 1.0, -0.4, 5.0, 0.1}, {-0.5, -1.0, 0.6, 5.0, -0.2}, {0.0, 0.0, -0.1, 5.0, 0.4}};
  const auto rho = design::feature_seed_correlation(seeds);
  REQUIRE(rho.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) CHECK(rho[i][i] == 1.0);
  CHECK(rho[0][1] == doctest::Approx(0.98));
  CHECK(rho[1][0] == rho[0][1]);
  CHECK(rho[0][2] < -0.5);
  CHECK(rho[0][3] == 0.0);  // no scatter
  CHECK(rho[0][4] == 0.0);  // four seeds give both: 1/√1 lowers anything below 0.76 to 0
}

TEST_CASE("the noise of terms linked through a correlation matrix") {
  const std::vector<std::vector<double>> identity = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  CHECK(design::correlated_noise_variance({1.0, 2.0, 3.0}, identity, {0.5, 0.0, 0.0}) == doctest::Approx(14.5));
  // As many terms as the Markov chain's, the same numbers: (1 + 2 + 3)² when fully linked.
  const std::vector<std::vector<double>> ones = {{1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}};
  CHECK(design::correlated_noise_variance({1.0, 2.0, 3.0}, ones, {}) ==
        doctest::Approx(design::chained_noise_variance({1.0, 2.0, 3.0}, {0.0, 1.0, 1.0}, {})));
  // Linked with opposite signs: they cancel, (1 − 2)² = 1; anti-correlated with opposite signs: add.
  CHECK(design::correlated_noise_variance({1.0, -2.0}, {{1.0, 1.0}, {1.0, 1.0}}, {}) == doctest::Approx(1.0));
  CHECK(design::correlated_noise_variance({1.0, -2.0}, {{1.0, -0.5}, {-0.5, 1.0}}, {}) == doctest::Approx(1.0 + 4.0 + 2.0));
  // A matrix of lowered correlations that is not positive semidefinite: the linked part is never negative.
  const std::vector<std::vector<double>> bad = {{1.0, -0.98, -0.98}, {-0.98, 1.0, -0.98}, {-0.98, -0.98, 1.0}};
  CHECK(design::correlated_noise_variance({1.0, 1.0, 1.0}, bad, {0.25}) == doctest::Approx(0.25));
}

TEST_CASE("the noise of linked terms adds up: a Markov chain's variance of a sum") {
  // Unlinked: the variances add (1 + 4 + 9, and 0.5 of their own).
  CHECK(design::chained_noise_variance({1.0, 2.0, 3.0}, {0.0, 0.0, 0.0}, {0.5}) == doctest::Approx(14.5));
  // Fully linked, same sign: the s.d.s add, (1 + 2 + 3)² = 36.
  CHECK(design::chained_noise_variance({1.0, 2.0, 3.0}, {0.0, 1.0, 1.0}, {}) == doctest::Approx(36.0));
  // Opposite signs cancel: (1 − 2)² = 1.
  CHECK(design::chained_noise_variance({1.0, -2.0}, {0.0, 1.0}, {}) == doctest::Approx(1.0));
  // ρ = 0.5 between neighbours, 0.25 across two: 1 + 1 + 1 + 2·(0.5 + 0.5 + 0.25) = 5.5.
  CHECK(design::chained_noise_variance({1.0, 1.0, 1.0}, {0.0, 0.5, 0.5}, {}) == doctest::Approx(5.5));
}
