// The laws the mechanics tests do not reach: mass-dependent restitution, sJKR cohesion, air drag,
// local damping, each against its closed form; the epsd2 and cdt rolling laws and the friction
// limits beside cohesion, against LIGGGHTS 3.8 single contacts; and generation's bad input.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <rampart/engine/error.h>
#include <rampart/engine/generation.h>
#include <rampart/engine/registry.h>

#include "engine_fixtures.h"

using namespace rampart;
using namespace rampart::engine;
using namespace rampart::engine::testing;

TEST_CASE("mass-dependent restitution rebounds with 1/(1 + (m/B)^2) (Geosciences 2022 eq. 37)") {
  for (double ratio : {1.0, 0.5}) {  // B = m gives e = 0.5; B = 2m gives e = 0.8
    auto laws = hertz_laws(0.5, 0.0);
    laws.damping = {"mass_restitution", {{"mass_scale", sphere_mass() / ratio}}};
    auto spec = single_sphere({0, 0, R + 1e-4}, {0, 0, -1}, {0, 0, 0}, laws, 1e-7);
    auto sim = Simulation::create(spec);
    bool touched = false;
    while (!(touched && sim.last_step().wall_contacts == 0)) {
      sim.step();
      touched |= sim.last_step().wall_contacts > 0;
    }
    CHECK(sim.particles().vz[0] == doctest::Approx(1.0 / (1.0 + ratio * ratio)).epsilon(0.01));
  }
}

