// Walls and boundaries beyond the base plane: a periodic slice, a box obstacle, and a flume of two
// inclined stretches under global gravity (seed 000's 37°/8° flume is of this kind).
#include <cmath>
#include <numbers>

#include <doctest/doctest.h>
#include <rampart/engine/error.h>

#include <rampart/engine/generation.h>

#include "engine_fixtures.h"

using namespace rampart::engine;
using namespace rampart::engine::testing;

namespace {
constexpr double deg = std::numbers::pi / 180.0;
}

TEST_CASE("two spheres collide across a periodic boundary and exchange momentum") {
  const double L = 0.032;  // the width of Kontoe et al.'s slice
  SimulationSpec s;
  s.gravity_mps2 = {0, 0, 0};
  s.material = {rho, E, nu};
  s.particle_laws = elastic_laws();
  s.radii = {R, R};
  s.positions = {{0.01, 0.003, 0.01}, {0.01, L - 0.003, 0.01}};  // 6 mm apart across y = 0
  s.velocities = {{0, -1.0, 0}, {0, 0, 0}};
  s.periodic_y = true;
  s.domain_min = {0, 0, 0};
  s.domain_max = {0.02, L, 0.02};
  s.time_step_s = 1e-6;
  s.threads = 1;
  auto sim = Simulation::create(s);
  sim.advance_to(0.004);
  const auto& p = sim.particles();
  // Equal masses, elastic, head-on: the mover stops and the other leaves at its speed.
  const std::size_t a = p.id[0] == 0 ? 0 : 1, b = 1 - a;
  CHECK(std::abs(p.vy[a]) < 1e-3);
  CHECK(p.vy[b] == doctest::Approx(-1.0).epsilon(1e-3));
  CHECK(p.y[a] >= 0.0);  // positions stay wrapped into the slice
  CHECK(p.y[a] < L);
}

TEST_CASE("a periodic slice narrower than three neighbour cells is refused") {
  SimulationSpec s;
  s.material = {rho, E, nu};
  s.radii = {R};
  s.positions = {{0.01, 0.004, 0.01}};
  s.periodic_y = true;
  s.domain_min = {0, 0, 0};
  s.domain_max = {0.02, 0.008, 0.02};
  CHECK_THROWS_AS(Simulation::create(s), rampart::InputError);
}

TEST_CASE("a sphere rebounds from a box obstacle's face with the set restitution") {
  auto s = single_sphere({0.0, 0.0, 0.05}, {1.0, 0, 0}, {0, 0, 0}, hertz_laws(0.5, 0.0), 1e-6);
  s.walls.clear();
  WallSpec box;
  box.name = "pier";
  box.shape = WallShape::box;
  box.point = {0.01, -0.004, 0.0};
  box.box_max = {0.02, 0.004, 0.3};
  box.laws = hertz_laws(0.5, 0.0);
  s.walls = {box};
  auto sim = Simulation::create(s);
  sim.advance_to(0.02);
  CHECK(sim.particles().vx[0] == doctest::Approx(-0.5).epsilon(0.01));
  const auto& f = sim.wall_samples(sim.wall("pier"));
  double peak = 0;
  for (const auto& x : f) peak = std::max(peak, x.force.x);
  CHECK(peak > 0.0);  // the pier is pushed downstream
}

