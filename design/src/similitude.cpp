#include <rampart/design/similitude.h>

#include <numbers>

#include <rampart/design/froude.h>
#include <rampart/engine/drag.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <rampart/engine/error.h>

namespace rampart::design {

const std::vector<QuantityScaling>& froude_similitude_table() {
  static const std::vector<QuantityScaling> table = {
      {"length", "m", "m", 1.0, 0.0},
      {"area", "m2", "m^2", 2.0, 0.0},
      {"volume", "m3", "m^3", 3.0, 0.0},
      {"time", "s", "s", 0.5, 0.0},
      {"frequency", "Hz", "Hz", -0.5, 0.0},
      {"velocity", "mps", "m/s", 0.5, 0.0},
      {"acceleration", "mps2", "m/s^2", 0.0, 0.0},
      {"density", "kg_per_m3", "kg/m^3", 0.0, 1.0},
      {"mass", "kg", "kg", 3.0, 1.0},
      {"mass_flow", "kg_per_s", "kg/s", 2.5, 1.0},
      {"discharge", "m3_per_s", "m^3/s", 2.5, 0.0},
      {"force", "N", "N", 3.0, 1.0},
      {"force_per_width", "N_per_m", "N/m", 2.0, 1.0},
      {"pressure", "Pa", "Pa", 1.0, 1.0},
      {"moment", "Nm", "N*m", 4.0, 1.0},
      {"moment_per_width", "Nm_per_m", "N*m/m", 3.0, 1.0},
      {"energy", "J", "J", 4.0, 1.0},
      {"angle", "deg", "deg", 0.0, 0.0},
      {"froude", "1", "-", 0.0, 0.0},
  };
  return table;
}

std::string allowed_unit_suffixes() {
  std::string s;
  for (const auto& q : froude_similitude_table()) {
    s += fmt::format("{}_{} ({})", s.empty() ? "" : ", ", q.unit_suffix, q.key);
  }
  return s;
}

const QuantityScaling& scaling_for_quantity(std::string_view key, std::string_view where) {
  for (const auto& q : froude_similitude_table()) {
    if (q.key == key) return q;
  }
  std::string keys;
  for (const auto& q : froude_similitude_table()) keys += (keys.empty() ? "" : ", ") + q.key;
  throw InputError(fmt::format("{}: unknown quantity '{}'; allowed: {}", where, key, keys));
}

const QuantityScaling* scaling_for_column(std::string_view name) {
  const QuantityScaling* best = nullptr;
  for (const auto& q : froude_similitude_table()) {
    const std::string suffix = "_" + q.unit_suffix;
    if (name.size() > suffix.size() && name.ends_with(suffix) &&
        (!best || q.unit_suffix.size() > best->unit_suffix.size())) {
      best = &q;
    }
  }
  return best;
}

double Similitude::factor(const QuantityScaling& q, ScaleDirection direction) const {
  const double f = std::pow(lambda, q.length_exponent) * std::pow(density_ratio, q.density_exponent);
  return direction == ScaleDirection::to_prototype ? f : 1.0 / f;
}

Similitude make_similitude(double lambda, double density_ratio) {
  if (!(lambda > 0.0) || !std::isfinite(lambda)) {
    throw InputError(fmt::format("--lambda {}: the geometric scale must be a finite number > 0",
                                 format_value(lambda)));
  }
  if (!(density_ratio > 0.0) || !std::isfinite(density_ratio)) {
    throw InputError(fmt::format("--density-ratio {}: must be a finite number > 0",
                                 format_value(density_ratio)));
  }
  return {lambda, density_ratio};
}

std::string reynolds_regime(double re) {
  if (re < 1.0) return "Stokes";
  if (re < 1.0e3) return "transitional";
  if (re < 2.0e5) return "Newton";
  return "drag crisis";
}

FlowNumbers flow_numbers(double v, double h, double d, double rho_s, double E, double phi_deg, double g, double rho_a,
                         double mu_a) {
  FlowNumbers n;
  n.Fr = froude_number(v, h, FroudeDefinition::plain, std::nullopt, g);
  n.h_over_d = h / d;
  const double shear_rate = v / h;
  n.savage = rho_s * d * d * shear_rate * shear_rate / ((rho_s - rho_a) * g * h * std::tan(phi_deg * std::numbers::pi / 180.0));
  n.cauchy = rho_s * v * v / E;
  n.grain_reynolds = rho_a * v * d / mu_a;
  n.drag_to_weight = 0.75 * rho_a / rho_s * engine::sphere_drag_coefficient(n.grain_reynolds) * v * v / (g * d);
  n.reynolds_regime = reynolds_regime(n.grain_reynolds);
  return n;
}

}  // namespace rampart::design
