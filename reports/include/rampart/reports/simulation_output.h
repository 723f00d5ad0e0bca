#pragma once
// What `rampart simulate` writes into its output folder: the load-cell history (force.csv), one
// record per probe (probe-<name>.csv), and summary.json — the contract `rampart report`, the
// validation and the diagnosis read. Numbers in SI units, units in every column header and key.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <rampart/data/scenario.h>
#include <rampart/data/scenario_run.h>
#include <rampart/design/run_record.h>
#include <rampart/reports/hand_check_output.h>

namespace rampart::reports {

// `t_s,F_total_N,F_cell1_N,…`
std::string force_csv(const design::ForceRecord& force);
// `t_s,v_mean_mps,h_flow_m,Fr,n_particles,mass_kg` (Fr = v/√(g·h·cos θ); 0 where the probe is empty)
std::string probe_csv(const design::ProbeRecord& probe, double slope_deg, double g_mps2);

nlohmann::ordered_json simulation_summary_json(const data::Scenario& scenario, const data::RunResult& run,
                                               const design::RunSummary& summary, const Provenance& provenance);

// What the command line changed in the scenario (a warning and "overrides" in the summary, so
// the validation never reuses such a run) and further files the run wrote (snapshots).
struct RunOutputNotes {
  std::vector<std::string> overrides;
  std::vector<std::string> files;
};

// Writes force.csv, probe-*.csv and summary.json into dir (created), each atomically; returns
// the summary it wrote.
nlohmann::ordered_json write_simulation_outputs(const std::filesystem::path& dir, const data::Scenario& scenario,
                                                const data::RunResult& run, const Provenance& provenance,
                                                const RunOutputNotes& notes = {});

}  // namespace rampart::reports
