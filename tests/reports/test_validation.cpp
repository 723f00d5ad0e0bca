#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <rampart/data/validation_plan.h>
#include <rampart/engine/error.h>
#include <rampart/reports/validation.h>

using namespace rampart;

namespace {

const char* plan_text = R"(
[[row]]
case = "a"
scenario = "s"
also = ["ref"]
seeds = 2
source = "test"
checks = [
  { key = "F_peak_N", mean = 10.0, sd = 1.0, n_sd = 2 },
  { key = "F_late_cell_N[1]", value = 4.0, rel_tol = 0.10 },
  { key = "h_flow_m", range = [0.01, 0.02] },
  { key = "F_peak_N", per_width = true, relative_to = "ref", value = 2.0, rel_tol = 0.05 },
  { key = "h_flow_m", scenario = "ref", min = 0.012 },
]
)";

// Two seeds of scenario s and of ref, with given numbers.
nlohmann::json summary(const std::string& scenario, int seed, double peak_s, double cell1_s, double h_s) {
  nlohmann::json j;
  j["wall_s"] = 1.0;
  j["threads"] = 1;
  j["scenario"] = {{"checksum_fnv1a64", "x"}};
  if (scenario == "ref") {
    j["F_peak_N"] = 10.0 + seed;  // per width: / 0.2
    j["barrier_width_m"] = 0.2;
  } else {
    j["F_peak_N"] = peak_s + (seed == 1 ? -0.5 : 0.5);
    j["barrier_width_m"] = 0.05;
  }
  j["F_late_cell_N"] = {1.0, cell1_s};
  j["h_flow_m"] = h_s;
  return j;
}

}  // namespace

TEST_CASE("validation rows: each tolerance passes inside and misses outside, with the deviation") {
  const auto plan = data::parse_validation_plan(plan_text, "plan.toml");
  REQUIRE(plan.size() == 1);
  CHECK(plan[0].scenarios() == std::vector<std::string>{"s", "ref"});
  CHECK(plan[0].checks[1].index == std::size_t{1});
  CHECK(plan[0].checks[3].label() == "F_peak_N per width / ref");
  CHECK(plan[0].checks[4].label() == "h_flow_m of ref");

  // Ratio check: (F_s/0.05)/(F_ref/0.2) per seed: seed 1 (10.5/0.05)/(11/0.2), seed 2 (11.5/0.05)/(12/0.2).
  const auto pass = reports::evaluate_validation_row(
      plan[0], [](const std::string& s, int k) { return summary(s, k, 11.0, 4.2, 0.015); }, "test");
  CHECK(pass["pass"] == false);  // the ratio check misses: 3.82 and 3.83 against 2.0
  CHECK(pass["checks"][0]["pass"] == true);
  CHECK(pass["checks"][0]["mean"].get<double>() == doctest::Approx(11.0));
  CHECK(pass["checks"][0]["deviation"] == "+1.00 σ");
  CHECK(pass["checks"][1]["pass"] == true);
  CHECK(pass["checks"][1]["deviation"] == "+5.0 %");
  CHECK(pass["checks"][2]["pass"] == true);
  CHECK(pass["checks"][2]["deviation"] == "inside");
  CHECK(pass["checks"][3]["pass"] == false);
  CHECK(pass["checks"][3]["mean"].get<double>() ==
        doctest::Approx(0.5 * ((10.5 / 0.05) / (11 / 0.2) + (11.5 / 0.05) / (12 / 0.2))));

  const auto miss = reports::evaluate_validation_row(
      plan[0], [](const std::string& s, int k) { return summary(s, k, 13.5, 4.5, 0.025); }, "test");
  CHECK(miss["checks"][0]["pass"] == false);
  CHECK(miss["checks"][0]["deviation"] == "+3.50 σ");
  CHECK(miss["checks"][1]["pass"] == false);
  CHECK(miss["checks"][2]["pass"] == false);
  CHECK(miss["checks"][2]["deviation"] == "25.0 % above");

  // A lower bound on the other scenario's value: met at 0.015, missed at 0.010 (by 16.7 %).
  CHECK(pass["checks"][4]["pass"] == true);
  CHECK(pass["checks"][4]["deviation"] == "met");
  CHECK(pass["checks"][4]["target"] == "≥ 0.012");
  const auto shallow = reports::evaluate_validation_row(
      plan[0], [](const std::string& s, int k) { return summary(s, k, 11.0, 4.2, 0.010); }, "test");
  CHECK(shallow["checks"][4]["pass"] == false);
  CHECK(shallow["checks"][4]["deviation"] == "16.7 % below");
}

