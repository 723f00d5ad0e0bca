#pragma once
// A simulation described as plain data, checked once by Simulation::create. SI units
// throughout; the unit of every field is in its comment. The solver never parses text.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <rampart/engine/clump.h>
#include <rampart/engine/contact_law.h>
#include <rampart/engine/vec3.h>

namespace rampart::engine {

enum class WallShape {
  plane,      // infinite, one-sided: particles live on the side `normal` points to
  rectangle,  // finite, two-sided, contact with its face, edges and corners
  box,        // axis-aligned solid block (an obstacle narrower than the flow)
  mesh,       // triangles (read from STL/OFF by data/); one contact per mesh: the closest point
};

struct WallSpec {
  std::string name;
  WallShape shape = WallShape::plane;
  Vec3 point;                 // plane: a point on it; rectangle: a corner; box: the min corner. m
  Vec3 normal{0, 0, 1};       // plane: unit normal towards the particles. -
  Vec3 edge_u, edge_v;        // rectangle: edges from `point`, m; load cells are stacked along edge_v
  Vec3 box_max;               // box: the max corner, m
  // mesh: triangles, m. Contact is with the closest point of the whole mesh, which is exact for
  // a flat or convex mesh (a barrier face); in a concave corner a sphere touching two faces
  // feels only the nearer. Load cells, if any, are stacked along edge_v from `point`.
  std::vector<std::array<Vec3, 3>> triangles;
  double youngs_modulus_Pa = 0.0;  // 0: the particles' value
  double poisson_ratio = -2.0;     // < −1: the particles' value
  ContactModelSpec laws;      // particle–this-wall contact laws
  int load_cells = 1;         // rectangle: equal cells along edge_v, each particle's force assigned by its centre
  bool removed_when_settled = false;  // a gate: removed when settling ends (t = 0)
  std::optional<double> removed_at_s; // or removed at this time, s
};

struct ParticleMaterial {
  double density_kg_per_m3 = 2500.0;
  double youngs_modulus_Pa = 5.0e6;
  double poisson_ratio = 0.3;
};

// Settling before the flow (Simulation::settle): run until the translational kinetic energy
// falls below a threshold (checked every interval), then remove the gates and start the clock at t = 0.
struct SettleSpec {
  double kinetic_energy_J = 1.0e-6;
  double check_interval_s = 0.02;
  double max_time_s = 5.0;
};

// A box the flow passes through, sampled at an interval: particle count, mean velocity
// (arithmetic, not mass-weighted) and flow height max(z + r).
struct RegionProbeSpec {
  std::string name;
  Vec3 min, max;              // m
  double interval_s = 0.01;
};

// A clump placed in the simulation: a rigid body made of the spheres of one shape.
struct ClumpPlacement {
  std::size_t shape = 0;                          // index into SimulationSpec::clump_shapes
  Vec3 position;                                  // centre of mass, m
  std::array<double, 4> orientation{1, 0, 0, 0};  // unit quaternion (w, x, y, z): shape frame → world
  Vec3 velocity;                                  // m/s
  Vec3 angular_velocity;                          // rad/s, world frame
};

struct SimulationSpec {
  Vec3 gravity_mps2{0, 0, -9.81};
  ParticleMaterial material;
  std::vector<Vec3> positions;      // m
  std::vector<double> radii;        // m
  std::vector<Vec3> velocities;     // m/s (empty: at rest)
  std::vector<std::uint8_t> rotation_locked;  // 1: that sphere may not rotate (empty: all free)
  // Clumps (rigid multi-sphere bodies), after the free spheres. Their mass and inertia are those
  // of the union of their spheres (clump.h) at the particle density.
  std::vector<ClumpShape> clump_shapes;
  std::vector<ClumpPlacement> clumps;
  ContactModelSpec particle_laws;   // particle–particle
  std::vector<WallSpec> walls;
  std::vector<LawChoice> body_forces;  // by name: air_drag, viscous_drag, local_damping
  double time_step_s = 0.0;         // 0: chosen from the stiffest contact (time_step_safety)
  double time_step_safety = 0.15;   // fraction of the Rayleigh time; also ≤ contact time / 30
  double impact_speed_mps = 3.0;    // for the Hertz contact time in the time-step policy
  double neighbor_skin_m = 0.0;     // 0: 0.3 × the largest radius
  Vec3 domain_min{-1e9, -1e9, -1e9}, domain_max{1e9, 1e9, 1e9};  // particles leaving are deleted, m
  bool periodic_y = false;          // periodic across y between domain_min.y and domain_max.y
  // Overlap / radius beyond which the run stops as unstable. Soft Hertz spheres (flume-A, E = 5 MPa)
  // reach 0.2–0.3 in a 3 m/s impact, so the default only catches what is certainly wrong.
  double max_overlap_fraction = 0.4;
  SettleSpec settle;
  double wall_sample_interval_s = 0.001;  // load cells record the mean over this window, s
  std::vector<RegionProbeSpec> probes;
  int threads = 0;                  // 0: all cores
};

}  // namespace rampart::engine
