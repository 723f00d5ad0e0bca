#include <rampart/reports/validation.h>

#include <cmath>
#include <ctime>

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/engine/error.h>
#include <rampart/reports/text_table.h>

namespace rampart::reports {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

double quantity(const json& summary, const data::ValidationCheck& c, const std::string& scenario) {
  if (!summary.contains(c.key)) throw InputError(fmt::format("{}: summary.json has no key {}", scenario, c.key));
  const json* v = &summary.at(c.key);
  if (c.index) {
    if (!v->is_array() || *c.index >= v->size()) {
      throw InputError(fmt::format("{}: summary.json key {} has no element {}", scenario, c.key, *c.index));
    }
    v = &v->at(*c.index);
  }
  if (!v->is_number()) return std::nan("");  // null: not computed (the summary's notes say why)
  double x = v->get<double>();
  if (c.per_width) x /= summary.at("barrier_width_m").get<double>();
  return x;
}

std::string target_text(const data::ValidationCheck& c) {
  switch (c.kind) {
    case data::ValidationCheck::Kind::mean_sd: return fmt::format("{} ± {}", num(c.mean), num(c.sd));
    case data::ValidationCheck::Kind::value: return num(c.value);
    case data::ValidationCheck::Kind::range: return fmt::format("{} – {}", num(c.lo), num(c.hi));
    case data::ValidationCheck::Kind::at_least: return fmt::format("≥ {}", num(c.lo));
  }
  return "";
}

std::string tolerance_text(const data::ValidationCheck& c) {
  switch (c.kind) {
    case data::ValidationCheck::Kind::mean_sd: return fmt::format("{} σ", num(c.n_sd));
    case data::ValidationCheck::Kind::value: return fmt::format("{} %", num(100 * c.rel_tol));
    case data::ValidationCheck::Kind::range:
      return c.rel_tol > 0 ? fmt::format("inside, or within {} %", num(100 * c.rel_tol)) : std::string("inside");
    case data::ValidationCheck::Kind::at_least: return "at least";
  }
  return "";
}

}  // namespace

ordered_json evaluate_validation_row(const data::ValidationRow& row, const SummaryProvider& summary, const std::string& command) {
  ordered_json out;
  out["case"] = row.case_name;
  out["scenarios"] = row.scenarios();
  out["seeds"] = row.seeds;
  out["source"] = row.source;
  out["command"] = command;
  out["rampart_version"] = RAMPART_VERSION;
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  out["date"] = date;
  double wall = 0.0;
  ordered_json runs = ordered_json::array();
  for (const auto& sc : row.scenarios()) {
    for (int k = 1; k <= row.seeds; ++k) {
      const json s = summary(sc, k);
      wall += s.value("wall_s", 0.0);
      runs.push_back({{"scenario", sc}, {"seed", k}, {"wall_s", s.value("wall_s", 0.0)}, {"threads", s.value("threads", 0)},
                      {"checksum_fnv1a64", s["scenario"].value("checksum_fnv1a64", "")}});
    }
  }
  out["runs"] = runs;
  out["run_wall_s"] = wall;
  bool pass = true;
  ordered_json checks = ordered_json::array();
  for (const auto& c : row.checks) {
    std::vector<double> values;
    for (int k = 1; k <= row.seeds; ++k) {
      double v = quantity(summary(c.scenario, k), c, c.scenario);
      if (!c.relative_to.empty()) v /= quantity(summary(c.relative_to, k), c, c.relative_to);
      values.push_back(v);
    }
    double mean = 0.0, var = 0.0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    for (double v : values) var += (v - mean) * (v - mean);
    const double sd = values.size() > 1 ? std::sqrt(var / static_cast<double>(values.size() - 1)) : 0.0;
    bool ok = std::isfinite(mean);
    std::string deviation;
    switch (c.kind) {
      case data::ValidationCheck::Kind::mean_sd:
        ok = ok && std::abs(mean - c.mean) <= c.n_sd * c.sd;
        deviation = fmt::format("{:+.2f} σ", (mean - c.mean) / c.sd);
        break;
      case data::ValidationCheck::Kind::value:
        ok = ok && std::abs(mean - c.value) <= c.rel_tol * std::abs(c.value);
        deviation = fmt::format("{:+.1f} %", 100.0 * (mean - c.value) / c.value);
        break;
      case data::ValidationCheck::Kind::range: {
        const double below = (c.lo - mean) / c.lo, above = (mean - c.hi) / c.hi;
        ok = ok && below <= c.rel_tol && above <= c.rel_tol;
        deviation = mean < c.lo ? fmt::format("{:.1f} % below", 100 * below)
                    : mean > c.hi ? fmt::format("{:.1f} % above", 100 * above) : std::string("inside");
        break;
      }
      case data::ValidationCheck::Kind::at_least:
        ok = ok && mean >= c.lo;
        deviation = mean < c.lo ? fmt::format("{:.1f} % below", 100 * (c.lo - mean) / c.lo) : std::string("met");
        break;
    }
    pass = pass && ok;
    ordered_json cj;
    cj["quantity"] = c.label();
    cj["scenario"] = c.scenario;
    cj["target"] = target_text(c);
    cj["tolerance"] = tolerance_text(c);
    cj["values"] = values;
    cj["mean"] = std::isfinite(mean) ? json(mean) : json(nullptr);
    cj["sd"] = sd;
    cj["deviation"] = std::isfinite(mean) ? deviation : std::string("not computed");
    cj["pass"] = ok;
    checks.push_back(cj);
  }
  out["checks"] = checks;
  out["pass"] = pass;
  return out;
}

