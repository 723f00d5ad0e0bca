// Single-contact verification: restitution, static overlap, oblique and grazing impacts and
// sliding friction, against closed forms and the LIGGGHTS 3.8 values of SCENARIO.md §8.
#include <cmath>

#include <doctest/doctest.h>

#include "engine_fixtures.h"

using namespace rampart::engine;
using namespace rampart::engine::testing;

namespace {

// Throws the sphere at the base with gravity off; returns the velocity and spin after contact.
struct Rebound {
  Vec3 v;
  Vec3 w;
};
// The sphere starts 0.1 mm above the wall: at Δt = 4e-5 s that puts the first contact step at
// the phase of the LIGGGHTS single-contact runs (the coarse-step rebound depends on that phase).
Rebound rebound(Vec3 v0, ContactModelSpec laws, double dt) {
  auto spec = single_sphere({0, 0, R + 1e-4}, v0, {0, 0, 0}, laws, dt);
  spec.max_overlap_fraction = 0.6;  // a 5 m/s impact on these soft spheres overlaps by ~0.4 R
  auto sim = Simulation::create(spec);
  const auto& p = sim.particles();
  bool touched = false;
  for (int k = 0; k < 10000000; ++k) {
    sim.step();
    touched |= sim.last_step().wall_contacts > 0;
    if (touched && sim.last_step().wall_contacts == 0) break;
  }
  return {{p.vx[0], p.vy[0], p.vz[0]}, {p.wx[0], p.wy[0], p.wz[0]}};
}

}  // namespace

TEST_CASE("head-on rebound has the set restitution, linear and Hertz, at 1 and 5 m/s") {
  for (double e : {0.5, 0.8}) {
    for (double v : {1.0, 5.0}) {
      const double m = sphere_mass();
      const double k = 1e4;
      const double dt_linear = std::numbers::pi * std::sqrt(m / k) / 200.0;
      CHECK(rebound({0, 0, -v}, linear_laws(k, e, 0), dt_linear).v.z / v == doctest::Approx(e).epsilon(0.02));
      CHECK(rebound({0, 0, -v}, hertz_laws(e, 0), 2e-7).v.z / v == doctest::Approx(e).epsilon(0.02));
    }
  }
}

TEST_CASE("1 m/s wall rebound matches LIGGGHTS 3.8 at its time step (SCENARIO.md §8)") {
  CHECK(rebound({0, 0, -1}, hertz_laws(0.5, 0.4), 4e-5).v.z == doctest::Approx(0.490684).epsilon(2e-6));
  CHECK(rebound({0, 0, -1}, hertz_laws(0.5, 0.4), 1e-7).v.z == doctest::Approx(0.499990).epsilon(2e-5));
}

TEST_CASE("clipping the attractive normal force raises the effective restitution") {
  auto laws = hertz_laws(0.5, 0);
  laws.normal.params["clip_attractive"] = 1;
  const double e = rebound({0, 0, -1}, laws, 1e-7).v.z;
  CHECK(e > 0.53);
  CHECK(e < 0.58);
}

TEST_CASE("static overlap on a wall under m*g (Hertz closed form; LIGGGHTS 4.25082796859e-6 m)") {
  auto spec = single_sphere({0, 0, R}, {0, 0, 0}, {0, 0, -9.81}, hertz_laws(0.5, 0.4), 4e-6);
  auto sim = Simulation::create(spec);
  sim.advance_to(0.05);
  const double delta = R - sim.particles().z[0];
  // F = 4/3 Y* sqrt(R) delta^1.5 = m g
  const double y = 1.0 / (2 * (1 - nu * nu) / E);
  const double exact = std::pow(3 * sphere_mass() * 9.81 / (4 * y * std::sqrt(R)), 2.0 / 3.0);
  CHECK(delta == doctest::Approx(exact).epsilon(1e-4));
  CHECK(delta == doctest::Approx(4.25082796859e-06).epsilon(1e-4));
}

TEST_CASE("oblique and grazing impacts match LIGGGHTS 3.8 (tangential history, SCENARIO.md §8)") {
  const auto oblique = rebound({0.2, 0, -1}, hertz_laws(0.5, 0.4), 4e-5);
  CHECK(oblique.v.x == doctest::Approx(0.146928).epsilon(1e-5));
  CHECK(oblique.w.y == doctest::Approx(52.34).epsilon(1e-4));
  const auto grazing = rebound({3.0, 0, -1}, hertz_laws(0.5, 0.4), 4e-5);
  CHECK(grazing.v.x == doctest::Approx(2.360282).epsilon(1e-5));
  CHECK(grazing.w.y == doctest::Approx(619.7).epsilon(1e-4));
}

TEST_CASE("an oblique collision of two unequal spheres conserves linear and angular momentum") {
  // The pair pass gives the first sphere its force and torque; the second gets the reaction,
  // whose torque is rebuilt from the geometry (and the rolling torque, when there is one): any
  // error in the lever or its sign breaks the balance of angular momentum about the origin.
  for (const bool rolling : {false, true}) {
    CAPTURE(rolling);
    SimulationSpec s;
    s.gravity_mps2 = {0, 0, 0};
    s.material = {rho, E, nu};
    s.positions = {{0, 0, 0}, {2.4 * R + 1e-4, 0.0, 0.9 * R}};
    s.radii = {R, 1.5 * R};
    s.velocities = {{0.8, 0.1, 0.3}, {-0.4, 0.0, -0.2}};
    s.particle_laws = hertz_laws(0.5, 0.4);
    if (rolling) s.particle_laws.rolling = LawChoice{"epsd2", {{"rolling_friction", 0.3}}};
    s.time_step_s = 2e-6;
    s.threads = 1;
    auto sim = Simulation::create(s);
    const auto& p = sim.particles();
    const auto momenta = [&] {
      Vec3 P{0, 0, 0}, L{0, 0, 0};
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 x{p.x[i], p.y[i], p.z[i]}, v{p.vx[i], p.vy[i], p.vz[i]}, w{p.wx[i], p.wy[i], p.wz[i]};
        P = P + p.m[i] * v;
        L = L + p.m[i] * cross(x, v) + (0.4 * p.m[i] * p.r[i] * p.r[i]) * w;
      }
      return std::pair{P, L};
    };
    const auto [P0, L0] = momenta();
    bool touched = false;
    for (int k = 0; k < 2000000; ++k) {
      sim.step();
      touched |= sim.last_step().pair_contacts > 0;
      if (touched && sim.last_step().pair_contacts == 0) break;
    }
    REQUIRE(touched);
    const auto [P1, L1] = momenta();
    // The contact spun the spheres up (friction acted), and both momenta are kept to rounding.
    double spin = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) spin = std::max(spin, std::abs(p.wy[i]));
    CHECK(spin > 5.0);
    const double l_scale = sphere_mass() * 1.0 * 2.5 * R;
    CHECK(norm(P1 - P0) < 1e-12 * sphere_mass());
    CHECK(norm(L1 - L0) < 1e-9 * l_scale);
  }
}
