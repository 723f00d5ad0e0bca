#include <rampart/reports/design_report.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <tuple>

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/data/csv_table.h>
#include <rampart/data/design_run.h>
#include <rampart/design/alpha_laws.h>
#include <rampart/design/similitude.h>
#include <rampart/engine/error.h>
#include <rampart/reports/diagnosis_output.h>
#include <rampart/reports/text_table.h>

namespace rampart::reports {

using nlohmann::json;

namespace {

constexpr std::uint32_t blue = 0x1f77b4, orange = 0xff7f0e, green = 0x2ca02c, red = 0xd62728, purple = 0x9467bd,
                        grey = 0x7f7f7f, brown = 0x8c564b, pink = 0xe377c2;
const std::uint32_t palette[] = {blue, orange, green, red, purple, brown, pink, grey};

// The threads the seeds ran on, as data::threads_text says them.
std::string threads_text(const json& model) {
  std::vector<int> by_seed;
  if (model.contains("threads_by_seed") && model["threads_by_seed"].is_array()) {
    for (const auto& t : model["threads_by_seed"]) by_seed.push_back(t.is_number() ? t.get<int>() : 0);
  }
  if (by_seed.empty()) by_seed.push_back(model.value("threads_per_seed", 1));  // a design.json from before threads_by_seed
  return data::threads_text(by_seed);
}

double num_or_nan(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

// A results row: its key carries the unit (the similitude table reads it), so the prototype
// value follows from λ without a second list of units.
struct ResultRow {
  std::string label, key;
  double value;
};

std::string unit_of(const std::string& key) {
  const auto* s = design::scaling_for_column(key);
  return s ? s->unit : "-";
}

Table results_table(const std::vector<ResultRow>& rows, std::optional<double> lambda, std::vector<CsvRow>& csv,
                    const std::string& section) {
  Table t;
  t.header = {"quantity", "key", "unit", lambda ? "model scale" : "value"};
  if (lambda) t.header.push_back(fmt::format("prototype (λ = {})", num(*lambda)));
  t.column_weights = lambda ? std::vector<double>{3.2, 2.4, 0.8, 1.3, 1.6} : std::vector<double>{3.2, 2.4, 0.8, 1.3};
  const auto sim = design::make_similitude(lambda.value_or(1.0), 1.0);
  for (const auto& r : rows) {
    if (!std::isfinite(r.value)) continue;
    const auto* s = design::scaling_for_column(r.key);
    const double proto = s ? r.value * sim.factor(*s) : r.value;
    std::vector<std::string> cells{r.label, r.key, unit_of(r.key), num(r.value)};
    if (lambda) cells.push_back(num(proto));
    t.rows.push_back(cells);
    csv.push_back({section, r.key, unit_of(r.key), r.value, lambda ? std::optional<double>(proto) : std::nullopt});
  }
  return t;
}

std::string csv_text(const std::vector<std::string>& header, const std::vector<std::vector<double>>& columns) {
  std::string out = fmt::format("{}\n", fmt::join(header, ","));
  const std::size_t n = columns.empty() ? 0 : columns[0].size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < columns.size(); ++c) out += fmt::format("{}{:.9g}", c ? "," : "", columns[c][i]);
    out += '\n';
  }
  return out;
}

// α–Fr chart: α = X/Fr with its 95 % band (Geosciences 2022 Table 3), the constant presets,
// and the points given.
Plot alpha_fr_plot(const std::vector<std::pair<std::string, std::pair<double, double>>>& points, ReportOutput& out,
                   const ReportExtras& extras) {
  Plot p;
  p.title = "α against Fr (Fr = v/√(g·h_{f}))";
  p.x_label = "Froude number Fr (-)";
  p.y_label = "dynamic coefficient α (-)";
  p.log_x = p.log_y = true;
  p.x_min = 1.0;
  p.x_max = 30.0;
  p.y_min = 0.1;
  p.y_max = 10.0;
  std::vector<double> fr, mid, lo, hi;
  for (double f = 1.0; f <= 30.0001; f *= 1.05) {
    fr.push_back(f);
    mid.push_back(9.89 / f);
    lo.push_back(9.31 / f);
    hi.push_back(10.46 / f);
  }
  p.bands.push_back({"X 95 % band 9.31–10.46", fr, lo, hi, blue});
  p.series.push_back({"α = 9.89/Fr (Geosciences 2022)", fr, mid, blue, PlotSeries::Style::line, 1.4});
  std::vector<double> onr(fr.size(), 1.0), hungr(fr.size(), 0.5);
  p.series.push_back({"ONR 24801: α = 1", fr, onr, grey, PlotSeries::Style::dashed, 1.0});
  p.series.push_back({"Hungr et al. 1984: α = 0.5", fr, hungr, brown, PlotSeries::Style::dashed, 1.0});
  if (!extras.test_points.empty()) {
    PlotSeries tests{"tests (" + std::filesystem::path(extras.tests_source).filename().string() + ")", {}, {}, purple, PlotSeries::Style::points, 1.0};
    std::vector<double> tf, ta;
    for (const auto& [f, a] : extras.test_points) tests.x.push_back(f), tests.y.push_back(a), tf.push_back(f), ta.push_back(a);
    p.series.push_back(tests);
    out.csv_files.push_back({"alpha-fr-tests", csv_text({"Fr", "alpha"}, {tf, ta})});
  }
  std::size_t k = 0;
  for (const auto& [name, xy] : points) {
    if (!(xy.first > 0 && xy.second > 0)) continue;
    p.series.push_back({name, {xy.first}, {xy.second}, k == 0 ? red : green, PlotSeries::Style::points, 1.0});
    ++k;
  }
  out.csv_files.push_back({"alpha-fr", csv_text({"Fr", "alpha_X_over_Fr", "alpha_lo_95", "alpha_hi_95"}, {fr, mid, lo, hi})});
  return p;
}

std::vector<std::pair<std::string, std::string>> title_block(const json& j, const std::string& case_name,
                                                             const std::string& barrier, std::optional<double> lambda,
                                                             const ReportExtras& extras) {
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::vector<std::pair<std::string, std::string>> tb = {
      {"Project", extras.project.empty() ? std::string("—") : extras.project},
      {"Barrier", extras.barrier.empty() ? barrier : extras.barrier + " — " + barrier},
      {"Case", case_name},
      {"Date", date},
      {"Rampart version", j.value("rampart_version", std::string(RAMPART_VERSION))},
      {"Command that produced the result", j.value("command", std::string("?"))},
  };
  if (lambda) tb.push_back({"Model scale", fmt::format("λ = {} (Froude similitude, same densities)", num(*lambda))});
  return tb;
}

}  // namespace

