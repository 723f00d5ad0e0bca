#include "cmd_report.h"

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/data/checks.h>
#include <rampart/data/csv_table.h>
#include <rampart/design/froude.h>
#include <rampart/engine/error.h>
#include <rampart/reports/design_report.h>

#include "cli_support.h"

namespace rampart::cli {

std::shared_ptr<ReportOptions> setup_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  auto* sub = app.add_subcommand("report", "Write the design report (PDF and CSVs) of a result JSON");
  sub->add_option("RESULT", o->result,
                  "A result JSON: hand-check --out FILE, or a simulation's summary.json (its folder holds force.csv)")
      ->required();
  sub->add_option("--out", o->out, "The PDF to write; the CSVs go beside it (<stem>.csv, <stem>-<series>.csv)")->required();
  add_optional(*sub, "--lambda", o->lambda, "Also give every result at prototype scale by Froude similitude with this λ");
  add_optional(*sub, "--project", o->project, "Project name for the title block");
  add_optional(*sub, "--barrier", o->barrier, "Barrier name or reference for the title block");
  add_optional(*sub, "--tests", o->tests,
               "Test series to plot on the α–Fr chart (the calibrate CSV: F_peak_N, rho_kg_per_m3, v_mps, h_flow_m, width_m)");
  add_optional(*sub, "--recording", o->recording, "A recorded force CSV (t_s,F_total_N,F_cell1_N,…) to overlay on a simulation");
  sub->add_flag("--png", o->png, "Also write each plot as <stem>-plot-<k>.png for quick looks");
  return o;
}

namespace {

// α and Fr (plain) of each test with a peak force, as `rampart calibrate` reads them.
std::vector<std::pair<double, double>> test_points(const std::string& path) {
  const auto t = data::CsvTable::read(path);
  const auto F = t.column("F_peak_N"), rho = t.column("rho_kg_per_m3"), v = t.column("v_mps"), h = t.column("h_flow_m"),
             b = t.column("width_m");
  std::vector<std::pair<double, double>> pts;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.cell(r, F).empty()) continue;
    const auto pos = [&](std::size_t c) { return data::check_positive(t.number(r, c), t.where(r, c) + ": " + t.header()[c], ""); };
    const double Fr = design::froude_number(pos(v), pos(h), design::FroudeDefinition::plain, std::nullopt);
    pts.push_back({Fr, pos(F) / (pos(rho) * pos(v) * pos(v) * pos(h) * pos(b))});
  }
  if (pts.empty()) throw InputError(fmt::format("--tests {}: no row with F_peak_N", path));
  return pts;
}

}  // namespace

void write_report_and_say(const nlohmann::json& result, const std::filesystem::path& pdf, std::optional<double> lambda,
                          bool say, const std::filesystem::path& result_dir, const ReportOptions* o) {
  if (lambda) data::check_positive(*lambda, "--lambda", "");
  if (pdf.extension() != ".pdf") throw InputError(fmt::format("--out {}: allowed: a path ending in .pdf", pdf.string()));
  reports::ReportExtras extras;
  if (o) {
    extras.project = o->project.value_or("");
    extras.barrier = o->barrier.value_or("");
    if (o->tests) extras.test_points = test_points(*o->tests), extras.tests_source = *o->tests;
    if (o->recording) {
      if (!std::filesystem::exists(*o->recording)) throw IoError(fmt::format("--recording {}: cannot read the file", *o->recording));
      extras.recording = *o->recording;
    }
  }
  const std::string kind = result.value("kind", std::string());
  reports::ReportOutput r;
  if (!extras.recording.empty() && kind != "simulation") throw InputError("--recording: only for a simulation result");
  if (kind == "hand-check") {
    r = reports::hand_check_report(result, lambda, command_line(), extras);
  } else if (kind == "simulation") {
    r = reports::simulation_report(result, result_dir, lambda, command_line(), extras);
  } else if (kind == "upscale") {
    if (lambda) throw InputError("--lambda: an upscale result carries its own λ");
    r = reports::upscale_report(result, result_dir, command_line(), extras);
  } else if (kind == "design") {
    if (lambda) throw InputError("--lambda: a design result carries its own λ");
    r = reports::design_run_report(result, result_dir, command_line(), extras);
  } else if (kind == "diagnosis") {
    if (lambda) throw InputError("--lambda: a diagnosis is at the recording's scale");
    r = reports::diagnosis_report(result, result_dir, command_line(), extras);
  } else {
    throw InputError(fmt::format("result kind '{}': allowed: hand-check, simulation, upscale, design, diagnosis", kind));
  }
  int pages = 0;
  auto files = reports::write_report(pdf, r, &pages);
  if (o && o->png) {
    for (const auto& p : reports::write_report_pngs(pdf, r)) files.push_back(p);
  }
  if (say) {
    fmt::print("report written: {} ({} pages)\n", files.front().string(), pages);
    for (std::size_t i = 1; i < files.size(); ++i) fmt::print("  with {}\n", files[i].string());
  }
}

int run_report(const ReportOptions& o) {
  const auto text = data::read_file_if_readable(o.result);
  if (!text) throw IoError(fmt::format("RESULT {}: cannot read the file", o.result));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("RESULT {}: not JSON: {}", o.result, e.what()));
  }
  try {
    write_report_and_say(j, o.out, o.lambda, true, std::filesystem::path(o.result).parent_path(), &o);
  } catch (const nlohmann::json::exception& e) {
    // A hand-edited or truncated result: name the file and the key, not the JSON library.
    std::string what = e.what();
    if (const auto k = what.find("] "); k != std::string::npos) what = what.substr(k + 2);
    const auto kind = j.contains("kind") && j["kind"].is_string() ? j["kind"].get<std::string>() : std::string("?");
    throw InputError(
        fmt::format("RESULT {}: not a complete '{}' result: {}; allowed: a result JSON as Rampart wrote it", o.result, kind, what));
  }
  return ok;
}

}  // namespace rampart::cli
