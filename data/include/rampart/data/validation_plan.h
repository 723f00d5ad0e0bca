#pragma once
// The validation table's rows (data/validation.toml): which scenario, how many seeds, which
// summary quantities against which published targets and tolerances.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rampart::data {

struct ValidationCheck {
  std::string key;                 // summary.json key
  std::optional<std::size_t> index;  // element of a list key: F_late_cell_N[0]
  std::string scenario;            // the row's scenario unless given
  bool own_scenario = false;       // given: the label names it
  bool per_width = false;          // divide by barrier_width_m
  std::string relative_to;         // divide by the same quantity of this scenario
  enum class Kind { mean_sd, value, range, at_least } kind = Kind::value;
  double mean = 0, sd = 0, n_sd = 2;  // mean_sd
  double value = 0;                   // value
  double lo = 0, hi = 0;              // range; at_least: lo
  double rel_tol = 0;                 // value; range: allowed distance from the nearer end, relative
  std::string label() const;          // "F_late_cell_N[0] per width", "h_flow_over_d of innsbruck-steel-30-slice"
};

struct ValidationRow {
  std::string case_name, scenario, source;
  std::vector<std::string> also;   // further scenarios the checks need
  int seeds = 3;
  std::vector<ValidationCheck> checks;
  std::vector<std::string> scenarios() const;  // scenario, then also
};

std::vector<ValidationRow> parse_validation_plan(std::string_view text, const std::string& origin);
std::vector<ValidationRow> load_validation_plan();  // the embedded data/validation.toml
std::vector<ValidationRow> load_validation_plan(const std::filesystem::path& file);  // another plan, same format

}  // namespace rampart::data
