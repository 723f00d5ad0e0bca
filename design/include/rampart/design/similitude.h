#pragma once
// Similitude between a 1-g model and its prototype under Froude's model law with a geometric
// scale λ = L_prototype/L_model (Geosciences 2022, 12, 278, Table 5; Kontoe et al. 2024:
// p* = λp, F* = λ³F, v* = √λ·v, t* = √λ·t), extended with an optional density ratio
// λ_ρ = ρ_prototype/ρ_model in the form of Iai, Tobita & Nakahara (2005, Géotechnique 55(5)
// 355–362, generalised scaling relations). prototype = model · λ^a · λ_ρ^b.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rampart::design {

struct QuantityScaling {
  std::string key;          // "force"
  std::string unit_suffix;  // "N": the column-name suffix that carries it (`F_total_N`)
  std::string unit;         // "N"
  double length_exponent;   // a
  double density_exponent;  // b
};

const std::vector<QuantityScaling>& froude_similitude_table();
const QuantityScaling& scaling_for_quantity(std::string_view key, std::string_view where);
// The quantity a column name carries through its unit suffix, or nullptr.
const QuantityScaling* scaling_for_column(std::string_view column_name);
std::string allowed_unit_suffixes();

enum class ScaleDirection { to_prototype, to_model };

struct Similitude {
  double lambda = 1.0;
  double density_ratio = 1.0;
  // Factor that takes a model value to the prototype (or back, for to_model).
  double factor(const QuantityScaling& q, ScaleDirection direction = ScaleDirection::to_prototype) const;
};

// Checks λ > 0 (λ < 1 is allowed: downscaling) and λ_ρ > 0; `where` names the options.
Similitude make_similitude(double lambda, double density_ratio);

// The dimensionless groups of a dry granular flow that decide whether a model is similar to
// its prototype (Iverson 1997, Rev. Geophys. 35(3) 245–296; Iverson 2015, Earth Surf. Process.
// Landforms 40, 1560–1577). Froude scaling with grains scaled geometrically keeps Fr, h/d and
// N_Sav; it does not keep the Cauchy number unless E is scaled, nor the grain Reynolds number.
struct FlowNumbers {
  double Fr = 0.0;               // v/√(g·h), plain (froude.h)
  double h_over_d = 0.0;         // grains across the flow depth
  double savage = 0.0;           // N_Sav = ρ_s·d²·γ̇²/((ρ_s − ρ_a)·g·h·tan φ), γ̇ = v/h (Iverson 1997)
  double cauchy = 0.0;           // Ca = ρ_s·v²/E*: inertial stress over contact stiffness
  double grain_reynolds = 0.0;   // Re_p = ρ_a·v·d/μ_a: air flow around a grain (Kesseler et al. 2020)
  double drag_to_weight = 0.0;   // air drag of a grain at v over its weight: ¾·(ρ_a/ρ_s)·C_d(Re_p)·v²/(g·d)
  std::string reynolds_regime;   // "Stokes" (Re < 1), "transitional" (< 1e3), "Newton" (< 2e5), "drag crisis"
};

FlowNumbers flow_numbers(double v_mps, double h_flow_m, double d_m, double rho_solid_kg_per_m3, double modulus_Pa,
                         double friction_angle_deg, double g_mps2 = 9.81, double rho_air_kg_per_m3 = 1.2,
                         double mu_air_Pa_s = 1.81e-5);
std::string reynolds_regime(double grain_reynolds);

}  // namespace rampart::design
