#pragma once
// What every subcommand shares: the exact command line, exit codes, and writing a result
// (stdout or an atomically written file).
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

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

// An option whose value is kept in a std::optional (CLI11 2.1 has no optional support by default).
CLI::Option* add_optional(CLI::App& app, const std::string& name, std::optional<double>& target,
                          const std::string& description);
CLI::Option* add_optional(CLI::App& app, const std::string& name, std::optional<std::string>& target,
                          const std::string& description);

}  // namespace rampart::cli
