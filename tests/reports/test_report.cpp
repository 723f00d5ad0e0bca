#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <unistd.h>

#include <rampart/data/csv_table.h>
#include <rampart/data/scenario.h>
#include <rampart/data/scenario_run.h>
#include <rampart/design/hand_check.h>
#include <rampart/reports/design_report.h>
#include <rampart/reports/diagnosis_output.h>
#include <rampart/reports/hand_check_output.h>
#include <rampart/reports/simulation_output.h>

#include "../cases.h"

using namespace rampart;

namespace {

std::string run(const std::string& command) {
  std::array<char, 4096> buf{};
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  REQUIRE(pipe);
  while (auto n = std::fread(buf.data(), 1, buf.size(), pipe.get())) out.append(buf.data(), n);
  return out;
}

int pdf_pages(const std::filesystem::path& pdf) {
  const std::string info = run("pdfinfo '" + pdf.string() + "' 2>&1");
  const auto at = info.find("Pages:");
  REQUIRE_MESSAGE(at != std::string::npos, info);
  return std::stoi(info.substr(at + 6));
}

std::string pdf_text(const std::filesystem::path& pdf) { return run("pdftotext -layout '" + pdf.string() + "' - 2>&1"); }

std::filesystem::path fresh_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("rampart-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The row of <stem>.csv with this section and quantity: its model value.
double csv_value(const data::CsvTable& t, const std::string& section, const std::string& quantity, std::size_t column = 3) {
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.cell(r, 0) == section && t.cell(r, 1) == quantity) return t.number(r, column);
  }
  FAIL("no row " << section << "," << quantity);
  return 0.0;
}

nlohmann::json innsbruck_hand_check() {
  const auto in = tests::innsbruck_hand_check_input();
  const auto result = design::hand_check(in);
  return nlohmann::json::parse(reports::hand_check_json(result, {"rampart hand-check (test)", "innsbruck-test", "test", "0"}).dump());
}

}  // namespace

