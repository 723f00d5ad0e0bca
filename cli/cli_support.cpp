#include "cli_support.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <thread>

#include <cstdio>

#include <rampart/data/atomic_file.h>

namespace rampart::cli {

namespace {
std::atomic<bool> interrupted{false};
extern "C" void on_sigint(int) { interrupted.store(true); }
}  // namespace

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
