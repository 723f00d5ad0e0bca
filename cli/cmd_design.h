#pragma once
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace rampart::cli {

struct DesignOptions {
  std::optional<std::string> design_case;  // none: the embedded default innsbruck-proto-40
  std::optional<std::string> out, lambda, report, stiffness_rule;
  std::optional<double> seeds, budget;
  int threads = 0;
  bool example = false;
  bool quiet = false;
  bool dry_run = false;
  bool check_routes = false;
};

std::shared_ptr<DesignOptions> setup_design(CLI::App& app);
int run_design(const DesignOptions& options);

}  // namespace rampart::cli
