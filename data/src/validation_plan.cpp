#include <rampart/data/validation_plan.h>

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/data/embedded.h>
#include <rampart/engine/error.h>
#include <toml++/toml.h>

#include "table_reader.h"
#include "toml_support.h"

namespace rampart::data {

std::string ValidationCheck::label() const {
  std::string l = key;
  if (index) l += fmt::format("[{}]", *index);
  if (per_width) l += " per width";
  if (!relative_to.empty()) l += " / " + relative_to;
  if (own_scenario) l += " of " + scenario;
  return l;
}

std::vector<std::string> ValidationRow::scenarios() const {
  std::vector<std::string> s{scenario};
  s.insert(s.end(), also.begin(), also.end());
  return s;
}

// A plan can come from the user (--plan): read through the one TOML reader, so a misspelt key
// or a value of the wrong kind is an error naming file, line and key, not a check left out.
std::vector<ValidationRow> parse_validation_plan(std::string_view text, const std::string& origin) {
  const toml::table root = parse_toml(text, origin);
  TableReader top(&root, origin, "", 1);
  auto row_tables = top.tables("row");
  top.finish();
  if (row_tables.empty()) throw InputError(fmt::format("{}: no [[row]] tables", origin));
  std::vector<ValidationRow> rows;
  for (auto& t : row_tables) {
    ValidationRow r;
    r.case_name = t.string("case").value_or(std::string());
    r.scenario = t.string("scenario").value_or(std::string());
    r.source = t.string("source").value_or(std::string());
    if (const auto n = t.number("seeds")) r.seeds = static_cast<int>(check_whole(*n, 1, std::nullopt, t.at("seeds")));
    if (r.case_name.empty() || r.scenario.empty()) throw InputError(fmt::format("{}: a row needs case and scenario", t.here()));
    if (const toml::node* also = t.get("also")) {
      const toml::array* a = also->as_array();
      if (!a) throw InputError(fmt::format("{}: must be a list of scenario names", t.at("also")));
      for (const auto& e : *a) {
        if (!e.is_string()) throw InputError(fmt::format("{}: must be a list of scenario names; has {}", t.at("also"), TableReader::describe(e)));
        r.also.push_back(*e.value<std::string>());
      }
    }
    auto checks = t.tables("checks");
    t.finish();
    if (checks.empty()) throw InputError(fmt::format("{}: row '{}' has no checks", t.here(), r.case_name));
    for (auto& c : checks) {
      ValidationCheck k;
      std::string key = c.string("key").value_or(std::string());
      if (key.empty()) throw InputError(fmt::format("{}: a check needs key (a summary.json key, e.g. F_late_N)", c.here()));
      if (const auto b = key.find('['); b != std::string::npos) {
        const std::string digits = key.substr(b + 1, key.size() - b - 2);
        if (key.back() != ']' || digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
          throw InputError(fmt::format("{} \"{}\": allowed: a summary key, or a list key with an index like F_late_cell_N[0]",
                                       c.at("key"), key));
        }
        k.index = std::stoul(digits);
        key = key.substr(0, b);
      }
      k.key = key;
      k.own_scenario = c.has("scenario");
      k.scenario = c.string("scenario").value_or(r.scenario);
      k.per_width = c.flag("per_width").value_or(false);
      k.relative_to = c.string("relative_to").value_or(std::string());
      k.rel_tol = c.number("rel_tol").value_or(0.0);
      if (c.has("mean")) {
        k.kind = ValidationCheck::Kind::mean_sd;
        k.mean = *c.number("mean");
        k.sd = c.number("sd").value_or(0.0);
        k.n_sd = c.number("n_sd").value_or(2.0);
      } else if (c.has("range")) {
        k.kind = ValidationCheck::Kind::range;
        const auto v = c.numbers("range");
        if (v.size() != 2) throw InputError(fmt::format("{}: allowed: [lo, hi]", c.at("range")));
        k.lo = v[0], k.hi = v[1];
      } else if (c.has("min")) {
        // A premise of the row rather than a published target (h_f/d >= 4 for a coarse grain).
        k.kind = ValidationCheck::Kind::at_least;
        k.lo = *c.number("min");
      } else if (c.has("value")) {
        k.kind = ValidationCheck::Kind::value;
        k.value = *c.number("value");
      } else {
        throw InputError(fmt::format("{}: check '{}' needs mean and sd, value, range, or min", c.here(), k.key));
      }
      c.finish();
      r.checks.push_back(k);
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<ValidationRow> load_validation_plan() {
  const auto text = find_embedded("validation.toml");
  if (!text) throw IoError("the embedded validation plan (data/validation.toml) is missing from this build");
  return parse_validation_plan(*text, "embedded:validation.toml");
}

std::vector<ValidationRow> load_validation_plan(const std::filesystem::path& file) {
  const auto text = read_file_if_readable(file);
  if (!text) throw InputError(fmt::format("{}: cannot read this validation plan (a TOML file of [[row]] tables)", file.string()));
  return parse_validation_plan(*text, file.string());
}

}  // namespace rampart::data
