// Mechanics checks of the engine against closed forms: sliding and rolling on an incline,
// rolling resistance, energy conservation, a settled column's weight, determinism, and the
// rejection of bad set-ups before any step runs.
#include <cmath>
#include <numbers>
#include <string>

#include <doctest/doctest.h>
#include <omp.h>
#include <rampart/engine/error.h>
#include <rampart/engine/generation.h>
#include <rampart/engine/random.h>

#include "engine_fixtures.h"

using namespace rampart;
using namespace rampart::engine;
using namespace rampart::engine::testing;

namespace {

constexpr double g0 = 9.81;

Vec3 tilted_gravity(double theta_deg) {
  const double t = theta_deg * std::numbers::pi / 180.0;
  return {g0 * std::sin(t), 0.0, -g0 * std::cos(t)};
}

// Acceleration down the slope of one sphere resting on the base, from 0.05 s to 0.25 s.
double incline_acceleration(double theta_deg, ContactModelSpec laws, bool lock_rotation) {
  auto spec = single_sphere({0, 0, R}, {0, 0, 0}, tilted_gravity(theta_deg), laws, 2e-5);
  spec.rotation_locked = {static_cast<std::uint8_t>(lock_rotation ? 1 : 0)};
  auto sim = Simulation::create(spec);
  sim.advance_to(0.05);
  const double v1 = sim.particles().vx[0], t1 = sim.time_s();
  sim.advance_to(0.25);
  return (sim.particles().vx[0] - v1) / (sim.time_s() - t1);
}

std::string error_of(const SimulationSpec& spec) {
  try {
    Simulation::create(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a sphere that cannot rotate slides down an incline at g(sin - mu cos)") {
  const double theta = 30.0, mu = 0.3, t = theta * std::numbers::pi / 180.0;
  const double a = incline_acceleration(theta, hertz_laws(0.5, mu), true);
  CHECK(a == doctest::Approx(g0 * (std::sin(t) - mu * std::cos(t))).epsilon(0.01));
}

TEST_CASE("a free sphere rolls without slip at 5/7 g sin(theta); linear and Hertz contacts") {
  const double theta = 10.0, t = theta * std::numbers::pi / 180.0;
  CHECK(incline_acceleration(theta, hertz_laws(0.5, 0.5), false) == doctest::Approx(5.0 / 7.0 * g0 * std::sin(t)).epsilon(0.01));
  CHECK(incline_acceleration(theta, linear_laws(2e3, 0.5, 0.5), false) ==
        doctest::Approx(5.0 / 7.0 * g0 * std::sin(t)).epsilon(0.01));
}

TEST_CASE("rolling resistance holds a sphere below its angle and lets it roll above") {
  for (const char* law : {"epsd2", "cdt"}) {
    CAPTURE(law);
    auto laws = hertz_laws(0.5, 0.5);
    laws.rolling = LawChoice{law, {{"rolling_friction", 0.1}}};  // tan(theta_r) = 0.1: 5.7 deg
    // Below the angle: it does not run away (cdt chatters about rest, epsd2 holds it).
    auto spec = single_sphere({0, 0, R}, {0, 0, 0}, tilted_gravity(4.0), laws, 2e-5);
    auto sim = Simulation::create(spec);
    sim.advance_to(0.3);
    CHECK(std::abs(sim.particles().vx[0]) < 2e-3);
    // Above it: a = 5/7 g (sin - mu_r cos).
    const double t = 10.0 * std::numbers::pi / 180.0;
    CHECK(incline_acceleration(10.0, laws, false) ==
          doctest::Approx(5.0 / 7.0 * g0 * (std::sin(t) - 0.1 * std::cos(t))).epsilon(0.02));
  }
}

TEST_CASE("an undamped frictionless gas in a closed box conserves energy over 1e5 steps") {
  const double L = 0.05;
  SimulationSpec spec;
  spec.gravity_mps2 = {0, 0, 0};
  spec.material = {rho, E, nu};
  const ContactModelSpec elastic = elastic_laws();
  spec.particle_laws = elastic;
  spec.radii.assign(150, R);
  spec.positions = insert_random({0, 0, 0}, {L, L, L}, spec.radii, 7);
  rampart::SplitMix64 rng(11);
  for (std::size_t i = 0; i < spec.radii.size(); ++i) spec.velocities.push_back(Vec3{rng.normal(), rng.normal(), rng.normal()} * 0.3);
  spec.walls = {plane("x0", {0, 0, 0}, {1, 0, 0}, elastic), plane("x1", {L, 0, 0}, {-1, 0, 0}, elastic),
                plane("y0", {0, 0, 0}, {0, 1, 0}, elastic), plane("y1", {0, L, 0}, {0, -1, 0}, elastic),
                plane("z0", {0, 0, 0}, {0, 0, 1}, elastic), plane("z1", {0, 0, L}, {0, 0, -1}, elastic)};
  spec.time_step_s = 2e-6;
  spec.threads = 2;
  auto sim = Simulation::create(spec);
  const double y_pp = 1.0 / (2 * (1 - nu * nu) / E);
  const auto energy = [&] {
    const auto& p = sim.particles();
    double u = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        const double d = std::sqrt((p.x[i] - p.x[j]) * (p.x[i] - p.x[j]) + (p.y[i] - p.y[j]) * (p.y[i] - p.y[j]) +
                                   (p.z[i] - p.z[j]) * (p.z[i] - p.z[j]));
        const double delta = 2 * R - d;
        if (delta > 0) u += 8.0 / 15.0 * y_pp * std::sqrt(R / 2) * std::pow(delta, 2.5);
      }
      for (double c : {p.x[i], L - p.x[i], p.y[i], L - p.y[i], p.z[i], L - p.z[i]}) {
        if (R - c > 0) u += 8.0 / 15.0 * y_pp * std::sqrt(R) * std::pow(R - c, 2.5);
      }
    }
    return sim.kinetic_energy_J() + sim.rotational_energy_J() + u;
  };
  const double e0 = energy();
  sim.step(100000);
  CHECK(sim.last_step().pair_contacts + sim.last_step().wall_contacts < 150);
  CHECK(std::abs(energy() - e0) / e0 < 1e-4);
}

namespace {

// A column of spheres settled in a 2 cm square box (about 4 widths tall); returns the mean base
// force over 0.1 s and the weight. `settle_s` is how long it settles before the measurement.
std::pair<double, double> column_base_force(double wall_friction, int threads, std::vector<double>* final_x = nullptr,
                                            double settle_s = 1.0) {
  const double L = 0.02;
  SimulationSpec spec;
  spec.gravity_mps2 = {0, 0, -g0};
  spec.material = {rho, E, nu};
  spec.particle_laws = hertz_laws(0.5, 0.4);
  spec.radii = sample_radii({SizeDistribution::Kind::uniform, 0.0045, 0.0055, {}, {}}, 400, 3);
  spec.positions = insert_random({0, 0, 0}, {L, L, 0.3}, spec.radii, 5);
  const auto side = hertz_laws(0.5, wall_friction);
  spec.walls = {plane("base", {0, 0, 0}, {0, 0, 1}, hertz_laws(0.5, 0.4)), plane("x0", {0, 0, 0}, {1, 0, 0}, side),
                plane("x1", {L, 0, 0}, {-1, 0, 0}, side), plane("y0", {0, 0, 0}, {0, 1, 0}, side),
                plane("y1", {0, L, 0}, {0, -1, 0}, side)};
  spec.time_step_s = 4e-5;
  spec.wall_sample_interval_s = 0.01;
  spec.threads = threads;
  auto sim = Simulation::create(spec);
  sim.advance_to(settle_s);
  const auto base = sim.wall("base");
  const std::size_t before = sim.wall_samples(base).size();
  sim.advance_to(settle_s + 0.1);
  const auto& samples = sim.wall_samples(base);
  double f = 0.0;
  for (std::size_t k = before; k < samples.size(); ++k) f += samples[k].force.z;
  f /= static_cast<double>(samples.size() - before);
  double weight = 0.0;
  for (double m : sim.particles().m) weight += m * g0;
  if (final_x) {
    const auto& p = sim.particles();
    final_x->assign(p.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) (*final_x)[p.id[i]] = p.x[i] + p.y[i] + p.z[i];
  }
  return {-f, weight};  // the base is pushed down: force on it is −z
}

}  // namespace

TEST_CASE("a settled column puts its weight on the base; frictional side walls carry part of it (Janssen)") {
  const auto [frictionless, weight] = column_base_force(0.0, 2);
  CHECK(frictionless == doctest::Approx(weight).epsilon(0.01));
  const auto [frictional, weight2] = column_base_force(0.5, 2);
  MESSAGE("base force / weight with frictional side walls: ", frictional / weight2);
  CHECK(frictional < 0.95 * weight2);
  CHECK(frictional > 0.3 * weight2);
}

TEST_CASE("the same set-up gives the same result bit for bit, on 1, 2 and 3 threads, and when OpenMP gives fewer") {
  // 400 spheres make about 16 pair blocks: each thread's run of blocks ends inside the column,
  // so partners whose pairs span two runs (their reactions deferred) are part of the check.
  std::vector<double> a, b, c, d, e;
  column_base_force(0.3, 2, &a, 0.2);
  column_base_force(0.3, 2, &b, 0.2);
  column_base_force(0.3, 1, &c, 0.2);
  column_base_force(0.3, 3, &d, 0.2);
  CHECK(a == b);
  CHECK(a == c);
  CHECK(a == d);
  // Called from inside a parallel region (nesting off), every region of the engine gets a team
  // of one, fewer than the two asked for: the neighbour search and the runs of pair blocks must
  // still cover every particle.
  omp_set_max_active_levels(1);
#pragma omp parallel num_threads(2)
  {
    if (omp_get_thread_num() == 0) column_base_force(0.3, 2, &e, 0.2);
  }
  CHECK(a == e);
}

TEST_CASE("bad parameters are rejected before any step runs, naming law, parameter and bound") {
  auto ok = single_sphere({0, 0, 0.01}, {0, 0, 0}, {0, 0, -g0}, hertz_laws(0.5, 0.4), 1e-5);
  CHECK(error_of(ok).empty());

  auto bad = ok;
  bad.particle_laws = linear_laws(-100, 0.5, 0.4);
  auto m = error_of(bad);
  CHECK(m.find("particle-particle: normal law 'linear': parameter stiffness = -100 N/m is out of range; allowed: 0 < stiffness") !=
        std::string::npos);

  bad = ok;
  bad.walls[0].laws.damping.params["restitution"] = 1.5;
  m = error_of(bad);
  CHECK(m.find("wall 'base': damping law 'restitution': parameter restitution = 1.5") != std::string::npos);
  CHECK(m.find("0 < restitution <= 1") != std::string::npos);
  bad.walls[0].laws.damping.params["restitution"] = 0.0;
  CHECK(!error_of(bad).empty());

  bad = ok;
  bad.positions = {{0, 0, 0.0005}};
  CHECK(error_of(bad).find("overlaps wall 'base'") != std::string::npos);

  bad = ok;
  bad.particle_laws.tangential.name = "mindlinn";
  m = error_of(bad);
  CHECK(m.find("unknown tangential law 'mindlinn'; allowed: mindlin, linear, none") != std::string::npos);

  bad = ok;
  bad.particle_laws.tangential.params = {{"friction", 0.4}, {"frcition", 0.4}};
  CHECK(error_of(bad).find("unknown parameter 'frcition'; allowed: friction") != std::string::npos);

  bad = ok;
  bad.particle_laws.tangential.params = {};
  CHECK(error_of(bad).find("missing required parameter friction") != std::string::npos);

  bad = ok;
  bad.radii = {-0.001};
  CHECK(error_of(bad).find("radius -0.001 m") != std::string::npos);
}

TEST_CASE("a contact's stored strain set free is supplied energy, not an instability") {
  // A sphere pressed 0.1 R into the base without gravity: Hertz stores U = 2/5·F·δ, which the
  // release turns into motion. Counted as supplied (the bound F·δ), the run goes on; before, the
  // check saw kinetic energy from nothing and stopped it at step 500.
  const double delta = 0.1 * R;
  auto spec = single_sphere({0, 0, R - delta}, {0, 0, 0}, {0, 0, 0}, hertz_laws(0.9, 0.4), 1e-6);
  auto sim = Simulation::create(spec);
  const double bound = sim.last_step().strain_energy_bound_J;
  const double e_star = E / (2.0 * (1.0 - nu * nu));  // sphere on a wall of the same material
  const double f_n = 4.0 / 3.0 * e_star * std::sqrt(R) * std::pow(delta, 1.5);
  CHECK(bound == doctest::Approx(f_n * delta).epsilon(1e-9));
  CHECK_NOTHROW(sim.step(2000));
  const double ke = 0.5 * rho * 4.0 / 3.0 * std::numbers::pi * R * R * R * sim.particles().vz[0] * sim.particles().vz[0];
  CHECK(sim.particles().vz[0] > 0.0);  // pushed off the base
  CHECK(ke <= 0.4 * bound * (1.0 + 1e-6));  // at most the Hertz strain energy, 2/5 of the bound
  CHECK(ke > 0.2 * bound);                  // most of it (restitution 0.9)
}

TEST_CASE("an unstable run stops with the cause and a suggested time step") {
  auto spec = single_sphere({0, 0, R + 1e-4}, {0, 0, -3}, {0, 0, 0}, hertz_laws(0.5, 0.4), 2e-3);
  auto sim = Simulation::create(spec);
  try {
    sim.step(200);
    FAIL("expected the run to stop");
  } catch (const PhysicsError& e) {
    const std::string m = e.what();
    CHECK(m.find("DEM run unstable") != std::string::npos);
    CHECK(m.find("suggested time step") != std::string::npos);
  }
}
