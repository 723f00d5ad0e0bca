#include <cmath>
#include <numbers>

#include <doctest/doctest.h>
#include <rampart/engine/clump.h>
#include <rampart/engine/error.h>
#include <rampart/engine/generation.h>
#include <rampart/engine/simulation.h>

#include "engine_fixtures.h"

using namespace rampart;
using namespace rampart::engine;
using rampart::engine::testing::E;
using rampart::engine::testing::elastic_laws;
using rampart::engine::testing::hertz_laws;
using rampart::engine::testing::nu;
using rampart::engine::testing::plane;
using rampart::engine::testing::R;
using rampart::engine::testing::rho;

namespace {
constexpr double pi = std::numbers::pi;
double sphere_volume(double r) { return 4.0 / 3.0 * pi * r * r * r; }
}  // namespace

TEST_CASE("one sphere: volume 4/3 pi R^3, inertia 2/5 V R^2 on every axis") {
  const auto p = union_mass_properties({"one", {{0.1, -0.2, 0.3}}, {1.0}});
  CHECK(p.volume_m3 == doctest::Approx(sphere_volume(1.0)).epsilon(1e-5));
  CHECK(p.centre_m.x == doctest::Approx(0.1).epsilon(1e-6));
  for (int i = 0; i < 3; ++i) CHECK(p.inertia[i][i] == doctest::Approx(0.4 * sphere_volume(1.0)).epsilon(1e-4));
  CHECK(std::abs(p.inertia[0][1]) < 1e-6);
}

