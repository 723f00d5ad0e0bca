#pragma once
// A design case (TOML, data/design/*.toml or a user's file): a real site at prototype scale —
// slope, release, material, barrier — and how to back it with a reduced DEM model at scale
// 1/λ. Read and checked once here (file:line:key messages, unknown keys are errors);
// model_scenario() derives the model-scale scenario the DEM runs. Key reference:
// docs/design.md.
#include <cmath>
#include <optional>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include <rampart/data/scenario.h>
#include <rampart/engine/generation.h>

namespace rampart::data {

enum class StiffnessRule {
  cauchy,    // contact modulus ÷ λ in the model: the Cauchy number ρv²/E is the prototype's
  measured,  // the material's modulus kept in the model (what a lab test does)
};
enum class DesignRule {
  partial_factor,  // F_d = γ · max(analytical, DEM mean)
  mean_k_sigma,    // F_d = γ · max(analytical, DEM mean + k·s)
};
std::string_view to_string(StiffnessRule r);
std::string_view to_string(DesignRule r);

struct DesignCase {
  std::string origin, text;     // path or "embedded:design/<name>.toml"; the file's text
  std::string name, title, source;

  // [site], prototype scale
  double slope_deg = 0.0;              // the slope, or with stretches the slope at the barrier
  std::vector<FlumeStretch> stretches; // [[site.stretch]] from the top: global gravity, inclined bases
  double channel_width_m = 0.0;
  double channel_depth_m = 0.0;     // side-wall height: the barrier and the release must fit
  double release_length_m = 0.0;    // reservoir behind the gate, along the slope
  double runout_m = 0.0;            // gate to barrier face, along the slope
  double release_mass_kg = 0.0;     // from release_mass_kg, or release_volume_m3 × bulk density
  double g_mps2 = 9.81;

  // [material]
  double particle_density_kg_per_m3 = 0.0;
  double bulk_density_kg_per_m3 = 0.0;
  double grain_diameter_m = 0.0;     // the grains' representative size: with a grading, its mass-median d50
  engine::SizeDistribution size;     // grain_diameter_m alone, or [material.size] as in scenarios (prototype scale)
  double friction = 0.0;             // particle–particle (and wall) Coulomb coefficient
  double friction_angle_deg = 0.0;   // bulk, for K models and the Savage number; default atan(friction)
  double restitution = 0.5;
  double rolling_resistance = 0.0;   // LIGGGHTS cdt coefficient; 0: none
  double cohesion_energy_J_per_m3 = 0.0;  // sjkr cohesion energy density; 0: none
  // Linear contact stiffness as measured: k_n = stiffness_N_per_m for grains of
  // stiffness_grain_diameter_m, i.e. the modulus E* = k_n/d (k_n ∝ E·d, docs/scenarios.md).
  double stiffness_N_per_m = 0.0;
  double stiffness_grain_diameter_m = 0.0;
  double contact_modulus_Pa() const { return stiffness_N_per_m / stiffness_grain_diameter_m; }

  // [barrier]
  double barrier_height_m = 0.0;
  double barrier_width_m = 0.0;
  int load_cells = 1;

  // [impact]: optional known flow at impact (else taken from the upscaled DEM probe)
  std::optional<double> impact_velocity_mps, impact_flow_depth_m;

  // [model]
  double lambda = 40.0;
  std::size_t particle_budget = 0;
  std::string particle_budget_where;    // "case.toml:40: model.particle_budget" or "--budget"
  std::optional<double> slice_width_m;  // prototype scale: a periodic slice of the channel
  StiffnessRule stiffness_rule = StiffnessRule::cauchy;
  int seeds = 3;
  std::uint64_t first_seed = 1;
  double duration_s = 0.0;              // prototype time after the gate opens
  double probe_upstream_m = 0.0;        // prototype: probe window's downstream edge to the barrier
  double probe_length_m = 0.0;
  double load_cell_rate_Hz = 1000.0;    // load-cell sampling at the scale of `lambda` (a lab instrument)
  // The scale whose clock the sampling rate and the 20 ms smoothing window belong to: the
  // case's λ. A route check that runs the same case at λ = 1 keeps it, so both runs sample the
  // same prototype time windows (rate ÷ √(λ_ref/λ), window × √(λ_ref/λ)).
  std::optional<double> clock_lambda;
  double clock_factor() const { return std::sqrt(clock_lambda.value_or(lambda) / lambda); }
  bool quick = false;                   // a coarse budget: flagged in every output
  std::string quick_note;

  // [reference]: known prototype values to set the DEM beside (e.g. upscaled measurements)
  struct Reference {
    std::string key, unit;  // F_peak_N, F_stat_N, v_mps, h_flow_m, h_deposit_m
    double value = 0.0;
  };
  std::vector<Reference> reference;
  std::string reference_source;

  // [design]
  std::vector<std::string> alpha_models{"froude", "onr", "hungr"};  // the first is the primary
  std::string K_model = "onr";
  DesignRule rule = DesignRule::partial_factor;
  double partial_factor = 1.0;
  double k_sigma = 1.645;
};

DesignCase parse_design_case(std::string_view text, std::string origin);
// An embedded name (data/design/NAME.toml) or a path.
DesignCase load_design_case(std::string_view name_or_path);
std::vector<std::string> embedded_design_case_names();
// The commented example `rampart design --example` prints.
std::string_view example_design_case_text();

// With λ or the particle budget changed from the CLI: checks them as the file's keys are
// checked, naming the option.
void set_lambda(DesignCase& c, double lambda, std::string_view where);
void set_particle_budget(DesignCase& c, double budget, std::string_view where);

// `--lambda auto`: the largest of the usual lab scales (100 … 2) at which a lab model with the
// real grains ÷ λ keeps the prototype's grain-Reynolds (air-drag) regime, with the impact
// velocity given or estimated as a sliding block, v = √(2·g·L·(sin θ − μ·cos θ)). Returns λ
// and the reason in words.
std::pair<double, std::string> auto_lambda(const DesignCase& c);

// The reduced model at scale 1/λ: geometry ÷ λ, same densities, friction and restitution,
// grains coarse-grained to the budget (same released mass), stiffness by the case's rule.
struct ModelScale {
  double lambda = 1.0;
  double width_factor = 1.0;        // channel width / modelled width (a periodic slice)
  double modelled_width_m = 0.0;    // model scale
  double d_model_m = 0.0;           // coarse-grained grain diameter in the model (d50 of a grading)
  double d_geometric_m = 0.0;       // the real grain ÷ λ (d50 of a grading)
  engine::SizeDistribution size_model;  // the case's sizes ÷ λ × coarse_graining (a grading keeps its shape)
  double coarse_graining = 1.0;     // d_model / d_geometric
  double modulus_model_Pa = 0.0;    // E* used in the model
  double stiffness_model_N_per_m = 0.0;
  double mass_model_kg = 0.0;       // of the modelled width
  std::size_t particles = 0;        // estimated count
  std::vector<std::string> notes;
  std::vector<std::string> warnings;
  Scenario scenario;                // ready to run
  std::string scenario_text;        // its TOML (written beside the results: `rampart simulate` reruns it)
};

ModelScale model_scenario(const DesignCase& c);

}  // namespace rampart::data
