#pragma once
// What `rampart diagnose` writes into its output folder: diagnosis.json (mismatch, candidates,
// selected, RMSE before/after/floor, improvement, verdict, summary), diagnosis-force.csv (the
// recording and the ensemble means before and after on one grid), diagnosis-features.csv and
// diagnosis-candidates.csv. Every file is written atomically.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <rampart/data/diagnosis_run.h>
#include <rampart/reports/hand_check_output.h>

namespace rampart::reports {

nlohmann::ordered_json diagnosis_json(const data::DiagnosisResult& result, const Provenance& provenance,
                                      const data::RecordingFiles& recording);

// The largest terms of a confirmed χ² (data::named_chi2_terms, or its JSON), largest first, as
// "force history 20.5, t_probe_stop_s 9.83, …": what decided between candidates, for the CLI's
// table and the report alike.
std::string largest_chi2_terms(std::vector<std::pair<std::string, double>> terms, std::size_t count = 3);

nlohmann::ordered_json write_diagnosis_outputs(const std::filesystem::path& dir, const data::DiagnosisResult& result,
                                               const Provenance& provenance, const data::RecordingFiles& recording);

}  // namespace rampart::reports