TEST_CASE("fully overlapping spheres count once") {
  const auto same = union_mass_properties({"same", {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {1.0, 1.0, 1.0}});
  CHECK(same.volume_m3 == doctest::Approx(sphere_volume(1.0)).epsilon(1e-5));
  const auto inside = union_mass_properties({"inside", {{0, 0, 0}, {0.3, 0.1, 0}}, {1.0, 0.5}});
  CHECK(inside.volume_m3 == doctest::Approx(sphere_volume(1.0)).epsilon(1e-5));
  CHECK(std::abs(inside.centre_m.x) < 1e-6);
}

TEST_CASE("two overlapping spheres: volume minus the lens, centre between them") {
  const double r = 1.0, d = 1.2;
  const double lens = pi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
  const auto p = union_mass_properties({"pair", {{-d / 2, 0, 0}, {d / 2, 0, 0}}, {r, r}});
  CHECK(p.volume_m3 == doctest::Approx(2 * sphere_volume(r) - lens).epsilon(1e-5));
  CHECK(std::abs(p.centre_m.x) < 1e-6);
  CHECK(p.inertia[1][1] == doctest::Approx(p.inertia[2][2]).epsilon(1e-5));
  CHECK(p.inertia[0][0] < p.inertia[1][1]);  // slender along x
}

TEST_CASE("Wu et al. 2016 tetrahedral clumps: d = 0, 0.5R, R, 1.5R, 2R") {
  const double R = 1.0;
  CHECK(union_mass_properties(wu2016_clump(R, 0.0)).volume_m3 == doctest::Approx(sphere_volume(R)).epsilon(1e-5));
  CHECK(union_mass_properties(wu2016_clump(R, 2.0)).volume_m3 == doctest::Approx(4 * sphere_volume(R)).epsilon(1e-5));
  // Wu et al. obtained these by curve fitting; the integral of the union agrees to 0.1 %.
  CHECK(union_mass_properties(wu2016_clump(R, 0.5)).volume_m3 == doctest::Approx(7.4374).epsilon(1e-3));
  CHECK(union_mass_properties(wu2016_clump(R, 1.0)).volume_m3 == doctest::Approx(11.167).epsilon(1e-3));
  CHECK(union_mass_properties(wu2016_clump(R, 1.5)).volume_m3 == doctest::Approx(14.7668).epsilon(1e-3));
  // A regular tetrahedron of spheres has an isotropic inertia tensor.
  const auto p = union_mass_properties(wu2016_clump(R, 1.5));
  CHECK(p.inertia[0][0] == doctest::Approx(p.inertia[1][1]).epsilon(1e-4));
  CHECK(p.inertia[0][0] == doctest::Approx(p.inertia[2][2]).epsilon(1e-4));
  CHECK(std::abs(p.inertia[0][1]) < 1e-4 * p.inertia[0][0]);
  CHECK_THROWS_AS(wu2016_clump(R, 2.5), InputError);
}

namespace {

// Four spheres in a 2 x 2 square in the x–y plane: a flat-bottomed clump that slides, not rolls.
ClumpShape flat_clump(double r) {
  const double a = 0.6 * r;  // overlapping neighbours (centre spacing 1.2 r)
  return {"flat", {{-a, -a, 0}, {a, -a, 0}, {-a, a, 0}, {a, a, 0}}, {r, r, r, r}};
}

}  // namespace

TEST_CASE("a clump's weight on the base is that of the union of its spheres") {
  SimulationSpec s;
  s.material = {rho, E, nu};
  s.particle_laws = hertz_laws(0.5, 0.4);
  s.walls = {plane("base", {0, 0, 0}, {0, 0, 1}, hertz_laws(0.5, 0.4))};
  s.clump_shapes = {flat_clump(R)};
  s.clumps = {{0, {0, 0, R * 1.01}, {1, 0, 0, 0}, {}, {}}};
  s.time_step_s = 1e-5;
  s.wall_sample_interval_s = 0.01;
  s.threads = 1;
  auto sim = Simulation::create(s);
  sim.advance_to(0.3);
  const double volume = union_mass_properties(flat_clump(R)).volume_m3;
  CHECK(volume < 4 * sphere_volume(R));
  CHECK(-sim.wall_samples(sim.wall("base")).back().force.z == doctest::Approx(rho * volume * 9.81).epsilon(1e-3));
}

TEST_CASE("a flat-bottomed clump slides down an incline at g(sin - mu cos)") {
  const double theta = 30.0 * pi / 180.0, mu = 0.3;
  SimulationSpec s;
  s.gravity_mps2 = {9.81 * std::sin(theta), 0, -9.81 * std::cos(theta)};
  s.material = {rho, E, nu};
  s.particle_laws = hertz_laws(0.5, mu);
  s.walls = {plane("base", {0, 0, 0}, {0, 0, 1}, hertz_laws(0.5, mu))};
  s.clump_shapes = {flat_clump(R)};
  s.clumps = {{0, {0, 0, R}, {1, 0, 0, 0}, {}, {}}};
  s.time_step_s = 1e-5;
  s.threads = 1;
  auto sim = Simulation::create(s);
  const auto vx = [&] {
    const auto& p = sim.particles();
    double v = 0;
    for (std::size_t i = 0; i < p.size(); ++i) v += p.vx[i];
    return v / static_cast<double>(p.size());
  };
  sim.advance_to(0.05);
  const double v1 = vx(), t1 = sim.time_s();
  sim.advance_to(0.25);
  CHECK((vx() - v1) / (sim.time_s() - t1) == doctest::Approx(9.81 * (std::sin(theta) - mu * std::cos(theta))).epsilon(0.01));
}

TEST_CASE("a clump sliding fast on a frictionless base does not start to spin") {
  // The base's force passes through the centre of a one-sphere clump, so nothing turns it. The
  // kick's torque must take each force's lever arm where the force was computed: from positions
  // already drifted by v·dt (as before 2026-12-21) the arm gains v·dt and the normal force a
  // torque v·dt·W, which spun this clump up to 19.6 rad/s in 0.2 s.
  SimulationSpec s;
  s.gravity_mps2 = {0, 0, -9.81};
  s.material = {rho, E, nu};
  s.particle_laws = hertz_laws(0.5, 0.0);
  s.walls = {plane("base", {0, 0, 0}, {0, 0, 1}, hertz_laws(0.5, 0.0))};
  s.clump_shapes = {{"one", {{0, 0, 0}}, {R}}};
  s.clumps = {{0, {0, 0, R}, {1, 0, 0, 0}, {5.0, 0, 0}, {}}};
  s.time_step_s = 1e-5;
  s.threads = 1;
  auto sim = Simulation::create(s);
  sim.advance_to(0.2);
  const auto& p = sim.particles();
  REQUIRE(sim.last_step().wall_contacts == 1);
  CHECK(p.vx[0] == doctest::Approx(5.0).epsilon(1e-6));
  const double spin = std::sqrt(p.wx[0] * p.wx[0] + p.wy[0] * p.wy[0] + p.wz[0] * p.wz[0]);
  MESSAGE("spin after 0.2 s: ", spin, " rad/s");
  CHECK(spin < 1e-6);
}

TEST_CASE("an asymmetric clump spinning freely after a bounce keeps its kinetic energy") {
  // Three unequal spheres (three different principal moments) dropped obliquely, tilted, onto a
  // base: the bounce sets it tumbling; in free flight without gravity its energy must stay.
  SimulationSpec s;
  s.gravity_mps2 = {0, 0, 0};
  s.material = {rho, E, nu};
  s.particle_laws = hertz_laws(0.5, 0.4);
  s.clump_shapes = {{"asymmetric", {{-0.6 * R, 0, 0}, {0.6 * R, 0, 0}, {0, 0.5 * R, 0}}, {R, R, 0.7 * R}}};
  s.clumps = {{0, {0, 0, 0.01}, {0.9, 0.1, 0.3, 0.2}, {0.3, 0.2, -1.0}, {}}};
  s.walls = {plane("base", {0, 0, 0}, {0, 0, 1}, hertz_laws(0.9, 0.5))};
  s.time_step_s = 1e-5;
  s.threads = 1;
  auto sim = Simulation::create(s);
  sim.advance_to(0.02);
  REQUIRE(sim.last_step().wall_contacts == 0);
  const auto& p = sim.particles();
  const double spin = std::sqrt(p.wx[0] * p.wx[0] + p.wy[0] * p.wy[0] + p.wz[0] * p.wz[0]);
  MESSAGE("spin after the bounce: ", spin, " rad/s");
  CHECK(spin > 10.0);  // about one turn in the 0.18 s of free flight below
  const double e0 = sim.kinetic_energy_J() + sim.rotational_energy_J();
  sim.advance_to(0.2);
  CHECK(sim.last_step().wall_contacts == 0);
  CHECK(sim.kinetic_energy_J() + sim.rotational_energy_J() == doctest::Approx(e0).epsilon(1e-3));
}

namespace {
// 60 of Wu et al.'s clump 4 inserted at random orientations (seed 3) into a 4 cm × 4 cm box.
SimulationSpec clumps_in_a_box(int threads) {
  const auto shape = wu2016_clump(R, 1.5);
  SimulationSpec s;
  s.material = {rho, E, nu};
  s.particle_laws = hertz_laws(0.5, 0.4);
  const double L = 0.04;
  s.walls = {plane("base", {0, 0, 0}, {0, 0, 1}, hertz_laws(0.5, 0.4)), plane("x0", {0, 0, 0}, {1, 0, 0}, hertz_laws(0.5, 0)),
             plane("x1", {L, 0, 0}, {-1, 0, 0}, hertz_laws(0.5, 0)), plane("y0", {0, 0, 0}, {0, 1, 0}, hertz_laws(0.5, 0)),
             plane("y1", {0, L, 0}, {0, -1, 0}, hertz_laws(0.5, 0))};
  s.clump_shapes = {shape};
  s.clumps = insert_random_clumps({0, 0, 0}, {L, L, 0.1}, shape, 0, 60, 3);
  s.time_step_s = 2e-5;
  s.threads = threads;
  return s;
}
}  // namespace

TEST_CASE("clumps inserted at random settle into a deposit whose weight is theirs") {
  auto s = clumps_in_a_box(2);
  REQUIRE(s.clumps.size() == 60);
  s.wall_sample_interval_s = 0.02;
  const auto shape = s.clump_shapes[0];
  auto sim = Simulation::create(s);
  CHECK(sim.particles().size() == 240);
  sim.advance_to(0.8);
  const double weight = 60 * rho * union_mass_properties(shape).volume_m3 * 9.81;
  CHECK(-sim.wall_samples(sim.wall("base")).back().force.z == doctest::Approx(weight).epsilon(0.02));
  CHECK(sim.kinetic_energy_J() < 1e-6);
}

TEST_CASE("clumps falling into a pile move the same bit for bit on 1, 2 and 3 threads") {
  // The members are placed in the particles' order, each thread its own stretch of the arrays,
  // and the clumps are kicked and turned each by one thread: no sum may depend on the split.
  const auto member_positions = [](int threads) {
    auto sim = Simulation::create(clumps_in_a_box(threads));
    sim.advance_to(0.2);  // the fall and the first impacts on the base and on each other
    const auto& p = sim.particles();
    std::vector<double> x(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) x[p.id[i]] = p.x[i] + 2.0 * p.y[i] + 3.0 * p.z[i] + p.wx[i] + p.wy[i] + p.wz[i];
    return x;
  };
  const auto one = member_positions(1);
  CHECK(one == member_positions(2));
  CHECK(one == member_positions(3));
}

namespace {
// The asymmetric three-sphere clump spinning freely (no gravity, nothing to touch) until t_end
// with time step dt: returns member 0's offset from member 1 (the orientation, seen in the world).
Vec3 free_top_after(double dt, double t_end) {
  SimulationSpec s;
  s.gravity_mps2 = {0, 0, 0};
  s.material = {rho, E, nu};
  s.particle_laws = hertz_laws(0.5, 0.4);
  s.clump_shapes = {{"asymmetric", {{-0.6 * R, 0, 0}, {0.6 * R, 0, 0}, {0, 0.5 * R, 0}}, {R, R, 0.7 * R}}};
  ClumpPlacement c{0, {0, 0, 0}, {0.9, 0.1, 0.3, 0.2}, {0, 0, 0}, {20.0, 35.0, -50.0}};
  s.clumps = {c};
  s.time_step_s = dt;
  s.threads = 1;
  auto sim = Simulation::create(s);
  sim.step(static_cast<std::uint64_t>(std::llround(t_end / dt)));
  const auto& p = sim.particles();
  Vec3 m[2];
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.id[i] < 2) m[p.id[i]] = {p.x[i], p.y[i], p.z[i]};
  }
  return m[0] - m[1];
}
}  // namespace

