#pragma once
// Internal state of a Simulation, shared by simulation.cpp (set-up, stepping, records),
// neighbors.cpp (cell list, pair list, history transfer) and contacts.cpp (force passes).
#include <memory>
#include <vector>

#include <rampart/engine/contact_batch.h>
#include <rampart/engine/error.h>
#include <rampart/engine/simulation.h>

namespace rampart::engine {

struct WallGeometry {
  WallShape shape = WallShape::plane;
  Vec3 p, n, uh, vh;   // point, unit normal, unit edges
  double lu = 0, lv = 0;
  Vec3 bmin, bmax;
  int cells = 1;
  // mesh: per triangle its first vertex, edges ab and ac, and bounding box.
  std::vector<Vec3> ta, tab, tac, tmin, tmax;
  // A mesh of many triangles is binned on a grid over its box (cells about a triangle's size):
  // a particle then tests the triangles of the cells its sphere's box overlaps, not all of them.
  Vec3 bin_min;
  double bin_size = 0.0;  // 0: no bins, every triangle is tested
  int bnx = 1, bny = 1, bnz = 1;
  std::vector<std::uint32_t> bin_start, bin_triangle;  // CSR: the triangles of each cell
  // Bounding box of a finite wall (rectangle, box, mesh), for skipping blocks of particles far
  // from it; a plane is unbounded and tested by its signed distance.
  Vec3 lo, hi;
};

struct WallState {
  WallSpec spec;
  WallGeometry g;
  ContactModel model;
  bool active = true;
  std::vector<double> history;  // one row of model.history_stride() per particle
  std::vector<std::uint8_t> touching;  // 1 where the particle touched this wall in the last step
  std::vector<WallSample> samples;
  std::vector<Vec3> window_cell_force;
  Vec3 window_moment;
  int window_steps = 0;
};

struct ProbeState {
  RegionProbeSpec spec;
  std::uint64_t every_steps = 1;
  std::vector<ProbeSample> samples;
};

// Rigid clumps: translation of the centre of mass, rotation by a unit quaternion with the
// angular momentum in the world frame; the member spheres follow (their own 1/m and 1/I are 0,
// so the sphere integrator leaves them alone).
using Rotation = std::array<double, 9>;  // row-major 3 × 3

struct Clumps {
  std::vector<Vec3> x, v, L;                  // centre of mass, m; velocity, m/s; angular momentum, kg·m²/s
  std::vector<Vec3> w;                        // angular velocity, rad/s, from L after each kick
  std::vector<std::array<double, 4>> q;       // principal frame → world
  std::vector<Rotation> rot;                  // R(q), kept with q
  std::vector<Vec3> inv_inertia;              // 1/principal moments, 1/(kg·m²)
  std::vector<double> mass;                   // kg
  std::vector<std::uint8_t> alive;            // 0 once the clump has left the domain (its members are deleted)
  std::vector<std::uint32_t> member_begin;    // members of clump c: ids member_begin[c] .. member_begin[c+1]−1
  std::vector<Vec3> offset;                   // per member (by id − first member id): position in the principal frame, m
  std::vector<Vec3> arm;                      // per member: R·offset, from the centre of mass in the world frame, m
  std::uint32_t first_member_id = 0;
  std::size_t size() const { return x.size(); }
  // A member's share of its clump's mass (each member carries the whole mass for its contacts).
  double member_share(std::int32_t body) const {
    return mass[body] / static_cast<double>(member_begin[body + 1] - member_begin[body]);
  }
};

struct Simulation::State {
  SimulationSpec spec;
  ParticleArrays p;
  double mass_share(std::size_t i) const { return p.body[i] < 0 ? p.m[i] : clumps.member_share(p.body[i]); }
  ContactModel pair_model;
  Clumps clumps;
  std::vector<WallState> walls;
  std::vector<std::unique_ptr<BodyForceLaw>> additive_forces;
  std::vector<std::unique_ptr<BodyForceLaw>> force_modifiers;
  Vec3 g;
  double dt = 0, dt_recommended = 0, t = 0;
  std::uint64_t steps = 0;
  std::uint64_t wall_window_steps = 1;
  int threads = 1;

  // Neighbour list: half list in CSR form over particles in cell order.
  double skin = 0, cell_size = 0;
  // compute_forces sums stats.strain_energy_bound_J only while this is set: at creation and on
  // the last step of each settling check, the moments the energy check takes its reference.
  bool measure_strain = false;
  int ncx = 1, ncy = 1, ncz = 1;
  Vec3 grid_min;
  // Slot k of owner i (pair_off[i] ≤ k < pair_off[i+1]) holds the pair (i, pair_j[k]), i < j.
  std::vector<std::uint32_t> pair_off, pair_j;
  std::vector<double> pair_history;                      // pair_model.history_stride() per slot
  // The owner i of a slot gets its force and torque directly in the pair pass; the partner j
  // gets the reaction in its reaction sums, which join its own forces in the wall pass. The pair
  // blocks are cut into one run per configured thread (of about equal cost), each taken whole
  // and in order by one thread, so a partner whose pairs all lie in one run gets its reactions
  // in slot order; one whose pairs span two runs (reaction_shared) has them deferred to the
  // runs' lists and summed afterwards in run order, which is slot order too: the same sums, bit
  // for bit, on any number of threads.
  std::vector<double> reaction_fx, reaction_fy, reaction_fz;  // per particle, N (zero between steps)
  std::vector<double> reaction_tx, reaction_ty, reaction_tz;  // per particle, N·m
  std::vector<std::uint8_t> reaction_shared;                  // 1: the particle's pairs span two runs
  std::vector<std::uint32_t> run_block_start;                 // run t: pair blocks [t], [t+1])
  struct DeferredReaction {
    std::uint32_t j;
    double f[3], t[3], m[3];  // force, the torque of the force, the rolling torque
  };
  std::vector<std::vector<DeferredReaction>> deferred_reactions;  // per run
  std::vector<std::uint32_t> pair_block_start;           // first owner particle of each pair block
  std::vector<std::uint8_t> pair_active;                 // 1 where the slot is in contact this step
  std::vector<double> x_ref, y_ref, z_ref;               // positions at the last rebuild
  std::uint64_t rebuilds = 0;
  std::vector<std::uint32_t> index_of_id;  // rebuild scratch

  std::vector<ProbeState> probes;
  std::vector<std::unique_ptr<ContactBatch>> batches;  // one per thread
  std::vector<double> wall_partials;                    // per particle block: per wall, per cell, force + moment
  StepStats stats;

  double energy_ref = 0, potential_ref = 0;  // for the energy-growth check
  std::size_t deleted = 0;
  double deleted_mass = 0;

  void rebuild_neighbors();        // neighbors.cpp
  void compute_forces();           // contacts.cpp
  Instability instability(const std::string& cause) const;  // simulation.cpp: the error to throw
  int move_clump_members(bool positions, double moved_limit2);  // simulation.cpp: members follow their bodies
  void kick_clumps(double h);               // simulation.cpp: sums member forces, half kick
};

inline constexpr std::size_t block_size = ContactBatch::capacity;

}  // namespace rampart::engine
