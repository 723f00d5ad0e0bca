#include <rampart/data/validation_plan.h>

#include <fstream>
#include <initializer_list>
#include <sstream>

#include <fmt/format.h>
#include <rampart/data/embedded.h>
#include <rampart/engine/error.h>
#include <toml++/toml.h>

#include "toml_support.h"

namespace rampart::data {

std::string ValidationCheck::label() const {
  std::string l = key;
  if (index) l += fmt::format("[{}]", *index);
  if (per_width) l += " per width";
  if (!relative_to.empty()) l += " / " + relative_to;
  return l;
}

std::vector<std::string> ValidationRow::scenarios() const {
  std::vector<std::string> s{scenario};
  s.insert(s.end(), also.begin(), also.end());
  return s;
}

namespace {

// A plan can come from the user (--plan), so a misspelt key or a value of the wrong kind is an
// error, not a check left out or a default taken.
enum class Kind { text, whole_number, number, flag, list };
struct KeySpec {
  std::string_view name;
  Kind kind;
};

bool is_kind(const toml::node& n, Kind k) {
  switch (k) {
    case Kind::text: return n.is_string();
    case Kind::whole_number: return n.is_integer();
    case Kind::number: return n.is_number();
    case Kind::flag: return n.is_boolean();
    case Kind::list: return n.is_array();
  }
  return false;
}

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::text: return "a string";
    case Kind::whole_number: return "a whole number";
    case Kind::number: return "a number";
    case Kind::flag: return "true or false";
    case Kind::list: return "a list [...]";
  }
  return "";
}

void check_keys(const toml::table& t, std::initializer_list<KeySpec> allowed, const std::string& origin, std::string_view what) {
  for (auto&& [k, node] : t) {
    const KeySpec* spec = nullptr;
    for (const auto& a : allowed) spec = k.str() == a.name ? &a : spec;
    if (!spec) {
      std::vector<std::string_view> names;
      for (const auto& a : allowed) names.push_back(a.name);
      throw InputError(fmt::format("{}:{}: {}: unknown key in {}; allowed: {}", origin, node.source().begin.line, k.str(), what,
                                   fmt::join(names, ", ")));
    }
    if (!is_kind(node, spec->kind)) {
      std::ostringstream value;
      node.visit([&](const auto& v) { value << v; });
      throw InputError(fmt::format("{}:{}: {} = {}: must be {}", origin, node.source().begin.line, k.str(), value.str(),
                                   kind_name(spec->kind)));
    }
  }
}

}  // namespace

std::vector<ValidationRow> parse_validation_plan(std::string_view text, const std::string& origin) {
  const toml::table root = parse_toml(text, origin);
  check_keys(root, {{"row", Kind::list}}, origin, "the plan");
  std::vector<ValidationRow> rows;
  const toml::array* arr = root["row"].as_array();
  if (!arr) throw InputError(fmt::format("{}: no [[row]] tables", origin));
  for (const auto& node : *arr) {
    if (!node.is_table()) throw InputError(fmt::format("{}:{}: row: must be a [[row]] table", origin, node.source().begin.line));
    const auto& t = *node.as_table();
    check_keys(t,
               {{"case", Kind::text}, {"scenario", Kind::text}, {"source", Kind::text}, {"seeds", Kind::whole_number},
                {"also", Kind::list}, {"checks", Kind::list}},
               origin, "a [[row]]");
    const auto where = [&](const toml::node& n) { return fmt::format("{}:{}", origin, n.source().begin.line); };
    ValidationRow r;
    r.case_name = t["case"].value_or(std::string());
    r.scenario = t["scenario"].value_or(std::string());
    r.source = t["source"].value_or(std::string());
    r.seeds = t["seeds"].value_or(3);
    if (r.case_name.empty() || r.scenario.empty() || r.seeds < 1) {
      throw InputError(fmt::format("{}: a row needs case, scenario and seeds >= 1", where(node)));
    }
    if (const auto* also = t["also"].as_array()) {
      for (const auto& a : *also) r.also.push_back(a.value_or(std::string()));
    }
    const auto* checks = t["checks"].as_array();
    if (!checks) throw InputError(fmt::format("{}: row '{}' has no checks", where(node), r.case_name));
    for (const auto& cn : *checks) {
      if (!cn.is_table()) throw InputError(fmt::format("{}: checks: each check must be an inline table {{ key = ... }}", where(cn)));
      const auto& c = *cn.as_table();
      check_keys(c,
                 {{"key", Kind::text}, {"scenario", Kind::text}, {"per_width", Kind::flag}, {"relative_to", Kind::text},
                  {"mean", Kind::number}, {"sd", Kind::number}, {"n_sd", Kind::number}, {"value", Kind::number},
                  {"range", Kind::list}, {"rel_tol", Kind::number}},
                 origin, "a check");
      ValidationCheck k;
      std::string key = c["key"].value_or(std::string());
      if (key.empty()) throw InputError(fmt::format("{}: a check needs key (a summary.json key, e.g. F_late_N)", where(cn)));
      if (const auto b = key.find('['); b != std::string::npos) {
        const std::string digits = key.substr(b + 1, key.size() - b - 2);
        if (key.back() != ']' || digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
          throw InputError(fmt::format("{}: key = \"{}\": allowed: a summary key, or a list key with an index like F_late_cell_N[0]",
                                       where(cn), key));
        }
        k.index = std::stoul(digits);
        key = key.substr(0, b);
      }
      k.key = key;
      k.scenario = c["scenario"].value_or(r.scenario);
      k.per_width = c["per_width"].value_or(false);
      k.relative_to = c["relative_to"].value_or(std::string());
      k.rel_tol = c["rel_tol"].value_or(0.0);
      if (c.contains("mean")) {
        k.kind = ValidationCheck::Kind::mean_sd;
        k.mean = c["mean"].value_or(0.0);
        k.sd = c["sd"].value_or(0.0);
        k.n_sd = c["n_sd"].value_or(2.0);
      } else if (c.contains("range")) {
        k.kind = ValidationCheck::Kind::range;
        k.lo = c["range"][0].value_or(0.0);
        k.hi = c["range"][1].value_or(0.0);
      } else if (c.contains("value")) {
        k.kind = ValidationCheck::Kind::value;
        k.value = c["value"].value_or(0.0);
      } else {
        throw InputError(fmt::format("{}: check '{}' needs mean and sd, value, or range", where(cn), k.key));
      }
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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read this validation plan (a TOML file of [[row]] tables)", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_validation_plan(text.str(), file.string());
}

}  // namespace rampart::data