ReportOutput hand_check_report(const json& j, std::optional<double> lambda, const std::string& report_command,
                               const ReportExtras& extras) {
  if (j.value("kind", std::string()) != "hand-check") throw InputError("not a hand-check result (kind != hand-check)");
  ReportOutput out;
  Document& d = out.doc;
  const auto& in = j.at("inputs");
  const std::string case_name = j["case"].value("name", std::string("(command line)"));
  d.title = "Barrier load design report — hand-check";
  d.title_block = title_block(j, case_name, fmt::format("rigid, loaded width b = {} m{}", num(in["width_m"].get<double>()),
                                                        in["barrier_height_m"].is_number()
                                                            ? fmt::format(", height {} m", num(in["barrier_height_m"].get<double>()))
                                                            : std::string()),
                              lambda, extras);
  d.title_block.push_back({"Input file and checksum", fmt::format("{} (FNV-1a 64: {})", j["case"].value("origin", std::string("—")),
                                                                  j["case"].value("checksum_fnv1a64", std::string("—")))});
  d.title_block.push_back({"Report command", report_command});
  d.footer = fmt::format("Rampart {} — {} — hand-check", j.value("rampart_version", std::string("?")), case_name);

  d.blocks.push_back(heading("1 Inputs"));
  Table inputs;
  inputs.header = {"input", "symbol", "value", "unit", "source"};
  inputs.column_weights = {3, 1.5, 1.2, 0.9, 2.8};
  const std::string src = j["case"].value("origin", std::string("command line"));
  const auto add_input = [&](const char* label, const char* sym, const char* key, const char* unit) {
    if (in.contains(key) && in[key].is_number()) inputs.rows.push_back({label, sym, num(in[key].get<double>()), unit, src});
  };
  add_input("bulk density of the flow", "ρ", "rho_bulk_kg_per_m3", "kg/m³");
  add_input("velocity at impact", "v", "v_mps", "m/s");
  add_input("flow depth at impact", "h_f", "h_flow_m", "m");
  add_input("deposit height at the barrier", "h_st", "h_deposit_m", "m");
  add_input("loaded barrier width", "b", "width_m", "m");
  add_input("bed inclination", "θ", "slope_deg", "°");
  add_input("barrier height", "H", "barrier_height_m", "m");
  add_input("flow width (narrow obstacle)", "B", "flow_width_m", "m");
  add_input("measured peak force", "F_peak,meas", "F_peak_measured_N", "N");
  add_input("measured static force", "F_stat,meas", "F_stat_measured_N", "N");
  d.blocks.push_back(table_block(inputs));
  d.blocks.push_back(paragraph(fmt::format("Dynamic coefficient: {} ({}); Froude number definition used: {} ({}). Static coefficient: "
                                           "K = {} in the {} convention ({}).",
                                           j.value("alpha_form", ""), j.value("alpha_citation", ""), j.value("fr_definition", ""),
                                           j.value("fr_formula", ""), num(j["K"].get<double>()), j.value("K_convention", ""),
                                           j.value("K_source", ""))));

  d.blocks.push_back(heading("2 Method"));
  d.blocks.push_back(formula("Fr = v / √(g·h_{f})", "Froude number at impact, Geosciences 2022, 12, 278, eq. 32 (plain definition)"));
  d.blocks.push_back(formula("p_{dyn} = α·ρ·v^{2},  F_{dyn} = p_{dyn}·h_{f}·b,  acting at h_{f}/2",
                             "hydrodynamic load, Geosciences 2022 eqs. 4–6; α = " + j.value("alpha_form", std::string()) + ", " +
                                 j.value("alpha_citation", std::string())));
  if (j.value("K_convention", std::string()) == "onr") {
    d.blocks.push_back(formula("p_{stat} = K·ρ·g·h_{st} (mean),  F_{stat} = K·ρ·g·h_{st}^{2}·b",
                               "static load, ONR 24801 convention (Geosciences 2022 eq. 3); triangular over h_st, resultant at h_st/3"));
  } else {
    d.blocks.push_back(formula("p(z) = K·ρ·g·(h_{st} − z),  F_{stat} = ½·K·ρ·g·h_{st}^{2}·b",
                               "static load, earth-pressure convention (K_ep = 2·K_ONR); resultant at h_st/3"));
  }
  d.blocks.push_back(formula("V(z) = b·∫_{z}^{H} p(ζ) dζ,   M(z) = b·∫_{z}^{H} p(ζ)·(ζ − z) dζ",
                             "shear and bending moment along the barrier height, cantilever fixed at the base"));
  d.blocks.push_back(formula("F_{d} = γ·max(F_{dyn}, F_{stat})", fmt::format("design value with partial factor γ = {}",
                                                                             num(j.value("partial_factor", 1.0)))));

  d.blocks.push_back(heading("3 Results"));
  std::vector<ResultRow> rows = {
      {"Froude number", "Fr", num_or_nan(j, "Fr")},
      {"dynamic coefficient α", "alpha", num_or_nan(j, "alpha")},
      {"static coefficient K (" + j.value("K_convention", std::string()) + ")", "K", num_or_nan(j, "K")},
      {"peak (dynamic) force", "F_peak_N", num_or_nan(j, "F_peak_N")},
      {"static force", "F_stat_N", num_or_nan(j, "F_stat_N")},
      {"surge force", "F_surge_N", num_or_nan(j, "F_surge_N")},
      {"governing design force (" + j.value("governing_force", std::string()) + ")", "F_design_N", num_or_nan(j, "F_design_N")},
      {"governing base bending moment (" + j.value("governing_moment", std::string()) + ")", "M_design_Nm", num_or_nan(j, "M_design_Nm")},
      {"α back-computed from the measured peak", "alpha_back", num_or_nan(j, "alpha_back_computed")},
      {"K back-computed from the measured static force", "K_back", num_or_nan(j, "K_back_computed")},
  };
  d.blocks.push_back(table_block(results_table(rows, lambda, out.csv_rows, "results")));
  for (const auto& a : j["actions"]) {
    const std::string name = a["name"];
    std::vector<ResultRow> ar = {
        {"resultant per unit width", "F_per_width_N_per_m", a["F_per_width_N_per_m"].get<double>()},
        {"resultant over the width", "F_N", a["F_N"].get<double>()},
        {"base shear", "V_base_N", a["base_shear_N"].get<double>()},
        {"height of action above the base", "z_action_m", a["z_action_m"].get<double>()},
        {"base bending moment per unit width", "M_base_per_width_Nm_per_m", a["M_base_per_width_Nm_per_m"].get<double>()},
        {"base bending moment", "M_base_Nm", a["M_base_Nm"].get<double>()},
    };
    d.blocks.push_back(table_block(results_table(ar, lambda, out.csv_rows, name),
                                   fmt::format("{} action: {}", name, a.value("description", std::string()))));
  }

  // Pressure, shear and moment along the height.
  double h_top = 0.0;
  for (const auto& a : j["actions"]) {
    for (const auto& pc : a["pressure_pieces"]) h_top = std::max(h_top, pc["z1_m"].get<double>());
  }
  if (in["barrier_height_m"].is_number()) h_top = std::max(h_top, in["barrier_height_m"].get<double>());
  const double b = in["width_m"].get<double>();
  const int n = 200;
  std::vector<double> z(n + 1);
  for (int i = 0; i <= n; ++i) z[i] = h_top * i / n;
  const auto pressure_at = [&](const json& a, double zz) {
    for (const auto& pc : a["pressure_pieces"]) {
      const double z0 = pc["z0_m"], z1 = pc["z1_m"];
      if (zz >= z0 && zz <= z1 && z1 > z0) return pc["p0_Pa"].get<double>() + (pc["p1_Pa"].get<double>() - pc["p0_Pa"].get<double>()) * (zz - z0) / (z1 - z0);
    }
    return 0.0;
  };
  Plot pp;
  pp.title = "Pressure on the barrier over its height, with the resultants";
  pp.x_label = "pressure p (kPa)";
  pp.y_label = "height above the base z (m)";
  pp.x_min = 0.0;
  pp.y_min = 0.0;
  std::vector<std::vector<double>> csv_cols{z};
  std::vector<std::string> csv_head{"z_m"};
  std::vector<double> combined(n + 1, 0.0);
  double p_max_kPa = 0.0;
  for (const auto& a : j["actions"]) {
    for (const auto& pc : a["pressure_pieces"]) p_max_kPa = std::max({p_max_kPa, pc["p0_Pa"].get<double>() / 1000, pc["p1_Pa"].get<double>() / 1000});
  }
  std::size_t k = 0;
  for (const auto& a : j["actions"]) {
    // The outline of each piece, exactly: (0, z0) → (p0, z0) → (p1, z1) → (0, z1).
    std::vector<double> xs, ys;
    for (const auto& pc : a["pressure_pieces"]) {
      const double z0 = pc["z0_m"], z1 = pc["z1_m"];
      xs.insert(xs.end(), {0.0, pc["p0_Pa"].get<double>() / 1000, pc["p1_Pa"].get<double>() / 1000, 0.0});
      ys.insert(ys.end(), {z0, z0, z1, z1});
    }
    const std::string nm = a["name"];
    const std::uint32_t c = palette[k++ % 8];
    pp.series.push_back({nm + " (" + num(a["F_N"].get<double>()) + " N)", xs, ys, c, PlotSeries::Style::line, 1.5});
    std::vector<double> p_Pa(n + 1);
    for (int i = 0; i <= n; ++i) p_Pa[i] = pressure_at(a, z[i]), combined[i] = std::max(combined[i], p_Pa[i]);
    csv_cols.push_back(p_Pa);
    csv_head.push_back("p_" + nm + "_Pa");
    const double za = a["z_action_m"].get<double>();
    pp.arrows.push_back({p_max_kPa * 0.8, za, 0.0, za, fmt::format("R = {} N at z = {} m", num(a["F_N"].get<double>()), num(za)), c});
  }
  {
    std::vector<double> env_kPa(n + 1);
    for (int i = 0; i <= n; ++i) env_kPa[i] = combined[i] / 1000;
    pp.series.push_back({"combined: envelope of both", env_kPa, z, grey, PlotSeries::Style::dashed, 1.0});
  }
  csv_cols.push_back(combined);
  csv_head.push_back("p_envelope_Pa");
  out.csv_files.push_back({"pressure", csv_text(csv_head, csv_cols)});
  d.blocks.push_back(plot_block(pp, 85));

  Plot shear, moment;
  shear.title = "Shear force along the barrier height";
  shear.x_label = "shear force V (N)";
  moment.title = "Bending moment along the barrier height";
  moment.x_label = "bending moment M (N·m)";
  shear.y_label = moment.y_label = "height above the base z (m)";
  shear.x_min = moment.x_min = 0.0;
  shear.y_min = moment.y_min = 0.0;
  std::vector<std::vector<double>> vm_cols{z};
  std::vector<std::string> vm_head{"z_m"};
  k = 0;
  for (const auto& a : j["actions"]) {
    // Cantilever fixed at the base, integrated from the top down: V(z) = b∫p, M(z) = b∫p·(ζ − z).
    std::vector<double> V(n + 1, 0.0), M(n + 1, 0.0);
    for (int i = n - 1; i >= 0; --i) {
      const double dz = z[i + 1] - z[i];
      const double pm = 0.5 * (pressure_at(a, z[i]) + pressure_at(a, z[i + 1]));
      V[i] = V[i + 1] + b * pm * dz;
      M[i] = M[i + 1] + V[i + 1] * dz + b * pm * dz * dz / 2;
    }
    const std::string nm = a["name"];
    shear.series.push_back({nm, V, z, palette[k % 8], PlotSeries::Style::line, 1.5});
    moment.series.push_back({nm, M, z, palette[k % 8], PlotSeries::Style::line, 1.5});
    vm_cols.push_back(V), vm_cols.push_back(M);
    vm_head.push_back("V_" + nm + "_N"), vm_head.push_back("M_" + nm + "_Nm");
    ++k;
  }
  out.csv_files.push_back({"shear-moment", csv_text(vm_head, vm_cols)});
  d.blocks.push_back(plot_block(shear, 70));
  d.blocks.push_back(plot_block(moment, 70));

  std::vector<std::pair<std::string, std::pair<double, double>>> pts = {{"this case (model α)", {num_or_nan(j, "Fr"), num_or_nan(j, "alpha")}}};
  if (j["alpha_back_computed"].is_number()) pts.push_back({"this case (α from measured F_{peak})", {num_or_nan(j, "Fr"), j["alpha_back_computed"].get<double>()}});
  d.blocks.push_back(plot_block(alpha_fr_plot(pts, out, extras), 90));

  d.blocks.push_back(heading("4 Warnings"));
  std::vector<std::string> warn;
  for (const auto& w : j["warnings"]) warn.push_back(w.get<std::string>());
  if (warn.empty()) warn.push_back("none: every model was used inside its calibrated range");
  d.blocks.push_back(bullets(warn));
  std::vector<std::string> notes;
  for (const auto& w : j["notes"]) notes.push_back(w.get<std::string>());
  if (!notes.empty()) d.blocks.push_back(bullets(notes));

  d.blocks.push_back(heading("5 Assumptions and limitations"));
  d.blocks.push_back(bullets({
      "The barrier is rigid and fixed at its base; the loads are those of a dry granular flow (no pore pressure, no water).",
      "The dynamic load is a uniform pressure over the flow depth at impact, the static load a pressure over the deposit "
      "height; the two do not act at the same time, and the governing one per quantity is reported.",
      "α and K come from the empirical laws named above, fitted to small-scale tests; outside their range of Froude "
      "numbers the result is an extrapolation (see the warnings).",
      "Values at prototype scale follow Froude similitude with the same densities: forces × λ³, moments × λ⁴, "
      "pressures × λ, lengths × λ, velocities and times × √λ. Effects that do not scale this way (grain Reynolds "
      "number, contact stiffness) are not corrected for.",
      "Velocity, flow depth and deposit height are inputs: their uncertainty carries straight into the loads "
      "(F_dyn ∝ v², F_stat ∝ h_st²).",
  }));
  return out;
}

