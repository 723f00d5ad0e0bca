#pragma once
// Inputs several test files use.
#include <string>

#include <rampart/data/atomic_file.h>
#include <rampart/design/hand_check.h>

namespace rampart::tests {

// The Innsbruck steel-sphere test (Geosciences 2022, 12, 278, Tables 2 and 8).
inline design::HandCheckInput innsbruck_hand_check_input() {
  design::HandCheckInput in;
  in.rho_bulk_kg_per_m3 = 4850;
  in.v_mps = 4.5;
  in.h_flow_m = 0.0097;
  in.h_deposit_m = 0.146;
  in.width_m = 0.325;
  in.slope_deg = 30.2;
  in.measured_F_peak_N = 249.81;
  in.measured_F_stat_N = 120.21;
  return in;
}

// The text of tests/data/scenarios/tiny.toml: 300 spheres, a run of seconds.
inline std::string tiny_scenario_text() {
  return data::read_file(std::string(RAMPART_SOURCE_DIR) + "/tests/data/scenarios/tiny.toml", "the tiny test scenario");
}

}  // namespace rampart::tests
