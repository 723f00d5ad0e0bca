#include <rampart/data/scenario.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <rampart/data/checks.h>
#include <rampart/data/embedded.h>
#include <rampart/engine/error.h>
#include <rampart/engine/registry.h>
#include <toml++/toml.h>

#include "size_reader.h"
#include "table_reader.h"
#include "toml_support.h"

namespace rampart::data {

namespace {

using engine::ContactModelSpec;
using engine::LawChoice;
using engine::LawKind;

std::string kind_key(LawKind k) { return std::string(engine::to_string(k)); }

std::vector<std::string> law_names(LawKind kind) {
  std::vector<std::string> names;
  for (const auto& e : engine::LawRegistry::builtin().laws()) {
    if (e.kind == kind) names.push_back(e.name);
  }
  return names;
}

// One law: an inline table { law = "mindlin", friction = 0.4 }. Its parameters are checked
// against the law's declaration here, so the message can name the file and line.
LawChoice read_law(TableReader& group, LawKind kind) {
  const std::string k = kind_key(kind);
  TableReader t = group.sub(k);
  LawChoice c;
  auto name = t.string("law");
  if (!name) throw InputError(fmt::format("{}: missing required key {}.law (one of: {})", t.here(), t.key(""), fmt::join(law_names(kind), ", ")));
  c.name = *name;
  const auto& names = law_names(kind);
  if (std::find(names.begin(), names.end(), c.name) == names.end()) {
    throw InputError(fmt::format("{} \"{}\": unknown {} law; allowed: {}", t.at("law"), c.name, k, fmt::join(names, ", ")));
  }
  const auto& entry = engine::LawRegistry::builtin().find(kind, c.name, k);
  for (const auto& p : entry.params) {
    if (auto v = t.number(p.name)) c.params[p.name] = *v;
  }
  t.finish();
  engine::check_params(fmt::format("{}: {} law '{}'", t.here(), k, c.name), entry.params, c.params);
  return c;
}

// A group of laws ([contact.particle], [contact.base], …). Kinds a wall group leaves out are
// taken from [contact.walls], then from the particle group, so adding a sidewall friction is
// one line.
ContactModelSpec read_group(TableReader& contact, std::string_view name, const ContactModelSpec* fallback) {
  TableReader g = contact.sub(name);
  ContactModelSpec m;
  if (fallback) m = *fallback;
  for (LawKind kind : {LawKind::normal, LawKind::damping, LawKind::tangential, LawKind::rolling, LawKind::cohesion}) {
    if (!g.has(kind_key(kind))) {
      g.get(kind_key(kind));
      continue;
    }
    LawChoice c = read_law(g, kind);
    switch (kind) {
      case LawKind::normal: m.normal = c; break;
      case LawKind::damping: m.damping = c; break;
      case LawKind::tangential: m.tangential = c; break;
      case LawKind::rolling: m.rolling = c; break;
      case LawKind::cohesion: m.cohesion = c; break;
    }
  }
  g.finish();
  return m;
}



}  // namespace

engine::SizeDistribution read_size(TableReader t, std::string& where) {
  where = t.here();
  engine::SizeDistribution d;
  const std::string kind = t.choice("distribution", {"monodisperse", "uniform", "grading"}, "monodisperse");
  if (kind == "monodisperse") {
    d.kind = engine::SizeDistribution::Kind::monodisperse;
    d.d_min_m = d.d_max_m = t.required_positive("diameter_m", "particle diameter", "m");
  } else if (kind == "uniform") {
    d.kind = engine::SizeDistribution::Kind::uniform;
    d.d_min_m = t.required_positive("d_min_m", "smallest diameter", "m");
    d.d_max_m = t.required_positive("d_max_m", "largest diameter", "m");
    if (d.d_max_m < d.d_min_m) {
      throw InputError(fmt::format("{} {}: must be >= d_min_m = {}", t.at("d_max_m"), d.d_max_m, d.d_min_m));
    }
  } else {
    d.kind = engine::SizeDistribution::Kind::grading;
    d.class_bounds_m = t.numbers("class_bounds_m");
    d.mass_fractions = t.numbers("mass_fractions");
    if (d.class_bounds_m.size() < 2 || d.mass_fractions.size() != d.class_bounds_m.size() - 1) {
      throw InputError(fmt::format("{}: class_bounds_m needs n+1 ascending diameters for n mass_fractions "
                                   "(has {} bounds, {} fractions)", t.at("class_bounds_m"),
                                   d.class_bounds_m.size(), d.mass_fractions.size()));
    }
    double sum = 0.0;
    for (std::size_t i = 0; i < d.class_bounds_m.size(); ++i) {
      check_positive(d.class_bounds_m[i], t.at("class_bounds_m"), "m");
      if (i > 0 && !(d.class_bounds_m[i] > d.class_bounds_m[i - 1])) {
        throw InputError(fmt::format("{}: bounds must ascend; {} follows {}", t.at("class_bounds_m"),
                                     d.class_bounds_m[i], d.class_bounds_m[i - 1]));
      }
    }
    for (double f : d.mass_fractions) sum += check_non_negative(f, t.at("mass_fractions"), "");
    if (std::abs(sum - 1.0) > 1e-6) {
      throw InputError(fmt::format("{}: fractions sum to {}; allowed: 1", t.at("mass_fractions"), sum));
    }
    d.d_min_m = d.class_bounds_m.front();
    d.d_max_m = d.class_bounds_m.back();
  }
  t.finish();
  return d;
}

int ScenarioBarrier::engine_cells() const {
  if (cell_bounds_m.empty()) return load_cells;
  double step = 1e9;
  for (std::size_t i = 1; i < cell_bounds_m.size(); ++i) step = std::min(step, cell_bounds_m[i] - cell_bounds_m[i - 1]);
  return static_cast<int>(std::lround(height_m / step));
}

int ScenarioBarrier::cell_of_engine_cell(int e) const {
  if (cell_bounds_m.empty()) return e;
  const double mid = (e + 0.5) * height_m / engine_cells();
  for (std::size_t c = 0; c + 1 < cell_bounds_m.size(); ++c) {
    if (mid < cell_bounds_m[c + 1]) return static_cast<int>(c);
  }
  return static_cast<int>(cell_bounds_m.size()) - 2;
}

std::vector<std::string> clump_shape_names() { return {"sphere", "wu2016-d0.5R", "wu2016-d1.0R", "wu2016-d1.5R"}; }

Scenario parse_scenario(std::string_view text, std::string origin, const std::filesystem::path& base_dir) {
  const toml::table root = parse_toml(text, origin);
  Scenario s;
  s.origin = origin;
  s.text = std::string(text);
  TableReader top(&root, origin, "", 1);
  s.name = top.string("name").value_or("");
  if (s.name.empty()) throw InputError(fmt::format("{}: missing required key name", origin));
  s.title = top.string("title").value_or(s.name);
  s.source = top.string("source").value_or("");
  s.quick = top.flag("quick").value_or(false);
  s.quick_note = top.string("quick_note").value_or("");
  s.coarse_grained = top.string("coarse_grained").value_or("");

  {
    TableReader r = top.sub("run");
    s.seed = static_cast<std::uint64_t>(r.non_negative("seed", 1.0, ""));
    if (r.has("seed") && std::floor(*r.number("seed")) != *r.number("seed")) {
      throw InputError(fmt::format("{}: must be a whole number", r.at("seed")));
    }
    s.duration_s = r.required_positive("duration_s", "simulated time after the gate opens", "s");
    s.time_step_s = r.non_negative("time_step_s", 0.0, "s");
    s.time_step_safety = r.positive("time_step_safety", 0.15, "");
    s.neighbor_skin_m = r.non_negative("neighbor_skin_m", 0.0, "m");
    s.max_overlap_fraction = r.positive("max_overlap_fraction", 0.4, "");
    s.settle.kinetic_energy_J = r.positive("settle_kinetic_energy_J", 1e-6, "J");
    s.settle.check_interval_s = r.positive("settle_check_interval_s", 0.02, "s");
    s.settle.max_time_s = r.positive("settle_max_time_s", 5.0, "s");
    s.stop_at_rest = r.flag("stop_at_rest").value_or(true);
    r.finish();
  }
  {
    TableReader g = top.sub("gravity");
    s.g_mps2 = g.positive("g_mps2", 9.81, "m/s2");
    if (auto slope = g.number("slope_deg")) s.slope_deg = check_in_range(*slope, 0.0, 90.0, g.at("slope_deg"), "deg", false);
    g.finish();
  }
  {
    TableReader f = top.required_sub("flume");
    s.width_m = f.required_positive("width_m", "flume width", "m");
    s.length_m = f.required_positive("length_m", "along-flume end of the domain (outflow)", "m");
    s.domain_height_m = f.positive("domain_height_m", 1.0, "m");
    s.periodic_sides = f.choice("sides", {"walls", "periodic"}, "walls") == "periodic";
    s.back_wall = f.flag("back_wall").value_or(true);
    for (auto& t : f.tables("stretch")) {
      FlumeStretch fs;
      fs.length_m = t.required_positive("length_m", "stretch length along its base", "m");
      fs.slope_deg = check_in_range(t.required_number("slope_deg", "stretch inclination"), 0.0, 90.0, t.at("slope_deg"), "deg", false);
      t.finish();
      s.stretches.push_back(fs);
    }
    if (s.stretches.empty() == !s.slope_deg.has_value()) {
      throw InputError(fmt::format("{}: give either gravity.slope_deg (one slope, rotated gravity) or [[flume.stretch]] "
                                   "tables (several slopes, global gravity), not {}", origin,
                                   s.stretches.empty() ? "neither" : "both"));
    }
    f.finish();
  }
  {
    TableReader r = top.required_sub("reservoir");
    s.gate_x_m = r.required_positive("gate_x_m", "along-flume gate position", "m");
    s.fill_height_m = r.required_positive("fill_height_m", "height of the insertion box above the base", "m");
    s.fill_margin_m = r.non_negative("fill_margin_m", 0.001, "m");
    s.gate_open_s = r.non_negative("gate_open_s", 0.0, "s");
    r.finish();
  }
  {
    TableReader b = top.required_sub("barrier");
    s.barrier.kind = b.choice("kind", {"wall", "obstacle"}, "wall") == "wall" ? ScenarioBarrier::Kind::wall
                                                                             : ScenarioBarrier::Kind::obstacle;
    s.barrier.x_m = b.required_positive("x_m", "along-flume distance of the barrier face", "m");
    s.barrier.height_m = b.required_positive("height_m", "barrier height", "m");
    s.barrier.width_m = b.positive("width_m", s.width_m, "m");
    s.barrier.y_min_m = b.number("y_min_m").value_or((s.width_m - s.barrier.width_m) / 2.0);
    if (s.barrier.y_min_m < -1e-12 || s.barrier.y_min_m + s.barrier.width_m > s.width_m + 1e-12) {
      throw InputError(fmt::format("{}: barrier y_min_m = {} with width_m = {} leaves the flume (width {} m)",
                                   b.here(), s.barrier.y_min_m, s.barrier.width_m, s.width_m));
    }
    if (s.barrier.kind == ScenarioBarrier::Kind::obstacle) {
      s.barrier.thickness_m = b.required_positive("thickness_m", "obstacle extent downstream", "m");
      if (s.slope_deg == std::nullopt) throw InputError(fmt::format("{}: an obstacle needs a single-slope flume (gravity.slope_deg)", b.at("kind")));
    }
    if (auto n = b.number("load_cells")) {
      check_whole(*n, 1, 64, b.at("load_cells"));
      if (s.barrier.kind == ScenarioBarrier::Kind::obstacle && *n != 1) {
        throw InputError(fmt::format("{} {}: an obstacle records one total force; allowed: 1", b.at("load_cells"), *n));
      }
      s.barrier.load_cells = static_cast<int>(*n);
    }
    s.barrier.cell_bounds_m = b.numbers("cell_bounds_m");
    if (!s.barrier.cell_bounds_m.empty()) {
      const auto& cb = s.barrier.cell_bounds_m;
      const std::string at = b.at("cell_bounds_m");
      if (b.has("load_cells")) throw InputError(fmt::format("{}: give load_cells or cell_bounds_m, not both", at));
      if (s.barrier.kind != ScenarioBarrier::Kind::wall) throw InputError(fmt::format("{}: only a wall barrier has load cells", at));
      if (cb.size() < 2 || cb.front() != 0.0 || std::abs(cb.back() - s.barrier.height_m) > 1e-9) {
        throw InputError(fmt::format("{}: must run from 0 to barrier.height_m = {} m", at, s.barrier.height_m));
      }
      double step = 1e9;
      for (std::size_t i = 1; i < cb.size(); ++i) {
        if (!(cb[i] > cb[i - 1])) throw InputError(fmt::format("{}: bounds must ascend; {} follows {}", at, cb[i], cb[i - 1]));
        step = std::min(step, cb[i] - cb[i - 1]);
      }
      for (double v : cb) {
        if (std::abs(v / step - std::round(v / step)) > 1e-6) {
          throw InputError(fmt::format("{}: bound {} m is not a multiple of the smallest cell ({} m); allowed: bounds on that grid", at, v, step));
        }
      }
      if (std::round(s.barrier.height_m / step) > 256) throw InputError(fmt::format("{}: more than 256 cells of the smallest height", at));
      s.barrier.load_cells = static_cast<int>(cb.size() - 1);
    }
    b.finish();
    if (!(s.barrier.x_m > s.gate_x_m && s.barrier.x_m < s.length_m)) {
      throw InputError(fmt::format("{} {}: must lie between reservoir.gate_x_m = {} and flume.length_m = {}", b.at("x_m"), s.barrier.x_m,
                                   s.gate_x_m, s.length_m));
    }
  }
  {
    TableReader m = top.required_sub("material");
    s.material.density_kg_per_m3 = m.required_positive("density_kg_per_m3", "particle (solid) density", "kg/m3");
    s.material.youngs_modulus_Pa = m.required_positive("youngs_modulus_Pa", "particle Young's modulus", "Pa");
    s.material.poisson_ratio = check_in_range(m.required_number("poisson_ratio", "particle Poisson ratio"), -1.0, 0.5,
                                              m.at("poisson_ratio"), "", false);
    s.shape = m.choice("shape", clump_shape_names(), "sphere");
    if (auto f = m.string("packing_file")) {
      std::filesystem::path p(*f);
      // Embedded packings are named below data/ ("peer/…"); files relative to the scenario.
      if (!find_embedded(*f) && p.is_relative() && !base_dir.empty()) p = base_dir / p;
      s.packing_file = find_embedded(*f) ? *f : p.string();
      if (!find_embedded(*f) && !std::filesystem::exists(p)) {
        throw InputError(fmt::format("{} \"{}\": no such file ({}) and no embedded packing of that name; allowed: a LIGGGHTS "
                                     "dump path, relative to the scenario file, or peer/flume-a-settled.dump",
                                     m.at("packing_file"), *f, p.string()));
      }
      s.packing_jitter_mps = m.non_negative("packing_jitter_mps", 1e-6, "m/s");
      s.packing_settle = m.flag("packing_settle").value_or(false);
      for (const char* k : {"count", "mass_kg", "size"}) {
        if (m.has(k)) throw InputError(fmt::format("{}: not allowed with packing_file (the packing sets the particles)", m.at(k)));
      }
      if (s.shape != "sphere") throw InputError(fmt::format("{}: a packing file holds spheres; shape must be sphere", m.at("shape")));
    } else {
      for (const char* k : {"packing_jitter_mps", "packing_settle"}) {
        if (m.has(k)) throw InputError(fmt::format("{}: allowed only with packing_file", m.at(k)));
      }
      if (auto c = m.number("count")) {
        s.count = static_cast<std::size_t>(check_whole(*c, 1, std::nullopt, m.at("count")));
      }
      if (auto kg = m.number("mass_kg")) s.mass_kg = check_positive(*kg, m.at("mass_kg"), "kg");
      if (s.count.has_value() == s.mass_kg.has_value()) {
        throw InputError(fmt::format("{}: give either count or mass_kg, not {}", m.here(), s.count ? "both" : "neither"));
      }
      std::string where;
      s.size = read_size(m.required_sub("size"), where);
      if (s.shape != "sphere" && s.size.kind != engine::SizeDistribution::Kind::monodisperse) {
        throw InputError(fmt::format("{}: clumps ({}) need a monodisperse size (the diameter of their spheres)", where, s.shape));
      }
    }
    m.finish();
  }
  {
    TableReader c = top.sub("contact");
    if (!c.present()) throw InputError(fmt::format("{}: missing required table [contact] (at least [contact.particle])", origin));
    if (!c.has("particle")) throw InputError(fmt::format("{}: missing required table [contact.particle]", c.here()));
    s.particle_laws = read_group(c, "particle", nullptr);
    if (s.particle_laws.normal.name.empty() || s.particle_laws.damping.name.empty() || s.particle_laws.tangential.name.empty()) {
      throw InputError(fmt::format("{}: [contact.particle] needs normal, damping and tangential laws", c.here()));
    }
    const ContactModelSpec walls = read_group(c, "walls", &s.particle_laws);
    s.base_laws = read_group(c, "base", &walls);
    s.side_laws = read_group(c, "side_walls", &walls);
    s.back_laws = read_group(c, "back_wall", &walls);
    s.gate_laws = read_group(c, "gate", &walls);
    s.barrier_laws = read_group(c, "barrier", &walls);
    s.wall_youngs_modulus_Pa = c.non_negative("wall_youngs_modulus_Pa", 0.0, "Pa");
    if (auto nu = c.number("wall_poisson_ratio")) s.wall_poisson_ratio = check_in_range(*nu, -1.0, 0.5, c.at("wall_poisson_ratio"), "", false);
    c.finish();
  }
  for (auto& t : top.tables("body_force")) {
    LawChoice lc;
    std::vector<std::string> names;
    for (const auto& b : engine::LawRegistry::builtin().body_forces()) names.push_back(b.name);
    lc.name = t.choice("law", names, "");
    if (lc.name.empty()) throw InputError(fmt::format("{}: missing required key law (one of: {})", t.here(), fmt::join(names, ", ")));
    const auto& entry = engine::LawRegistry::builtin().find_body_force(lc.name);
    for (const auto& p : entry.params) {
      if (auto v = t.number(p.name)) lc.params[p.name] = *v;
    }
    t.finish();
    engine::check_params(fmt::format("{}: body force '{}'", t.here(), lc.name), entry.params, lc.params);
    s.body_forces.push_back(lc);
  }
  {
    TableReader o = top.sub("output");
    if (auto hz = o.number("load_cell_rate_Hz")) s.load_cell_rate_Hz = check_in_range(*hz, 100.0, 4800.0, o.at("load_cell_rate_Hz"), "Hz");
    s.probe_interval_s = o.positive("probe_interval_s", 0.01, "s");
    s.snapshot_interval_s = o.non_negative("snapshot_interval_s", 0.0, "s");
    s.late_window_s = o.positive("late_window_s", 0.3, "s");
    s.deposit_window_m = o.positive("deposit_window_m", 0.02, "m");
    if (auto a = o.number("arrival_threshold_N")) s.arrival_threshold_N = check_positive(*a, o.at("arrival_threshold_N"), "N");
    o.finish();
  }
  for (auto& t : top.tables("probe")) {
    ScenarioProbe p;
    p.name = t.string("name").value_or(fmt::format("probe{}", s.probes.size() + 1));
    p.x_min_m = t.required_number("x_min_m", "upstream end of the probe window");
    p.x_max_m = t.required_number("x_max_m", "downstream end of the probe window");
    if (!(p.x_max_m > p.x_min_m)) throw InputError(fmt::format("{} {}: must exceed x_min_m = {}", t.at("x_max_m"), p.x_max_m, p.x_min_m));
    // A window off the flume would record nothing, and every feature read from it would be empty.
    if (!(p.x_min_m >= 0.0 && p.x_min_m < s.length_m)) {
      throw InputError(fmt::format("{} {}: allowed: 0 <= x_min_m < flume.length_m = {} m (the window on the flume)", t.at("x_min_m"), p.x_min_m, s.length_m));
    }
    if (!(p.x_max_m <= s.length_m)) {
      throw InputError(fmt::format("{} {}: allowed: x_max_m <= flume.length_m = {} m (the window on the flume)", t.at("x_max_m"), p.x_max_m, s.length_m));
    }
    t.finish();
    s.probes.push_back(p);
  }
  top.finish();
  if (s.fill_margin_m * 2 >= std::min(s.width_m, s.gate_x_m)) {
    throw InputError(fmt::format("{}: reservoir.fill_margin_m = {} leaves no room in a {} m × {} m reservoir", origin,
                                 s.fill_margin_m, s.gate_x_m, s.width_m));
  }
  return s;
}

std::vector<std::string> embedded_scenario_names() { return embedded_names("scenarios", ".toml"); }

Scenario load_scenario(std::string_view name_or_path) {
  const auto in = read_embedded_or_file(name_or_path, "scenarios", ".toml", "SCENARIO", "scenario");
  return parse_scenario(in.text, in.origin, in.base_dir);
}

}  // namespace rampart::data
