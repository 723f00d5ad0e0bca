#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <doctest/doctest.h>
#include <rampart/design/signal.h>
#include <rampart/engine/error.h>
#include <rampart/engine/random.h>

using namespace rampart;
using namespace rampart::design;

namespace {

std::vector<double> times(std::size_t n, double dt_s) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) * dt_s;
  return t;
}

double max_abs(const std::vector<double>& x, std::size_t from, std::size_t to) {
  double m = 0.0;
  for (std::size_t i = from; i < to; ++i) m = std::max(m, std::abs(x[i]));
  return m;
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t m = x.size();
  return m % 2 == 1 ? x[m / 2] : 0.5 * (x[m / 2 - 1] + x[m / 2]);
}

// The Hampel filter written the slow, obvious way, to check the sorted-window version.
std::vector<std::size_t> hampel_by_brute_force(const std::vector<double>& x, std::size_t w, double n_mad) {
  std::vector<std::size_t> replaced;
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= w / 2 ? i - w / 2 : 0;
    const std::size_t hi = std::min(n - 1, i + (w - 1) / 2);
    std::vector<double> win(x.begin() + static_cast<std::ptrdiff_t>(lo), x.begin() + static_cast<std::ptrdiff_t>(hi + 1));
    const double med = median(win);
    for (double& v : win) v = std::abs(v - med);
    if (std::abs(x[i] - med) > n_mad * 1.4826 * median(win)) replaced.push_back(i);
  }
  return replaced;
}

}  // namespace

TEST_CASE("signal: centred moving average of a ramp is the ramp inside, truncated at the ends") {
  std::vector<double> ramp(100);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = 2.0 + 0.5 * static_cast<double>(i);

  const auto odd = centred_moving_average(ramp, 21);  // i-10 ... i+10
  REQUIRE(odd.size() == ramp.size());
  for (std::size_t i = 10; i < 90; ++i) CHECK(odd[i] == doctest::Approx(ramp[i]).epsilon(1e-14));
  CHECK(odd[0] == doctest::Approx(2.0 + 0.5 * 5.0));    // mean of samples 0 ... 10
  CHECK(odd[99] == doctest::Approx(2.0 + 0.5 * 94.0));  // mean of samples 89 ... 99

  // Even window: i-10 ... i+9, the ramp half a sample earlier.
  const auto even = centred_moving_average(ramp, 20);
  for (std::size_t i = 10; i < 90; ++i) CHECK(even[i] == doctest::Approx(ramp[i] - 0.25).epsilon(1e-14));
  CHECK(even[0] == doctest::Approx(2.0 + 0.5 * 4.5));  // samples 0 ... 9

  CHECK(centred_moving_average(ramp, 1) == ramp);
  const auto all = centred_moving_average(std::vector<double>{1, 2, 3}, 1000);
  CHECK(all == std::vector<double>{2, 2, 2});
}

TEST_CASE("signal: the running sum of a long record on a large offset does not drift") {
  const std::size_t n = 100000;
  std::vector<double> x(n);
  SplitMix64 rng(3);
  for (auto& v : x) v = 1e8 + rng.normal();
  const std::size_t w = 50;
  const auto m = centred_moving_average(x, w);
  for (std::size_t i : {std::size_t{25}, std::size_t{50000}, n - 30}) {
    long double direct = 0.0L;
    for (std::size_t j = i - w / 2; j <= i + (w - 1) / 2; ++j) direct += static_cast<long double>(x[j]) - 1e8L;
    CHECK(m[i] - 1e8 == doctest::Approx(static_cast<double>(direct / w)).epsilon(1e-6));
  }
}