std::vector<std::string> stale_reasons(const data::ValidationRow& row, const json& result, const ChecksumProvider& checksum_now) {
  std::vector<std::string> why;
  std::vector<std::string> changed;
  for (const auto& sc : row.scenarios()) {
    const std::string now = checksum_now(sc);
    if (now.empty()) continue;  // unreadable now: no claim either way
    for (const auto& r : result.value("runs", json::array())) {
      if (r.value("scenario", "") == sc && r.value("checksum_fnv1a64", "") != now) {
        changed.push_back(fmt::format("{} (runs {}, file now {})", sc, r.value("checksum_fnv1a64", ""), now));
        break;
      }
    }
  }
  if (!changed.empty()) why.push_back(fmt::format("scenario text changed since the runs: {}", fmt::join(changed, "; ")));
  if (result.value("seeds", 0) != row.seeds) why.push_back(fmt::format("{} seeds run, the plan asks {}", result.value("seeds", 0), row.seeds));
  const json checks = result.value("checks", json::array());
  bool same = checks.size() == row.checks.size();
  for (std::size_t i = 0; same && i < checks.size(); ++i) {
    const auto& c = row.checks[i];
    same = checks[i].value("quantity", "") == c.label() && checks[i].value("target", "") == target_text(c) &&
           checks[i].value("tolerance", "") == tolerance_text(c);
  }
  if (!same) why.push_back("the plan's checks, targets or tolerances changed since");
  return why;
}

ValidationTable validation_markdown(const std::vector<data::ValidationRow>& plan, const std::filesystem::path& results_dir,
                                    const ChecksumProvider& checksum_now) {
  ValidationTable table;
  std::string md =
      "# Validation\n\n"
      "Regenerated by `rampart validate` (all rows) or `rampart validate --rows CASE[,CASE…]` (those rows; the\n"
      "others keep their last results, one file per row in docs/validation/). Each row runs its scenario with\n"
      "the seeds listed, 1 to n, and compares the mean over the seeds with the target. The command exits\n"
      "non-zero when a row it ran misses. Targets and tolerances are in data/validation.toml with their\n"
      "sources; a miss is reported as a miss, with the number. What each miss is, and what was tried, is in\n"
      "[validation-notes.md](validation-notes.md).\n\n"
      "| case | quantity | target | tolerance | Rampart mean ± sd (seeds) | deviation | result |\n"
      "|---|---|---|---|---|---|---|\n";
  std::string runs_md = "\n## Runs\n\n| case | source of the target | seeds | run time (wall, all runs) | date | version |\n|---|---|---|---|---|---|\n";
  for (const auto& row : plan) {
    const auto file = results_dir / (row.case_name + ".json");
    const auto text = data::read_file_if_readable(file);
    if (!text) {
      md += fmt::format("| {} | {} | | | not run yet | | — |\n", row.case_name, row.checks.empty() ? "" : row.checks[0].label());
      runs_md += fmt::format("| {} | {} | {} | not run yet | | |\n", row.case_name, row.source, row.seeds);
      continue;
    }
    json r;
    try {
      r = json::parse(*text);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}: not a validation result: {}", file.string(), e.what()));
    }
    const auto why = stale_reasons(row, r, checksum_now);
    if (!why.empty()) table.stale.push_back({row.case_name, why});
    for (const auto& c : r["checks"]) {
      const std::string value = c["mean"].is_null() ? "not computed"
                                                    : fmt::format("{} ± {} ({})", num(c["mean"].get<double>()),
                                                                  num(c["sd"].get<double>(), 2), r["seeds"].get<int>());
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", r["case"].get<std::string>(), c["quantity"].get<std::string>(),
                        c["target"].get<std::string>(), c["tolerance"].get<std::string>(), value,
                        c["deviation"].get<std::string>(),
                        fmt::format("{}{}", c["pass"].get<bool>() ? "pass" : "**MISS**", why.empty() ? "" : " (stale)"));
    }
    runs_md += fmt::format("| {} | {} | {} | {:.0f} s | {} | {} |\n", r["case"].get<std::string>(), r["source"].get<std::string>(),
                           r["seeds"].get<int>(), r["run_wall_s"].get<double>(), r["date"].get<std::string>(),
                           r["rampart_version"].get<std::string>());
  }
  if (!table.stale.empty()) {
    md += "\n**Stale rows** — their results no longer stand for the row as it is now; rerun them with\n"
          "`rampart validate --rows CASE`:\n\n";
    for (const auto& [name, why] : table.stale) md += fmt::format("- {}: {}.\n", name, fmt::join(why, "; "));
  }
  table.markdown = md + runs_md;
  return table;
}

}  // namespace rampart::reports
