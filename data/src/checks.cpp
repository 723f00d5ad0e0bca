#include <rampart/data/checks.h>

#include <cmath>

#include <fmt/format.h>
#include <rampart/engine/error.h>

namespace rampart::data {

double check_positive(double value, std::string_view where, std::string_view unit) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(fmt::format("{} {}: must be a finite number > 0 {}", where, format_value(value), unit));
  }
  return value;
}

double check_non_negative(double value, std::string_view where, std::string_view unit) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw InputError(fmt::format("{} {}: must be a finite number >= 0 {}", where, format_value(value), unit));
  }
  return value;
}

long long check_whole(double value, long long lo, std::optional<long long> hi, std::string_view where, std::string_view hint) {
  const bool ok = std::isfinite(value) && std::floor(value) == value && value >= static_cast<double>(lo) &&
                  (!hi || value <= static_cast<double>(*hi));
  if (!ok) {
    throw InputError(fmt::format("{} {}: allowed: a whole number {}{}", where, format_value(value),
                                 hi ? fmt::format("{}..{}", lo, *hi) : fmt::format(">= {}", lo), hint));
  }
  return static_cast<long long>(value);
}

double check_in_range(double value, double lo, double hi, std::string_view where, std::string_view unit,
                      bool hi_inclusive) {
  const bool ok = value >= lo && (hi_inclusive ? value <= hi : value < hi) && std::isfinite(value);
  if (!ok) {
    throw InputError(fmt::format("{} {}: allowed {} <= value {} {} {}", where, format_value(value),
                                 format_value(lo), hi_inclusive ? "<=" : "<", format_value(hi), unit));
  }
  return value;
}

}  // namespace rampart::data