TEST_CASE("a free asymmetric top turns with second-order accuracy in the time step") {
  // Torque-free: L is constant and ω = R·I⁻¹·Rᵀ·L changes with the orientation (the top
  // nutates). Halving Δt must cut the orientation error about fourfold (second order); a
  // rotation about the current ω alone is first order (twofold).
  const double t_end = 0.1;  // about half a turn at |ω| ≈ 64 rad/s
  const Vec3 ref = free_top_after(2.5e-7, t_end);
  const double e1 = norm(free_top_after(8e-6, t_end) - ref);
  const double e2 = norm(free_top_after(4e-6, t_end) - ref);
  const double e3 = norm(free_top_after(2e-6, t_end) - ref);
  MESSAGE("orientation error at dt = 8, 4, 2 us: ", e1, ", ", e2, ", ", e3, " m (member offset ", norm(ref), " m)");
  CHECK(e1 / e2 > 3.5);
  CHECK(e2 / e3 > 3.5);
  CHECK(e1 < 1e-4 * norm(ref));
}

TEST_CASE("a free top's turn stays second order across the small-angle series' limit") {
  // Below a half-angle of 0.01 rad a step's turn takes cos and sin from their series, above it
  // from the functions; at |ω| ≈ 64 rad/s the limit lies between dt = 2e-4 s (series) and 4e-4 s
  // (functions). A turn that slips at the switch (a wrong factor, a lost term of low order)
  // would break the fourfold drop of the error there.
  const double t_end = 0.1;
  const Vec3 ref = free_top_after(2.5e-6, t_end);
  double e[4];
  const double dts[4] = {8e-4, 4e-4, 2e-4, 1e-4};
  for (int k = 0; k < 4; ++k) e[k] = norm(free_top_after(dts[k], t_end) - ref);
  MESSAGE("orientation error at dt = 800, 400, 200, 100 us: ", e[0], ", ", e[1], ", ", e[2], ", ", e[3], " m");
  for (int k = 0; k < 3; ++k) CHECK(e[k] / e[k + 1] == doctest::Approx(4.0).epsilon(0.15));
}