ReportOutput simulation_report(const json& s, const std::filesystem::path& run_dir, std::optional<double> lambda,
                               const std::string& report_command, const ReportExtras& extras) {
  if (s.value("kind", std::string()) != "simulation") throw InputError("not a simulation result (kind != simulation)");
  ReportOutput out;
  Document& d = out.doc;
  const auto& sc = s.at("scenario");
  const std::string case_name = sc.value("name", std::string("?"));
  d.title = "Barrier load report — DEM simulation";
  d.title_block = title_block(s, case_name,
                              fmt::format("rigid, width {} m, height {} m, {} load cell(s)", num(s["barrier_width_m"].get<double>()),
                                          num(s["barrier_height_m"].get<double>()), s["F_late_cell_N"].size()),
                              lambda, extras);
  d.title_block.push_back({"Scenario file and checksum", fmt::format("{} (FNV-1a 64: {})", sc.value("origin", std::string()),
                                                                     sc.value("checksum_fnv1a64", std::string()))});
  d.title_block.push_back({"Source of the scenario", sc.value("source", std::string())});
  d.title_block.push_back({"Report command", report_command});
  d.footer = fmt::format("Rampart {} — {} — simulation, seed {}", s.value("rampart_version", std::string("?")), case_name,
                         s.value("seed", 0));

  d.blocks.push_back(heading("1 Run"));
  Table run;
  run.header = {"item", "value"};
  run.column_weights = {2, 3};
  run.rows = {{"scenario", sc.value("title", std::string())},
              {"seed, threads", fmt::format("{}, {}", s.value("seed", 0), s.value("threads", 0))},
              {"particles", fmt::format("{} ({} kg; {} left through the outflow)", s.value("n_particles", 0),
                                        num(s["total_mass_kg"].get<double>()), s.value("n_deleted", 0))},
              {"time step, steps", fmt::format("{} s, {} after settling ({} settling steps)", num(s["dt_s"].get<double>()),
                                               s.value("steps", 0), s.value("settle_steps", 0))},
              {"simulated, wall time",
               fmt::format("{} s of {} s{}, {} s", num(s["t_end_s"].get<double>()), num(s["duration_s"].get<double>()),
                           s.contains("rest_from_s") && s["rest_from_s"].is_number() ? " (at rest: the records hold its values to the end)" : "",
                           num(s["wall_s"].get<double>()))},
              {"slope", fmt::format("{}°", num(s["slope_deg"].get<double>()))},
              {"arrival rule", s.value("arrival_rule", std::string())}};
  d.blocks.push_back(table_block(run));

  d.blocks.push_back(heading("2 Method"));
  d.blocks.push_back(paragraph("The flow is simulated with Rampart's discrete-element engine (contact laws as named in the "
                               "scenario file; docs/engine.md gives each law with its source). The barrier records the force "
                               "along the flume on each load cell, averaged over each sampling window."));
  d.blocks.push_back(formula("F_{late} = mean of F_{total} over the last " + num(s["late_window_s"].get<double>()) +
                                 " s,   M_{base} = Σ F_{i}·h_{i}",
                             "residual (static) force and base moment from the cells (Wu et al. 2016, eq. 19)"));
  d.blocks.push_back(formula("α = F_{peak,20 ms} / (m′·v^{2}),   m′ = ρ·h_{f}·b (probe mass per length)",
                             "dynamic coefficient from the run's own probe, so no bulk density is assumed (SCENARIO.md §6)"));
  d.blocks.push_back(formula("K = F_{late} / (ρ_{dep}·g·cos θ·h_{dep}^{2}·b)", "static coefficient, ONR convention (Geosciences 2022 eq. 3)"));
  d.blocks.push_back(formula("Fr = v / √(g·h_{f}·cos θ)", "Froude number at the probe (Kontoe et al. 2024, eq. 5)"));

  d.blocks.push_back(heading("3 Results"));
  std::vector<ResultRow> rows = {
      {"peak force (output rate)", "F_peak_N", num_or_nan(s, "F_peak_N")},
      {"peak of the 20 ms moving mean", "F_peak_smoothed_N", num_or_nan(s, "F_peak_smoothed_N")},
      {"time of the peak", "t_peak_s", num_or_nan(s, "t_peak_s")},
      {"arrival time", "t_arrival_s", num_or_nan(s, "t_arrival_s")},
      {"late (static) force", "F_late_N", num_or_nan(s, "F_late_N")},
      {"late base moment", "M_base_late_Nm", num_or_nan(s, "M_base_late_Nm")},
      {"peak base moment", "M_base_peak_Nm", num_or_nan(s, "M_base_peak_Nm")},
      {"deposit height at the barrier", "h_deposit_m", num_or_nan(s, "h_deposit_m")},
      {"retained mass", "m_retained_kg", num_or_nan(s, "m_retained_kg")},
      {"probe velocity before impact", "v_probe_mps", num_or_nan(s, "v_probe_mps")},
      {"probe flow height before impact", "h_flow_m", num_or_nan(s, "h_flow_m")},
      {"Froude number", "Fr", num_or_nan(s, "Fr")},
      {"α (back-computed)", "alpha", num_or_nan(s, "alpha")},
      {"K (back-computed, ONR)", "K", num_or_nan(s, "K")},
  };
  d.blocks.push_back(table_block(results_table(rows, lambda, out.csv_rows, "results")));
  std::vector<ResultRow> cells;
  for (std::size_t c = 0; c < s["F_late_cell_N"].size(); ++c) {
    cells.push_back({fmt::format("cell {} at h = {} m: late force", c + 1, num(s["cell_height_m"][c].get<double>())),
                     fmt::format("F_late_cell{}_N", c + 1), s["F_late_cell_N"][c].get<double>()});
    if (s.contains("F_peak_cell_N")) {
      cells.push_back({fmt::format("cell {}: peak force", c + 1), fmt::format("F_peak_cell{}_N", c + 1), s["F_peak_cell_N"][c].get<double>()});
    }
  }
  d.blocks.push_back(table_block(results_table(cells, lambda, out.csv_rows, "load cells"), "Load cells"));

  // Force–time plot from force.csv beside the summary.
  const auto force_path = run_dir / "force.csv";
  const auto table = data::CsvTable::read(force_path);
  const auto t = table.numeric_column(table.column("t_s"));
  Plot fp;
  fp.title = "Force on the barrier against time";
  fp.x_label = "time after the gate opens t (s)";
  fp.y_label = "force F (N)";
  fp.series.push_back({"total", t, table.numeric_column(table.column("F_total_N")), 0x000000, PlotSeries::Style::line, 1.0});
  for (std::size_t c = 0; c < s["F_late_cell_N"].size(); ++c) {
    const std::string col = fmt::format("F_cell{}_N", c + 1);
    if (table.find_column(col)) fp.series.push_back({fmt::format("cell {}", c + 1), t, table.numeric_column(*table.find_column(col)), palette[c % 8], PlotSeries::Style::line, 0.8});
  }
  d.blocks.push_back(plot_block(fp, 90));
  if (!extras.recording.empty()) {
    // A recording with the same columns, overlaid on the simulation: total and each cell.
    const auto rec = data::CsvTable::read(extras.recording);
    const auto rt = rec.numeric_column(rec.column("t_s"));
    Plot ov;
    ov.title = "Recording and simulation";
    ov.x_label = fp.x_label;
    ov.y_label = fp.y_label;
    ov.series.push_back({"simulation, total", t, table.numeric_column(table.column("F_total_N")), 0x000000, PlotSeries::Style::line, 0.9});
    ov.series.push_back({"recording, total", rt, rec.numeric_column(rec.column("F_total_N")), red, PlotSeries::Style::line, 0.9});
    d.blocks.push_back(plot_block(ov, 80));
    Plot cells_ov;
    cells_ov.title = "Recording (dashed) and simulation per load cell";
    cells_ov.x_label = fp.x_label;
    cells_ov.y_label = fp.y_label;
    for (std::size_t c = 0; c < s["F_late_cell_N"].size(); ++c) {
      const std::string col = fmt::format("F_cell{}_N", c + 1);
      if (!table.find_column(col) || !rec.find_column(col)) continue;
      cells_ov.series.push_back({fmt::format("cell {}", c + 1), t, table.numeric_column(*table.find_column(col)), palette[c % 8], PlotSeries::Style::line, 0.8});
      cells_ov.series.push_back({"", rt, rec.numeric_column(*rec.find_column(col)), palette[c % 8], PlotSeries::Style::dashed, 0.8});
    }
    d.blocks.push_back(plot_block(cells_ov, 80));
    d.title_block.push_back({"Recording overlaid", extras.recording.string()});
  }
  if (lambda) {
    Plot up = fp;
    up.title = fmt::format("The same at prototype scale (λ = {}): t × √λ, F × λ³", num(*lambda));
    up.x_label = "prototype time (s)";
    up.y_label = "prototype force (kN)";
    for (auto& se : up.series) {
      for (auto& x : se.x) x *= std::sqrt(*lambda);
      for (auto& y : se.y) y *= std::pow(*lambda, 3) / 1000;
    }
    d.blocks.push_back(plot_block(up, 80));
  }
  // The chart's law was fitted with the plain Froude number; the run reports the slope one.
  const double fr_plain = num_or_nan(s, "Fr") * std::sqrt(std::cos(s["slope_deg"].get<double>() * 3.14159265358979323846 / 180.0));
  std::vector<std::pair<std::string, std::pair<double, double>>> pts = {{"this run", {fr_plain, num_or_nan(s, "alpha")}}};
  d.blocks.push_back(plot_block(alpha_fr_plot(pts, out, extras), 90));
  d.blocks.push_back(paragraph("The run's Froude number is reported with the slope definition; on the chart it is "
                               "converted to the plain one the law was fitted with (Fr_plain = Fr_slope·√cos θ)."));

  d.blocks.push_back(heading("4 Warnings and notes"));
  std::vector<std::string> warn;
  for (const auto& w : s["warnings"]) warn.push_back(w.get<std::string>());
  for (const auto& w : s["notes"]) warn.push_back(w.get<std::string>());
  if (warn.empty()) warn.push_back("none");
  d.blocks.push_back(bullets(warn));
  d.blocks.push_back(heading("5 Assumptions and limitations"));
  d.blocks.push_back(bullets({
      "One realisation (one seed): DEM flows are chaotic, and another seed gives another record; the seed-to-seed "
      "scatter of flume-A is in docs/validation.md.",
      "Contact parameters the papers do not state are assumed in the scenario file's header; coarse-grained particles "
      "keep the flow at least four particles deep only where the scenario says so.",
      "Values at prototype scale follow Froude similitude with the same densities; the contact-stiffness and "
      "grain-Reynolds numbers are not preserved.",
  }));
  out.csv_files.push_back({"force", std::string()});  // copied verbatim below
  out.force_csv_source = force_path;
  return out;
}

