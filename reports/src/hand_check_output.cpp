#include <rampart/reports/hand_check_output.h>

#include <cmath>

#include <fmt/format.h>
#include <rampart/reports/text_table.h>

namespace rampart::reports {

using json = nlohmann::ordered_json;

json json_number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

namespace {

template <class T>
json optional_json(const std::optional<T>& v) {
  return v ? json_number(*v) : json(nullptr);
}

json action_json(const design::LoadAction& a) {
  json pieces = json::array();
  for (const auto& p : a.pressure.pieces()) {
    pieces.push_back({{"z0_m", p.z0_m}, {"z1_m", p.z1_m}, {"p0_Pa", p.p0_Pa}, {"p1_Pa", p.p1_Pa}});
  }
  return {{"name", a.name},
          {"description", a.description},
          {"width_m", a.width_m},
          {"F_per_width_N_per_m", a.F_per_width_N_per_m},
          {"F_N", a.F_N},
          {"base_shear_N", a.F_N},
          {"z_action_m", a.z_action_m},
          {"M_base_per_width_Nm_per_m", a.M_base_per_width_Nm_per_m},
          {"M_base_Nm", a.M_base_Nm},
          {"pressure_pieces", pieces}};
}

}  // namespace

json hand_check_json(const design::HandCheckResult& r, const Provenance& prov) {
  const auto& in = r.input;
  json j;
  j["kind"] = "hand-check";
  j["rampart_version"] = RAMPART_VERSION;
  j["command"] = prov.command;
  j["case"] = {{"name", prov.case_name}, {"origin", prov.case_origin}, {"checksum_fnv1a64", prov.case_checksum}};
  j["inputs"] = {{"rho_bulk_kg_per_m3", in.rho_bulk_kg_per_m3},
                 {"v_mps", in.v_mps},
                 {"h_flow_m", in.h_flow_m},
                 {"h_deposit_m", optional_json(in.h_deposit_m)},
                 {"width_m", in.width_m},
                 {"slope_deg", optional_json(in.slope_deg)},
                 {"barrier_height_m", optional_json(in.barrier_height_m)},
                 {"flow_width_m", optional_json(in.flow_width_m)},
                 {"static_distribution", design::to_string(in.static_distribution)},
                 {"static_gravity", design::to_string(in.static_gravity)},
                 {"surge", in.surge},
                 {"runup_k", in.runup_k},
                 {"F_peak_measured_N", optional_json(in.measured_F_peak_N)},
                 {"F_stat_measured_N", optional_json(in.measured_F_stat_N)}};
  j["Fr"] = r.Fr;
  j["fr_definition"] = design::to_string(in.fr_definition);
  j["fr_formula"] = design::formula(in.fr_definition);
  j["alpha"] = r.alpha.alpha;
  j["alpha_model"] = in.alpha_law.key;
  j["alpha_form"] = in.alpha_law.form;
  j["alpha_citation"] = in.alpha_law.citation;
  j["alpha_Fr"] = r.alpha.Fr_model;
  j["alpha_fr_definition"] = design::to_string(r.alpha.Fr_model_definition);
  j["K"] = in.K.value;
  j["K_convention"] = design::to_string(in.K.convention);
  j["K_model"] = in.K.model;
  j["K_source"] = in.K.source;
  j["K_other_convention"] = design::k_in_convention(in.K, design::other_convention(in.K.convention));
  j["g_static_mps2"] = r.g_static_mps2;
  j["F_peak_N"] = r.dynamic.F_N;
  j["M_peak_Nm"] = r.dynamic.M_base_Nm;
  j["F_stat_N"] = r.static_action ? json(r.static_action->F_N) : json(nullptr);
  j["M_stat_Nm"] = r.static_action ? json(r.static_action->M_base_Nm) : json(nullptr);
  j["F_surge_N"] = r.surge ? json(r.surge->F_N) : json(nullptr);
  j["M_surge_Nm"] = r.surge ? json(r.surge->M_base_Nm) : json(nullptr);
  j["partial_factor"] = in.partial_factor;
  j["governing_force"] = r.governing_force;
  j["governing_moment"] = r.governing_moment;
  j["F_design_N"] = r.F_design_N;
  j["M_design_Nm"] = r.M_design_Nm;
  j["actions"] = json::array();
  for (const auto* a : r.actions()) j["actions"].push_back(action_json(*a));
  j["blockage"] = r.blockage ? json{{"ratio", r.blockage->ratio}, {"factor", r.blockage->factor}} : json(nullptr);
  j["runup"] = {{"k", r.runup.k}, {"h_runup_m", r.runup.h_runup_m},
                {"overflow_margin_m", optional_json(r.runup.overflow_margin_m)}};
  j["alpha_back_computed"] = optional_json(r.alpha_back);
  j["K_back_computed"] = optional_json(r.K_back);
  j["warnings"] = r.warnings;
  j["notes"] = r.notes;
  return j;
}

std::string hand_check_text(const design::HandCheckResult& r, const Provenance& prov) {
  const auto& in = r.input;
  std::string out;
  out += fmt::format("Rampart {} hand-check{}\n", RAMPART_VERSION,
                     prov.case_name.empty() ? "" : " - case " + prov.case_name + " (" + prov.case_origin + ")");
  out += fmt::format("Flow at impact: rho = {} kg/m^3 (bulk), v = {} m/s, h_f = {} m{}, b = {} m\n",
                     num(in.rho_bulk_kg_per_m3), num(in.v_mps), num(in.h_flow_m),
                     in.h_deposit_m ? ", h_st = " + num(*in.h_deposit_m) + " m" : "", num(in.width_m));
  out += fmt::format("Froude number: Fr = {} ({}, {})\n", num(r.Fr), design::to_string(in.fr_definition),
                     design::formula(in.fr_definition));
  out += fmt::format("Dynamic: alpha = {} from '{}' [{}], {}\n", num(r.alpha.alpha), in.alpha_law.key,
                     in.alpha_law.form, in.alpha_law.citation);
  out += fmt::format("Static:  K = {} ({} convention; {} in the other) from '{}', {}; g = {} m/s^2\n",
                     num(in.K.value), design::to_string(in.K.convention),
                     num(design::k_in_convention(in.K, design::other_convention(in.K.convention))),
                     in.K.model, in.K.source, num(r.g_static_mps2));
  if (r.blockage) {
    out += fmt::format("Blockage: ratio {} -> factor {} on the dynamic pressure\n", num(r.blockage->ratio),
                       num(r.blockage->factor));
  }
  out += '\n';
  TextTable t({"action", "F'_N_per_m", "F_N", "z_action_m", "base_shear_N", "M_base_Nm"});
  for (const auto* a : r.actions()) {
    t.row({a->name, num(a->F_per_width_N_per_m), num(a->F_N), num(a->z_action_m), num(a->F_N), num(a->M_base_Nm)});
  }
  out += t.str();
  out += fmt::format("\nGoverning force: {}; governing base moment: {}\n", r.governing_force, r.governing_moment);
  out += fmt::format("Design values (partial factor {}): F_design = {} N, M_design = {} N*m\n",
                     num(in.partial_factor), num(r.F_design_N), num(r.M_design_Nm));
  out += fmt::format("Run-up: h_r = k^2 v^2/(2g) = {} m (k = {})\n", num(r.runup.h_runup_m), num(r.runup.k));
  if (in.measured_F_peak_N || in.measured_F_stat_N) {
    out += "\nAgainst the measured values:\n";
    TextTable m({"quantity", "measured", "predicted", "ratio", "back-computed"});
    if (in.measured_F_peak_N) {
      m.row({"F_peak_N", num(*in.measured_F_peak_N), num(r.dynamic.F_N), num(r.dynamic.F_N / *in.measured_F_peak_N),
             "alpha = " + num(*r.alpha_back)});
    }
    if (in.measured_F_stat_N && r.static_action) {
      m.row({"F_stat_N", num(*in.measured_F_stat_N), num(r.static_action->F_N),
             num(r.static_action->F_N / *in.measured_F_stat_N),
             fmt::format("K = {} ({})", num(*r.K_back), design::to_string(in.K.convention))});
    }
    out += m.str();
  }
  for (const auto& n : r.notes) out += "note: " + n + "\n";
  for (const auto& w : r.warnings) out += "warning: " + w + "\n";
  return out;
}

}  // namespace rampart::reports