TEST_CASE("a clump whose centre leaves the domain is deleted whole; the one inside stays") {
  SimulationSpec s;
  s.gravity_mps2 = {0, 0, 0};
  s.material = {rho, E, nu};
  s.particle_laws = hertz_laws(0.5, 0.4);
  s.clump_shapes = {wu2016_clump(R, 1.0)};
  s.clumps = {{0, {0.05, 0.05, 0.05}, {1, 0, 0, 0}, {2.0, 0, 0}, {}}, {0, {0.05, 0.05, 0.02}, {1, 0, 0, 0}, {}, {}}};
  s.radii = {R};
  s.positions = {{0.05, 0.02, 0.05}};  // a free sphere at rest
  s.domain_min = {0, 0, 0};
  s.domain_max = {0.1, 0.1, 0.1};
  s.time_step_s = 1e-5;
  s.threads = 1;
  auto sim = Simulation::create(s);
  REQUIRE(sim.particles().size() == 9);
  const double clump_mass = rho * union_mass_properties(wu2016_clump(R, 1.0)).volume_m3;
  const double e_moving = 0.5 * clump_mass * 4.0;
  CHECK(sim.kinetic_energy_J() == doctest::Approx(e_moving).epsilon(1e-9));
  sim.advance_to(0.03);  // the first clump's centre passes x = 0.1 m at t = 0.025 s
  CHECK(sim.particles().size() == 5);
  CHECK(sim.deleted_particles() == 4);
  CHECK(sim.deleted_mass_kg() == doctest::Approx(clump_mass).epsilon(1e-12));
  CHECK(sim.kinetic_energy_J() == 0.0);  // neither the deleted clump nor its members count
  for (std::size_t i = 0; i < sim.particles().size(); ++i) CHECK(sim.particles().x[i] < 0.06);
  sim.advance_to(0.04);  // and the run goes on
  CHECK(sim.particles().size() == 5);
}

