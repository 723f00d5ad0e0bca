#include <rampart/reports/diagnosis_output.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <rampart/data/atomic_file.h>
#include <rampart/engine/error.h>

namespace rampart::reports {

using nlohmann::ordered_json;

namespace {

ordered_json deviations_json(const std::vector<design::FeatureDeviation>& ds) {
  ordered_json a = ordered_json::array();
  for (const auto& d : ds) {
    a.push_back({{"feature", d.name},
                 {"unit", d.unit},
                 {"observed", json_number(d.observed)},
                 {"simulated", json_number(d.predicted)},
                 {"sigma", json_number(d.sigma)},
                 {"z", json_number(d.z)},
                 {"direction", !std::isfinite(d.z) ? "n/a" : d.z > 0 ? "recording higher" : "recording lower"},
                 {"gates", d.gates},
                 {"significant", d.significant}});
  }
  return a;
}

}  // namespace

ordered_json diagnosis_json(const data::DiagnosisResult& r, const Provenance& prov, const data::RecordingFiles& files) {
  ordered_json j;
  j["kind"] = "diagnosis";
  j["rampart_version"] = RAMPART_VERSION;
  j["command"] = prov.command;
  j["scenario"] = {{"name", prov.case_name}, {"origin", prov.case_origin}, {"checksum_fnv1a64", prov.case_checksum}};
  j["recording"] = {{"force_csv", files.force_csv.string()},
                    {"probe_csv", files.probe_csv ? ordered_json(files.probe_csv->string()) : ordered_json()},
                    {"observed_json", files.observed_json ? ordered_json(files.observed_json->string()) : ordered_json()}};
  j["verdict"] = r.verdict;
  j["summary"] = r.summary;
  j["interval_s"] = r.interval_s;
  j["noise_sd_N"] = json_number(r.noise_sd_N);
  j["time_shift_s"] = json_number(r.time_shift_s);
  j["rmse_before_N"] = json_number(r.rmse_before_N);
  j["rmse_before_aligned_N"] = json_number(r.rmse_before_aligned_N);
  j["rmse_floor_N"] = json_number(r.rmse_floor_N);
  j["rmse_seed_N"] = json_number(r.rmse_seed_N);
  j["rmse_after_N"] = r.rmse_after_N ? json_number(*r.rmse_after_N) : ordered_json();
  j["improvement"] = r.improvement ? json_number(*r.improvement) : ordered_json();
  j["improvement_definition"] = "1 - (rmse_after^2 - rmse_floor^2)/(rmse_before^2 - rmse_floor^2)";
  j["improvement_significant"] = r.improvement_significant;
  ordered_json windows = ordered_json::array();
  for (const auto& w : r.windows) {
    if (!w.significant) continue;
    windows.push_back({{"channel", w.channel},
                       {"t_from_s", w.t_from_s},
                       {"t_to_s", w.t_to_s},
                       {"mean_residual_N", json_number(w.mean_residual_N)},
                       {"rms_residual_N", json_number(w.rms_residual_N)},
                       {"rms_band_N", json_number(w.rms_band_N)}});
  }
  ordered_json sig_features = ordered_json::array();
  for (const auto& d : r.before) {
    if (d.significant) sig_features.push_back(d.name);
  }
  const auto& h = r.history;
  j["mismatch"] = {{"significant_features", sig_features},
                   {"history", {{"rmse_N", json_number(r.rmse_before_N)},
                                {"floor_N", json_number(r.rmse_floor_N)},
                                {"seed_score_sd_N", json_number(h.seed_score_sd_N)},
                                {"z", json_number(h.z)},
                                {"gate", json_number(h.gate)},
                                {"significant", h.significant},
                                {"z_after", json_number(h.z_after)},
                                {"significant_after", h.significant_after}}},
                   {"windows", windows},
                   {"features", deviations_json(r.before)}};
  // A confirmed χ²'s terms, the features by name (those compared), so that a reader can see what
  // decided between candidates.
  const auto terms_json = [&](const std::optional<data::Chi2Terms>& t) {
    if (!t) return ordered_json(nullptr);
    ordered_json features = ordered_json::object(), history = ordered_json::array();
    for (const auto& [name, value] : data::named_chi2_terms(*t, r.before)) {
      if (name != data::chi2_history_label && name != data::chi2_penalty_label) features[name] = json_number(value);
    }
    for (double x : t->history_window) history.push_back(json_number(x));
    return ordered_json{{"total", json_number(t->total)},
                        {"features", features},
                        {"scatter_penalty", json_number(t->scatter_penalty)},
                        {"force_history", json_number(t->history)},
                        {"force_history_window_s", json_number(t->window_s)},
                        {"force_history_windows", history}};
  };
  ordered_json cands = ordered_json::array();
  for (const auto& c : r.candidates) {
    ordered_json sz = ordered_json::array();
    for (double x : c.signature_z) sz.push_back(json_number(x));
    cands.push_back({{"rank", c.rank},
                     {"mechanism", c.mechanism},
                     {"model", c.model},
                     {"parameter", c.parameter},
                     {"unit", c.unit},
                     {"nominal", c.nominal},
                     {"probe", c.probe},
                     {"bounds", {c.lo, c.hi}},
                     {"estimate", json_number(c.parameter_estimate)},
                     {"amplitude", json_number(c.fit.amplitude)},
                     {"amplitude_sd", json_number(c.fit.amplitude_sd)},
                     {"chi2", json_number(c.fit.chi2)},
                     {"chi2_none", json_number(c.fit.chi2_none)},
                     {"delta_chi2", json_number(c.delta_chi2)},
                     {"aic", json_number(c.fit.aic)},
                     {"confirmed_value", c.confirmed_value ? json_number(*c.confirmed_value) : ordered_json(nullptr)},
                     {"confirmed_chi2", c.confirmed_chi2 ? json_number(*c.confirmed_chi2) : ordered_json(nullptr)},
                     {"confirmed_chi2_sd", c.confirmed_chi2_sd ? json_number(*c.confirmed_chi2_sd) : ordered_json(nullptr)},
                     {"confirmed_seeds", c.confirmed_seeds},
                     {"confirmed_chi2_terms", terms_json(c.confirmed_chi2_terms)},
                     {"signature_z", sz},
                     {"signature_seeds", c.signature_seeds}});
  }
  j["candidates"] = cands;
  if (r.selected) {
    const auto& s = *r.selected;
    ordered_json ev = ordered_json::array();
    for (const auto& e : s.evaluations) {
      ev.push_back({{"value", e.value}, {"chi2", json_number(e.chi2)}, {"rmse_N", json_number(e.rmse_N)}, {"seeds", e.seeds}});
    }
    const auto param = [](const data::DiagnosisResult::Selected& x) {
      return ordered_json{{"value", x.value}, {"unit", x.unit}, {"interval", {x.lo, x.hi}}};
    };
    if (r.paired) {
      // A pair: the mechanism is the list of two names, each parameter keyed mechanism.parameter.
      const auto& p2 = *r.paired;
      j["selected"] = {{"mechanism", {s.mechanism, p2.mechanism}},
                       {"parameters", {{s.mechanism + "." + s.parameter, param(s)}, {p2.mechanism + "." + p2.parameter, param(p2)}}},
                       {"evaluations", ev}};
    } else {
      j["selected"] = {{"mechanism", s.mechanism}, {"parameters", {{s.parameter, param(s)}}}, {"evaluations", ev}};
    }
  } else {
    j["selected"] = nullptr;
  }
  if (r.pair_trial) {
    const auto& t = *r.pair_trial;
    j["pair_trial"] = {{"mechanism", t.mechanism}, {"parameter", t.parameter}, {"value", t.value}, {"chi2_pair", json_number(t.chi2_pair)},
                       {"chi2_single", json_number(t.chi2_single)},
                       {"chi2_pair_sd", json_number(t.chi2_pair_sd)}, {"chi2_single_sd", json_number(t.chi2_single_sd)}, {"kept", t.kept}};
  } else {
    j["pair_trial"] = nullptr;
  }
  j["after"] = deviations_json(r.after);
  j["unexplained_features"] = r.unexplained_features;
  j["undecided_features_after"] = r.undecided_features_after;
  j["rivals"] = r.rivals;
  j["chi2_nominal"] = json_number(r.chi2_nominal);
  j["ensemble_seeds"] = r.ensemble_seeds;
  j["runs"] = r.runs;
  j["runs_reused"] = r.runs_reused;
  j["wall_s"] = r.wall_s;
  j["notes"] = r.notes;
  j["warnings"] = r.warnings;
  j["files"] = ordered_json::array();
  return j;
}

ordered_json write_diagnosis_outputs(const std::filesystem::path& dir, const data::DiagnosisResult& r, const Provenance& prov,
                                     const data::RecordingFiles& files) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("--out {}: cannot create the folder: {}", dir.string(), ec.message()));
  ordered_json j = diagnosis_json(r, prov, files);
  std::string f = "t_s,F_recording_N,F_before_mean_N";
  if (!r.after_mean_N.empty()) f += ",F_after_mean_N";
  f += "\n";
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    f += fmt::format("{:.6f},{:.9g},{:.9g}", r.t_s[i], r.recording_N[i], r.before_mean_N[i]);
    if (!r.after_mean_N.empty()) f += i < r.after_mean_N.size() ? fmt::format(",{:.9g}", r.after_mean_N[i]) : std::string(",");
    f += "\n";
  }
  data::write_file_atomically(dir / "diagnosis-force.csv", f);
  j["files"].push_back("diagnosis-force.csv");
  std::string ft = "feature,unit,observed,simulated_before,sigma_before,z_before,simulated_after,z_after\n";
  for (std::size_t i = 0; i < r.before.size(); ++i) {
    const auto& b = r.before[i];
    const bool a = i < r.after.size();
    ft += fmt::format("{},{},{:.9g},{:.9g},{:.6g},{:.4g},{},{}\n", b.name, b.unit, b.observed, b.predicted, b.sigma, b.z,
                      a ? fmt::format("{:.9g}", r.after[i].predicted) : "", a ? fmt::format("{:.4g}", r.after[i].z) : "");
  }
  data::write_file_atomically(dir / "diagnosis-features.csv", ft);
  j["files"].push_back("diagnosis-features.csv");
  std::string ct = "rank,mechanism,parameter,nominal,probe,estimate,delta_chi2,aic,confirmed_value,confirmed_chi2\n";
  const auto opt = [](const std::optional<double>& v) { return v ? fmt::format("{:.6g}", *v) : std::string(); };
  for (const auto& c : r.candidates) {
    ct += fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{}\n", c.rank, c.mechanism, c.parameter, c.nominal, c.probe,
                      c.parameter_estimate, c.delta_chi2, c.fit.aic, opt(c.confirmed_value), opt(c.confirmed_chi2));
  }
  data::write_file_atomically(dir / "diagnosis-candidates.csv", ct);
  j["files"].push_back("diagnosis-candidates.csv");
  data::write_file_atomically(dir / "diagnosis.json", j.dump(1) + "\n");
  return j;
}

std::string largest_chi2_terms(std::vector<std::pair<std::string, double>> terms, std::size_t count) {
  std::stable_sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> shown;
  for (std::size_t i = 0; i < std::min(count, terms.size()); ++i) shown.push_back(fmt::format("{} {:.3g}", terms[i].first, terms[i].second));
  return shown.empty() ? std::string("-") : fmt::format("{}", fmt::join(shown, ", "));
}

}  // namespace rampart::reports