TEST_CASE("the embedded validation plan names its scenarios, and a bad plan is an error") {
  const auto plan = data::load_validation_plan();
  CHECK(plan.front().case_name == "flume-a");
  CHECK(plan.front().seeds == 10);  // the full row: ten seeds (docs/validation-notes.md)
  CHECK_THROWS_AS(data::parse_validation_plan("[[row]]\ncase = \"x\"\n", "p.toml"), InputError);
  CHECK_THROWS_WITH_AS(data::parse_validation_plan("[[row]]\ncase = \"x\"\nscenario = \"y\"\nchecks = [ { key = \"F\" } ]\n", "p.toml"),
                       doctest::Contains("needs mean and sd, value, range, or min"), InputError);
  const std::string row = "[[row]]\ncase = \"x\"\nscenario = \"y\"\n";
  CHECK_THROWS_WITH_AS(data::parse_validation_plan(row + "checks = [ { key = \"F[a]\", value = 1.0, rel_tol = 0.1 } ]\n", "p.toml"),
                       doctest::Contains("p.toml:4: row.checks.key \"F[a]\": allowed: a summary key, or a list key with an index"), InputError);
  CHECK_THROWS_WITH_AS(data::parse_validation_plan(row + "checks = [ { value = 1.0 } ]\n", "p.toml"),
                       doctest::Contains("p.toml:4: [row.checks]: a check needs key"), InputError);
  CHECK_THROWS_WITH_AS(data::parse_validation_plan(row + "checks = [ { key = \"F\", min = \"4\" } ]\n", "p.toml"),
                       doctest::Contains("p.toml:4: row.checks.min: must be a number, not the string \"4\""), InputError);
  CHECK_THROWS_WITH_AS(data::parse_validation_plan(row + "checks = [ { key = \"F\", value = \"1\" } ]\n", "p.toml"),
                       doctest::Contains("p.toml:4: row.checks.value: must be a number, not the string \"1\""), InputError);
  CHECK_THROWS_WITH_AS(data::parse_validation_plan(row + "seed = 3\nchecks = [ { key = \"F\", value = 1.0, rel_tol = 0.1 } ]\n", "p.toml"),
                       doctest::Contains("p.toml:4: row.seed: unknown key; allowed in [row]: also, case, checks, scenario, seeds, source"), InputError);
}

TEST_CASE("a row's result is marked stale when its scenario, seeds or targets changed since it was run") {
  const auto plan = data::parse_validation_plan(plan_text, "plan.toml");
  const auto result = reports::evaluate_validation_row(
      plan[0], [](const std::string& s, int k) { return summary(s, k, 11.0, 4.2, 0.015); }, "test");
  const auto same = [](const std::string&) { return std::string("x"); };
  CHECK(reports::stale_reasons(plan[0], result, same).empty());
  CHECK(reports::stale_reasons(plan[0], result, [](const std::string&) { return std::string(); }).empty());  // unreadable: no claim

  const auto ref_edited = [](const std::string& s) { return std::string(s == "ref" ? "y" : "x"); };
  const auto why = reports::stale_reasons(plan[0], result, ref_edited);
  REQUIRE(why.size() == 1);
  CHECK(why[0] == "scenario text changed since the runs: ref (runs x, file now y)");

  auto more_seeds = plan[0];
  more_seeds.seeds = 3;
  more_seeds.checks[1].value = 4.5;
  const auto why2 = reports::stale_reasons(more_seeds, result, same);
  REQUIRE(why2.size() == 2);
  CHECK(why2[0] == "2 seeds run, the plan asks 3");
  CHECK(why2[1] == "the plan's checks, targets or tolerances changed since");

  const auto dir = std::filesystem::temp_directory_path() / ("rampart-test-validation-stale-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.json") << result.dump();
  const auto fresh = reports::validation_markdown(plan, dir, same).markdown;
  CHECK(fresh.find("stale") == std::string::npos);
  const auto table = reports::validation_markdown(plan, dir, ref_edited);
  const auto& stale = table.markdown;
  REQUIRE(table.stale.size() == 1);
  CHECK(table.stale[0].first == "a");
  CHECK(stale.find("| **MISS** (stale) |") != std::string::npos);
  CHECK(stale.find("- a: scenario text changed since the runs: ref (runs x, file now y).") != std::string::npos);
  std::filesystem::remove_all(dir);
}
