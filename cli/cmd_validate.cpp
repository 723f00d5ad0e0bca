#include "cmd_validate.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/data/job_runner.h>
#include <rampart/data/scenario.h>
#include <rampart/data/scenario_run.h>
#include <rampart/data/validation_plan.h>
#include <rampart/engine/error.h>
#include <rampart/reports/simulation_output.h>
#include <rampart/reports/text_table.h>
#include <rampart/reports/validation.h>

#include "cli_support.h"

namespace rampart::cli {

std::shared_ptr<ValidateOptions> setup_validate(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  auto* sub = app.add_subcommand("validate", "Run the validation rows (data/validation.toml, or --plan) and regenerate docs/validation.md");
  sub->add_option("--plan", o->plan, "A validation plan of your own, in data/validation.toml's format (default: that file)");
  sub->add_option("--rows", o->rows, "Comma-separated cases to run (default: all); the others keep their last results");
  sub->add_option("--runs", o->runs, "Folder of the runs (<scenario name>/seed-<k>/); a complete run of the same scenario text is reused");
  sub->add_option("--results", o->results, "Folder of the per-row result files (default docs/validation)");
  sub->add_option("--doc", o->doc, "The Markdown table to regenerate (default docs/validation.md)");
  sub->add_option("--threads", o->threads,
                  "Cores in all (0: every core): the runs go as independent jobs, as many at once as there are cores")
      ->check(CLI::Range(0, 1024));
  sub->add_flag("--list", o->list, "List the rows and exit");
  sub->add_flag("--table-only", o->table_only, "Run nothing: regenerate the table from the row results, marking stale rows")
      ->excludes("--rows");
  sub->footer("\nExit code: 0 when every row run passes, 5 when one misses.\n");
  return o;
}

int run_validate(const ValidateOptions& o) {
  const auto plan = o.plan.empty() ? data::load_validation_plan() : data::load_validation_plan(o.plan);
  if (o.list) {
    reports::TextTable t({"case", "scenarios", "seeds", "source"});
    for (const auto& r : plan) t.row({r.case_name, fmt::format("{}", fmt::join(r.scenarios(), ", ")), std::to_string(r.seeds), r.source});
    std::printf("%s", t.str().c_str());
    return ok;
  }
  std::vector<const data::ValidationRow*> selected;
  if (o.table_only) {
    // nothing to run
  } else if (o.rows.empty()) {
    for (const auto& r : plan) selected.push_back(&r);
  } else {
    std::string rest = o.rows;
    while (!rest.empty()) {
      const auto comma = rest.find(',');
      const std::string name = rest.substr(0, comma);
      rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
      const data::ValidationRow* found = nullptr;
      for (const auto& r : plan) found = r.case_name == name ? &r : found;
      if (!found) {
        std::vector<std::string> names;
        for (const auto& r : plan) names.push_back(r.case_name);
        throw InputError(fmt::format("--rows {}: no row '{}'; allowed: {}", o.rows, name, fmt::join(names, ", ")));
      }
      selected.push_back(found);
    }
  }
  // By the scenario's own name: a plan may give a scenario as a path.
  const auto run_dir = [&](const data::Scenario& sc, int seed) {
    return std::filesystem::path(o.runs) / sc.name / fmt::format("seed-{}", seed);
  };
  data::LocalJobRunner runner(cores_to_use(o.threads));
  std::map<std::pair<std::string, int>, nlohmann::json> cache;
  // The runs a row needs that no earlier row made: a complete summary of the same scenario text
  // and seed is reused; the others run as independent jobs, as many at once as there are cores.
  // Row by row, so each row's result is written as soon as its runs are done.
  const auto run_row = [&](const data::ValidationRow& row) {
    std::vector<std::pair<std::string, int>> to_run;
    std::map<std::string, data::Scenario> loaded;  // read once, shared read-only by the row's jobs
    for (const auto& name : row.scenarios()) {
      const data::Scenario& sc = loaded.emplace(name, data::load_scenario(name)).first->second;
      const std::string checksum = reports::fnv1a64_hex(sc.text);
      for (int seed = 1; seed <= row.seeds; ++seed) {
        const auto key = std::make_pair(name, seed);
        if (cache.count(key) || std::find(to_run.begin(), to_run.end(), key) != to_run.end()) continue;
        const auto dir = run_dir(sc, seed);
        bool reused = false;
        if (const auto text = data::read_file_if_readable(dir / "summary.json")) {
          try {
            const auto j = nlohmann::json::parse(*text);
            if (!j.value("partial", true) && !j.contains("overrides") && j["scenario"].value("checksum_fnv1a64", "") == checksum &&
                j.value("seed", 0) == seed) {
              std::fprintf(stderr, "validate: reusing %s\n", dir.string().c_str());
              cache[key] = j, reused = true;
            }
          } catch (const std::exception&) {
            // not a complete summary: run again
          }
        }
        if (!reused) to_run.push_back(key);
      }
    }
    const bool tty = isatty(fileno(stderr)) && (to_run.size() == 1 || runner.cores() == 1);  // one progress line: one run at a time
    std::vector<nlohmann::json> ran(to_run.size());
    std::vector<data::Job> jobs;
    for (std::size_t i = 0; i < to_run.size(); ++i) {
      jobs.push_back({fmt::format("{} seed {}", to_run[i].first, to_run[i].second), [&, i](int threads) {
                        const auto& [name, seed] = to_run[i];
                        const data::Scenario& sc = loaded.at(name);
                        const auto dir = run_dir(sc, seed);
                        std::fprintf(stderr, "validate: running %s seed %d on %d thread%s\n", name.c_str(), seed, threads,
                                     threads == 1 ? "" : "s");
                        data::RunControl control;
                        if (tty) {
                          control.progress = [](std::string_view phase, double t, double t_end, std::size_t n, double wall) {
                            std::fprintf(stderr, "\r  %s t = %.3f s of %.3g s, %zu particles, %.0f s   ", std::string(phase).c_str(),
                                         t, t_end, n, wall);
                          };
                        }
                        const auto run = data::run_scenario(sc, static_cast<std::uint64_t>(seed), threads, control);
                        if (tty) std::fprintf(stderr, "\n");
                        reports::Provenance prov{fmt::format("rampart simulate {} --seed {} --out {}", name, seed, dir.string()),
                                                 sc.name, sc.origin, reports::fnv1a64_hex(sc.text)};
                        ran[i] = reports::write_simulation_outputs(dir, sc, run, prov);
                        std::fprintf(stderr, "validate: %s seed %d done (%.0f s)\n", name.c_str(), seed, run.wall_s);
                      }});
    }
    runner.run_all(jobs);
    for (std::size_t i = 0; i < to_run.size(); ++i) cache[to_run[i]] = std::move(ran[i]);
  };
  const auto summary = [&](const std::string& name, int seed) -> nlohmann::json { return cache.at({name, seed}); };
  bool all_pass = true;
  for (const auto* row : selected) {
    run_row(*row);
    const auto result = reports::evaluate_validation_row(*row, summary, command_line());
    std::filesystem::create_directories(o.results);
    data::write_file_atomically(std::filesystem::path(o.results) / (row->case_name + ".json"), result.dump(1) + "\n");
    reports::TextTable t({"quantity", "target", "tolerance", "mean", "deviation", "result"});
    for (const auto& c : result["checks"]) {
      t.row({c["quantity"], c["target"], c["tolerance"], c["mean"].is_null() ? "-" : reports::num(c["mean"].get<double>()),
             c["deviation"], c["pass"].get<bool>() ? "pass" : "MISS"});
    }
    std::printf("%s (%d seeds): %s\n%s", row->case_name.c_str(), row->seeds, result["pass"].get<bool>() ? "pass" : "MISS",
                t.str().c_str());
    all_pass = all_pass && result["pass"].get<bool>();
  }
  const auto checksum_now = [](const std::string& name) {
    try {
      return reports::fnv1a64_hex(data::load_scenario(name).text);
    } catch (const std::exception&) {
      return std::string();  // a scenario that no longer loads: its row's other checks still say it
    }
  };
  const auto table = reports::validation_markdown(plan, o.results, checksum_now);
  data::write_file_atomically(o.doc, table.markdown);
  std::printf("wrote %s\n", o.doc.c_str());
  for (const auto& [name, why] : table.stale) std::printf("stale: %s: %s\n", name.c_str(), fmt::format("{}", fmt::join(why, "; ")).c_str());
  return all_pass ? ok : validation_miss;
}

}  // namespace rampart::cli
