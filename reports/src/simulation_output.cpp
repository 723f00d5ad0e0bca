#include <rampart/reports/simulation_output.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/design/froude.h>
#include <rampart/engine/error.h>

namespace rampart::reports {

using nlohmann::ordered_json;

namespace {

ordered_json opt(const std::optional<double>& v) { return v ? json_number(*v) : ordered_json(nullptr); }

}  // namespace

std::string force_csv(const design::ForceRecord& f) {
  std::string out = "t_s,F_total_N";
  for (std::size_t c = 0; c < f.cell_N.size(); ++c) out += fmt::format(",F_cell{}_N", c + 1);
  out += '\n';
  for (std::size_t i = 0; i < f.t_s.size(); ++i) {
    out += fmt::format("{:.6f},{:.9g}", f.t_s[i], f.total_N[i]);
    for (const auto& cell : f.cell_N) out += fmt::format(",{:.9g}", cell[i]);
    out += '\n';
  }
  return out;
}

std::string probe_csv(const design::ProbeRecord& p, double slope_deg, double g_mps2) {
  std::string out = "t_s,v_mean_mps,h_flow_m,Fr,n_particles,mass_kg\n";
  for (std::size_t i = 0; i < p.t_s.size(); ++i) {
    const double fr = (p.n_particles[i] > 0 && p.h_flow_m[i] > 0)
                          ? design::froude_number(std::abs(p.v_mps[i]), p.h_flow_m[i], design::FroudeDefinition::slope,
                                                  slope_deg, g_mps2)
                          : 0.0;
    out += fmt::format("{:.6f},{:.9g},{:.9g},{:.6g},{},{:.9g}\n", p.t_s[i], p.v_mps[i], p.h_flow_m[i], fr,
                       static_cast<long>(p.n_particles[i]), p.mass_kg[i]);
  }
  return out;
}

ordered_json simulation_summary_json(const data::Scenario& sc, const data::RunResult& run, const design::RunSummary& s,
                                     const Provenance& prov) {
  ordered_json j;
  j["kind"] = "simulation";
  j["rampart_version"] = RAMPART_VERSION;
  j["command"] = prov.command;
  j["scenario"] = {{"name", sc.name}, {"title", sc.title}, {"origin", sc.origin}, {"checksum_fnv1a64", prov.case_checksum},
                   {"source", sc.source}};
  j["quick_variant"] = sc.quick;
  if (sc.quick) j["quick_note"] = sc.quick_note;
  j["partial"] = run.partial;
  j["seed"] = run.seed;
  j["threads"] = run.threads;
  j["F_peak_N"] = json_number(s.F_peak_N);
  j["t_peak_s"] = json_number(s.t_peak_s);
  j["F_peak_smoothed_N"] = json_number(s.F_peak_smoothed_N);
  j["t_peak_smoothed_s"] = json_number(s.t_peak_smoothed_s);
  j["F_peak_trend_N"] = opt(s.F_peak_trend_N);
  j["t_peak_trend_s"] = opt(s.t_peak_trend_s);
  j["trend_definition"] = "maximum of a*exp(-((t-b)/c)^2) fitted to the total after removing samples over 3 MADs from "
                          "the running median (window as the moving mean): Kontoe et al. 2024 3.1";
  j["t_arrival_s"] = opt(s.t_arrival_s);
  j["arrival_threshold_N"] = json_number(s.arrival_threshold_N);
  j["arrival_rule"] = s.arrival_rule;
  j["F_late_N"] = json_number(s.F_late_N);
  j["late_window_s"] = sc.late_window_s;
  j["F_late_cell_N"] = s.F_late_cell_N;
  j["F_peak_cell_N"] = s.F_peak_cell_N;
  j["F_peak_smoothed_cell_N"] = s.F_peak_smoothed_cell_N;
  j["cell_height_m"] = run.record.force.cell_height_m;
  j["M_base_late_Nm"] = json_number(s.M_base_late_Nm);
  j["M_base_peak_Nm"] = json_number(s.M_base_peak_Nm);
  j["h_deposit_m"] = opt(s.h_deposit_m);
  j["m_retained_kg"] = opt(s.m_retained_kg);
  j["deposit_bulk_density_kg_per_m3"] = opt(run.record.deposit_bulk_density_kg_per_m3);
  j["v_probe_mps"] = opt(s.v_probe_mps);
  j["h_flow_m"] = opt(s.h_flow_m);
  j["Fr"] = opt(s.froude);
  j["d_mean_m"] = json_number(run.d_mean_m);
  j["h_flow_over_d"] = s.h_flow_m && run.d_mean_m > 0 ? json_number(*s.h_flow_m / run.d_mean_m) : ordered_json(nullptr);
  j["h_flow_passage_m"] = opt(s.h_flow_passage_m);
  j["h_flow_passage_over_d"] =
      s.h_flow_passage_m && run.d_mean_m > 0 ? json_number(*s.h_flow_passage_m / run.d_mean_m) : ordered_json(nullptr);
  j["h_flow_passage_definition"] = "median of the first probe's h_flow over its samples with enough particles up to t_peak_smoothed_s";
  j["Fr_definition"] = std::string(design::formula(design::FroudeDefinition::slope));
  j["flow_mass_per_length_kg_per_m"] = opt(s.flow_mass_per_length_kg_per_m);
  j["alpha"] = opt(s.alpha);
  j["alpha_definition"] = "F_peak_smoothed_N / (m' v^2), m' = probe mass per length = rho h_f b";
  j["K"] = opt(s.K_onr);
  j["K_convention"] = "onr";
  j["K_definition"] = "F_late_N / (rho_deposit g cos(theta) h_deposit^2 b)";
  j["n_particles"] = run.n_particles;
  j["n_deleted"] = run.n_deleted;
  j["total_mass_kg"] = json_number(run.total_mass_kg);
  j["dt_s"] = json_number(run.dt_s);
  j["steps"] = run.flow_steps;
  j["settle_steps"] = run.settle_steps;
  j["settle_time_s"] = json_number(run.settle_time_s);
  j["t_end_s"] = json_number(run.t_end_s);
  j["rest_from_s"] = opt(run.rest_from_s);
  j["duration_s"] = sc.duration_s;
  j["wall_s"] = json_number(run.wall_s);
  j["slope_deg"] = run.record.slope_deg;
  j["barrier_width_m"] = sc.barrier.width_m;
  j["barrier_height_m"] = sc.barrier.height_m;
  j["files"] = ordered_json::array();
  j["notes"] = s.notes;
  if (run.rest_from_s) {
    j["notes"].push_back(fmt::format("at rest from t = {:.4g} s (kinetic energy below {:.3g} J over {:.3g} s, barrier force steady): the run "
                                     "stopped there and the records to {} s hold the values at rest ([run] stop_at_rest)",
                                     *run.rest_from_s, run.rest_energy_J, run.rest_window_s, sc.duration_s));
  }
  ordered_json warnings = ordered_json::array();
  if (sc.quick) warnings.push_back("quick variant: coarser than the validation case; numbers are for tests, not design");
  if (!sc.coarse_grained.empty()) warnings.push_back("coarse-grained particles: " + sc.coarse_grained);
  if (const auto w = data::time_step_warning(run.dt_s, run.dt_recommended_s)) warnings.push_back(*w);
  if (run.partial) warnings.push_back(fmt::format("partial: interrupted at t = {:.4f} s of {} s", run.t_end_s, sc.duration_s));
  j["warnings"] = warnings;
  return j;
}

ordered_json write_simulation_outputs(const std::filesystem::path& dir, const data::Scenario& sc, const data::RunResult& run,
                                      const Provenance& prov, const RunOutputNotes& notes) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("--out {}: cannot create the folder: {}", dir.string(), ec.message()));
  const bool have_force = run.record.force.t_s.size() >= 2;
  design::RunSummary s;
  if (have_force) {
    s = design::summarize(run.record, data::summary_options(sc));
  } else {
    s.notes.push_back("fewer than 2 load-cell samples: no force summary");
    s.h_deposit_m = run.record.h_deposit_m;
    s.m_retained_kg = run.record.m_retained_kg;
  }
  ordered_json j = simulation_summary_json(sc, run, s, prov);
  data::write_file_atomically(dir / "force.csv", force_csv(run.record.force));
  j["files"].push_back("force.csv");
  for (const auto& p : run.record.probes) {
    const std::string name = fmt::format("probe-{}.csv", p.name);
    data::write_file_atomically(dir / name, probe_csv(p, run.record.slope_deg, run.record.g_mps2));
    j["files"].push_back(name);
  }
  if (!notes.overrides.empty()) {
    j["warnings"].push_back(fmt::format("scenario overridden on the command line: {}", fmt::join(notes.overrides, " ")));
    j["overrides"] = notes.overrides;
  }
  for (const auto& f : notes.files) j["files"].push_back(f);
  data::write_file_atomically(dir / "summary.json", j.dump(1) + "\n");
  return j;
}

}  // namespace rampart::reports
