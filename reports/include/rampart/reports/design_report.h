#pragma once
// Design reports: a result JSON (hand-check, simulation) turned into a Document (document.h)
// and the CSVs beside the PDF: <stem>.csv with every number of the tables (model and, with λ,
// prototype scale) and <stem>-<series>.csv with every plotted series, units in the headers.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <rampart/reports/document.h>

namespace rampart::reports {

struct CsvRow {
  std::string section, quantity, unit;
  double model;
  std::optional<double> prototype;
};

struct ReportOutput {
  Document doc;
  std::vector<CsvRow> csv_rows;                                   // -> <stem>.csv
  std::vector<std::pair<std::string, std::string>> csv_files;     // name, text -> <stem>-<name>.csv
  std::filesystem::path force_csv_source;                         // simulation: copied as <stem>-force.csv
};

// What the person asking for the report adds: names for the title block, test points for the
// α–Fr chart (a calibration series), a recording to overlay on a simulation.
struct ReportExtras {
  std::string project, barrier;
  std::vector<std::pair<double, double>> test_points;  // (Fr, α)
  std::string tests_source;
  std::filesystem::path recording;                     // force CSV with the simulation's columns
};

ReportOutput hand_check_report(const nlohmann::json& result, std::optional<double> lambda, const std::string& report_command,
                               const ReportExtras& extras = {});
// run_dir holds the summary's force.csv.
ReportOutput simulation_report(const nlohmann::json& summary, const std::filesystem::path& run_dir,
                               std::optional<double> lambda, const std::string& report_command,
                               const ReportExtras& extras = {});
// λ comes from the result itself; a series result reads its input and output CSVs (as named, or
// relative to result_dir).
ReportOutput upscale_report(const nlohmann::json& result, const std::filesystem::path& result_dir,
                            const std::string& report_command, const ReportExtras& extras = {});
// A design run's design.json; result_dir holds its design-force.csv.
ReportOutput design_run_report(const nlohmann::json& result, const std::filesystem::path& result_dir,
                               const std::string& report_command, const ReportExtras& extras = {});
// A diagnosis.json; result_dir holds its diagnosis-force.csv.
ReportOutput diagnosis_report(const nlohmann::json& result, const std::filesystem::path& result_dir,
                              const std::string& report_command, const ReportExtras& extras = {});
// Each plot of the document as <stem>-plot-<k>.png beside the PDF; returns the paths.
std::vector<std::filesystem::path> write_report_pngs(const std::filesystem::path& pdf, const ReportOutput& report);

std::string results_csv(const std::vector<CsvRow>& rows);
// Writes the PDF and its CSVs (each atomically); returns the paths written.
std::vector<std::filesystem::path> write_report(const std::filesystem::path& pdf, ReportOutput& report, int* pages = nullptr);

}  // namespace rampart::reports
