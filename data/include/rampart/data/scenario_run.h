#pragma once
// Runs a scenario: builds the engine set-up, settles the reservoir (or starts from the packing
// file), opens the gate and records what a lab would — load cells, probes, the deposit — into
// a design::RunRecord. Progress, snapshots and an interruption go through RunControl, so the
// CLI, the design run and the diagnosis all run scenarios the same way.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <rampart/data/scenario.h>
#include <rampart/design/run_record.h>
#include <rampart/engine/error.h>
#include <rampart/engine/simulation.h>

namespace rampart::data {

struct RunControl {
  // Called about every progress_interval_wall_s of wall time: the phase ("settling" or "flow"),
  // the simulated time of that phase and its end, the particle count and the wall time so far.
  std::function<void(std::string_view phase, double t_s, double t_end_s, std::size_t n, double wall_s)> progress;
  double progress_interval_wall_s = 0.5;
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT): the run ends at the next sample
  // Called at t = 0 and every snapshot_interval_s (the scenario's) with the snapshot number.
  std::function<void(const engine::Simulation&, std::size_t index)> snapshot;
};

struct RunResult {
  design::RunRecord record;
  bool partial = false;          // stopped before duration_s
  double t_end_s = 0.0;          // simulated time reached after the gate opened
  // When the run stopped at rest (Scenario::stop_at_rest): the time rest was confirmed; the
  // records from there to duration_s hold the values at rest.
  std::optional<double> rest_from_s;
  double rest_window_s = 0.0;  // the window over which rest was judged
  double rest_energy_J = 0.0;  // the kinetic energy the run stayed below over that window
  double settle_time_s = 0.0;
  std::uint64_t settle_steps = 0, flow_steps = 0;
  double dt_s = 0.0;
  double dt_recommended_s = 0.0;  // the engine's automatic step for this scenario
  double wall_s = 0.0;
  std::size_t n_particles = 0;   // at t = 0
  std::size_t n_deleted = 0;     // left through the outflow
  double total_mass_kg = 0.0;
  double d_mean_m = 0.0;         // mean sphere diameter at t = 0 (a clump's spheres for clumps)
  int threads = 0;
  std::uint64_t seed = 0;
};

// A warning when an explicit time step (the scenario's time_step_s) is longer than the engine's
// automatic one, which the run then does not respect; nothing when it is within it. The run may
// still complete (the automatic step is conservative), but its contacts are resolved by fewer
// steps than the engine asks for and an impact may go unstable or lose accuracy.
std::optional<std::string> time_step_warning(double dt_s, double dt_recommended_s);

// How a run of this scenario is summarised (its late window and arrival threshold).
design::SummaryOptions summary_options(const Scenario& scenario);

RunResult run_scenario(const Scenario& scenario, std::uint64_t seed, int threads, const RunControl& control = {});

// run_scenario for a scenario a program varied itself (the diagnosis's candidate runs): where the
// run goes unstable it is run again at the engine's suggested time step, at most `max_reruns`
// times, `on_rerun` told each time. A scenario as the user wrote it is not rerun: its
// instability stops the run with the cause and the suggestion, for the user to decide.
RunResult run_scenario_rerunning_unstable(const Scenario& scenario, std::uint64_t seed, int threads, const RunControl& control,
                                          int max_reruns, const std::function<void(const Instability&)>& on_rerun);

// The deposit quantities of SCENARIO.md §6 from the particles now in the simulation: height
// max(along-normal z + r) within deposit_window_m upstream of the barrier, retained mass
// upstream of it, and the bulk density in that window.
void measure_deposit(const Scenario& scenario, const engine::Simulation& sim, design::RunRecord& record);

}  // namespace rampart::data