ReportOutput upscale_report(const json& u, const std::filesystem::path& result_dir, const std::string& report_command,
                            const ReportExtras& extras) {
  // The series files as the upscale command named them: from where it ran, or beside the result.
  const auto locate = [&](const std::string& name) {
    const std::filesystem::path p(name);
    if (p.is_absolute() || std::filesystem::exists(p) || result_dir.empty()) return p;
    return result_dir / p;
  };
  if (u.value("kind", std::string()) != "upscale") throw InputError("not an upscale result (kind != upscale)");
  ReportOutput out;
  Document& d = out.doc;
  const double lambda = u.at("lambda").get<double>(), rho_ratio = u.value("density_ratio", 1.0);
  const bool to_proto = u.value("direction", std::string("to-prototype")) == "to-prototype";
  d.title = "Upscaling report — Froude similitude";
  d.title_block = title_block(u, "upscale", "—", lambda, extras);
  d.title_block.push_back({"Direction", to_proto ? "model → prototype" : "prototype → model"});
  d.title_block.push_back({"Density ratio ρ_p/ρ_m", num(rho_ratio)});
  d.title_block.push_back({"Report command", report_command});
  d.footer = fmt::format("Rampart {} — upscale, λ = {}", u.value("rampart_version", std::string(RAMPART_VERSION)), num(lambda));
  d.blocks.push_back(heading("1 Method"));
  d.blocks.push_back(formula("X_{p} = λ^{a}·λ_{ρ}^{b}·X_{m}", "Froude similitude: geometric scale λ = L_p/L_m, density ratio λ_ρ; "
                                                               "exponents per quantity below (Kontoe et al. 2024 eqs. 6–9; Geosciences 2022 Table 5)"));
  Table sim;
  sim.header = {"quantity", "unit", "a (length)", "b (density)", fmt::format("factor at λ = {}", num(lambda))};
  const auto similitude = design::make_similitude(lambda, rho_ratio);
  for (const auto& q : design::froude_similitude_table()) {
    sim.rows.push_back({q.key, q.unit, num(q.length_exponent), num(q.density_exponent), num(similitude.factor(q))});
  }
  d.blocks.push_back(table_block(sim, "Scale factors"));
  d.blocks.push_back(heading("2 Results"));
  if (u.contains("model_value")) {
    Table t;
    t.header = {"quantity", "unit", "model", "prototype"};
    t.rows.push_back({u["quantity"], u["unit"], num(u["model_value"].get<double>()), num(u["prototype_value"].get<double>())});
    out.csv_rows.push_back({"results", u["quantity"], u["unit"], u["model_value"].get<double>(), u["prototype_value"].get<double>()});
    d.blocks.push_back(table_block(t));
  }
  if (u.contains("v_prototype_mps")) {
    Table t;
    t.header = {"quantity", "key", "prototype"};
    for (const char* k : {"v_prototype_mps", "h_flow_prototype_m", "Fr_prototype"}) {
      if (u[k].is_number()) {
        t.rows.push_back({k, k, num(u[k].get<double>())});
        out.csv_rows.push_back({"results", k, unit_of(k), u[k].get<double>(), std::nullopt});
      }
    }
    d.blocks.push_back(table_block(t));
    std::vector<std::string> ranges;
    for (const auto& r : u["field_ranges"]) ranges.push_back(r.get<std::string>());
    d.blocks.push_back(paragraph("The prototype Froude number against the ranges observed in the field:"));
    d.blocks.push_back(bullets(ranges));
  }
  if (u.contains("input") && u.contains("output")) {
    Table cols;
    cols.header = {"column", "quantity", "factor"};
    for (const auto& c : u["columns"]) cols.rows.push_back({c["column"], c["quantity"], num(c["factor"].get<double>())});
    d.blocks.push_back(table_block(cols, fmt::format("{} → {}", u["input"].get<std::string>(), u["output"].get<std::string>())));
    const auto model = data::CsvTable::read(locate(u["input"].get<std::string>()));
    const auto proto = data::CsvTable::read(locate(u["output"].get<std::string>()));
    if (model.find_column("t_s") && proto.find_column("t_s")) {
      for (const auto& [tab, label, unit_scale] : {std::tuple{&model, std::string(to_proto ? "model" : "prototype"), 1.0},
                                                   std::tuple{&proto, std::string(to_proto ? "prototype" : "model"), 1.0}}) {
        Plot p;
        p.title = "Force series at " + label + " scale";
        p.x_label = label + " time t (s)";
        p.y_label = "force F (N)";
        const auto tt = tab->numeric_column(tab->column("t_s"));
        std::size_t k = 0;
        for (std::size_t c = 0; c < tab->header().size(); ++c) {
          const auto& h = tab->header()[c];
          if (h.size() > 2 && h.compare(h.size() - 2, 2, "_N") == 0) {
            p.series.push_back({h, tt, tab->numeric_column(c), palette[k++ % 8], PlotSeries::Style::line, 1.0});
          }
        }
        (void)unit_scale;
        if (!p.series.empty()) d.blocks.push_back(plot_block(p, 75));
      }
    }
  }
  d.blocks.push_back(heading("3 Assumptions and limitations"));
  d.blocks.push_back(bullets({
      "Froude similitude keeps the Froude number, h_f/d and the Savage number of a geometrically scaled test; it does not "
      "keep the contact-stiffness (Cauchy) number when the material is the same, nor the grain Reynolds number (air drag).",
      "Densities scale by the given ratio only; a different material at prototype scale needs its own friction and restitution.",
  }));
  return out;
}