TEST_CASE("signal: window means of known data") {
  // 1.05 s at 100 Hz, value = sample index: 0.1 s windows of 10 samples, mean 10k + 4.5.
  const auto t = times(105, 0.01);
  std::vector<double> v(t.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>(i);
  const auto w = window_means(t, v, 0.1);
  REQUIRE(w.size() == 11);
  for (std::size_t k = 0; k < 10; ++k) {
    CHECK(w[k].n == 10);
    CHECK(w[k].mean == doctest::Approx(10.0 * static_cast<double>(k) + 4.5));
    CHECK(w[k].t_start_s == doctest::Approx(0.1 * static_cast<double>(k)));
    CHECK(w[k].t_end_s == doctest::Approx(0.1 * static_cast<double>(k + 1)));
  }
  CHECK(w[10].n == 5);  // the record ends inside the last window
  CHECK(w[10].mean == doctest::Approx(102.0));

  // A gap leaves a window out; an origin before the record shifts the grid.
  const std::vector<double> tg{0.0, 0.05, 0.25, 0.27};
  const std::vector<double> vg{1.0, 3.0, 10.0, 20.0};
  const auto g = window_means(tg, vg, 0.1);
  REQUIRE(g.size() == 2);
  CHECK(g[0].mean == doctest::Approx(2.0));
  CHECK(g[1].t_start_s == doctest::Approx(0.2));
  CHECK(g[1].mean == doctest::Approx(15.0));
  const auto shifted = window_means(tg, vg, 0.1, 0.02);  // windows [0.02, 0.12), ...; t = 0 is before
  REQUIRE(shifted.size() == 2);
  CHECK(shifted[0].n == 1);
  CHECK(shifted[0].mean == doctest::Approx(3.0));
  CHECK(shifted[1].t_start_s == doctest::Approx(0.22));
  CHECK(shifted[1].n == 2);
}

TEST_CASE("signal: zero-phase low-pass keeps the pass band, removes the stop band, does not shift") {
  const double dt = 1e-3;  // 1 kHz
  const double cutoff = 20.0;
  const std::size_t n = 2000;
  std::vector<double> slow(n);
  std::vector<double> fast(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    slow[i] = std::sin(2.0 * std::numbers::pi * 2.0 * t);
    fast[i] = std::sin(2.0 * std::numbers::pi * 200.0 * t);
  }
  const auto slow_f = low_pass(slow, dt, cutoff);
  const auto fast_f = low_pass(fast, dt, cutoff);
  // Away from the ends (filter memory ~ 1/(2π·20 Hz) = 8 ms = 8 samples).
  CHECK(max_abs(slow_f, 100, 1900) == doctest::Approx(1.0).epsilon(0.01));
  CHECK(max_abs(fast_f, 100, 1900) < 0.05);
  // Two passes of a 2nd-order Butterworth: gain 1/(1 + (f/fc)^4) on prewarped frequencies.
  const double w = std::tan(std::numbers::pi * 200.0 * dt) / std::tan(std::numbers::pi * cutoff * dt);
  CHECK(max_abs(fast_f, 100, 1900) == doctest::Approx(1.0 / (1.0 + std::pow(w, 4))).epsilon(0.05));
  // No delay: a lag of one sample would be an error of 2π·2 Hz·1 ms = 0.013 here.
  double worst = 0.0;
  for (std::size_t i = 100; i < 1900; ++i) worst = std::max(worst, std::abs(slow_f[i] - slow[i]));
  CHECK(worst < 1e-3);

  // A pulse keeps its peak sample (a one-way pass would delay it by several samples).
  std::vector<double> pulse(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = (static_cast<double>(i) - 1000.0) / 15.0;
    pulse[i] = 10.0 * std::exp(-0.5 * s * s);
  }
  const auto pulse_f = low_pass(pulse, dt, cutoff);
  CHECK(std::max_element(pulse_f.begin(), pulse_f.end()) - pulse_f.begin() == 1000);

  // Edges: a constant passes unchanged, even at the first and last sample.
  const auto c = low_pass(std::vector<double>(50, 3.5), dt, cutoff);
  for (double v : c) CHECK(v == doctest::Approx(3.5).epsilon(1e-12));
  const auto one = low_pass(std::vector<double>{4.0}, dt, cutoff);
  REQUIRE(one.size() == 1);
  CHECK(one[0] == doctest::Approx(4.0).epsilon(1e-12));
}

TEST_CASE("signal: the Hampel filter cleans a spike off a constant and reports its index") {
  std::vector<double> x(100, 2.0);
  x[37] = 50.0;
  const auto r = remove_outliers_mad(x, 11);
  CHECK(r.replaced == std::vector<std::size_t>{37});
  CHECK(r.values == std::vector<double>(100, 2.0));

  // On noise, a spike of 20σ is caught and set to the local median.
  SplitMix64 rng(11);
  std::vector<double> y(400);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::sin(0.02 * static_cast<double>(i)) + 0.05 * rng.normal();
  y[200] += 1.0;
  const auto ry = remove_outliers_mad(y, 15);
  CHECK(std::find(ry.replaced.begin(), ry.replaced.end(), 200u) != ry.replaced.end());
  CHECK(ry.values[200] == doctest::Approx(std::sin(4.0)).epsilon(0.1));
  CHECK(ry.replaced.size() < 8);  // 3 MADs: a few of 400 normal samples at most
  CHECK(remove_outliers_mad(y, 1).replaced.empty());  // a 1-sample window is its own median
}

TEST_CASE("signal: the Hampel filter's sorted window agrees with a brute-force one") {
  // Coarsely quantised values: many ties, and windows where the MAD is 0.
  SplitMix64 rng(5);
  std::vector<double> x(300);
  for (auto& v : x) v = std::round(4.0 * rng.normal()) / 2.0;
  for (std::size_t i = 0; i < x.size(); i += 37) x[i] += 12.0;
  for (std::size_t w : {2u, 3u, 4u, 7u, 8u, 25u, 400u}) {
    for (double k : {1.0, 3.0}) {
      CAPTURE(w);
      CAPTURE(k);
      CHECK(remove_outliers_mad(x, w, k).replaced == hampel_by_brute_force(x, w, k));
    }
  }
}

TEST_CASE("signal: the Gaussian trend recovers a noisy Gaussian, leaving its spikes out") {
  // 2 s at 1 kHz of 500·exp(−((t − 0.8)/0.15)²) with 20 N of noise and ten +2000 N spikes.
  const auto t = times(2000, 0.001);
  SplitMix64 rng(7);
  std::vector<double> f(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double u = (t[i] - 0.8) / 0.15;
    f[i] = 500.0 * std::exp(-u * u) + 20.0 * rng.normal();
  }
  for (std::size_t i = 700; i < 900; i += 20) f[i] += 2000.0;
  const auto g = gaussian_trend(t, f, 21);
  REQUIRE(g.has_value());
  CHECK(g->peak == doctest::Approx(500.0).epsilon(0.01));
  CHECK(g->t_peak_s == doctest::Approx(0.8).epsilon(0.002));
  CHECK(g->width_s == doctest::Approx(0.15).epsilon(0.01));
  CHECK(g->rms_residual == doctest::Approx(20.0).epsilon(0.1));
  CHECK(g->outliers_left_out >= 10);
  // With the spikes kept (a 1-sample window cannot tell them) the fit is pulled up.
  const auto kept = gaussian_trend(t, f, 1);
  REQUIRE(kept.has_value());
  CHECK(kept->peak > 510.0);
}

TEST_CASE("signal: the Gaussian trend of a rise to a lasting plateau is below the plateau's start") {
  // A force that jumps to 1000 N and decays to a 300 N residual: the trend, fitted to the whole
  // record as Kontoe et al. do, is a compromise lower than the first peak.
  const auto t = times(2000, 0.001);
  std::vector<double> f(t.size(), 0.0);
  for (std::size_t i = 500; i < t.size(); ++i) f[i] = 300.0 + 700.0 * std::exp(-(t[i] - 0.5) / 0.1);
  const auto g = gaussian_trend(t, f, 21);
  REQUIRE(g.has_value());
  CHECK(g->peak < 1000.0);
  CHECK(g->peak > 300.0);
  CHECK_FALSE(gaussian_trend(t, std::vector<double>(t.size(), 0.0), 21).has_value());  // no positive peak
  // A force still rising when the record ends has no peak inside it.
  std::vector<double> ramp(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) ramp[i] = 100.0 * t[i] * t[i];
  CHECK_FALSE(gaussian_trend(t, ramp, 21).has_value());
  CHECK_THROWS_WITH_AS(gaussian_trend(std::vector<double>{0, 1, 2}, std::vector<double>{0, 1, 0}, 1),
                       doctest::Contains("Gaussian trend: needs at least 4 samples (has 3)"), InputError);
}

TEST_CASE("signal: a top's centroid moves continuously where the maximum's time jumps") {
  // Two humps at t = 1 and t = 3 on a 0.01 grid; the second's height h is swept past the first's.
  std::vector<double> t;
  for (int i = 0; i <= 400; ++i) t.push_back(0.01 * i);
  const auto humps = [&](double h) {
    std::vector<double> v;
    for (double x : t) v.push_back(std::exp(-std::pow((x - 1.0) / 0.2, 2)) + h * std::exp(-std::pow((x - 3.0) / 0.2, 2)));
    return v;
  };
  // One hump: its centre (the excess over 0.9 of it is symmetric about it).
  CHECK(top_centroid_time(t, humps(0.0), 0.9) == doctest::Approx(1.0).epsilon(1e-9));
  // Equal humps: half-way; a second hump below 0.9 of the first: not counted.
  CHECK(top_centroid_time(t, humps(1.0), 0.9) == doctest::Approx(2.0).epsilon(1e-9));
  CHECK(top_centroid_time(t, humps(0.89), 0.9) == doctest::Approx(1.0).epsilon(1e-9));
  // Across the swap the maximum's time jumps by 2 s; the centroid moves by little per step.
  double before = top_centroid_time(t, humps(0.9), 0.9);
  for (double h = 0.91; h <= 1.1 + 1e-9; h += 0.01) {
    const double now = top_centroid_time(t, humps(h), 0.9);
    CHECK(now >= before);
    CHECK(now - before < 0.35);
    before = now;
  }
  CHECK(find_peak(t, humps(0.99)).t_s == doctest::Approx(1.0));
  CHECK(find_peak(t, humps(1.01)).t_s == doctest::Approx(3.0));
  CHECK_THROWS_WITH_AS(top_centroid_time(t, humps(1.0), 1.0), doctest::Contains("fraction 1; allowed: 0 < fraction < 1"), InputError);
  CHECK_THROWS_WITH_AS(top_centroid_time(t, std::vector<double>(t.size(), -1.0), 0.9), doctest::Contains("allowed: above 0"), InputError);
}

TEST_CASE("signal: peak, first crossing and mean over an interval on a small array") {
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0, 4.0};
  const std::vector<double> v{1.0, 3.0, 7.0, 7.0, 2.0};
  const auto p = find_peak(t, v);
  CHECK(p.index == 2);  // the first of the two maxima
  CHECK(p.t_s == 2.0);
  CHECK(p.value == 7.0);

  const auto c = first_crossing(t, v, 5.0);
  REQUIRE(c.has_value());
  CHECK(c->index == 2);
  CHECK(c->t_s == 2.0);
  CHECK(c->t_interpolated_s == doctest::Approx(1.5));  // 3 → 7 between t = 1 and 2
  CHECK_FALSE(first_crossing(t, v, 7.0).has_value());  // strictly above
  const auto at_start = first_crossing(t, v, 0.0);
  REQUIRE(at_start.has_value());
  CHECK(at_start->index == 0);
  CHECK(at_start->t_interpolated_s == 0.0);

  const auto m = mean_over(t, v, 0.5, 3.0);  // t = 1, 2, 3
  CHECK(m.n == 3);
  CHECK(m.mean == doctest::Approx(17.0 / 3.0));
  const auto m1 = mean_over(t, v, 1.0, 2.0);  // the start is excluded, the end included
  CHECK(m1.n == 1);
  CHECK(m1.mean == 7.0);
  CHECK_THROWS_WITH_AS(mean_over(t, v, 3.2, 3.8), doctest::Contains("no sample in (3.2 s, 3.8 s]"), InputError);
  CHECK_THROWS_AS(mean_over(t, v, 2.0, 2.0), InputError);
}

