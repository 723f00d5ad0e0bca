#pragma once
// What every subcommand shares: the exact command line, exit codes, and writing a result
// (stdout or an atomically written file).
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <rampart/data/scenario.h>

namespace rampart::cli {

enum ExitCode : int { ok = 0, internal_error = 1, input_error = 2, io_error = 3, physics_error = 4, validation_miss = 5 };

void set_command_line(int argc, char** argv);
const std::string& command_line();

// Prints to stdout, or writes atomically to `path` when given.
void emit(const std::string& text, const std::optional<std::string>& path);

// Ctrl-C during a run: while a StopOnInterrupt lives, SIGINT sets flag() instead of killing
// the process, so the run ends at its next sample and writes complete, partial files.
class StopOnInterrupt {
 public:
  StopOnInterrupt();
  ~StopOnInterrupt();
  StopOnInterrupt(const StopOnInterrupt&) = delete;
  StopOnInterrupt& operator=(const StopOnInterrupt&) = delete;
  const std::atomic<bool>* flag() const;
};

// --threads N of the commands that run several jobs: N, or all cores for 0.
int cores_to_use(int threads_option);

// One progress line on a terminal (rewritten in place), nothing when quiet or not a terminal.
class ProgressLine {
 public:
  explicit ProgressLine(bool quiet);
  std::function<void(const std::string&)> callback() const;  // empty when silent
  void finish() const;                                       // ends the line
 private:
  bool on_ = false;
};

// h:mm:ss (or m:ss) of a duration in seconds; "?" where it is not a finite one.
std::string clock_text(double seconds);

// The cost of one run of a scenario, for the dry runs: the engine built (particles inserted, the
// time step chosen), nothing run. The wall times are the flow's at the development machine's
// measured rate — flume-A at 5.6 M particle-steps/s on one thread, 7.3 M on two
// (docs/benchmarks.md) — a rough guide, not a promise.
struct RunCost {
  std::size_t spheres = 0;
  double dt_s = 0.0, dt_recommended_s = 0.0;
  double flow_steps = 0.0, settle_steps_max = 0.0;
  double flow_s_one_thread = 0.0, flow_s_two_threads = 0.0;
};
RunCost estimate_run_cost(const data::Scenario& scenario, std::uint64_t seed, int threads);

// An option whose value is kept in a std::optional (CLI11 2.1 has no optional support by default).
CLI::Option* add_optional(CLI::App& app, const std::string& name, std::optional<double>& target,
                          const std::string& description);
CLI::Option* add_optional(CLI::App& app, const std::string& name, std::optional<std::string>& target,
                          const std::string& description);

}  // namespace rampart::cli
