#pragma once
// The DEM solver: Simulation::create(spec) checks and freezes the set-up, then settle() and
// advance_to(t) run it. Outputs are read through typed records: load cells of each wall and the
// region probes, sampled as a lab would record them.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <rampart/engine/particles.h>
#include <rampart/engine/registry.h>
#include <rampart/engine/spec.h>

namespace rampart::engine {

struct WallId {
  std::size_t index;
};
struct ProbeId {
  std::size_t index;
};

// Mean force and moment the particles put on a wall over one sampling window.
struct WallSample {
  double t_s;                    // end of the window
  std::vector<Vec3> cell_force;  // N, one per load cell, force ON the wall
  Vec3 force;                    // N, total
  Vec3 moment;                   // N·m about the wall's `point`
};

struct ProbeSample {
  double t_s;
  std::size_t n_particles;
  Vec3 v_mean;        // m/s
  double h_max_m;     // max(z + r), m
  double mass_kg;     // of the spheres inside (a clump's spheres each with their share)
};

struct StepStats {
  double max_overlap_fraction = 0.0;
  // Σ max(0, F_n)·δ over the contacts, J: at least the elastic energy they store (∫F dδ ≤ F·δ for
  // a normal force that grows with the overlap — Hertz stores 2/5 of it, a linear spring 1/2).
  // Summed only at creation and on the last step of each settling check (else 0): the energy
  // check's reference moments, kept off the other steps' force loops.
  double strain_energy_bound_J = 0.0;
  std::size_t pair_contacts = 0;
  std::size_t wall_contacts = 0;
  std::size_t pair_slots = 0;        // pairs in the neighbour list (within the skin)
  std::uint64_t rebuilds = 0;        // neighbour-list builds since the start
};

class Simulation {
 public:
  static Simulation create(const SimulationSpec& spec, const LawRegistry& registry = LawRegistry::builtin());
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  ~Simulation();

  // Runs the settling phase of the spec; returns the settling time, s. The clock is then 0.
  // on_check, if given, is called at each kinetic-energy check with the settling time so far;
  // returning false ends settling there (an interrupted run), without opening the gates.
  double settle(const std::function<bool(double t_s)>& on_check = {});
  void advance_to(double t_s);
  void step(std::uint64_t n = 1);

  double time_s() const;
  double time_step_s() const;
  // The automatic step: the spec's safety factor times the smallest sphere's Rayleigh time (Hertz),
  // and at most a tenth of the shortest contact at the impact speed. An explicit step may differ.
  double recommended_time_step_s() const;
  std::uint64_t steps() const;
  int threads() const;
  const ParticleArrays& particles() const;  // in solver order (sorted by cell); use `id`
  // Mass that sphere i stands for in a sum over spheres, kg: its own, or its share of its clump
  // (ParticleArrays::m of a clump member is the whole clump's mass, which its contacts see).
  double mass_share_kg(std::size_t i) const;
  double kinetic_energy_J() const;          // translational
  double rotational_energy_J() const;
  double potential_energy_J() const;        // −Σ m g·x
  std::size_t deleted_particles() const;
  double deleted_mass_kg() const;
  const StepStats& last_step() const;

  WallId wall(const std::string& name) const;
  const std::vector<WallSample>& wall_samples(WallId id) const;
  ProbeId probe(const std::string& name) const;
  const std::vector<ProbeSample>& probe_samples(ProbeId id) const;

  struct State;

 private:
  explicit Simulation(std::unique_ptr<State> s);
  std::unique_ptr<State> s_;
};

// The Rayleigh time of a sphere, π·R·√(ρ/G)/(0.1631ν + 0.8766), G = E/(2(1+ν)) (SCENARIO.md §4).
double rayleigh_time_s(double radius_m, double density, double youngs_Pa, double poisson);

}  // namespace rampart::engine