TEST_CASE("signal: plateau finds the residual force and the end of a steady stretch") {
  // Impact at 1 s decaying to a residual 2 N, with noise: the last 1 s window is steady.
  const double dt = 0.01;
  const auto t = times(1001, dt);  // 0 ... 10 s
  SplitMix64 rng(8);
  std::vector<double> f(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    f[i] = (t[i] < 1.0 ? 0.0 : 2.0 + 8.0 * std::exp(-(t[i] - 1.0) / 0.5)) + 0.05 * rng.normal();
  }
  // Tolerance 5 % = 0.1 N: nine standard deviations of a 20-sample part mean.
  const auto p = plateau(t, f, 1.0, 0.05);
  REQUIRE(p.has_value());
  CHECK(p->t_end_s == t.back());
  CHECK(p->t_start_s == doctest::Approx(9.0));
  CHECK(p->n >= 100);  // (9 s, 10 s]: 100 samples, 101 if 900·0.01 rounds below 9
  CHECK(p->n <= 101);
  CHECK(p->mean == doctest::Approx(2.0).epsilon(0.01));
  CHECK(p->spread <= 0.05 * std::abs(p->mean));

  // 3 N held until 6 s, then a decline of 0.5 N/s: the latest steady 1 s window ends at
  // 6.1-6.2 s (its last fifth, (t_e - 0.2, t_e], may sag by 0.03 N = 1 % of 3 N).
  std::vector<double> g(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) g[i] = t[i] <= 6.0 ? 3.0 : 3.0 - 0.5 * (t[i] - 6.0);
  const auto q = plateau(t, g, 1.0, 0.01);
  REQUIRE(q.has_value());
  CHECK(q->t_end_s > 6.05);
  CHECK(q->t_end_s < 6.2);
  CHECK(q->mean == doctest::Approx(3.0).epsilon(0.005));

  // A steady decline never qualifies; a window longer than the record cannot fit.
  std::vector<double> ramp(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) ramp[i] = 10.0 - 0.5 * t[i];
  CHECK_FALSE(plateau(t, ramp, 1.0, 0.01).has_value());
  CHECK_FALSE(plateau(t, f, 20.0, 0.5).has_value());
}