ReportOutput design_run_report(const json& j, const std::filesystem::path& result_dir, const std::string& report_command,
                               const ReportExtras& extras) {
  if (j.value("kind", std::string()) != "design") throw InputError("not a design result (kind != design)");
  ReportOutput out;
  Document& d = out.doc;
  const auto& cs = j.at("case");
  const auto& in = j.at("inputs");
  const auto& md = j.at("model");
  const double lambda = j.at("lambda").get<double>();
  const double wf = md.at("width_factor").get<double>();
  const std::string case_name = cs.value("name", std::string("?"));
  const bool quick = j.value("quick", false);
  const auto g = [&](const json& o, const char* k) { return o.contains(k) && o[k].is_number() ? o[k].get<double>() : std::nan(""); };
  // A key absent from an older design.json shows as no value.
  const auto band = [&](const char* k) { return j.contains(k) ? j.at(k) : json{{"mean", nullptr}}; };
  const auto bt = [&](const json& b) {
    if (!b["mean"].is_number()) return std::string("—");
    return fmt::format("{} ({} … {})", num(b["mean"].get<double>()), num(b["min"].get<double>()), num(b["max"].get<double>()));
  };
  d.title = quick ? "Barrier design report — QUICK design run (indicative)" : "Barrier design report — design run";
  d.title_block = title_block(j, case_name,
                              fmt::format("rigid, {} m high × {} m wide, {} load cell(s)", num(g(in, "barrier_height_m")),
                                          num(g(in, "barrier_width_m")), in.value("load_cells", 1)),
                              lambda, extras);
  d.title_block.push_back({"Case file and checksum", fmt::format("{} (FNV-1a 64: {})", cs.value("origin", std::string()),
                                                                 cs.value("checksum_fnv1a64", std::string()))});
  d.title_block.push_back({"Source of the case", cs.value("source", std::string())});
  d.title_block.push_back({"Report command", report_command});
  d.footer = fmt::format("Rampart {} — {} — design run at 1:{}{}", j.value("rampart_version", std::string("?")), case_name, num(lambda),
                         quick ? " (QUICK)" : "");

  d.blocks.push_back(heading("1 Design values (prototype scale)"));
  Table dv;
  dv.header = {"quantity", "value", "unit", "basis", "DEM seed band × γ"};
  dv.column_weights = {2.2, 1.4, 0.7, 2.2, 2.4};
  dv.rows.push_back({"design load F_d", num(g(j, "design_load_N")), "N", j.value("design_load_basis", std::string()), bt(j["design_load_band_N"])});
  dv.rows.push_back({"design base moment M_d", num(g(j, "design_moment_Nm")), "N·m", j.value("design_moment_basis", std::string()),
                     bt(j["design_moment_band_Nm"])});
  d.blocks.push_back(table_block(dv, fmt::format("Rule {}: F_d = γ·max(primary analytical model, DEM {}), γ = {}",
                                                 in.value("design_rule", std::string()),
                                                 in.value("design_rule", std::string()) == "mean_k_sigma"
                                                     ? fmt::format("mean + {}·s", num(g(in, "k_sigma")))
                                                     : std::string("seed mean"),
                                                 num(g(in, "partial_factor")))));
  out.csv_rows.push_back({"design", "design_load_N", "N", g(j, "design_load_N") / (std::pow(lambda, 3) * wf), g(j, "design_load_N")});
  out.csv_rows.push_back({"design", "design_moment_Nm", "N*m", g(j, "design_moment_Nm") / (std::pow(lambda, 4) * wf), g(j, "design_moment_Nm")});
  if (!j["warnings"].empty()) {
    std::vector<std::string> w;
    for (const auto& x : j["warnings"]) w.push_back(x.get<std::string>());
    d.blocks.push_back(paragraph("Warnings:"));
    d.blocks.push_back(bullets(w));
  }

  d.blocks.push_back(heading("2 Inputs"));
  Table it;
  it.header = {"input", "value", "unit"};
  it.column_weights = {3, 1.6, 1};
  const auto add = [&](const char* label, const char* key, const char* unit) {
    if (in.contains(key) && in[key].is_number()) it.rows.push_back({label, num(in[key].get<double>()), unit});
  };
  add("slope", "slope_deg", "°");
  add("channel width", "channel_width_m", "m");
  add("channel depth (side walls)", "channel_depth_m", "m");
  add("release reservoir length", "release_length_m", "m");
  add("run-out, gate to barrier", "runout_m", "m");
  add("release mass", "release_mass_kg", "kg");
  add("particle density", "particle_density_kg_per_m3", "kg/m³");
  add("bulk density", "bulk_density_kg_per_m3", "kg/m³");
  // Sizes other than one diameter: d50 by mass stands for them. A design.json from before
  // grain_size_distribution is told by its description's first word ("grading: …", "uniform …").
  const std::string sizes = in.contains("grain_sizes") && in["grain_sizes"].is_string() ? in["grain_sizes"].get<std::string>() : "";
  const std::string distribution = in.contains("grain_size_distribution") && in["grain_size_distribution"].is_string()
                                       ? in["grain_size_distribution"].get<std::string>()
                                       : sizes.substr(0, sizes.find_first_of(" :"));
  const bool graded = distribution == "grading" || distribution == "uniform";
  add(graded ? "grain diameter (d50 by mass)" : "grain diameter", "grain_diameter_m", "m");
  if (graded) it.rows.push_back({"grain sizes", sizes, ""});
  add("Coulomb friction (particles, walls)", "friction", "-");
  add("friction angle", "friction_angle_deg", "°");
  add("restitution", "restitution", "-");
  add("rolling resistance (cdt)", "rolling_resistance", "-");
  add("cohesion energy density (sjkr)", "cohesion_energy_J_per_m3", "J/m³");
  add("contact modulus E* = k_n/d, as measured", "contact_modulus_Pa", "Pa");
  add("barrier height", "barrier_height_m", "m");
  add("barrier width", "barrier_width_m", "m");
  d.blocks.push_back(table_block(it, "Prototype scale, as in the case file"));
  Table mt;
  mt.header = {"reduced DEM model", "value"};
  mt.column_weights = {3, 3};
  mt.rows = {{"scale", fmt::format("1:{} (λ = {})", num(lambda), num(lambda))},
             {"modelled width", fmt::format("{} m at model scale ({}; loads × {})", num(g(md, "modelled_width_m")),
                                            in["slice_width_m"].is_number() ? "a periodic slice of the channel" : "the full channel",
                                            num(wf))},
             {"grains", fmt::format("{} spheres of {} m (real grains ÷ λ: {} m; coarse-graining × {})", md.value("particles", 0),
                                    num(g(md, "d_model_m")), num(g(md, "d_geometric_m")), num(g(md, "coarse_graining_factor")))},
             {"stiffness", fmt::format("rule {}: E* = {} Pa, k_n = {} N/m", in.value("stiffness_rule", std::string()),
                                       num(g(md, "contact_modulus_Pa")), num(g(md, "stiffness_N_per_m")))},
             {"seeds, wall time", fmt::format("{}, {} s ({})", in.value("seeds", 0), num(g(md, "wall_s")), threads_text(md))},
             {"flow at impact for the analytical models", j["impact"].value("source", std::string())}};
  d.blocks.push_back(table_block(mt));

  d.blocks.push_back(heading("3 Method"));
  d.blocks.push_back(paragraph(
      "The case is modelled at 1:λ with the geometry divided by λ and the same densities, friction and restitution; the grains "
      "are coarse-grained to the particle budget with the released mass kept, and the linear contact stiffness is k_n = E*·d "
      "with E* chosen by the stiffness rule. The DEM runs with several seeds; every output is upscaled by Froude similitude "
      "(Geosciences 2022 Table 5):"));
  d.blocks.push_back(formula("F^{*} = λ^{3}·F,  M^{*} = λ^{4}·M,  p^{*} = λ·p,  v^{*} = √λ·v,  t^{*} = √λ·t,  L^{*} = λ·L",
                             "Froude's model law with equal densities (Geosciences 2022 Table 5; Kontoe et al. 2024)"));
  d.blocks.push_back(formula("α_{DEM} = F_{peak} / (m′·v^{2}),  K_{DEM} = F_{stat} / (ρ_{dep}·g·cos θ·h_{dep}^{2}·b)",
                             "back-computed from each seed's probe and deposit (ONR convention)"));
  d.blocks.push_back(formula("p_{dyn} = α·ρ·v^{2} over h_{f},  p_{stat} = K·ρ·g·h_{st}",
                             "analytical models at prototype scale (Geosciences 2022 eqs. 2, 3; α laws as listed)"));

  d.blocks.push_back(heading("4 DEM at prototype scale"));
  Table dt;
  dt.header = {"quantity", "key", "unit", "seed mean", "min", "max"};
  dt.column_weights = {3, 2.6, 0.7, 1.3, 1.3, 1.3};
  const std::vector<std::tuple<const char*, const char*, const char*, double, double>> keys = {
      {"peak force (moving mean)", "F_peak_prototype_N", "N", 3, wf},
      {"peak force (load-cell sample)", "F_peak_raw_prototype_N", "N", 3, wf},
      {"static (late) force", "F_stat_prototype_N", "N", 3, wf},
      {"peak base moment ΣF_i·h_i", "M_base_prototype_Nm", "N·m", 4, wf},
      {"static base moment", "M_base_stat_prototype_Nm", "N·m", 4, wf},
      {"arrival time", "t_arrival_prototype_s", "s", 0.5, 1},
      {"time of the peak", "t_peak_prototype_s", "s", 0.5, 1},
      {"velocity before impact", "v_prototype_mps", "m/s", 0.5, 1},
      {"flow depth before impact", "h_flow_prototype_m", "m", 1, 1},
      {"deposit height", "h_deposit_prototype_m", "m", 1, 1},
      {"retained mass", "m_retained_prototype_kg", "kg", 3, wf},
      {"static force / (m·g·sin θ)", "F_stat_over_downslope_weight", "-", 0, 1},
      {"α (back-computed)", "alpha_dem", "-", 0, 1},
      {"K (back-computed, ONR)", "K_dem", "-", 0, 1}};
  for (const auto& [label, key, unit, a, w] : keys) {
    const auto& b = band(key);
    if (!b["mean"].is_number()) continue;
    dt.rows.push_back({label, key, unit, num(b["mean"].get<double>()), num(b["min"].get<double>()), num(b["max"].get<double>())});
    const double mean = b["mean"].get<double>();
    out.csv_rows.push_back({"dem", key, unit, mean / (std::pow(lambda, a) * w), mean});
  }
  d.blocks.push_back(table_block(dt, fmt::format("Fr = {} in the model and the prototype (v/√(g·h_f) at the probe)", num(g(j, "Fr_model")))));

  if (j.contains("reference") && !j["reference"]["rows"].empty()) {
    Table rf;
    rf.header = {"quantity", "unit", "reference", "DEM seed mean (min … max)", "deviation"};
    rf.column_weights = {1.4, 0.7, 1.3, 3.0, 1.0};
    for (const auto& x : j["reference"]["rows"]) {
      rf.rows.push_back({x.value("key", std::string()), x.value("unit", std::string()), num(g(x, "reference")), bt(x["dem"]),
                         std::isfinite(g(x, "deviation")) ? fmt::format("{:+.1f} %", 100.0 * g(x, "deviation")) : "—"});
      out.csv_rows.push_back({"reference", x.value("key", std::string()), x.value("unit", std::string()), g(x, "reference"), g(x["dem"], "mean")});
    }
    d.blocks.push_back(table_block(rf, "Against the case's reference values: " + j["reference"].value("source", std::string())));
  }

  // Prototype force–time with the seed band.
  const auto table = data::CsvTable::read((result_dir / "design-force.csv").string());
  const auto t = table.numeric_column(table.column("t_s"));
  Plot fp;
  fp.title = "Barrier force at prototype scale (moving mean, seed band)";
  fp.x_label = "prototype time after the gate opens t (s)";
  fp.y_label = "total force F (N)";
  fp.bands.push_back({"seed min–max", t, table.numeric_column(table.column("F_min_N")), table.numeric_column(table.column("F_max_N")), blue});
  fp.series.push_back({"seed mean", t, table.numeric_column(table.column("F_mean_N")), 0x000000, PlotSeries::Style::line, 1.3});
  const auto& an = j.at("analytical");
  std::size_t k = 0;
  for (auto it2 = an.begin(); it2 != an.end(); ++it2, ++k) {
    const double F = it2.value()["F_peak_N"].get<double>();
    fp.series.push_back({fmt::format("{}: F_peak", it2.key()), {t.front(), t.back()}, {F, F}, palette[(k + 1) % 8], PlotSeries::Style::dashed, 1.0});
  }
  d.blocks.push_back(plot_block(fp, 85));

  d.blocks.push_back(heading("5 Analytical models beside the DEM"));
  Table at;
  at.header = {"model", "α", "F_peak (N)", "÷ DEM", "F_stat (N)", "÷ DEM", "M_base (N·m)", "÷ DEM"};
  at.column_weights = {1.4, 0.9, 1.4, 0.9, 1.4, 0.9, 1.5, 0.9};
  for (auto it2 = an.begin(); it2 != an.end(); ++it2) {
    const auto& a = it2.value();
    at.rows.push_back({it2.key(), num(a["alpha"].get<double>()), num(a["F_peak_N"].get<double>()), num(a["ratio_to_dem"].get<double>()),
                       num(a["F_stat_N"].get<double>()), num(a["ratio_stat_to_dem"].get<double>()),
                       num(std::max(a["M_base_peak_Nm"].get<double>(), a["M_base_stat_Nm"].get<double>())),
                       num(a["ratio_moment_to_dem"].get<double>())});
    out.csv_rows.push_back({"analytical", std::string("F_peak_N:") + it2.key(), "N",
                            a["F_peak_N"].get<double>() / (std::pow(lambda, 3) * wf), a["F_peak_N"].get<double>()});
  }
  d.blocks.push_back(table_block(at, fmt::format("Impact flow v = {} m/s, h_f = {} m, deposit {} m ({}); ratios to the DEM seed means",
                                                 num(j["impact"]["v_mps"].get<double>()), num(j["impact"]["h_flow_m"].get<double>()),
                                                 num(j["impact"]["h_deposit_m"].get<double>()), j["impact"].value("source", std::string()))));

  d.blocks.push_back(heading("6 Similitude check"));
  d.blocks.push_back(paragraph(j["similitude"].value("statement", std::string()) + "."));
  Table st;
  st.header = {"group", "DEM model (coarse-grained)", "lab model (real grains ÷ λ)", "prototype"};
  st.column_weights = {2.4, 1.8, 1.8, 1.6};
  const auto& sm = j["similitude"];
  const std::vector<std::pair<const char*, const char*>> groups = {{"Froude number Fr", "Fr"},
                                                                   {"grains over the depth h_f/d", "h_flow_over_d"},
                                                                   {"Savage number N_Sav", "savage"},
                                                                   {"Cauchy number ρ_s·v²/E*", "cauchy"},
                                                                   {"grain Reynolds number Re_p", "grain_reynolds"},
                                                                   {"air drag / weight of a grain", "air_drag_to_weight"}};
  for (const auto& [label, key] : groups) {
    st.rows.push_back({label, num(g(sm["dem_model"], key)), num(g(sm["lab_model_real_grains"], key)), num(g(sm["prototype"], key))});
  }
  st.rows.push_back({"drag regime", sm["dem_model"].value("reynolds_regime", std::string()),
                     sm["lab_model_real_grains"].value("reynolds_regime", std::string()), sm["prototype"].value("reynolds_regime", std::string())});
  d.blocks.push_back(table_block(st, "N_Sav = ρ_s·d²·γ̇²/((ρ_s − ρ_a)·g·h·tan φ), γ̇ = v/h (Iverson 1997); Re_p = ρ_a·v·d/μ_a; "
                                     "C_d(Re) of a sphere (Clift & Gauvin 1971). The DEM has no air."));

  if (j.contains("route_check") && j["route_check"].is_object()) {
    const auto& rc = j["route_check"];
    Table rt;
    rt.header = {"quantity", "model 1:λ upscaled", "prototype run directly (λ = 1)", "ratio", "within band + 10 %"};
    rt.column_weights = {1.6, 2.2, 2.2, 0.8, 1.2};
    rt.rows.push_back({"F_peak (N)", bt(j["F_peak_prototype_N"]), bt(rc["F_peak_direct_prototype_N"]),
                       num(rc["ratio_peak_model_to_direct"].get<double>()), rc["agree_peak"].get<bool>() ? "yes" : "NO"});
    rt.rows.push_back({"F_stat (N)", bt(j["F_stat_prototype_N"]), bt(rc["F_stat_direct_prototype_N"]),
                       num(rc["ratio_stat_model_to_direct"].get<double>()), rc["agree_stat"].get<bool>() ? "yes" : "NO"});
    d.blocks.push_back(table_block(rt, fmt::format("Route check, stiffness rule {}: {}", in.value("stiffness_rule", std::string()),
                                                   in.value("stiffness_rule", std::string()) == "measured"
                                                       ? "E* kept in the model, so the routes may drift apart: the stiffness scale effect"
                                                       : "Cauchy-similar stiffness, so the routes should agree")));
  }

  // The primary model's pressure distribution and diagrams, as the hand-check report draws them.
  if (j.contains("hand_check_primary") && j["hand_check_primary"].is_object()) {
    d.blocks.push_back(heading(fmt::format("7 Primary analytical model ({}) in detail", j.value("primary_model", std::string()))));
    ReportOutput hc = hand_check_report(j["hand_check_primary"], std::nullopt, report_command, extras);
    for (auto& b : hc.doc.blocks) {
      if (b.kind == Block::Kind::heading) b.text = "7." + b.text;
      d.blocks.push_back(std::move(b));
    }
    for (auto& f : hc.csv_files) out.csv_files.push_back({"primary-" + f.first, std::move(f.second)});
  }
  if (!j["notes"].empty()) {
    std::vector<std::string> nts;
    for (const auto& x : j["notes"]) nts.push_back(x.get<std::string>());
    d.blocks.push_back(heading("Notes"));
    d.blocks.push_back(bullets(nts));
  }
  out.force_csv_source = result_dir / "design-force.csv";
  out.csv_files.push_back({"force", ""});  // the prototype force–time of every seed and the band
  return out;
}

