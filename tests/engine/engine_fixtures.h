#pragma once
// Small set-ups shared by the engine verification tests (flume-A material: SCENARIO.md §3–4).
#include <cmath>
#include <numbers>

#include <rampart/engine/simulation.h>

namespace rampart::engine::testing {

inline constexpr double R = 0.0025, rho = 2500.0, E = 5e6, nu = 0.3;
inline double sphere_mass(double r = R) { return rho * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

inline ContactModelSpec hertz_laws(double e, double mu) {
  ContactModelSpec m;
  m.normal = {"hertz", {}};
  m.damping = {"restitution", {{"restitution", e}}};
  m.tangential = mu > 0 ? LawChoice{"mindlin", {{"friction", mu}}} : LawChoice{"none", {}};
  return m;
}

// Hertz without damping or friction: contacts that keep the energy.
inline ContactModelSpec elastic_laws() {
  ContactModelSpec m;
  m.damping = {"none", {}};
  m.tangential = {"none", {}};
  return m;
}

inline ContactModelSpec linear_laws(double k, double e, double mu) {
  ContactModelSpec m;
  m.normal = {"linear", {{"stiffness", k}}};
  m.damping = {"restitution", {{"restitution", e}}};
  m.tangential = mu > 0 ? LawChoice{"linear", {{"friction", mu}}} : LawChoice{"none", {}};
  return m;
}

inline WallSpec plane(const char* name, Vec3 point, Vec3 normal, ContactModelSpec laws) {
  WallSpec w;
  w.name = name;
  w.shape = WallShape::plane;
  w.point = point;
  w.normal = normal;
  w.laws = laws;
  return w;
}

// One sphere above the base plane z = 0.
inline SimulationSpec single_sphere(Vec3 position, Vec3 velocity, Vec3 gravity, ContactModelSpec wall_laws, double dt) {
  SimulationSpec s;
  s.gravity_mps2 = gravity;
  s.material = {rho, E, nu};
  s.positions = {position};
  s.radii = {R};
  s.velocities = {velocity};
  s.particle_laws = wall_laws;
  s.walls = {plane("base", {0, 0, 0}, {0, 0, 1}, wall_laws)};
  s.time_step_s = dt;
  s.threads = 1;
  return s;
}

}  // namespace rampart::engine::testing