TEST_CASE("signal: arrival threshold on synthetic noise and a step") {
  // 1 s of 0.05 N noise, then 10 N: the peak term (5 % of 10 N) governs, 0.5 N.
  const std::size_t n = 2000;
  const std::size_t arrival = 1000;
  SplitMix64 rng(21);
  std::vector<double> f(n);
  for (std::size_t i = 0; i < n; ++i) f[i] = (i < arrival ? 0.0 : 10.0) + 0.05 * rng.normal();
  const std::span<const double> before(f.data(), arrival);
  const auto a = arrival_threshold(before, f);
  CHECK(a.noise_sd_N == doctest::Approx(0.05).epsilon(0.1));
  CHECK(a.baseline_N == doctest::Approx(0.0).epsilon(0.01));
  CHECK(a.peak_N == doctest::Approx(10.0).epsilon(0.01));
  CHECK_FALSE(a.noise_governs);
  CHECK(a.threshold_N > 0.45);
  CHECK(a.threshold_N < 0.55);
  CHECK(arrival_threshold_N(before, f) == a.threshold_N);
  const std::vector<double> t = times(n, 1e-3);
  const auto c = first_crossing(t, f, a.threshold_N);
  REQUIRE(c.has_value());
  CHECK(c->index == arrival);

  // Ten times the noise: 5σ = 2.5 N governs. The level estimate agrees on white noise.
  std::vector<double> noisy(n);
  for (std::size_t i = 0; i < n; ++i) noisy[i] = (i < arrival ? 0.0 : 10.0) + 0.5 * rng.normal();
  const auto b = arrival_threshold(std::span<const double>(noisy.data(), arrival), noisy);
  CHECK(b.noise_governs);
  CHECK(b.threshold_N == doctest::Approx(2.5).epsilon(0.1));
  ArrivalThresholdOptions level;
  level.noise = NoiseEstimate::level;
  CHECK(arrival_threshold(std::span<const double>(noisy.data(), arrival), noisy, level).noise_sd_N ==
        doctest::Approx(0.5).epsilon(0.1));

  // A zero offset and a slow drift before the impact: the threshold rides on the baseline and the
  // difference-based noise does not see the drift.
  std::vector<double> drift(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double base = 0.3 + (i < arrival ? 0.4 * static_cast<double>(i) / arrival : 0.4);
    drift[i] = base + (i < arrival ? 0.0 : 10.0) + 0.05 * rng.normal();
  }
  const auto d = arrival_threshold(std::span<const double>(drift.data(), arrival), drift);
  CHECK(d.noise_sd_N == doctest::Approx(0.05).epsilon(0.1));
  CHECK(d.baseline_N == doctest::Approx(0.5).epsilon(0.05));
  CHECK(d.threshold_N == doctest::Approx(0.5 + 0.05 * (10.7 - 0.5)).epsilon(0.05));
}