ReportOutput diagnosis_report(const json& j, const std::filesystem::path& result_dir, const std::string& report_command,
                              const ReportExtras& extras) {
  if (j.value("kind", std::string()) != "diagnosis") throw InputError("not a diagnosis result (kind != diagnosis)");
  ReportOutput out;
  Document& d = out.doc;
  const std::string name = j["scenario"].value("name", std::string("?"));
  const auto g = [](const json& o, const char* k) { return o.contains(k) && o[k].is_number() ? o[k].get<double>() : std::nan(""); };
  d.title = "Mismatch diagnosis — " + j.value("verdict", std::string("?"));
  d.title_block = title_block(j, name, "as in the scenario", std::nullopt, extras);
  d.title_block.push_back({"Recording", j["recording"].value("force_csv", std::string())});
  d.title_block.push_back({"Report command", report_command});
  d.footer = fmt::format("Rampart {} — {} — diagnosis", j.value("rampart_version", std::string("?")), name);

  d.blocks.push_back(heading("1 Verdict"));
  d.blocks.push_back(paragraph(j.value("summary", std::string())));
  Table rt;
  rt.header = {"quantity", "value"};
  rt.column_weights = {3, 2};
  const auto row = [&](const char* label, double v, const char* unit) {
    rt.rows.push_back({label, std::isfinite(v) ? num(v) + " " + unit : "—"});
  };
  row("RMSE of F_total before", g(j, "rmse_before_N"), "N");
  row("RMSE after the fit", g(j, "rmse_after_N"), "N");
  row("floor (one seed vs the others, with the sensor noise)", g(j, "rmse_floor_N"), "N");
  row("share of the misfit above the floor removed", g(j, "improvement"), "");
  row("recording's sensor noise σ", g(j, "noise_sd_N"), "N");
  row("time shift (recording later when positive)", g(j, "time_shift_s"), "s");
  row("seeds of the noise band (extended while a feature was undecided)", g(j, "ensemble_seeds"), "");
  row("scenario runs", g(j, "runs"), "");
  d.blocks.push_back(table_block(rt));

  const auto table = data::CsvTable::read((result_dir / "diagnosis-force.csv").string());
  const auto t = table.numeric_column(table.column("t_s"));
  Plot fp;
  fp.title = "Barrier force: recording, simulation before and after the fit";
  fp.x_label = "time after the gate opens t (s)";
  fp.y_label = "total force F (N)";
  fp.series.push_back({"recording", t, table.numeric_column(table.column("F_recording_N")), 0x000000, PlotSeries::Style::line, 0.8});
  fp.series.push_back({"ensemble mean before", t, table.numeric_column(table.column("F_before_mean_N")), red, PlotSeries::Style::line, 1.2});
  if (auto c = table.find_column("F_after_mean_N")) {
    fp.series.push_back({"ensemble mean after", t, table.numeric_column(*c), blue, PlotSeries::Style::line, 1.2});
  }
  d.blocks.push_back(plot_block(fp, 85));
  out.csv_files.push_back({"force", ""});
  out.force_csv_source = result_dir / "diagnosis-force.csv";

  d.blocks.push_back(heading("2 Where the recording departs"));
  Table ft;
  ft.header = {"feature", "unit", "recording", "simulated", "σ", "z", "after", "z after"};
  ft.column_weights = {2.2, 0.7, 1.2, 1.2, 1.0, 0.8, 1.2, 0.8};
  const auto& feats = j["mismatch"]["features"];
  const auto& after = j["after"];
  for (std::size_t i = 0; i < feats.size(); ++i) {
    const auto& f = feats[i];
    const bool a = i < after.size();
    ft.rows.push_back({f.value("feature", std::string()) + (f.value("significant", false) ? " *" : f.value("gates", true) ? "" : " (no gate)"), f.value("unit", std::string()),
                       num(g(f, "observed")), num(g(f, "simulated")), num(g(f, "sigma")), num(g(f, "z")), a ? num(g(after[i], "simulated")) : "",
                       a ? num(g(after[i], "z")) : ""});
    out.csv_rows.push_back({"features", f.value("feature", std::string()), f.value("unit", std::string()), g(f, "observed"), g(f, "simulated")});
  }
  d.blocks.push_back(table_block(ft, "* beyond the band (Student's t of the ensemble size for 3σ); CSV: model = recording, prototype column = simulated"));
  std::vector<std::string> w;
  for (const auto& x : j["mismatch"]["windows"]) {
    w.push_back(fmt::format("{} {:.2f}–{:.2f} s: recording {} by {} N (RMS {} N against a band of {} N)", x.value("channel", std::string()),
                            g(x, "t_from_s"), g(x, "t_to_s"), g(x, "mean_residual_N") > 0 ? "higher" : "lower",
                            num(std::abs(g(x, "mean_residual_N"))), num(g(x, "rms_residual_N")), num(g(x, "rms_band_N"))));
  }
  if (!w.empty()) d.blocks.push_back(bullets(w));

  d.blocks.push_back(heading("3 Candidates"));
  Table ct;
  ct.header = {"rank", "mechanism", "parameter", "scenario", "probe", "estimate", "Δχ²", "AIC", "χ² run"};
  ct.column_weights = {0.6, 2.2, 2.0, 1.0, 1.0, 1.1, 1.0, 1.0, 1.0};
  for (const auto& c : j["candidates"]) {
    ct.rows.push_back({std::to_string(c.value("rank", 0)), c.value("mechanism", std::string()), c.value("parameter", std::string()),
                       num(g(c, "nominal")), num(g(c, "probe")), num(g(c, "estimate")), num(g(c, "delta_chi2")), num(g(c, "aic")),
                       c.contains("confirmed_chi2") && c["confirmed_chi2"].is_number() ? num(g(c, "confirmed_chi2")) : "—"});
  }
  d.blocks.push_back(table_block(ct, fmt::format("Signatures learnt on this scenario with seeds paired with the ensemble's; Δχ² against "
                                                 "doing nothing. χ² run: the best candidates re-run at their estimates (the scenario as "
                                                 "it is: {}); they are ranked by it",
                                                 j.contains("chi2_nominal") && j["chi2_nominal"].is_number() ? num(g(j, "chi2_nominal")) : "—")));
  // What decided between the confirmed candidates: their χ²'s largest terms.
  std::vector<std::string> decided;
  for (const auto& c : j["candidates"]) {
    if (!c.contains("confirmed_chi2_terms") || !c["confirmed_chi2_terms"].is_object()) continue;
    const auto& t = c["confirmed_chi2_terms"];
    std::vector<std::pair<std::string, double>> terms{{data::chi2_history_label, g(t, "force_history")},
                                                      {data::chi2_penalty_label, g(t, "scatter_penalty")}};
    if (t.contains("features") && t["features"].is_object()) {
      for (const auto& [name, v] : t["features"].items()) {
        if (v.is_number()) terms.emplace_back(name, v.get<double>());
      }
    }
    decided.push_back(fmt::format("{} at {}: χ² {}, its largest terms {}", c.value("mechanism", std::string()), num(g(c, "confirmed_value")),
                                  num(g(c, "confirmed_chi2")), largest_chi2_terms(terms)));
  }
  if (!decided.empty()) d.blocks.push_back(bullets(decided));
  if (j["selected"].is_object()) {
    Table st;
    st.header = {"evaluated value", "χ² (features and windows)", "RMSE (N)", "seeds"};
    for (const auto& e : j["selected"]["evaluations"]) {
      st.rows.push_back({num(g(e, "value")), num(g(e, "chi2")), num(g(e, "rmse_N")), std::to_string(e.value("seeds", 0))});
    }
    const auto& sm = j["selected"]["mechanism"];
    const std::string name = sm.is_array() ? fmt::format("{} (with {} as a pair: not refitted)", sm[0].get<std::string>(), sm[1].get<std::string>())
                                           : sm.get<std::string>();
    d.blocks.push_back(table_block(st, "The fit of " + name));
  }
  if (j.contains("pair_trial") && j["pair_trial"].is_object()) {
    const auto& pt = j["pair_trial"];
    d.blocks.push_back(bullets({fmt::format(
        "A pair was tried because the fitted mechanism left features outside the band: {} {} = {} with it gave χ² {} against {} "
        "alone; {}.",
        pt.value("mechanism", std::string()), pt.value("parameter", std::string()), num(g(pt, "value")), num(g(pt, "chi2_pair")),
        num(g(pt, "chi2_single")), pt.value("kept", false) ? "kept (3σ better, one parameter more)" : "not kept")}));
  }
  if (!j["warnings"].empty() || !j["notes"].empty()) {
    std::vector<std::string> nts;
    for (const auto& x : j["warnings"]) nts.push_back("warning: " + x.get<std::string>());
    for (const auto& x : j["notes"]) nts.push_back(x.get<std::string>());
    d.blocks.push_back(heading("Notes"));
    d.blocks.push_back(bullets(nts));
  }
  return out;
}

