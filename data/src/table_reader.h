#pragma once
// The one reader of TOML tables for scenarios and design cases: every key must be asked for
// (unknown keys are errors when finish() runs), and every message names the file, line and
// full key. Private to the data library.
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <rampart/data/checks.h>
#include <rampart/engine/error.h>
#include <toml++/toml.h>

namespace rampart::data {

class TableReader {
 public:
  TableReader(const toml::table* table, std::string origin, std::string prefix, int line)
      : table_(table), origin_(std::move(origin)), prefix_(std::move(prefix)), line_(line) {}

  bool present() const { return table_ != nullptr; }
  std::string key(std::string_view k) const { return prefix_.empty() ? std::string(k) : prefix_ + "." + std::string(k); }
  std::string at(std::string_view k) const {
    const toml::node* n = table_ ? table_->get(k) : nullptr;
    return fmt::format("{}:{}: {}", origin_, n ? static_cast<int>(n->source().begin.line) : line_, key(k));
  }
  std::string here() const { return fmt::format("{}:{}: [{}]", origin_, line_, prefix_); }
  const std::string& origin() const { return origin_; }

  const toml::node* get(std::string_view k) {
    seen_.insert(std::string(k));
    return table_ ? table_->get(k) : nullptr;
  }
  bool has(std::string_view k) const { return table_ && table_->get(k) != nullptr; }

  std::optional<double> number(std::string_view k) {
    const toml::node* n = get(k);
    if (!n) return std::nullopt;
    if (!n->is_number()) throw InputError(fmt::format("{}: must be a number, not {}", at(k), describe(*n)));
    return *n->value<double>();
  }
  double required_number(std::string_view k, std::string_view meaning) {
    auto v = number(k);
    if (!v) throw InputError(fmt::format("{}: missing required key {} ({})", here(), key(k), meaning));
    return *v;
  }
  double positive(std::string_view k, double fallback, std::string_view unit) {
    auto v = number(k);
    return v ? check_positive(*v, at(k), unit) : fallback;
  }
  double non_negative(std::string_view k, double fallback, std::string_view unit) {
    auto v = number(k);
    return v ? check_non_negative(*v, at(k), unit) : fallback;
  }
  double required_positive(std::string_view k, std::string_view meaning, std::string_view unit) {
    return check_positive(required_number(k, meaning), at(k), unit);
  }
  std::optional<std::string> string(std::string_view k) {
    const toml::node* n = get(k);
    if (!n) return std::nullopt;
    if (!n->is_string()) throw InputError(fmt::format("{}: must be a string, not {}", at(k), describe(*n)));
    return *n->value<std::string>();
  }
  std::string choice(std::string_view k, const std::vector<std::string>& allowed, std::string fallback) {
    auto v = string(k);
    if (!v) return fallback;
    for (const auto& a : allowed) {
      if (*v == a) return *v;
    }
    throw InputError(fmt::format("{} \"{}\": allowed: {}", at(k), *v, fmt::join(allowed, ", ")));
  }
  std::optional<bool> flag(std::string_view k) {
    const toml::node* n = get(k);
    if (!n) return std::nullopt;
    if (!n->is_boolean()) throw InputError(fmt::format("{}: must be true or false, not {}", at(k), describe(*n)));
    return *n->value<bool>();
  }
  std::vector<double> numbers(std::string_view k) {
    const toml::node* n = get(k);
    std::vector<double> out;
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) throw InputError(fmt::format("{}: must be an array of numbers", at(k)));
    for (const auto& e : *a) {
      if (!e.is_number()) throw InputError(fmt::format("{}: must be an array of numbers; has {}", at(k), describe(e)));
      out.push_back(*e.value<double>());
    }
    return out;
  }

  // Unknown keys are errors, with the list of what is allowed here.
  void finish() const {
    if (!table_) return;
    for (auto&& [k, node] : *table_) {
      if (!seen_.contains(std::string(k.str()))) {
        throw InputError(fmt::format("{}:{}: {}: unknown key; allowed in [{}]: {}", origin_, node.source().begin.line,
                                     key(k.str()), prefix_.empty() ? "top level" : prefix_, fmt::join(seen_, ", ")));
      }
    }
  }

  // The tables of an array of tables ([[flume.stretch]], [[probe]]), each its own reader.
  std::vector<TableReader> tables(std::string_view k) {
    std::vector<TableReader> out;
    const toml::node* n = get(k);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) throw InputError(fmt::format("{}: must be [[{}]] tables", at(k), key(k)));
    for (const auto& e : *a) out.emplace_back(e.as_table(), origin_, key(k), static_cast<int>(e.source().begin.line));
    return out;
  }

  // A table the scenario must have: missing, it is an error naming where it belongs.
  TableReader required_sub(std::string_view k) {
    if (!has(k)) throw InputError(fmt::format("{}: missing required table [{}]", prefix_.empty() ? origin_ : here(), key(k)));
    return sub(k);
  }

  TableReader sub(std::string_view k) {
    const toml::node* n = get(k);
    if (n && !n->is_table()) throw InputError(fmt::format("{}: must be a table", at(k)));
    return TableReader(n ? n->as_table() : nullptr, origin_, key(k),
                       n ? static_cast<int>(n->source().begin.line) : line_);
  }

  static std::string describe(const toml::node& n) {
    if (n.is_string()) return fmt::format("the string \"{}\"", *n.value<std::string>());
    if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
    if (n.is_array()) return "an array";
    if (n.is_table()) return "a table";
    if (n.is_number()) return fmt::format("{}", *n.value<double>());
    return "a value of another type";
  }

 private:
  const toml::table* table_;
  std::string origin_, prefix_;
  int line_;
  std::set<std::string> seen_;
};

}  // namespace rampart::data
