#pragma once
// Checks of single input values at the boundary (an option or a file key). `where` names it:
// "--rho" or "case.toml:7: flow.bulk_density_kg_per_m3". Messages give the value and the bound.
#include <optional>
#include <string_view>

namespace rampart::data {

double check_positive(double value, std::string_view where, std::string_view unit);
double check_non_negative(double value, std::string_view where, std::string_view unit);
// A count (load cells, seeds, particles): a whole number lo..hi, or >= lo without hi.
// Message: "<where> <value>: allowed: a whole number lo..hi[<hint>]".
long long check_whole(double value, long long lo, std::optional<long long> hi, std::string_view where,
                      std::string_view hint = {});
double check_in_range(double value, double lo, double hi, std::string_view where, std::string_view unit,
                      bool hi_inclusive = true);

}  // namespace rampart::data