std::string results_csv(const std::vector<CsvRow>& rows) {
  bool proto = false;
  for (const auto& r : rows) proto = proto || r.prototype.has_value();
  std::string out = proto ? "section,quantity,unit,model_value,prototype_value\n" : "section,quantity,unit,model_value\n";
  for (const auto& r : rows) {
    out += fmt::format("{},{},{},{:.10g}", r.section, r.quantity, r.unit, r.model);
    if (proto) out += r.prototype ? fmt::format(",{:.10g}", *r.prototype) : std::string(",");
    out += '\n';
  }
  return out;
}

std::vector<std::filesystem::path> write_report(const std::filesystem::path& pdf, ReportOutput& r, int* pages) {
  if (pdf.extension() != ".pdf") throw InputError(fmt::format("--out {}: allowed: a path ending in .pdf", pdf.string()));
  std::vector<std::filesystem::path> written;
  const auto beside = [&](const std::string& name) { return pdf.parent_path() / (pdf.stem().string() + "-" + name + ".csv"); };
  const int n = write_pdf(pdf, r.doc);
  if (pages) *pages = n;
  written.push_back(pdf);
  const auto main_csv = pdf.parent_path() / (pdf.stem().string() + ".csv");
  data::write_file_atomically(main_csv, results_csv(r.csv_rows));
  written.push_back(main_csv);
  for (const auto& [name, text] : r.csv_files) {
    if (name == "force" && !r.force_csv_source.empty()) {
      data::write_file_atomically(beside(name), data::read_file(r.force_csv_source, "the run's force history"));
    } else {
      data::write_file_atomically(beside(name), text);
    }
    written.push_back(beside(name));
  }
  return written;
}

std::vector<std::filesystem::path> write_report_pngs(const std::filesystem::path& pdf, const ReportOutput& r) {
  std::vector<std::filesystem::path> out;
  int k = 0;
  for (const auto& b : r.doc.blocks) {
    if (b.kind != Block::Kind::plot) continue;
    const auto path = pdf.parent_path() / fmt::format("{}-plot-{}.png", pdf.stem().string(), ++k);
    write_plot_png(path, b.plot);
    out.push_back(path);
  }
  return out;
}

}  // namespace rampart::reports
