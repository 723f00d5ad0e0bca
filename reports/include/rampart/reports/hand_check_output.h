#pragma once
// The hand-check result as JSON (the contract `rampart report` and the tests read) and as the
// terminal table.
#include <string>

#include <nlohmann/json.hpp>
#include <rampart/data/run_cache.h>
#include <rampart/design/hand_check.h>

namespace rampart::reports {

// Where a result came from, carried into every JSON result and report.
struct Provenance {
  std::string command;       // the exact command line
  std::string case_name;
  std::string case_origin;   // file path or embedded name
  std::string case_checksum; // FNV-1a 64 of the case text, hex; empty without a case file
};

nlohmann::ordered_json hand_check_json(const design::HandCheckResult& result, const Provenance& provenance);
std::string hand_check_text(const design::HandCheckResult& result, const Provenance& provenance);

// JSON numbers cannot be NaN or infinite: those become null.
nlohmann::ordered_json json_number(double value);
using data::fnv1a64_hex;  // the checksum of case and scenario files

}  // namespace rampart::reports
