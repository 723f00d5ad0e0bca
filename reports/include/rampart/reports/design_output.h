#pragma once
// What `rampart design` writes into its output folder: design.json (the contract `rampart
// report` reads), design-force.csv (prototype force–time of every seed and the band),
// design-seeds.csv (each seed's prototype numbers), model-scenario.toml (the derived model,
// rerun with `rampart simulate`) and seeds/seed-N/ (each model-scale run as `rampart simulate`
// writes it). Every file is written atomically.
#include <filesystem>

#include <nlohmann/json.hpp>
#include <rampart/data/design_run.h>
#include <rampart/reports/hand_check_output.h>

namespace rampart::reports {

nlohmann::ordered_json design_json(const data::DesignRun& run, const Provenance& provenance);

nlohmann::ordered_json write_design_outputs(const std::filesystem::path& dir, const data::DesignRun& run,
                                            const Provenance& provenance);

}  // namespace rampart::reports
