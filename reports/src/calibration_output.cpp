#include <rampart/reports/calibration_output.h>

#include <cmath>

#include <fmt/format.h>
#include <rampart/reports/hand_check_output.h>
#include <rampart/reports/text_table.h>

namespace rampart::reports {

using json = nlohmann::ordered_json;

namespace {
json regression_json(const design::OriginRegression& r) {
  return {{"n_tests", r.n},
          {"value", r.slope},
          {"R2", json_number(r.r_squared)},
          {"ci95_low", r.ci_low},
          {"ci95_high", r.ci_high},
          {"median_abs_pct_deviation", r.median_abs_pct_dev},
          {"bootstrap_samples", r.bootstrap_samples},
          {"bootstrap_seed", r.seed}};
}

// A percentage to two decimals: a perfect fit's rounding (1.4e-14 %) reads 0.00.
std::string percent(double pct) { return std::isfinite(pct) ? fmt::format("{:.2f}", pct) : num(pct); }
}  // namespace

json calibration_json(const CalibrationOutcome& c, const std::string& command) {
  json j;
  j["kind"] = "calibration";
  j["rampart_version"] = RAMPART_VERSION;
  j["command"] = command;
  j["tests"] = c.tests_source;
  j["fr_definition"] = c.fr_definition;
  j["method"] = "least-squares regression through the origin, pairs bootstrap (Geosciences 2022 eq. 23, Table 3)";
  j["X"] = c.froude_x ? regression_json(*c.froude_x) : json(nullptr);
  if (c.k_onr) {
    json k = regression_json(*c.k_onr);
    k["convention"] = "onr";
    k["value_earth_pressure"] = 2.0 * c.k_onr->slope;
    j["K"] = k;
  } else {
    j["K"] = nullptr;
  }
  j["warnings"] = c.warnings;
  return j;
}

std::string calibration_text(const CalibrationOutcome& c) {
  std::string out = fmt::format("Calibration from {} (Fr definition: {})\n\n", c.tests_source, c.fr_definition);
  TextTable t({"coefficient", "n_tests", "value", "ci95_low", "ci95_high", "R2", "MdAPD_pct"});
  if (c.froude_x) {
    const auto& r = *c.froude_x;
    t.row({"X in alpha = X/Fr", std::to_string(r.n), num(r.slope), num(r.ci_low), num(r.ci_high), num(r.r_squared),
           percent(r.median_abs_pct_dev)});
  }
  if (c.k_onr) {
    const auto& r = *c.k_onr;
    t.row({"K (onr)", std::to_string(r.n), num(r.slope), num(r.ci_low), num(r.ci_high), num(r.r_squared),
           percent(r.median_abs_pct_dev)});
    t.row({"K (earth-pressure)", std::to_string(r.n), num(2 * r.slope), num(2 * r.ci_low), num(2 * r.ci_high),
           num(r.r_squared), percent(r.median_abs_pct_dev)});
  }
  out += t.str();
  out += "\nInterval: 2.5-97.5 % quantiles of a seeded pairs bootstrap; R2 about the mean of the measured forces.\n";
  for (const auto& w : c.warnings) out += "warning: " + w + "\n";
  return out;
}

}  // namespace rampart::reports
