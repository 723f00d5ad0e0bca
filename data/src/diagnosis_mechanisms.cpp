// The library of candidate mechanisms a diagnosis can add to a scenario (docs/diagnosis.md, step 3):
// each entry names the physics, its parameter with the scenario's value, a probe value and bounds,
// and how it sets the scenario. Its signature is learnt from runs (diagnosis_run.cpp), not here.
#include <rampart/data/diagnosis_run.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <rampart/engine/clump.h>

namespace rampart::data {

namespace {

// Every wall group and the particles: a mechanism that is a property of the grains acts at
// walls too, as LIGGGHTS applies rolling resistance and restitution to every contact.
std::vector<engine::ContactModelSpec*> all_groups(Scenario& s) {
  return {&s.particle_laws, &s.base_laws, &s.side_laws, &s.back_laws, &s.gate_laws, &s.barrier_laws};
}

double friction_of(const engine::ContactModelSpec& m) {
  if (m.tangential.name == "none") return 0.0;
  const auto it = m.tangential.params.find("friction");
  return it == m.tangential.params.end() ? 0.0 : it->second;
}

// A tangential law with friction μ of the kind the particles use (Mindlin with Hertz, linear
// with linear springs), so a wall that had none gets one that matches.
engine::LawChoice tangential_like(const Scenario& s, double mu) {
  engine::LawChoice c = s.particle_laws.tangential.name == "none"
                            ? engine::LawChoice{s.particle_laws.normal.name == "linear" ? "linear" : "mindlin", {}}
                            : s.particle_laws.tangential;
  c.params["friction"] = mu;
  return c;
}

double restitution_of(const Scenario& s) {
  const auto& d = s.particle_laws.damping;
  const auto it = d.params.find("restitution");
  return it == d.params.end() ? 0.5 : it->second;
}

// Overlap of a resting contact under one grain's weight, for a cohesion probe of comparable size.
double weight_overlap_m(const Scenario& s) {
  const double d = 0.5 * (s.size.d_min_m + s.size.d_max_m);
  const double r = 0.5 * d;
  const double weight = s.material.density_kg_per_m3 * std::numbers::pi / 6.0 * d * d * d * s.g_mps2;
  if (s.particle_laws.normal.name == "linear") {
    const auto it = s.particle_laws.normal.params.find("stiffness");
    return it == s.particle_laws.normal.params.end() ? 1e-3 * d : weight / it->second;
  }
  const double E_star = s.material.youngs_modulus_Pa / (2.0 * (1.0 - s.material.poisson_ratio * s.material.poisson_ratio));
  const double R_star = 0.5 * r;
  return std::pow(3.0 * weight / (4.0 * E_star * std::sqrt(R_star)), 2.0 / 3.0);
}

}  // namespace

const std::vector<std::string>& mechanism_names() {
  static const std::vector<std::string> names = {"rolling_resistance", "sidewall_friction", "basal_friction",
                                                 "particle_friction",  "cohesion",          "restitution",
                                                 "polydispersity",     "particle_shape",    "air_drag"};
  return names;
}

std::vector<Mechanism> mechanism_library(const Scenario& sc, std::vector<std::string>* notes) {
  std::vector<Mechanism> lib;
  const auto note = [&](std::string n) {
    if (notes) notes->push_back(std::move(n));
  };
  {
    double nominal = 0.0;
    if (sc.particle_laws.rolling) nominal = sc.particle_laws.rolling->params.count("rolling_friction") ? sc.particle_laws.rolling->params.at("rolling_friction") : 0.0;
    lib.push_back({"rolling_resistance", "rolling_friction", "-", "constant directional torque μ_r·R*·k_n·δ at every contact (LIGGGHTS cdt)",
                   nominal, nominal + 0.25, 0.0, 0.6, 1.0, [](Scenario& s, double x) {
                     for (auto* g : all_groups(s)) g->rolling = engine::LawChoice{"cdt", {{"rolling_friction", x}}};
                   }});
    // The same physics by the elastic–plastic spring of LIGGGHTS epsd2: at rest it holds a
    // pile by an elastic torque rather than a constant one, so deposits and late forces differ.
    // Both sub-models are tried; the better one stands for rolling_resistance.
    lib.push_back({"rolling_resistance", "rolling_friction", "-", "elastic-plastic rolling spring k_r = k_t·R*², limit μ_r·R*·|F_n| (LIGGGHTS epsd2)",
                   nominal, nominal + 0.25, 0.0, 0.6, 1.0, [](Scenario& s, double x) {
                     for (auto* g : all_groups(s)) g->rolling = engine::LawChoice{"epsd2", {{"rolling_friction", x}}};
                   }});
  }
  lib.push_back({"sidewall_friction", "friction", "-", "Coulomb friction of the side walls", friction_of(sc.side_laws),
                 std::min(friction_of(sc.side_laws) + 0.5, 1.5), 0.0, 1.5, 1.0,
                 [](Scenario& s, double x) { s.side_laws.tangential = tangential_like(s, x); }});
  if (sc.periodic_sides) {
    lib.pop_back();
    note("sidewall_friction left out: the scenario has periodic sides, no side walls");
  }
  {
    const double b = friction_of(sc.base_laws);
    lib.push_back({"basal_friction", "friction", "-", "Coulomb friction of the base", b, b > 0.1 ? 1.5 * b : b + 0.3, 0.0, 1.5, 1.0,
                   [](Scenario& s, double x) { s.base_laws.tangential = tangential_like(s, x); }});
    if (b > 0.1) lib.back().probe_other = 0.5 * b;
  }
  {
    const double p = friction_of(sc.particle_laws);
    lib.push_back({"particle_friction", "friction", "-", "Coulomb friction between particles", p, p > 0.1 ? 1.5 * p : p + 0.3, 0.0, 1.5,
                   1.0, [](Scenario& s, double x) { s.particle_laws.tangential = tangential_like(s, x); }});
    if (p > 0.1) lib.back().probe_other = 0.5 * p;
  }
  {
    // Probe: a cohesive force of about half a grain's weight at the overlap under its weight
    // (sjkr: F = k_c·π·δ·R*... with contact area ≈ π·R*·δ).
    const double d = 0.5 * (sc.size.d_min_m + sc.size.d_max_m);
    const double weight = sc.material.density_kg_per_m3 * std::numbers::pi / 6.0 * d * d * d * sc.g_mps2;
    const double area = std::numbers::pi * 0.25 * d * weight_overlap_m(sc);
    const double probe = 0.5 * weight / area;
    double nominal = 0.0;
    if (sc.particle_laws.cohesion) nominal = sc.particle_laws.cohesion->params.count("cohesion_energy_density") ? sc.particle_laws.cohesion->params.at("cohesion_energy_density") : 0.0;
    lib.push_back({"cohesion", "cohesion_energy_density", "J/m^3", "simplified JKR cohesion between particles (LIGGGHTS sjkr)", nominal,
                   nominal + probe, 0.0, nominal + 10.0 * probe, 1.0, [](Scenario& s, double x) {
                     s.particle_laws.cohesion = engine::LawChoice{"sjkr", {{"cohesion_energy_density", x}}};
                   }});
  }
  if (sc.particle_laws.damping.name == "restitution") {
    const double e = restitution_of(sc);
    lib.push_back({"restitution", "restitution", "-", "coefficient of restitution of every contact", e, std::max(0.05, e - 0.25), 0.05,
                   0.95, 1.0, [](Scenario& s, double x) {
                     for (auto* g : all_groups(s)) {
                       if (g->damping.name == "restitution") g->damping.params["restitution"] = x;
                     }
                   }});
    if (e + 0.25 <= 0.95) lib.back().probe_other = e + 0.25;
  } else {
    note(fmt::format("restitution left out: the damping law is '{}', not 'restitution'", sc.particle_laws.damping.name));
  }
  if (sc.size.kind != engine::SizeDistribution::Kind::grading && sc.shape == "sphere" && sc.packing_file.empty()) {
    const double dm = 0.5 * (sc.size.d_min_m + sc.size.d_max_m);
    const double w0 = (sc.size.d_max_m - sc.size.d_min_m) / (sc.size.d_max_m + sc.size.d_min_m);
    lib.push_back({"polydispersity", "half_width", "-", "uniform diameters d̄·(1 ± w), the mass kept", w0, std::min(w0 + 0.4, 0.8), 0.0, 0.8,
                   1.3, [dm, mass_per_body = sc.count ? std::optional<double>(sc.material.density_kg_per_m3 * std::numbers::pi / 6.0 * dm * dm * dm) : std::nullopt](Scenario& s, double w) {
                     // E[d³] of d̄(1 + w·u), u uniform in [−1, 1], is d̄³(1 + w²): the mean is
                     // scaled so the released mass is the same.
                     const double mean = dm / std::cbrt(1.0 + w * w);
                     if (mass_per_body && s.count) {
                       s.mass_kg = *mass_per_body * static_cast<double>(*s.count);
                       s.count.reset();
                     }
                     s.size.kind = w > 0.0 ? engine::SizeDistribution::Kind::uniform : engine::SizeDistribution::Kind::monodisperse;
                     s.size.d_min_m = w > 0.0 ? mean * (1.0 - w) : dm;
                     s.size.d_max_m = w > 0.0 ? mean * (1.0 + w) : dm;
                     s.time_step_s = 0.0;  // the smallest grains set the time step
                   }});
    if (sc.count) {
      // A scenario that gives its grains by count (a DEM deck's `particles_in_region`, as the
      // LIGGGHTS flume-A deck does) may be varied keeping the count and the mean diameter, so the
      // mass grows by 1 + w²: the second sub-model; the better of the two stands for the name.
      lib.push_back({"polydispersity", "half_width", "-", "uniform diameters d̄·(1 ± w), the count and the mean diameter kept",
                     w0, std::min(w0 + 0.4, 0.8), 0.0, 0.8, 1.3, [dm](Scenario& s, double w) {
                       s.size.kind = w > 0.0 ? engine::SizeDistribution::Kind::uniform : engine::SizeDistribution::Kind::monodisperse;
                       s.size.d_min_m = dm * (1.0 - w);
                       s.size.d_max_m = dm * (1.0 + w);
                       s.time_step_s = 0.0;
                     }});
    }
  } else {
    note("polydispersity left out: it applies to spheres of one size or a uniform range inserted by Rampart");
  }
  if (sc.shape == "sphere" && sc.size.kind == engine::SizeDistribution::Kind::monodisperse && sc.packing_file.empty()) {
    // Wu et al. 2016 four-sphere clump of the same volume as the sphere (d = R overlap).
    const double d = sc.size.d_min_m;
    const double unit_volume = engine::union_mass_properties(engine::wu2016_clump(1.0, 1.0), 200).volume_m3;
    const double r_clump = std::cbrt(std::numbers::pi / 6.0 * d * d * d / unit_volume);
    const std::optional<double> mass = sc.count ? std::optional<double>(sc.material.density_kg_per_m3 * std::numbers::pi / 6.0 * d * d * d *
                                                                        static_cast<double>(*sc.count))
                                                : sc.mass_kg;
    lib.push_back({"particle_shape", "clump_fraction", "-",
                   "Wu et al. 2016 four-sphere clumps (d = R) of the spheres' volume instead of spheres; 1 = clumps", 0.0, 1.0, 0.0, 1.0, 5.5,
                   [r_clump, mass](Scenario& s, double x) {
                     if (x < 0.5) return;  // a discrete choice: spheres or clumps
                     s.shape = "wu2016-d1.0R";
                     s.size.kind = engine::SizeDistribution::Kind::monodisperse;
                     s.size.d_min_m = s.size.d_max_m = 2.0 * r_clump;
                     s.count.reset();
                     s.mass_kg = mass;
                     s.time_step_s = 0.0;
                   }});
    lib.back().discrete = true;
  } else {
    note("particle_shape left out: it replaces monodisperse spheres inserted by Rampart");
  }
  {
    double nominal = 0.0;
    for (const auto& b : sc.body_forces) {
      if (b.name == "air_drag") nominal = b.params.count("scale") ? b.params.at("scale") : 1.0;
    }
    lib.push_back({"air_drag", "scale", "-", "drag of still air on every grain (C_d of a sphere) × scale; 1 = smooth spheres in air",
                   nominal, nominal + 10.0, 0.0, 50.0, 1.1, [](Scenario& s, double x) {
                     s.body_forces.erase(std::remove_if(s.body_forces.begin(), s.body_forces.end(),
                                                        [](const engine::LawChoice& c) { return c.name == "air_drag"; }),
                                         s.body_forces.end());
                     if (x > 0.0) s.body_forces.push_back(engine::LawChoice{"air_drag", {{"scale", x}}});
                   }});
  }
  return lib;
}

}  // namespace rampart::data
