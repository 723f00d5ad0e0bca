#pragma once
// A recording to diagnose: a force–time CSV (t_s and F_total_N and/or F_cell<k>_N, any sampling
// rate, units in the headers), optionally a probe CSV (t_s, v_mean_mps, h_flow_m[, n_particles])
// and a small JSON of observed deposit quantities ({"deposit_height_m": …, "retained_mass_kg": …}).
// Read into the same design::RunRecord a simulation fills, checked once: non-monotonic time, a
// gap, a column without a unit, a cell count other than the scenario's are errors naming the
// file, line and column.
#include <filesystem>
#include <optional>
#include <string>

#include <rampart/design/run_record.h>

namespace rampart::data {

struct RecordingFiles {
  std::filesystem::path force_csv;
  std::optional<std::filesystem::path> probe_csv, observed_json;
  // The recording's time at which the gate opened, s: subtracted from the force and probe times,
  // and the samples before it dropped, so that t = 0 is the opening, as in the scenario's runs.
  double gate_time_s = 0.0;
};

struct Recording {
  design::RunRecord record;
  bool has_cells = false;     // the force CSV has per-cell columns
  bool has_total = false;     // … and a total column (else the total is the cells' sum)
  double interval_s = 0.0;    // sampling interval of the force record
  // The observed deposit's measurement s.d. where the file states one (a laboratory weighs and
  // gauges to a known accuracy); added to those features' noise. 0: none stated.
  double h_deposit_sd_m = 0.0, m_retained_sd_kg = 0.0;
  RecordingFiles files;
};

// expected_cells: the scenario's load cells (a recording with cell columns must have as many);
// probe_length_m: the scenario's first probe window length (for the probe's mass per length).
Recording read_recording(const RecordingFiles& files, int expected_cells, double probe_length_m);

}  // namespace rampart::data