TEST_CASE("a clump crossing a periodic width is wrapped by its centre and meets a sphere across the boundary") {
  const double L = 0.032;  // Kontoe et al.'s slice
  SimulationSpec s;
  s.gravity_mps2 = {0, 0, 0};
  s.material = {rho, E, nu};
  s.particle_laws = elastic_laws();
  s.clump_shapes = {wu2016_clump(R, 1.0)};
  s.clumps = {{0, {0.02, 0.020, 0.02}, {1, 0, 0, 0}, {0, 1.0, 0}, {}}};
  s.radii = {R};
  s.positions = {{0.02, 0.004, 0.02}};  // behind the clump: met only across y = L
  s.periodic_y = true;
  s.domain_min = {0, 0, 0};
  s.domain_max = {0.04, L, 0.04};
  s.time_step_s = 1e-6;
  s.threads = 1;
  auto sim = Simulation::create(s);
  REQUIRE(sim.last_step().pair_contacts == 0);
  const auto sphere_vy = [&] {
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.body[i] < 0) return p.vy[i];
    }
    return std::nan("");
  };
  // The clump's members (1.5 mm from its centre) reach the sphere, seen across y = L, when the
  // centre is at about y = L + 4 − 6.5 mm, after about 0.0095 s; before that nothing touches.
  sim.advance_to(0.005);
  CHECK(sphere_vy() == 0.0);
  const std::uint64_t rebuilds_before = sim.last_step().rebuilds;
  sim.advance_to(0.03);
  CHECK(sphere_vy() > 0.5);  // pushed along +y by the clump that came round the boundary
  // The members keep the positions their wrapped centre gives them: the list is not rebuilt
  // every step (one rebuild per half skin travelled: 0.025 s at about 1 m/s and a 0.75 mm
  // skin make about 70).
  CHECK(sim.last_step().rebuilds - rebuilds_before < 200);
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(p.y[i] > -0.01);
    CHECK(p.y[i] < L + 0.01);
  }
}
