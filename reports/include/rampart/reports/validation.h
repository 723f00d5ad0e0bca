#pragma once
// Validation rows evaluated from the runs' summary.json files, one result file per row, and
// the docs/validation.md table regenerated from all row results.
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <rampart/data/validation_plan.h>

namespace rampart::reports {

// The summary.json of `scenario` with `seed`, as the caller provides it (running it if needed).
using SummaryProvider = std::function<nlohmann::json(const std::string& scenario, int seed)>;

nlohmann::ordered_json evaluate_validation_row(const data::ValidationRow& row, const SummaryProvider& summary,
                                               const std::string& command);

// The checksum (FNV-1a 64, hex) of a scenario's text as it is now; empty when it cannot be read.
using ChecksumProvider = std::function<std::string(const std::string& scenario)>;

// What makes a row's result out of date against the plan and the scenarios as they are now: a
// scenario whose text changed since its runs, another number of seeds, other checks or targets.
// Empty when the result still stands for the row.
std::vector<std::string> stale_reasons(const data::ValidationRow& row, const nlohmann::json& result,
                                       const ChecksumProvider& checksum_now);

struct ValidationTable {
  std::string markdown;
  std::vector<std::pair<std::string, std::vector<std::string>>> stale;  // case, stale_reasons
};

// The Markdown table for all rows of the plan: rows with a result file in results_dir show
// it, the others say they have not been run; a stale result is marked and says why.
ValidationTable validation_markdown(const std::vector<data::ValidationRow>& plan, const std::filesystem::path& results_dir,
                                    const ChecksumProvider& checksum_now);

}  // namespace rampart::reports