TEST_CASE("a hand-check report is a valid PDF with the key numbers and units; its CSV gives the same numbers back") {
  const auto dir = fresh_dir("hc-report");
  const auto j = innsbruck_hand_check();
  auto r = reports::hand_check_report(j, 40.0, "rampart report (test)");
  int pages = 0;
  const auto files = reports::write_report(dir / "innsbruck.pdf", r, &pages);
  CHECK(pages >= 3);
  CHECK(pdf_pages(dir / "innsbruck.pdf") == pages);
  const std::string text = pdf_text(dir / "innsbruck.pdf");
  for (const char* s : {"209.9", "164.8", "F_peak_N", "F_stat_N", "M_base_Nm", "kg/m³", "N·m", "0.00485", "λ = 40",
                        "1.343e+07", "Assumptions and limitations", "Geosciences 2022", "ONR 24801", "Shear force",
                        "Bending moment", "Pressure on the barrier"}) {
    CHECK_MESSAGE(text.find(s) != std::string::npos, s);
  }
  const auto t = data::CsvTable::read(dir / "innsbruck.csv");
  CHECK(t.header() == std::vector<std::string>{"section", "quantity", "unit", "model_value", "prototype_value"});
  CHECK(csv_value(t, "results", "F_peak_N") == doctest::Approx(j["F_peak_N"].get<double>()).epsilon(1e-9));
  CHECK(csv_value(t, "results", "F_stat_N") == doctest::Approx(j["F_stat_N"].get<double>()).epsilon(1e-9));
  CHECK(csv_value(t, "results", "F_peak_N", 4) == doctest::Approx(j["F_peak_N"].get<double>() * 64000).epsilon(1e-9));
  CHECK(csv_value(t, "static", "M_base_Nm") == doctest::Approx(j["actions"][1]["M_base_Nm"].get<double>()).epsilon(1e-9));
  CHECK(csv_value(t, "static", "M_base_Nm", 4) == doctest::Approx(j["actions"][1]["M_base_Nm"].get<double>() * 2560000).epsilon(1e-9));
  CHECK(csv_value(t, "dynamic", "z_action_m", 4) == doctest::Approx(0.00485 * 40).epsilon(1e-9));
  // The plotted series: the base shear and moment of the static triangle equal the tables.
  const auto vm = data::CsvTable::read(dir / "innsbruck-shear-moment.csv");
  CHECK(vm.number(0, vm.column("V_static_N")) == doctest::Approx(j["actions"][1]["F_N"].get<double>()).epsilon(1e-3));
  CHECK(vm.number(0, vm.column("M_static_Nm")) == doctest::Approx(j["actions"][1]["M_base_Nm"].get<double>()).epsilon(1e-3));
  const auto pr = data::CsvTable::read(dir / "innsbruck-pressure.csv");
  CHECK(pr.number(0, pr.column("p_static_Pa")) == doctest::Approx(6946.461).epsilon(1e-6));
  // Nothing half-written is left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir)) CHECK(e.path().string().find(".tmp.") == std::string::npos);
  CHECK(files.size() == 5);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a report of a short simulation: force-time plot from its force.csv, cells and CSV round trip") {
  const auto dir = fresh_dir("sim-report");
  auto sc = data::parse_scenario(tests::tiny_scenario_text(), "tiny.toml");
  sc.duration_s = 0.5;
  const auto result = data::run_scenario(sc, 3, 1);
  const auto summary = reports::write_simulation_outputs(dir / "run", sc, result, {"test", "tiny", "tiny.toml", "0"});
  auto r = reports::simulation_report(nlohmann::json::parse(summary.dump()), dir / "run", std::nullopt, "test");
  int pages = 0;
  reports::write_report(dir / "sim.pdf", r, &pages);
  CHECK(pdf_pages(dir / "sim.pdf") == pages);
  CHECK(pages >= 2);
  const std::string text = pdf_text(dir / "sim.pdf");
  for (const char* s : {"Force on the barrier against time", "F_late_cell1_N", "F_peak_smoothed_N", "quick variant", "seed 3"}) {
    CHECK_MESSAGE(text.find(s) != std::string::npos, s);
  }
  const auto t = data::CsvTable::read(dir / "sim.csv");
  CHECK(csv_value(t, "results", "F_peak_N") == doctest::Approx(summary["F_peak_N"].get<double>()).epsilon(1e-9));
  CHECK(csv_value(t, "load cells", "F_late_cell2_N") == doctest::Approx(summary["F_late_cell_N"][1].get<double>()).epsilon(1e-9));
  const auto f = data::CsvTable::read(dir / "sim-force.csv");
  CHECK(f.rows() == 500);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a plot as PNG for quick looks") {
  const auto dir = fresh_dir("png");
  reports::Plot p;
  p.title = "test";
  p.series.push_back({"line", {0, 1, 2}, {0, 1, 4}});
  reports::write_plot_png(dir / "p.png", p, 600, 400);
  std::ifstream png(dir / "p.png", std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  CHECK(std::string(sig + 1, 3) == "PNG");
  std::filesystem::remove_all(dir);
}

TEST_CASE("a confirmed χ²'s largest terms, largest first, for the diagnosis table and report") {
  data::Chi2Terms t;
  t.feature = {0.3, std::nan(""), 9.83, 4.1};
  t.scatter_penalty = 9.86, t.history = 20.5;
  std::vector<design::FeatureDeviation> before(4);
  before[0].name = "t_arrival_s", before[1].name = "t_rise_s", before[2].name = "t_probe_stop_s", before[3].name = "h_deposit_m";
  const auto named = data::named_chi2_terms(t, before);
  CHECK(named.size() == 5);  // the feature not compared (NaN) is left out
  CHECK(reports::largest_chi2_terms(named) == "force history 20.5, scatter penalty 9.86, t_probe_stop_s 9.83");
  CHECK(reports::largest_chi2_terms(named, 1) == "force history 20.5");
  CHECK(reports::largest_chi2_terms({}) == "-");
}
