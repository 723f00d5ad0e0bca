#include <rampart/data/design_case.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <rampart/data/checks.h>
#include <rampart/data/embedded.h>
#include <rampart/design/alpha_laws.h>
#include <rampart/design/similitude.h>
#include <rampart/design/static_pressure.h>
#include <rampart/engine/error.h>

#include "size_reader.h"
#include "table_reader.h"
#include "toml_support.h"

namespace rampart::data {

namespace {

constexpr double pi = std::numbers::pi;
// Random sequential insertion fills a box to a solid fraction of ~0.3 at best; the release box
// is sized for half of that so insertion never fails for want of room.
constexpr double insertion_solid_fraction = 0.15;
// The modelled width must hold several grains side by side, the barrier several grains over
// its height, so the flow is granular at all.
constexpr double min_grains_across_width = 5.0;
constexpr double min_grains_over_barrier = 4.0;

void check_budget(DesignCase& c, double budget, const std::string& where) {
  c.particle_budget = static_cast<std::size_t>(check_whole(budget, 1, std::nullopt, where));
  c.particle_budget_where = where;
}

}  // namespace

std::string_view to_string(StiffnessRule r) { return r == StiffnessRule::cauchy ? "cauchy" : "measured"; }
std::string_view to_string(DesignRule r) { return r == DesignRule::partial_factor ? "partial_factor" : "mean_k_sigma"; }

void set_lambda(DesignCase& c, double lambda, std::string_view where) {
  if (!(lambda >= 1.0) || !std::isfinite(lambda)) {
    throw InputError(fmt::format("{} {}: allowed: λ >= 1 (λ = L_prototype/L_model; 1 runs the prototype directly)", where,
                                 lambda));
  }
  c.lambda = lambda;
}

void set_particle_budget(DesignCase& c, double budget, std::string_view where) { check_budget(c, budget, std::string(where)); }

DesignCase parse_design_case(std::string_view text, std::string origin) {
  const toml::table root = parse_toml(text, origin);
  DesignCase c;
  c.origin = origin;
  c.text = std::string(text);
  TableReader top(&root, origin, "", 1);
  c.name = top.string("name").value_or("");
  if (c.name.empty()) throw InputError(fmt::format("{}:1: missing required key name (the case's short name)", origin));
  c.title = top.string("title").value_or(c.name);
  c.source = top.string("source").value_or("");
  {
    TableReader s = top.required_sub("site");
    for (auto& t : s.tables("stretch")) {
      FlumeStretch fs;
      fs.length_m = t.required_positive("length_m", "stretch length along its base", "m");
      fs.slope_deg = check_in_range(t.required_number("slope_deg", "stretch inclination"), 0.0, 80.0, t.at("slope_deg"), "deg");
      t.finish();
      c.stretches.push_back(fs);
    }
    if (c.stretches.empty() == !s.has("slope_deg")) {
      throw InputError(fmt::format("{}: give either slope_deg (one slope) or [[site.stretch]] tables (several), not {}", s.here(),
                                   c.stretches.empty() ? "neither" : "both"));
    }
    if (c.stretches.empty()) c.slope_deg = check_in_range(*s.number("slope_deg"), 0.0, 80.0, s.at("slope_deg"), "deg");
    c.channel_width_m = s.required_positive("channel_width_m", "channel width", "m");
    c.channel_depth_m = s.required_positive("channel_depth_m", "channel (side-wall) depth", "m");
    c.release_length_m = s.required_positive("release_length_m", "release reservoir length behind the gate", "m");
    c.runout_m = s.required_positive("runout_m", "distance from the gate to the barrier face", "m");
    c.g_mps2 = s.positive("g_mps2", 9.81, "m/s^2");
    if (!c.stretches.empty()) {
      // The stretches must reach the barrier; its slope is the one the analytical models use.
      double along = 0.0;
      const double barrier_at = c.release_length_m + c.runout_m;
      for (const auto& st : c.stretches) {
        if (along <= barrier_at) c.slope_deg = st.slope_deg;
        along += st.length_m;
      }
      if (along < barrier_at) {
        throw InputError(fmt::format("{}: the stretches are {} m long; allowed: at least release_length_m + runout_m = {} m (to the barrier)",
                                     s.here(), along, barrier_at));
      }
    }
    const auto mass = s.number("release_mass_kg");
    const auto volume = s.number("release_volume_m3");
    if (mass.has_value() == volume.has_value()) {
      throw InputError(fmt::format("{}: give either release_mass_kg or release_volume_m3 (bulk), not {}", s.here(),
                                   mass ? "both" : "neither"));
    }
    // Volume needs the bulk density: resolved after [material].
    c.release_mass_kg = mass ? check_positive(*mass, s.at("release_mass_kg"), "kg") : -check_positive(*volume, s.at("release_volume_m3"), "m3");
    s.finish();
  }
  std::string release_where = fmt::format("{}: [site] release", origin);
  {
    TableReader m = top.required_sub("material");
    c.particle_density_kg_per_m3 = m.required_positive("particle_density_kg_per_m3", "grain (solid) density", "kg/m3");
    c.bulk_density_kg_per_m3 = m.required_positive("bulk_density_kg_per_m3", "bulk density of the flowing mass", "kg/m3");
    if (c.bulk_density_kg_per_m3 > c.particle_density_kg_per_m3) {
      throw InputError(fmt::format("{} {}: allowed: at most particle_density_kg_per_m3 = {}", m.at("bulk_density_kg_per_m3"),
                                   c.bulk_density_kg_per_m3, c.particle_density_kg_per_m3));
    }
    // One grain size, or a distribution in the scenarios' keys (a grading as in Wu et al. 2016
    // Table 3); d50 by mass stands for it in h_f/d, the Savage and Reynolds numbers and k_n.
    const bool has_size = m.has("size");
    if (has_size == m.has("grain_diameter_m")) {
      throw InputError(fmt::format("{}: give either grain_diameter_m or a [material.size] table, not {}", m.here(),
                                   has_size ? "both" : "neither"));
    }
    if (has_size) {
      std::string size_where;
      c.size = read_size(m.required_sub("size"), size_where);
      engine::sample_radii(c.size, 1, 1);  // the engine's own checks of the distribution, once here
    } else {
      c.size.kind = engine::SizeDistribution::Kind::monodisperse;
      c.size.d_min_m = c.size.d_max_m = m.required_positive("grain_diameter_m", "real grain diameter", "m");
    }
    c.grain_diameter_m = engine::mass_median_diameter_m(c.size);
    c.friction = check_in_range(m.required_number("friction", "particle Coulomb friction coefficient"), 0.0, 2.0, m.at("friction"), "");
    c.friction_angle_deg = std::atan(c.friction) * 180.0 / pi;
    if (auto phi = m.number("friction_angle_deg")) c.friction_angle_deg = check_in_range(*phi, 1.0, 60.0, m.at("friction_angle_deg"), "deg");
    c.restitution = check_in_range(m.required_number("restitution", "coefficient of restitution"), 0.01, 1.0, m.at("restitution"), "");
    c.rolling_resistance = check_in_range(m.number("rolling_resistance").value_or(0.0), 0.0, 1.0, m.at("rolling_resistance"), "");
    c.cohesion_energy_J_per_m3 = m.non_negative("cohesion_energy_J_per_m3", 0.0, "J/m3");
    c.stiffness_N_per_m = m.required_positive("stiffness_N_per_m", "linear normal contact stiffness as measured", "N/m");
    c.stiffness_grain_diameter_m =
        m.required_positive("stiffness_grain_diameter_m", "grain diameter the stiffness was measured for", "m");
    m.finish();
  }
  if (c.release_mass_kg < 0.0) c.release_mass_kg = -c.release_mass_kg * c.bulk_density_kg_per_m3;
  {
    TableReader b = top.required_sub("barrier");
    c.barrier_height_m = b.required_positive("height_m", "barrier height", "m");
    c.barrier_width_m = b.required_positive("width_m", "barrier width", "m");
    if (auto n = b.number("load_cells")) {
      c.load_cells = static_cast<int>(check_whole(*n, 1, 64, b.at("load_cells")));
    }
    if (c.barrier_height_m > c.channel_depth_m) {
      throw InputError(fmt::format("{} {}: the barrier is taller than the channel is deep (site.channel_depth_m = {} m); "
                                   "allowed: at most the channel depth",
                                   b.at("height_m"), c.barrier_height_m, c.channel_depth_m));
    }
    if (std::abs(c.barrier_width_m - c.channel_width_m) > 1e-9 * c.channel_width_m) {
      throw InputError(fmt::format("{} {}: a design barrier spans the channel (site.channel_width_m = {} m); allowed: "
                                   "that width (narrow obstacles: rampart hand-check --flow-width)",
                                   b.at("width_m"), c.barrier_width_m, c.channel_width_m));
    }
    b.finish();
  }
  {
    TableReader i = top.sub("impact");
    if (auto v = i.number("velocity_mps")) c.impact_velocity_mps = check_positive(*v, i.at("velocity_mps"), "m/s");
    if (auto h = i.number("flow_depth_m")) c.impact_flow_depth_m = check_positive(*h, i.at("flow_depth_m"), "m");
    i.finish();
  }
  {
    TableReader m = top.required_sub("model");
    set_lambda(c, m.required_number("lambda", "geometric scale L_prototype/L_model"), m.at("lambda"));
    check_budget(c, m.required_number("particle_budget", "number of particles in the model"), m.at("particle_budget"));
    if (auto w = m.number("slice_width_m")) {
      c.slice_width_m = check_positive(*w, m.at("slice_width_m"), "m");
      if (*w > c.channel_width_m) {
        throw InputError(fmt::format("{} {}: allowed: at most site.channel_width_m = {} m", m.at("slice_width_m"), *w, c.channel_width_m));
      }
    }
    c.stiffness_rule = m.choice("stiffness_rule", {"cauchy", "measured"}, "cauchy") == "cauchy" ? StiffnessRule::cauchy
                                                                                              : StiffnessRule::measured;
    if (auto n = m.number("seeds")) {
      c.seeds = static_cast<int>(check_whole(*n, 1, 100, m.at("seeds")));
    }
    if (auto s = m.number("first_seed")) {
      c.first_seed = static_cast<std::uint64_t>(check_whole(*s, 1, std::nullopt, m.at("first_seed")));
    }
    c.duration_s = m.required_positive("duration_s", "prototype time simulated after the gate opens", "s");
    c.probe_upstream_m = m.positive("probe_upstream_m", 0.075 * c.runout_m, "m");
    c.probe_length_m = m.positive("probe_length_m", 0.04 * c.runout_m, "m");
    if (c.probe_upstream_m + c.probe_length_m >= c.runout_m) {
      throw InputError(fmt::format("{}: probe_upstream_m + probe_length_m = {} m; allowed: less than site.runout_m = {} m",
                                   m.here(), c.probe_upstream_m + c.probe_length_m, c.runout_m));
    }
    c.load_cell_rate_Hz = check_in_range(m.number("load_cell_rate_Hz").value_or(1000.0), 10.0, 1e6, m.at("load_cell_rate_Hz"), "Hz");
    c.quick = m.flag("quick").value_or(false);
    c.quick_note = m.string("quick_note").value_or(c.quick ? "coarse particle budget" : "");
    m.finish();
  }
  {
    TableReader r = top.sub("reference");
    c.reference_source = r.string("source").value_or("");
    const std::pair<const char*, const char*> keys[] = {
        {"F_peak_N", "N"}, {"F_stat_N", "N"}, {"v_mps", "m/s"}, {"h_flow_m", "m"}, {"h_deposit_m", "m"}};
    for (const auto& [k, unit] : keys) {
      if (auto v = r.number(k)) c.reference.push_back({k, unit, check_positive(*v, r.at(k), unit)});
    }
    r.finish();
  }
  {
    TableReader d = top.sub("design");
    if (d.has("alpha_models")) {
      const toml::node* n = d.get("alpha_models");
      const toml::array* a = n->as_array();
      if (!a || a->empty()) throw InputError(fmt::format("{}: must be a non-empty array of α model names", d.at("alpha_models")));
      c.alpha_models.clear();
      for (const auto& e : *a) {
        if (!e.is_string()) throw InputError(fmt::format("{}: must be an array of strings", d.at("alpha_models")));
        const std::string spec = *e.value<std::string>();
        design::parse_alpha_law(spec, d.at("alpha_models"));  // checks the name
        c.alpha_models.push_back(spec);
      }
    }
    c.K_model = d.string("K_model").value_or("onr");
    design::parse_static_coefficient(c.K_model, design::KConvention::onr, c.friction_angle_deg, d.at("K_model"));
    c.rule = d.choice("rule", {"partial_factor", "mean_k_sigma"}, "partial_factor") == "partial_factor" ? DesignRule::partial_factor
                                                                                                     : DesignRule::mean_k_sigma;
    c.partial_factor = check_in_range(d.number("partial_factor").value_or(1.0), 1.0, 10.0, d.at("partial_factor"), "");
    c.k_sigma = check_in_range(d.number("k_sigma").value_or(1.645), 0.0, 10.0, d.at("k_sigma"), "");
    d.finish();
  }
  top.finish();

  // The release must fit the reservoir as a bulk volume.
  const double v_bulk = c.release_mass_kg / c.bulk_density_kg_per_m3;
  const double v_box = c.release_length_m * c.channel_width_m * c.channel_depth_m;
  if (v_bulk > v_box) {
    throw InputError(fmt::format("{}: a bulk volume of {:.4g} m3 does not fit the reservoir (release_length_m × channel_width_m × "
                                 "channel_depth_m = {:.4g} m3); allowed: a release at most that large, or a longer reservoir",
                                 release_where, v_bulk, v_box));
  }
  return c;
}

std::string_view example_design_case_text() { return *find_embedded("design/innsbruck-proto-40.toml"); }

std::vector<std::string> embedded_design_case_names() { return embedded_names("design", ".toml"); }

DesignCase load_design_case(std::string_view name_or_path) {
  const auto in = read_embedded_or_file(name_or_path, "design", ".toml", "CASE", "design case");
  return parse_design_case(in.text, in.origin);
}

std::pair<double, std::string> auto_lambda(const DesignCase& c) {
  const double th = c.slope_deg * pi / 180.0;
  const double slide = std::sin(th) - c.friction * std::cos(th);
  double v = 0.0;
  std::string how;
  if (c.impact_velocity_mps) {
    v = *c.impact_velocity_mps, how = "the given impact velocity";
  } else {
    v = std::sqrt(2.0 * c.g_mps2 * c.runout_m * std::max(slide, 0.05 * std::sin(th)));
    how = "a sliding-block estimate of the impact velocity";
  }
  const auto at = [&](double lambda) {
    return design::flow_numbers(v / std::sqrt(lambda), 0.1 / lambda, c.grain_diameter_m / lambda, c.particle_density_kg_per_m3,
                                c.contact_modulus_Pa(), c.friction_angle_deg, c.g_mps2);
  };
  const auto proto = at(1.0);
  for (double lambda : {100.0, 80.0, 60.0, 50.0, 40.0, 30.0, 25.0, 20.0, 15.0, 10.0, 5.0, 2.0}) {
    if (at(lambda).reynolds_regime == proto.reynolds_regime) {
      return {lambda, fmt::format("λ = {:g}: the largest usual scale whose lab grains ({:.3g} m) stay in the prototype's {} drag regime "
                                  "(Re_p = {:.3g} vs {:.3g}), from {} ({:.3g} m/s)",
                                  lambda, c.grain_diameter_m / lambda, proto.reynolds_regime, at(lambda).grain_reynolds,
                                  proto.grain_reynolds, how, v)};
    }
  }
  return {2.0, fmt::format("λ = 2: no usual scale keeps the prototype's {} drag regime (Re_p = {:.3g}, from {})",
                           proto.reynolds_regime, proto.grain_reynolds, how)};
}

ModelScale model_scenario(const DesignCase& c) {
  ModelScale m;
  const double L = c.lambda;
  m.lambda = L;
  const double width_p = c.slice_width_m.value_or(c.channel_width_m);
  m.width_factor = c.channel_width_m / width_p;
  m.modelled_width_m = width_p / L;
  m.mass_model_kg = c.release_mass_kg / (L * L * L) / m.width_factor;
  m.d_geometric_m = c.grain_diameter_m / L;
  const double v_solid = m.mass_model_kg / c.particle_density_kg_per_m3;
  // Every size × the same factor, so a grading keeps its shape; the factor sets the mean
  // particle volume to the solid volume over the budget.
  const auto geometric = engine::scaled(c.size, 1.0 / L);
  const double v_mean = engine::mean_particle_volume_m3(geometric);
  const double cg_budget = std::cbrt(v_solid / (static_cast<double>(c.particle_budget) * v_mean));
  m.coarse_graining = std::max(1.0, cg_budget);
  m.size_model = engine::scaled(geometric, m.coarse_graining);
  m.d_model_m = m.d_geometric_m * m.coarse_graining;
  m.particles = static_cast<std::size_t>(std::llround(v_solid / (v_mean * std::pow(m.coarse_graining, 3))));
  if (cg_budget <= 1.0) {
    m.notes.push_back(fmt::format("the budget of {} particles allows the real grains (d = {:.4g} m at model scale, {} particles)",
                                  c.particle_budget, m.d_geometric_m, m.particles));
  }
  const double barrier_h = c.barrier_height_m / L;
  const double d_max = std::min(m.modelled_width_m / min_grains_across_width, barrier_h / min_grains_over_barrier);
  if (m.d_model_m > d_max) {
    const double n_min = std::ceil(v_solid / (v_mean * std::pow(d_max / m.d_geometric_m, 3)));
    throw InputError(fmt::format("{} = {} is too small for the geometry: grains of {:.4g} m at model scale "
                                 "leave fewer than {} across the modelled width ({:.4g} m) or {} over the barrier ({:.4g} m); "
                                 "allowed: a budget of at least {:.0f}",
                                 c.particle_budget_where, c.particle_budget, m.d_model_m, min_grains_across_width, m.modelled_width_m,
                                 min_grains_over_barrier, barrier_h, n_min));
  }
  if (c.impact_flow_depth_m) {
    const double hf_over_d = *c.impact_flow_depth_m / L / m.d_model_m;
    if (hf_over_d < 1.0) {
      throw InputError(fmt::format("{} = {}: the known flow depth {} m is {:.2g} model grains deep; allowed: "
                                   "a budget that gives at least one grain (h_f/d >= 1; the rule for an accurate run is 4)",
                                   c.particle_budget_where, c.particle_budget, *c.impact_flow_depth_m, hf_over_d));
    }
    if (hf_over_d < 4.0) {
      m.warnings.push_back(fmt::format("coarse particle budget: the flow is {:.2g} grains deep (h_f/d < 4, the coarse-graining "
                                       "rule of docs/scenarios.md); loads from this run are indicative",
                                       hf_over_d));
    }
  }
  // Stiffness: k_n ∝ E*·d (docs/scenarios.md); the Cauchy rule divides E* by λ so ρv²/E* is
  // the prototype's (Iverson 2015: Froude scaling leaves the stiffness to be chosen).
  m.modulus_model_Pa = c.contact_modulus_Pa() / (c.stiffness_rule == StiffnessRule::cauchy ? L : 1.0);
  m.stiffness_model_N_per_m = m.modulus_model_Pa * m.d_model_m;
  if (c.stiffness_rule == StiffnessRule::measured && L > 1.0) {
    m.warnings.push_back(fmt::format("stiffness kept as measured (E* = {:.3g} Pa in the model): the model is {:.3g} times stiffer "
                                     "than Cauchy similarity asks; peak loads of short, stiff contacts do not scale by λ³",
                                     m.modulus_model_Pa, L));
  }

  // Model geometry (model scale, m): back wall at 0, gate, barrier.
  const double gate_x = c.release_length_m / L;
  const double barrier_x = gate_x + c.runout_m / L;
  const double length = barrier_x + std::max(5.0 * m.d_model_m, 0.015 * c.runout_m / L);
  const double fill_h = v_solid / (insertion_solid_fraction * gate_x * m.modelled_width_m);
  const double domain_h = std::max(c.channel_depth_m / L, 1.2 * fill_h + 2.0 * m.d_model_m);
  const double t_ref = std::sqrt(fill_h / c.g_mps2);  // fall time scale of the release
  const double settle_v = 5e-4 * std::sqrt(c.g_mps2 * fill_h);
  const double settle_ke = 0.5 * m.mass_model_kg * settle_v * settle_v;
  const double dur = c.duration_s / std::sqrt(L);
  const double probe_hi = barrier_x - c.probe_upstream_m / L;
  const double probe_lo = probe_hi - c.probe_length_m / L;
  const bool periodic = c.slice_width_m.has_value() && *c.slice_width_m < c.channel_width_m;
  const bool coarse = m.coarse_graining > 1.0 + 1e-9;

  std::string t;
  t += fmt::format("# Model-scale scenario derived by `rampart design` from {} (λ = {:g}).\n", c.origin, L);
  t += "# Geometry ÷ λ, same densities, friction and restitution; grains coarse-grained to the particle\n"
       "# budget (same mass), k_n = E*·d with E* by the case's stiffness rule. `rampart simulate` reruns it.\n";
  t += fmt::format("name = \"{}-model\"\n", c.name);
  t += fmt::format("title = \"{} — model at 1:{:g}\"\n", c.title, L);
  t += fmt::format("source = \"{}\"\n", c.source.empty() ? c.origin : c.source);
  if (c.quick) t += fmt::format("quick = true\nquick_note = \"{}\"\n", c.quick_note);
  if (coarse) {
    t += fmt::format("coarse_grained = \"{}{:.4g} m grains (÷λ: {:.4g} m) modelled as {:.4g} m (factor {:.3g})\"\n",
                     c.size.kind == engine::SizeDistribution::Kind::monodisperse ? "" : "d50 ", c.grain_diameter_m,
                     m.d_geometric_m, m.d_model_m, m.coarse_graining);
  }
  t += fmt::format("\n[run]\nseed = {}\nduration_s = {:.9g}\nsettle_max_time_s = {:.9g}\nsettle_check_interval_s = {:.9g}\n"
                   "settle_kinetic_energy_J = {:.9g}\n",
                   c.first_seed, dur, 30.0 * t_ref, 0.1 * t_ref, settle_ke);
  if (c.stretches.empty()) {
    t += fmt::format("\n[gravity]\ng_mps2 = {:.9g}\nslope_deg = {:.9g}\n", c.g_mps2, c.slope_deg);
  } else {
    t += fmt::format("\n[gravity]\ng_mps2 = {:.9g}\n", c.g_mps2);
  }
  t += fmt::format("\n[flume]\nwidth_m = {:.9g}\nlength_m = {:.9g}\ndomain_height_m = {:.9g}\nsides = \"{}\"\n", m.modelled_width_m,
                   length, domain_h, periodic ? "periodic" : "walls");
  // Stretches ÷ λ; the one under the barrier is cut or extended to end at the outflow.
  double along = 0.0;
  for (const auto& st : c.stretches) {
    const double l = st.length_m / L;
    const bool last = along + l >= length - 1e-12;
    t += fmt::format("[[flume.stretch]]\nlength_m = {:.9g}\nslope_deg = {:.9g}\n", last ? length - along : l, st.slope_deg);
    along += l;
    if (last) break;
  }
  if (!c.stretches.empty() && along < length - 1e-12) {
    t += fmt::format("[[flume.stretch]]\nlength_m = {:.9g}\nslope_deg = {:.9g}\n", length - along, c.stretches.back().slope_deg);
  }
  t += fmt::format("\n[reservoir]\ngate_x_m = {:.9g}\nfill_height_m = {:.9g}\nfill_margin_m = {:.9g}\n", gate_x, fill_h,
                   0.5 * m.d_model_m);
  t += fmt::format("\n[barrier]\nkind = \"wall\"\nx_m = {:.9g}\nheight_m = {:.9g}\nload_cells = {}\n", barrier_x, barrier_h,
                   c.load_cells);
  t += fmt::format("\n[material]\ndensity_kg_per_m3 = {:.9g}\nyoungs_modulus_Pa = {:.9g}\npoisson_ratio = 0.3\nmass_kg = {:.9g}\n",
                   c.particle_density_kg_per_m3, m.modulus_model_Pa, m.mass_model_kg);
  if (m.size_model.kind == engine::SizeDistribution::Kind::monodisperse) {
    t += fmt::format("[material.size]\ndistribution = \"monodisperse\"\ndiameter_m = {:.9g}\n", m.d_model_m);
  } else if (m.size_model.kind == engine::SizeDistribution::Kind::uniform) {
    t += fmt::format("[material.size]\ndistribution = \"uniform\"\nd_min_m = {:.9g}\nd_max_m = {:.9g}\n", m.size_model.d_min_m,
                     m.size_model.d_max_m);
  } else {
    std::vector<std::string> bounds, fractions;
    for (double b : m.size_model.class_bounds_m) bounds.push_back(fmt::format("{:.9g}", b));
    for (double f : m.size_model.mass_fractions) fractions.push_back(fmt::format("{:.9g}", f));
    t += fmt::format("[material.size]\ndistribution = \"grading\"\nclass_bounds_m = [{}]\nmass_fractions = [{}]\n",
                     fmt::join(bounds, ", "), fmt::join(fractions, ", "));
  }
  t += fmt::format("\n[contact.particle]\nnormal = {{ law = \"linear\", stiffness = {:.9g} }}\n"
                   "damping = {{ law = \"restitution\", restitution = {:.9g} }}\n"
                   "tangential = {{ law = \"linear\", friction = {:.9g}, stiffness_ratio = 1.0 }}\n",
                   m.stiffness_model_N_per_m, c.restitution, c.friction);
  if (c.rolling_resistance > 0.0) t += fmt::format("rolling = {{ law = \"cdt\", rolling_friction = {:.9g} }}\n", c.rolling_resistance);
  if (c.cohesion_energy_J_per_m3 > 0.0) {
    // sjkr's energy density is a pressure: it scales with λ under Froude similitude.
    t += fmt::format("cohesion = {{ law = \"sjkr\", cohesion_energy_density = {:.9g} }}\n", c.cohesion_energy_J_per_m3 / L);
  }
  t += fmt::format("\n[output]\nload_cell_rate_Hz = {:.9g}\nprobe_interval_s = {:.9g}\nlate_window_s = {:.9g}\ndeposit_window_m = {:.9g}\n",
                   c.load_cell_rate_Hz / c.clock_factor(), std::max(0.002, 0.004 * dur), 0.12 * dur, std::max(3.0 * m.d_model_m, 0.02 * barrier_h / 0.3));
  t += fmt::format("\n[[probe]]\nname = \"approach\"\nx_min_m = {:.9g}\nx_max_m = {:.9g}\n", probe_lo, probe_hi);
  m.scenario_text = t;
  m.scenario = parse_scenario(t, fmt::format("{} (model scenario)", c.origin));
  if (c.quick) {
    m.warnings.push_back(fmt::format("quick design run ({}): indicative loads, not for a final design", c.quick_note));
  }
  return m;
}

}  // namespace rampart::data