TEST_CASE("signal: bad input is rejected with what is wrong and what is allowed") {
  const std::vector<double> t{0.0, 0.1, 0.2};
  const std::vector<double> v{1.0, 2.0, 3.0};
  const std::vector<double> empty;
  CHECK_THROWS_WITH_AS(centred_moving_average(v, 0), doctest::Contains("allowed: >= 1"), InputError);
  CHECK_THROWS_WITH_AS(centred_moving_average(empty, 3), doctest::Contains("empty"), InputError);
  CHECK_THROWS_WITH_AS(find_peak(t, std::vector<double>{1.0, 2.0}), doctest::Contains("3 times but 2 values"),
                       InputError);
  CHECK_THROWS_WITH_AS(find_peak(std::vector<double>{0.0, 0.2, 0.1}, v),
                       doctest::Contains("time [2] = 0.1 s is not after time [1] = 0.2 s"), InputError);
  CHECK_THROWS_AS(find_peak(std::vector<double>{0.0, 0.1, 0.1}, v), InputError);  // repeated time
  CHECK_THROWS_WITH_AS(find_peak(t, std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN(), 3.0}),
                       doctest::Contains("value [1] is nan; allowed: finite"), InputError);
  CHECK_THROWS_AS(find_peak(empty, empty), InputError);
  CHECK_THROWS_AS(window_means(t, v, 0.0), InputError);
  CHECK_THROWS_WITH_AS(low_pass(v, 0.001, 500.0), doctest::Contains("allowed: 0 < cutoff < 500 Hz"), InputError);
  CHECK_THROWS_AS(low_pass(v, 0.001, 0.0), InputError);
  CHECK_THROWS_AS(low_pass(v, 0.001, -5.0), InputError);
  CHECK_THROWS_AS(low_pass(v, 0.0, 5.0), InputError);
  CHECK_NOTHROW(low_pass(v, 0.001, 499.0));
  CHECK_THROWS_AS(remove_outliers_mad(v, 0), InputError);
  CHECK_THROWS_AS(remove_outliers_mad(v, 3, 0.0), InputError);
  CHECK_THROWS_AS(first_crossing(t, v, std::numeric_limits<double>::infinity()), InputError);
  CHECK_THROWS_AS(plateau(t, v, 0.1, 0.0), InputError);
  CHECK_THROWS_AS(plateau(t, v, 0.1, 0.01, 1), InputError);
  CHECK_THROWS_WITH_AS(arrival_threshold(std::vector<double>{0.0}, v), doctest::Contains("1 pre-impact samples"),
                       InputError);
  ArrivalThresholdOptions bad;
  bad.peak_fraction = 1.5;
  CHECK_THROWS_AS(arrival_threshold(v, v, bad), InputError);
}
