#pragma once
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace rampart::cli {

struct DiagnoseOptions {
  std::string scenario, recording;
  std::optional<std::string> probe, observed, out, mechanisms, run_cache;
  std::optional<double> budget_runs, seeds;
  std::optional<double> max_seeds;
  std::optional<double> signature_seeds;
  std::optional<double> gate_time_s;
  std::optional<double> run_cache_max_mb;
  int threads = 0;
  bool quick = false;
  bool quiet = false;
  bool no_run_cache = false;
  bool dry_run = false;
};

std::shared_ptr<DiagnoseOptions> setup_diagnose(CLI::App& app);
int run_diagnose(const DiagnoseOptions& options);

}  // namespace rampart::cli
