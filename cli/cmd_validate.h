#pragma once
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace rampart::cli {

struct ValidateOptions {
  std::string plan;                 // a validation plan file; empty: the embedded data/validation.toml
  std::string rows;                 // comma-separated cases; empty: all
  std::string runs = "validation-runs";
  std::string results = "docs/validation";
  std::string doc = "docs/validation.md";
  int threads = 0;
  bool list = false;
  bool table_only = false;
};

std::shared_ptr<ValidateOptions> setup_validate(CLI::App& app);
int run_validate(const ValidateOptions& options);

}  // namespace rampart::cli