TEST_CASE("sJKR cohesion deepens the resting overlap to where elastic force = weight + k_c*pi*a^2") {
  const double kc = 2e4;  // J/m^3
  auto laws = hertz_laws(0.5, 0.0);
  laws.cohesion = LawChoice{"sjkr", {{"cohesion_energy_density", kc}}};
  auto spec = single_sphere({0, 0, R}, {0, 0, 0}, {0, 0, -9.81}, laws, 4e-6);
  auto sim = Simulation::create(spec);
  sim.advance_to(0.05);
  const double delta = R - sim.particles().z[0];
  const double y = 1.0 / (2 * (1 - nu * nu) / E);
  const auto residual = [&](double d) {
    return 4.0 / 3.0 * y * std::sqrt(R) * std::pow(d, 1.5) - sphere_mass() * 9.81 - kc * std::numbers::pi * (2 * R * d - d * d);
  };
  double lo = 1e-9, hi = 1e-3;  // bisection for the equilibrium overlap
  for (int k = 0; k < 200; ++k) (residual(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  CHECK(delta == doctest::Approx(lo).epsilon(1e-3));
  CHECK(delta > 4.3e-6);  // deeper than without cohesion (4.25e-6 m)
}

namespace {

// One contact of a sphere (R, flume-A material) with a plane below it, run once through the laws
// of `spec`: δ the overlap, v_n the approach speed, v_t the sliding velocity and ω the spin.
// Returns the batch with the laws' output and the contact's history cleared beforehand.
struct WallContact {
  ContactBatch b;
  std::vector<double> history;
};
WallContact wall_contact(const ContactModelSpec& spec, double delta, double vn, Vec3 vt, Vec3 spin) {
  const auto model = ContactModel::build(spec, PairMaterial{E, nu, E, nu}, LawRegistry::builtin(), "wall 'base'");
  WallContact c;
  c.history.assign(static_cast<std::size_t>(model.history_stride()), 0.0);
  ContactBatch& b = c.b;
  b.n = 1, b.dt = 4e-5, b.wall = true;
  b.nx[0] = 0, b.ny[0] = 0, b.nz[0] = 1;
  b.delta[0] = delta, b.r_eff[0] = R, b.m_eff[0] = sphere_mass(), b.a_contact[0] = std::sqrt(R * delta);
  b.ai[0] = R - 0.5 * delta, b.aj[0] = 0.0, b.vn[0] = vn;
  b.vtx[0] = vt.x, b.vty[0] = vt.y, b.vtz[0] = vt.z;
  b.wrx[0] = spin.x, b.wry[0] = spin.y, b.wrz[0] = spin.z;
  b.history[0] = c.history.empty() ? nullptr : c.history.data();
  model.apply(b);
  return c;
}

}  // namespace

TEST_CASE("epsd2 rolling spring: k_r = k_t*R*^2 as LIGGGHTS 3.8, limited at mu_r*R*|F_n|") {
  // A sphere pressed 50 µm into a plane and spun at 1 rad/s, one step of 4e-5 s: LIGGGHTS 3.8
  // (Debian binary, this configuration) turns the spin into a torque of 3.7e-7 N·m a step,
  // k_r = 0.0100 N·m/rad; the 2.25·k_n·μ_r²·R*² of the epsd model would give 7.3e-4.
  ContactModelSpec spec = hertz_laws(0.5, 0.0);
  spec.tangential = {"none", {}};
  spec.rolling = LawChoice{"epsd2", {{"rolling_friction", 0.2}}};
  const double delta = 5e-5;
  const double kt = 8.0 * PairMaterial{E, nu, E, nu}.shear_eff_Pa() * std::sqrt(R * delta);
  const auto spring = wall_contact(spec, delta, 0.0, {0, 0, 0}, {0, 1.0, 0});
  CHECK(spring.b.mry[0] == doctest::Approx(-kt * R * R * 1.0 * 4e-5).epsilon(1e-12));
  CHECK(-spring.b.mry[0] / 4e-5 == doctest::Approx(0.0100).epsilon(0.02));
  // Spun fast, the spring is cut at the plastic limit.
  const auto limit = wall_contact(spec, delta, 0.0, {0, 0, 0}, {0, 1e3, 0});
  CHECK(limit.b.mry[0] == doctest::Approx(-0.2 * R * limit.b.fn[0]).epsilon(1e-12));
}

TEST_CASE("cohesion stays out of the friction and rolling limits, as in LIGGGHTS 3.8") {
  // LIGGGHTS 3.8 (Debian binary), a sphere 50 µm into a plane with sjkr 2e5 J/m^3, friction 0.4,
  // epsd2 0.2, sliding at 1 m/s or spun at 1000 rad/s: the tangential force is 0.4 and the rolling
  // torque 0.2·R* times the elastic + damping normal force (0.0681 N), not the net −0.0888 N.
  ContactModelSpec spec = hertz_laws(0.5, 0.4);
  spec.rolling = LawChoice{"epsd2", {{"rolling_friction", 0.2}}};
  spec.cohesion = LawChoice{"sjkr", {{"cohesion_energy_density", 2e5}}};
  const double delta = 5e-5;
  const auto c = wall_contact(spec, delta, 0.0, {1.0, 0, 0}, {0, 1e3, 0});
  const double elastic = 4.0 / 3.0 * PairMaterial{E, nu, E, nu}.youngs_eff_Pa() * std::sqrt(R * delta) * delta;
  const double attraction = 2e5 * std::numbers::pi * (2.0 * R * delta - delta * delta);
  CHECK(c.b.fn[0] == doctest::Approx(elastic - attraction).epsilon(1e-12));
  CHECK(c.b.fn[0] < 0.0);
  CHECK(std::abs(c.b.ftx[0]) == doctest::Approx(0.4 * elastic).epsilon(1e-12));
  CHECK(std::abs(c.b.mry[0]) == doctest::Approx(0.2 * R * elastic).epsilon(1e-12));
}

TEST_CASE("cdt rolling torque: mu_r*R*k_n*delta along the rolling spin over the whole spin, as LIGGGHTS 3.8") {
  // LIGGGHTS 3.8 (Debian binary), a sphere 69.14 µm into a plane, approaching at 0.45 m/s, with
  // ω = (0, −0.1796, 1) rad/s: rolling torque 9.307e-6 N·m about y — the elastic force only (no
  // damping), times the rolling part of the spin over all of it.
  ContactModelSpec spec = hertz_laws(0.5, 0.0);
  spec.tangential = {"none", {}};
  spec.rolling = LawChoice{"cdt", {{"rolling_friction", 0.2}}};
  const auto c = wall_contact(spec, 6.914e-5, 0.45, {0, 0, 0}, {0, -0.1796, 1.0});
  CHECK(c.b.mry[0] == doctest::Approx(9.307e-6).epsilon(2e-3));
  CHECK(c.b.mrx[0] == 0.0);
  CHECK(c.b.mrz[0] == 0.0);
}

TEST_CASE("a sphere falling in still air reaches the terminal speed of the drag law") {
  auto spec = single_sphere({0, 0, 1000.0}, {0, 0, 0}, {0, 0, -9.81}, hertz_laws(0.5, 0.0), 1e-4);
  spec.walls.clear();
  spec.body_forces = {{"air_drag", {}}};
  auto sim = Simulation::create(spec);
  sim.advance_to(20.0);  // ten time constants v_t/g
  // Terminal speed: m g = ½ ρ_a C_d(Re) π r² v², C_d of Clift & Gauvin 1971.
  const auto drag = [](double v) {
    const double re = 1.2 * v * 2 * R / 1.81e-5;
    const double cd = 24 / re * (1 + 0.15 * std::pow(re, 0.687)) + 0.42 / (1 + 42500 * std::pow(re, -1.16));
    return 0.5 * 1.2 * cd * std::numbers::pi * R * R * v * v;
  };
  double lo = 0.01, hi = 100;
  for (int k = 0; k < 200; ++k) (drag(0.5 * (lo + hi)) > sphere_mass() * 9.81 ? hi : lo) = 0.5 * (lo + hi);
  CHECK(-sim.particles().vz[0] == doctest::Approx(lo).epsilon(1e-3));
}

TEST_CASE("viscous drag: a falling sphere follows v(t) = v_t·(1 − e^(−t/τ)), v_t = m g/γ, τ = m/γ, as LIGGGHTS fix viscous") {
  auto spec = single_sphere({0, 0, 1000.0}, {0, 0, 0}, {0, 0, -9.81}, hertz_laws(0.5, 0.0), 1e-5);
  spec.walls.clear();
  const double gamma = 2.0 * sphere_mass();  // τ = 0.5 s
  spec.body_forces = {{"viscous_drag", {{"gamma", gamma}}}};
  auto sim = Simulation::create(spec);
  sim.advance_to(0.5);
  const double tau = sphere_mass() / gamma, v_t = sphere_mass() * 9.81 / gamma;
  CHECK(-sim.particles().vz[0] == doctest::Approx(v_t * (1.0 - std::exp(-0.5 / tau))).epsilon(1e-4));
  CHECK(sim.particles().vx[0] == 0.0);
  spec.body_forces = {{"viscous_drag", {}}};  // gamma is required
  CHECK_THROWS_AS(Simulation::create(spec), InputError);
  spec.body_forces = {{"viscous_drag", {{"gamma", -1.0}}}};
  CHECK_THROWS_AS(Simulation::create(spec), InputError);
}

TEST_CASE("local damping reduces free-fall acceleration to (1 - alpha) g") {
  auto spec = single_sphere({0, 0, 1.0}, {0, 0, -0.1}, {0, 0, -9.81}, hertz_laws(0.5, 0.0), 1e-4);
  spec.walls.clear();
  spec.body_forces = {{"local_damping", {{"coefficient", 0.05}}}};
  auto sim = Simulation::create(spec);
  sim.advance_to(0.1);
  const double v1 = sim.particles().vz[0];
  sim.advance_to(0.2);
  CHECK((sim.particles().vz[0] - v1) / 0.1 == doctest::Approx(-0.95 * 9.81).epsilon(1e-6));
  spec.body_forces = {{"local_damping", {{"coefficient", 1.0}}}};
  CHECK_THROWS_AS(Simulation::create(spec), InputError);
  spec.body_forces = {{"air_dreg", {}}};
  CHECK_THROWS_AS(Simulation::create(spec), InputError);
}

TEST_CASE("generation: a box too full, bad gradings and bad sizes are refused") {
  try {
    insert_random({0, 0, 0}, {0.02, 0.02, 0.02}, std::vector<double>(2000, R), 1, 50);
    FAIL("expected an error");
  } catch (const PhysicsError& e) {
    CHECK(std::string(e.what()).find("too full") != std::string::npos);
  }
  SizeDistribution g{SizeDistribution::Kind::grading, 0, 0, {0.01, 0.02, 0.04}, {0.5, 0.4}};
  CHECK_THROWS_AS(sample_radii(g, 100, 1), InputError);  // fractions sum to 0.9
  g.mass_fractions = {0.5, 0.5};
  const auto r = sample_radii(g, 1000, 1);
  double small = 0, large = 0;
  for (double x : r) (x < 0.01 ? small : large) += x * x * x;
  CHECK(small / (small + large) == doctest::Approx(0.5).epsilon(0.05));  // mass fractions hold
  CHECK_THROWS_AS(sample_radii({SizeDistribution::Kind::uniform, 0.02, 0.01, {}, {}}, 10, 1), InputError);
}
