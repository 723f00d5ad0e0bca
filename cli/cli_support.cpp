#include "cli_support.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <thread>

#include <cstdio>

#include <cmath>

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/data/scenario_run.h>
#include <rampart/engine/simulation.h>

namespace rampart::cli {

namespace {
std::atomic<bool> interrupted{false};
extern "C" void on_sigint(int) { interrupted.store(true); }
}  // namespace

std::string clock_text(double s) {
  if (!(s >= 0) || s > 1e6) return "?";
  const long t = static_cast<long>(s + 0.5);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60) : fmt::format("{}:{:02}", t / 60, t % 60);
}

RunCost estimate_run_cost(const data::Scenario& sc, std::uint64_t seed, int threads) {
  const auto sim = engine::Simulation::create(data::build_simulation_spec(sc, seed, threads));
  RunCost c;
  c.spheres = sim.particles().size();
  c.dt_s = sim.time_step_s();
  c.dt_recommended_s = sim.recommended_time_step_s();
  c.flow_steps = std::ceil(sc.duration_s / c.dt_s);
  c.settle_steps_max = sc.settles_first() ? std::ceil(sc.settle.max_time_s / c.dt_s) : 0.0;
  const double particle_steps = c.flow_steps * static_cast<double>(c.spheres);
  c.flow_s_one_thread = particle_steps / 5.6e6;
  c.flow_s_two_threads = particle_steps / 7.3e6;
  return c;
}

int cores_to_use(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

ProgressLine::ProgressLine(bool quiet) : on_(!quiet && isatty(fileno(stderr))) {}
std::function<void(const std::string&)> ProgressLine::callback() const {
  if (!on_) return {};
  return [](const std::string& line) {
    std::fprintf(stderr, "\r%s   ", line.c_str());
    std::fflush(stderr);
  };
}
void ProgressLine::finish() const {
  if (on_) std::fprintf(stderr, "\n");
}

StopOnInterrupt::StopOnInterrupt() {
  interrupted.store(false);
  std::signal(SIGINT, on_sigint);
}
StopOnInterrupt::~StopOnInterrupt() { std::signal(SIGINT, SIG_DFL); }
const std::atomic<bool>* StopOnInterrupt::flag() const { return &interrupted; }

namespace {
std::string& stored_command_line() {
  static std::string s;
  return s;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    const bool quote = a.empty() || a.find_first_of(" \t\"'$") != std::string::npos;
    s += (i ? " " : "") + (quote ? "'" + a + "'" : a);
  }
  stored_command_line() = s;
}

const std::string& command_line() { return stored_command_line(); }

void emit(const std::string& text, const std::optional<std::string>& path) {
  if (path) {
    data::write_file_atomically(*path, text);
  } else {
    std::fwrite(text.data(), 1, text.size(), stdout);
  }
}

CLI::Option* add_optional(CLI::App& app, const std::string& name, std::optional<double>& target,
                          const std::string& description) {
  return app.add_option_function<double>(name, [&target](const double& v) { target = v; }, description);
}

CLI::Option* add_optional(CLI::App& app, const std::string& name, std::optional<std::string>& target,
                          const std::string& description) {
  return app.add_option_function<std::string>(name, [&target](const std::string& v) { target = v; },
                                              description);
}

}  // namespace rampart::cli