TEST_CASE("global gravity on two inclined stretches: slide down 37 degrees, stop on 8 degrees") {
  // Stretch 1 falls at 37° from x = 0 to the kink at x = 0.2 m; stretch 2 continues at 8°.
  const double mu = 0.5, t1 = 37 * deg, t2 = 8 * deg, len1 = 0.2 / std::cos(t1);
  const Vec3 kink{0.2, 0.0, 0.0};
  const Vec3 top = kink + Vec3{-len1 * std::cos(t1), 0, len1 * std::sin(t1)};
  const auto laws = hertz_laws(0.5, mu);
  WallSpec s1;
  s1.name = "stretch-37";
  s1.shape = WallShape::rectangle;
  s1.point = top;
  s1.edge_u = {len1 * std::cos(t1), 0, -len1 * std::sin(t1)};
  s1.edge_v = {0, 0.1, 0};
  s1.point.y = -0.05;
  s1.laws = laws;
  WallSpec s2 = s1;
  s2.name = "stretch-8";
  s2.point = {kink.x, -0.05, kink.z};
  s2.edge_u = {1.0 * std::cos(t2), 0, -1.0 * std::sin(t2)};
  // A sphere resting on stretch 1, a little below its top, rotation locked (it slides).
  const Vec3 n1{std::sin(t1), 0, std::cos(t1)};
  const Vec3 start = top + Vec3{0.02 * std::cos(t1), 0, -0.02 * std::sin(t1)} + n1 * R;
  SimulationSpec s;
  s.gravity_mps2 = {0, 0, -9.81};
  s.material = {rho, E, nu};
  s.particle_laws = laws;
  s.positions = {start};
  s.radii = {R};
  s.rotation_locked = {1};
  s.walls = {s1, s2};
  s.time_step_s = 1e-5;
  s.threads = 1;
  auto sim = Simulation::create(s);
  const auto& p = sim.particles();
  const auto speed = [&] { return std::sqrt(p.vx[0] * p.vx[0] + p.vz[0] * p.vz[0]); };
  sim.advance_to(0.05);
  const double v1 = speed(), ta = sim.time_s();
  sim.advance_to(0.15);
  CHECK((speed() - v1) / (sim.time_s() - ta) == doctest::Approx(9.81 * (std::sin(t1) - mu * std::cos(t1))).epsilon(0.01));
  // Run to the kink, then on the 8° stretch the friction brakes it to rest.
  while (p.x[0] < kink.x) sim.step(10);
  const double v_kink = speed(), x_kink = p.x[0];
  sim.advance_to(sim.time_s() + 1.0);
  CHECK(speed() < 1e-3);
  CHECK(p.x[0] > kink.x);
  // The corner costs the normal component of the velocity (a perfectly plastic turn of 29°):
  // the run-out on stretch 2 is at most the braking distance of the full speed.
  const double braking = 9.81 * (mu * std::cos(t2) - std::sin(t2));
  const double v_after = v_kink * std::cos(t1 - t2);
  const double run_out = (p.x[0] - x_kink) / std::cos(t2);
  CHECK(run_out <= v_kink * v_kink / (2 * braking) * 1.02);
  CHECK(run_out == doctest::Approx(v_after * v_after / (2 * braking)).epsilon(0.15));
}

TEST_CASE("a barrier of load cells holding a settled deposit carries a force its weight and friction admit") {
  // A 30° chute box, frictionless sides, base friction 0.4, barrier of 4 cells at x = L.
  const double L = 0.06, W = 0.03, theta = 30 * deg, mu_base = 0.4;
  SimulationSpec s;
  s.gravity_mps2 = {9.81 * std::sin(theta), 0, -9.81 * std::cos(theta)};
  s.material = {rho, E, nu};
  s.particle_laws = hertz_laws(0.5, 0.4);
  s.radii.assign(300, R);
  s.positions = rampart::engine::insert_random({0, 0, 0}, {L, W, 0.12}, s.radii, 9);
  s.walls = {plane("base", {0, 0, 0}, {0, 0, 1}, hertz_laws(0.5, mu_base)), plane("side-0", {0, 0, 0}, {0, 1, 0}, hertz_laws(0.5, 0)),
             plane("side-1", {0, W, 0}, {0, -1, 0}, hertz_laws(0.5, 0)), plane("back", {0, 0, 0}, {1, 0, 0}, hertz_laws(0.5, 0))};
  WallSpec barrier;
  barrier.name = "barrier";
  barrier.shape = WallShape::rectangle;
  barrier.point = {L, 0, 0};
  barrier.edge_u = {0, W, 0};
  barrier.edge_v = {0, 0, 0.2};
  barrier.load_cells = 4;
  barrier.laws = hertz_laws(0.5, 0);
  s.walls.push_back(barrier);
  s.time_step_s = 4e-5;
  s.wall_sample_interval_s = 0.01;
  s.threads = 2;
  auto sim = Simulation::create(s);
  sim.advance_to(1.0);
  const auto& samples = sim.wall_samples(sim.wall("barrier"));
  const auto& last = samples.back();
  double mass = 0;
  for (double m : sim.particles().m) mass += m;
  const double lo = mass * 9.81 * (std::sin(theta) - mu_base * std::cos(theta));
  const double hi = mass * 9.81 * (std::sin(theta) + mu_base * std::cos(theta));
  MESSAGE("barrier force ", last.force.x, " N; admissible ", lo, " .. ", hi, " N");
  CHECK(last.force.x > lo);
  CHECK(last.force.x < hi);
  double cells = 0;
  for (const auto& c : last.cell_force) cells += c.x;
  CHECK(cells == doctest::Approx(last.force.x).epsilon(1e-12));
  CHECK(last.cell_force[0].x > last.cell_force[1].x);  // the deposit pushes hardest low down
}
