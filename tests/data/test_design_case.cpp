#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include <rampart/data/design_case.h>
#include <rampart/data/design_run.h>
#include <rampart/data/job_runner.h>
#include <rampart/design/similitude.h>
#include <rampart/engine/error.h>
#include <rampart/engine/generation.h>

using namespace rampart;

namespace {

std::string tiny_design_text() {
  std::ifstream in(std::string(RAMPART_SOURCE_DIR) + "/tests/data/design/tiny-design.toml");
  REQUIRE(in);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

std::string edited(const std::string& from, const std::string& to) {
  std::string t = tiny_design_text();
  const auto at = t.find(from);
  REQUIRE(at != std::string::npos);
  return t.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    data::parse_design_case(text, "case.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("the embedded default design case is the Innsbruck test upscaled by 40 (Geosciences 2022 Table 9)") {
  const auto c = data::load_design_case("innsbruck-proto-40");
  CHECK(c.lambda == 40.0);
  CHECK(c.release_mass_kg == doctest::Approx(1.6e6));
  CHECK(c.grain_diameter_m == doctest::Approx(0.08));
  CHECK(c.channel_width_m == doctest::Approx(13.0));
  CHECK(c.seeds == 3);
  CHECK(c.quick);
  // E* = k_n/d: the lab's 1e5 N/m for 2 mm spheres, Cauchy-similar at the prototype (× 40).
  CHECK(c.contact_modulus_Pa() == doctest::Approx(2.0e9));
  CHECK(data::example_design_case_text().find("rampart design --example") != std::string_view::npos);
  // Table 10's upscaled measurements, for the report's comparison.
  REQUIRE(c.reference.size() == 5);
  CHECK(c.reference[0].key == "F_peak_N");
  CHECK(c.reference[0].value == doctest::Approx(16.0e6));
  CHECK(c.reference[4].key == "h_deposit_m");
  CHECK(c.reference[4].value == doctest::Approx(5.86));
}

TEST_CASE("the model at 1:λ divides the geometry by λ, keeps the mass of the modelled width and coarse-grains to the budget") {
  const auto c = data::load_design_case("innsbruck-proto-40");
  const auto m = data::model_scenario(c);
  const double L = 40.0;
  CHECK(m.modelled_width_m == doctest::Approx(2.8 / L));
  CHECK(m.width_factor == doctest::Approx(13.0 / 2.8));
  CHECK(m.scenario.gate_x_m == doctest::Approx(24.0 / L));
  CHECK(m.scenario.barrier.x_m == doctest::Approx((24.0 + 104.0) / L));
  CHECK(m.scenario.barrier.height_m == doctest::Approx(12.0 / L));
  CHECK(*m.scenario.slope_deg == doctest::Approx(30.2));
  CHECK(m.scenario.periodic_sides);
  // 25 kg in the lab (Table 9), the slice's share of it.
  CHECK(m.mass_model_kg == doctest::Approx(25.0 * 2.8 / 13.0).epsilon(1e-9));
  CHECK(*m.scenario.mass_kg == doctest::Approx(m.mass_model_kg));
  // d from the budget: N·π/6·d³·ρ_s = mass.
  const double d = std::cbrt(m.mass_model_kg / 7850.0 / (2600.0 * std::numbers::pi / 6.0));
  CHECK(m.d_model_m == doctest::Approx(d).epsilon(1e-9));
  CHECK(m.d_geometric_m == doctest::Approx(0.002));
  CHECK(m.coarse_graining == doctest::Approx(d / 0.002));
  // Cauchy rule: E*/λ = 5e7 Pa, the lab calibration; k_n = E*·d.
  CHECK(m.modulus_model_Pa == doctest::Approx(5.0e7));
  CHECK(m.stiffness_model_N_per_m == doctest::Approx(5.0e7 * d));
  CHECK(m.scenario.particle_laws.normal.params.at("stiffness") == doctest::Approx(5.0e7 * d).epsilon(1e-8));
  CHECK(m.scenario.duration_s == doctest::Approx(15.8 / std::sqrt(L)));
  CHECK(m.scenario.quick);

  auto measured = c;
  measured.stiffness_rule = data::StiffnessRule::measured;
  const auto mm = data::model_scenario(measured);
  CHECK(mm.stiffness_model_N_per_m == doctest::Approx(L * m.stiffness_model_N_per_m));
  bool warned = false;
  for (const auto& w : mm.warnings) warned = warned || w.find("stiffer than Cauchy similarity") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("λ = 1 builds the prototype itself with the same particle count (grains scale with the geometry)") {
  auto c = data::parse_design_case(tiny_design_text(), "tiny.toml");
  const auto m10 = data::model_scenario(c);
  data::set_lambda(c, 1.0, "--lambda");
  const auto m1 = data::model_scenario(c);
  CHECK(m1.particles == m10.particles);
  CHECK(m1.d_model_m == doctest::Approx(10.0 * m10.d_model_m));
  CHECK(m1.scenario.barrier.x_m == doctest::Approx(10.0 * m10.scenario.barrier.x_m));
  // Cauchy rule: k_n ∝ E*·d with E* ÷ λ, so k_n scales by λ² (force/length under Froude).
  CHECK(m1.stiffness_model_N_per_m == doctest::Approx(100.0 * m10.stiffness_model_N_per_m));
}

TEST_CASE("bad design cases are errors naming the file, line and key, the value and what is allowed") {
  CHECK(error_of(edited("lambda = 10.0", "lambda = 0.5")).find("case.toml:31: model.lambda 0.5: allowed: λ >= 1") != std::string::npos);
  CHECK(error_of(edited("lambda = 10.0", "lambda = -3")).find("allowed: λ >= 1") != std::string::npos);
  CHECK(error_of(edited("height_m = 2.0", "height_m = 5.0")).find("barrier.height_m 5: the barrier is taller than the channel is deep") !=
        std::string::npos);
  CHECK(error_of(edited("release_mass_kg = 6000.0", "release_mass_kg = 6.0e5")).find("does not fit the reservoir") != std::string::npos);
  CHECK(error_of(edited("release_mass_kg = 6000.0", "release_volume_m3 = 4.0\nrelease_mass_kg = 6000.0"))
            .find("give either release_mass_kg or release_volume_m3") != std::string::npos);
  CHECK(error_of(edited("friction = 0.4", "friction = 0.4\nfricton = 0.5")).find("case.toml:21: material.fricton: unknown key") !=
        std::string::npos);
  CHECK(error_of(edited("[barrier]", "[barrier]\nx = 1")).find("barrier.x: unknown key") != std::string::npos);
  CHECK(error_of(edited("rule = \"mean_k_sigma\"", "rule = \"max\"")).find("design.rule \"max\": allowed: partial_factor, mean_k_sigma") !=
        std::string::npos);
  CHECK(error_of(edited("alpha_models = [\"froude\", \"onr\"]", "alpha_models = [\"frude\"]")).find("unknown alpha model 'frude'") !=
        std::string::npos);
  CHECK(error_of(edited("[model]", "[modle]")).find("missing required table [model]") != std::string::npos);
  // A particle budget too small for the geometry: the grains would not fit across the slice.
  auto c = data::parse_design_case(edited("particle_budget = 500", "particle_budget = 50"), "case.toml");
  try {
    data::model_scenario(c);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("case.toml:32: model.particle_budget = 50 is too small for the geometry") != std::string::npos);
    CHECK(std::string(e.what()).find("allowed: a budget of at least") != std::string::npos);
  }
  // A known flow depth less than one model grain deep is refused; less than four is a warning.
  auto shallow = data::parse_design_case(edited("[model]", "[impact]\nflow_depth_m = 0.05\n\n[model]"), "case.toml");
  CHECK_THROWS_WITH_AS(data::model_scenario(shallow), doctest::Contains("grains deep; allowed: a budget that gives at least one grain"),
                       InputError);
  auto four = data::parse_design_case(edited("[model]", "[impact]\nflow_depth_m = 0.3\n\n[model]"), "case.toml");
  bool warned = false;
  for (const auto& w : data::model_scenario(four).warnings) warned = warned || w.find("h_f/d < 4") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("--lambda auto keeps the lab grains in the prototype's air-drag regime") {
  const auto c = data::load_design_case("innsbruck-proto-40");
  const auto [lambda, why] = data::auto_lambda(c);
  // Sliding block: v = √(2·9.81·104·(sin 30.2° − 0.26·cos 30.2°)) = 23.8 m/s; Re_p = 1.26e5
  // (Newton); a lab grain stays above Re_p = 1e3 while λ^1.5 ≤ 126, i.e. λ ≤ 25.
  CHECK(lambda == 25.0);
  CHECK(why.find("Newton") != std::string::npos);
}

TEST_CASE("flow numbers: Froude, Savage, Cauchy and grain Reynolds numbers by their definitions") {
  const auto n = design::flow_numbers(4.5, 0.0097, 0.002, 7850.0, 5.0e7, 40.0);
  CHECK(n.Fr == doctest::Approx(4.5 / std::sqrt(9.81 * 0.0097)));
  CHECK(n.h_over_d == doctest::Approx(4.85));
  const double gamma = 4.5 / 0.0097;
  CHECK(n.savage == doctest::Approx(7850.0 * 0.002 * 0.002 * gamma * gamma / ((7850.0 - 1.2) * 9.81 * 0.0097 * std::tan(40.0 * std::numbers::pi / 180.0))));
  CHECK(n.cauchy == doctest::Approx(7850.0 * 4.5 * 4.5 / 5.0e7));
  CHECK(n.grain_reynolds == doctest::Approx(1.2 * 4.5 * 0.002 / 1.81e-5));
  CHECK(n.reynolds_regime == "transitional");
  // Froude scaling keeps Fr, h/d and N_Sav; Re_p falls as λ^1.5.
  const double L = 40.0;
  const auto p = design::flow_numbers(4.5 * std::sqrt(L), 0.0097 * L, 0.002 * L, 7850.0, 5.0e7 * L, 40.0);
  CHECK(p.Fr == doctest::Approx(n.Fr));
  CHECK(p.savage == doctest::Approx(n.savage));
  CHECK(p.cauchy == doctest::Approx(n.cauchy));
  CHECK(p.grain_reynolds == doctest::Approx(n.grain_reynolds * std::pow(L, 1.5)));
  CHECK(p.reynolds_regime == "Newton");
}

TEST_CASE("band_of: mean, min, max and the sample standard deviation of the seeds") {
  const auto b = data::band_of({1.0, 2.0, 6.0});
  CHECK(b.mean == doctest::Approx(3.0));
  CHECK(b.min == 1.0);
  CHECK(b.max == 6.0);
  CHECK(b.sd == doctest::Approx(std::sqrt((4.0 + 1.0 + 9.0) / 2.0)));
}

TEST_CASE("two routes, one answer: the model at 1:10 upscaled and the prototype run directly agree (Cauchy-similar stiffness)") {
  // Issue 6: same prototype F_peak and F_stat within the seed band + 10 %. With E* ÷ λ every
  // dimensionless group of the two runs is the same, so they differ only by round-off chaos.
  const auto c = data::parse_design_case(tiny_design_text(), "tiny.toml");
  data::LocalJobRunner runner(2);
  data::DesignRunOptions o;
  o.route_check = true;
  const auto r = data::run_design(c, runner, o);
  REQUIRE(r.route_check.has_value());
  const auto& rc = *r.route_check;
  INFO("F_peak model ", r.F_peak_N.mean, " direct ", rc.F_peak_direct_N.mean, "; F_stat model ", r.F_stat_N.mean, " direct ",
       rc.F_stat_direct_N.mean);
  CHECK(rc.agree_peak);
  CHECK(rc.agree_stat);
  CHECK(rc.ratio_peak == doctest::Approx(1.0).epsilon(0.15));
  // The design run's own numbers are there and consistent.
  CHECK(r.runs.size() == 2);
  CHECK(r.threads_by_seed == std::vector<int>{1, 1});  // two seeds on two cores, side by side
  CHECK(data::threads_text(r.threads_by_seed) == "1 thread each");
  CHECK(data::threads_text({1, 1, 2}) == "1, 1, 2 threads, seed by seed");
  CHECK(r.F_peak_N.mean > 0.0);
  CHECK(r.F_peak_N.min <= r.F_peak_N.mean);
  CHECK(r.F_peak_N.mean <= r.F_peak_N.max);
  CHECK(r.Fr_model == doctest::Approx(r.Fr_prototype).epsilon(0.02));
  REQUIRE(r.analytical.size() == 2);
  CHECK(r.analytical[1].model == "onr");
  CHECK(r.analytical[1].ratio_peak_to_dem == doctest::Approx(r.analytical[1].F_peak_N / r.F_peak_N.mean));
  // mean_k_sigma with γ = 1.2: F_d = 1.2·max(analytical primary, mean + 1.645·s).
  const double F_dem = r.F_peak_N.mean + 1.645 * r.F_peak_N.sd;
  const double F_an = std::max(r.analytical[0].F_peak_N, r.analytical[0].F_stat_N);
  CHECK(r.design_load_N == doctest::Approx(1.2 * std::max(F_dem, F_an)));
  CHECK(r.t_s.size() == r.F_mean_N.size());
  CHECK(r.F_seed_N.size() == 2);
}

TEST_CASE("a site of several stretches: the model's stretches are the site's ÷ λ and the barrier's slope is the last one") {
  // The stretch tables go last in [site]: keys after them would belong to the stretch.
  const std::string t = tiny_design_text();
  const std::string stretched = [&] {
    std::string u = t;
    u.replace(u.find("slope_deg = 35.0\n"), std::string("slope_deg = 35.0\n").size(), "");
    const auto m = u.find("[material]");
    return u.substr(0, m) + "[[site.stretch]]\nlength_m = 6.0\nslope_deg = 40.0\n[[site.stretch]]\nlength_m = 10.0\nslope_deg = 20.0\n\n" +
           u.substr(m);
  }();
  const auto s = data::parse_design_case(stretched, "stretch.toml");
  REQUIRE(s.stretches.size() == 2);
  CHECK(s.slope_deg == 20.0);  // the barrier is 3 + 8 = 11 m down, on the second stretch
  const auto m = data::model_scenario(s);
  REQUIRE(m.scenario.stretches.size() == 2);
  CHECK(m.scenario.stretches[0].length_m == doctest::Approx(0.6));
  CHECK(m.scenario.stretches[0].slope_deg == 40.0);
  CHECK(m.scenario.stretches[1].slope_deg == 20.0);
  // The second stretch ends at the model's outflow, just past the barrier.
  CHECK(m.scenario.stretches[0].length_m + m.scenario.stretches[1].length_m == doctest::Approx(m.scenario.length_m));
  CHECK_FALSE(m.scenario.slope_deg.has_value());
  // Too short to reach the barrier, and both forms at once, are errors.
  std::string short_site = stretched;
  short_site.replace(short_site.find("length_m = 10.0"), 15, "length_m = 2.0");
  CHECK_THROWS_WITH_AS(data::parse_design_case(short_site, "s.toml"), doctest::Contains("allowed: at least release_length_m + runout_m = 11 m"),
                       InputError);
  std::string both = stretched;
  both.replace(both.find("channel_width_m"), 0, "slope_deg = 30.0\n");
  CHECK_THROWS_WITH_AS(data::parse_design_case(both, "s.toml"), doctest::Contains("give either slope_deg (one slope) or [[site.stretch]]"),
                       InputError);
}

TEST_CASE("a graded material: the model keeps the grading's shape, coarse-grained by one factor to the budget") {
  // Two classes at prototype scale, 0.05–0.1 m (40 % of the mass) and 0.1–0.2 m (60 %).
  std::string graded = edited("grain_diameter_m = 0.1\n", "");
  graded.replace(graded.find("particle_budget = 500"), 21, "particle_budget = 1500");  // d50 ≈ 0.16 m: coarser than 0.1 m
  std::string t = graded;
  t.replace(t.find("[barrier]"), 0,
            "[material.size]\ndistribution = \"grading\"\nclass_bounds_m = [0.05, 0.1, 0.2]\nmass_fractions = [0.4, 0.6]\n\n");
  const auto c = data::parse_design_case(t, "graded.toml");
  // d50 by mass: inside the upper class, where (d⁴ − a⁴)/(b⁴ − a⁴) = (0.5 − 0.4)/0.6.
  const double d50 = std::pow(std::pow(0.1, 4) + (0.1 / 0.6) * (std::pow(0.2, 4) - std::pow(0.1, 4)), 0.25);
  CHECK(c.grain_diameter_m == doctest::Approx(d50));
  CHECK(engine::describe(c.size) == "grading: 0.05–0.1 m 40 %, 0.1–0.2 m 60 %");  // the report's line
  const auto m = data::model_scenario(c);
  const double L = c.lambda;
  REQUIRE(m.scenario.size.kind == engine::SizeDistribution::Kind::grading);
  const double f = m.coarse_graining / L;
  REQUIRE(m.scenario.size.class_bounds_m.size() == 3);
  CHECK(m.scenario.size.class_bounds_m[0] == doctest::Approx(0.05 * f));
  CHECK(m.scenario.size.class_bounds_m[2] == doctest::Approx(0.2 * f));
  CHECK(m.scenario.size.mass_fractions[1] == doctest::Approx(0.6));
  CHECK(m.d_model_m == doctest::Approx(d50 * f));
  // The count: solid volume over the mean particle volume of the scaled grading, within the budget.
  const double v_solid = m.mass_model_kg / c.particle_density_kg_per_m3;
  CHECK(static_cast<double>(m.particles) == doctest::Approx(v_solid / engine::mean_particle_volume_m3(m.scenario.size)).epsilon(1e-3));
  REQUIRE(m.coarse_graining > 1.0);
  CHECK(static_cast<double>(m.particles) == doctest::Approx(1500.0).epsilon(1e-3));
  // Sampled radii give that mean volume (the generator's number fractions per class).
  const auto r = engine::sample_radii(m.scenario.size, 20000, 3);
  double v = 0.0;
  for (double x : r) v += 4.0 / 3.0 * std::numbers::pi * x * x * x;
  CHECK(v / r.size() == doctest::Approx(engine::mean_particle_volume_m3(m.scenario.size)).epsilon(0.02));
  // Both forms, or neither, are errors; a bad grading names its key.
  CHECK(error_of(edited("grain_diameter_m = 0.1\n", "grain_diameter_m = 0.1\n[material.size]\ndistribution = \"monodisperse\"\ndiameter_m = 0.1\n"))
            .find("give either grain_diameter_m or a [material.size] table, not both") != std::string::npos);
  CHECK(error_of(graded).find("give either grain_diameter_m or a [material.size] table, not neither") != std::string::npos);
  std::string bad = t;
  bad.replace(bad.find("[0.4, 0.6]"), 10, "[0.4, 0.5]");
  CHECK(error_of(bad).find("material.size.mass_fractions") != std::string::npos);
  CHECK(error_of(bad).find("allowed: 1") != std::string::npos);
}
