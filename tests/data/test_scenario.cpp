#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <sstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <rampart/data/scenario.h>
#include <rampart/data/scenario_run.h>
#include <rampart/engine/error.h>

#include "../cases.h"

using namespace rampart;

namespace {

std::string tiny_text() { return tests::tiny_scenario_text(); }

// The tiny scenario with one line replaced (or appended when `from` is empty).
std::string edited(const std::string& from, const std::string& to) {
  std::string t = tiny_text();
  if (from.empty()) return t + to + "\n";
  const auto at = t.find(from);
  REQUIRE(at != std::string::npos);
  return t.replace(at, from.size(), to);
}

doctest::String error_of(const std::string& text) {
  try {
    data::parse_scenario(text, "s.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("every embedded scenario loads and names its source") {
  const auto names = data::embedded_scenario_names();
  CHECK(names.size() >= 2);
  for (const auto& n : names) {
    CAPTURE(n);
    const auto s = data::load_scenario(n);
    CHECK(s.name == n);
    CHECK_FALSE(s.source.empty());
  }
}

TEST_CASE("flume-a builds the set-up of SCENARIO.md") {
  const auto s = data::load_scenario("flume-a");
  const auto spec = data::build_simulation_spec(s, 1, 1);
  CHECK(spec.radii.size() == 8000);
  CHECK(spec.gravity_mps2.x == doctest::Approx(4.905));
  CHECK(spec.gravity_mps2.z == doctest::Approx(-8.49571).epsilon(1e-6));
  CHECK(spec.time_step_s == 4e-5);
  CHECK(spec.wall_sample_interval_s == doctest::Approx(0.001));
  std::string names;
  for (const auto& w : spec.walls) names += w.name + " ";
  CHECK(names == "base side-0 side-1 back gate barrier ");
  const auto& barrier = spec.walls.back();
  CHECK(barrier.load_cells == 4);
  CHECK(barrier.point.x == doctest::Approx(1.30));
  CHECK(barrier.edge_v.z == doctest::Approx(0.20));
  CHECK(barrier.laws.tangential.name == "none");
  CHECK(spec.walls[0].laws.tangential.name == "mindlin");
  CHECK(spec.walls[0].laws.tangential.params.at("friction") == 0.4);
  CHECK(spec.walls[1].laws.tangential.name == "none");
  CHECK(spec.domain_max.x == doctest::Approx(1.35));
  for (std::size_t i = 0; i < spec.positions.size(); ++i) {
    const auto& p = spec.positions[i];
    const double r = spec.radii[i];
    REQUIRE((p.x - r >= 0.001 - 1e-12 && p.x + r <= 0.299 + 1e-12 && p.y - r >= 0.001 - 1e-12 &&
             p.y + r <= 0.079 + 1e-12 && p.z - r >= 0.001 - 1e-12 && p.z + r <= 0.135 + 1e-12));
  }
  // The same seed gives the same packing; another seed another.
  const auto again = data::build_simulation_spec(s, 1, 1);
  const auto other = data::build_simulation_spec(s, 2, 1);
  CHECK(again.positions[17].x == spec.positions[17].x);
  CHECK(other.positions[17].x != spec.positions[17].x);
}

TEST_CASE("flume-a-peer-packing starts from the peer's particles; seeds other than 1 perturb them slightly") {
  const auto s = data::load_scenario("flume-a-peer-packing");
  const auto one = data::build_simulation_spec(s, 1, 1);
  const auto two = data::build_simulation_spec(s, 2, 1);
  CHECK(one.positions.size() == 8000);
  CHECK(one.radii[0] == doctest::Approx(0.0025));
  // The packing leant on the gate at t = 0: the gate holds it while it settles, then goes.
  int gates = 0;
  for (const auto& w : one.walls) gates += w.name == "gate" && w.removed_when_settled;
  CHECK(gates == 1);
  double max_dv = 0.0;
  for (std::size_t i = 0; i < one.velocities.size(); ++i) {
    max_dv = std::max(max_dv, std::abs(two.velocities[i].x - one.velocities[i].x));
    CHECK(two.positions[i].x == one.positions[i].x);
  }
  CHECK(max_dv > 1e-7);
  CHECK(max_dv < 1e-5);
}

TEST_CASE("a packing started as read (packing_settle = false) is at t = 0: no gate") {
  auto s = data::load_scenario("flume-a-peer-packing");
  s.packing_settle = false;
  const auto spec = data::build_simulation_spec(s, 1, 1);
  for (const auto& w : spec.walls) CHECK(w.name != "gate");
}

TEST_CASE("a flume of two stretches: global gravity, an inclined rectangle per stretch, continuous base") {
  const auto s = data::load_scenario(std::string(RAMPART_SOURCE_DIR) + "/tests/data/scenarios/two-stretch.toml");
  const auto g = data::flume_geometry(s);
  const auto kink = g.to_world(0.35, 0, 0);
  CHECK(kink.x == doctest::Approx(0.35 * std::cos(37 * std::numbers::pi / 180)));
  CHECK(kink.z == doctest::Approx(-0.35 * std::sin(37 * std::numbers::pi / 180)));
  const auto just_after = g.to_world(0.35 + 1e-9, 0, 0);
  CHECK(just_after.z == doctest::Approx(kink.z).epsilon(1e-8));
  const auto spec = data::build_simulation_spec(s, 1, 1);
  CHECK(spec.gravity_mps2.x == 0.0);
  CHECK(spec.gravity_mps2.z == -9.81);
  CHECK(spec.walls[0].name == "base-1");
  CHECK(spec.walls[1].name == "base-2");
  // The barrier stands normal to the 8° stretch.
  const auto& b = spec.walls.back();
  CHECK(b.edge_v.x / b.edge_v.z == doctest::Approx(std::tan(8 * std::numbers::pi / 180)));
  // Particles start inside the first stretch's reservoir, above its base.
  for (const auto& p : spec.positions) {
    const double along = p.x * std::cos(37 * std::numbers::pi / 180) - p.z * std::sin(37 * std::numbers::pi / 180);
    const double above = p.x * std::sin(37 * std::numbers::pi / 180) + p.z * std::cos(37 * std::numbers::pi / 180);
    REQUIRE(along > 0.0);
    REQUIRE(along < 0.10);
    REQUIRE(above > 0.0);
  }
}

TEST_CASE("scenario errors name the file, the line, the key, the value and what is allowed") {
  CHECK(error_of(edited("late_window_s = 0.1", "late_window = 0.1")) ==
        doctest::Contains("s.toml:52: output.late_window: unknown key; allowed in [output]:"));
  CHECK(error_of(edited("settle_max_time_s = 2.0", "settle_max_time_s = 2.0\nstop_at_rest = 1")) ==
        doctest::Contains("s.toml:12: run.stop_at_rest: must be true or false"));
  CHECK(error_of(edited("count = 300", "count = -3")) == doctest::Contains("s.toml:34: material.count -3: allowed: a whole number >= 1"));
  CHECK(error_of(edited("count = 300", "mass_kg = 1.0\ncount = 300")) == doctest::Contains("give either count or mass_kg, not both"));
  CHECK(error_of(edited("width_m = 0.04", "")) == doctest::Contains("s.toml:16: [flume]: missing required key flume.width_m"));
  CHECK(error_of(edited("restitution = 0.5", "restitution = 1.5")) ==
        doctest::Contains("s.toml:42: [contact.particle.damping]: damping law 'restitution'"));
  CHECK(error_of(edited("restitution = 0.5", "restitution = 1.5")) == doctest::Contains("1.5"));
  CHECK(error_of(edited("law = \"hertz\"", "law = \"hertz2\"")) ==
        doctest::Contains("s.toml:41: contact.particle.normal.law \"hertz2\": unknown normal law; allowed: hertz, linear"));
  CHECK(error_of(edited("friction = 0.4 }\n\n[contact.walls]", "friction = 0.4, frictoin = 1 }\n\n[contact.walls]")) ==
        doctest::Contains("contact.particle.tangential.frictoin: unknown key"));
  CHECK(error_of(edited("load_cells = 2", "load_cells = 2.5")) == doctest::Contains("barrier.load_cells 2.5: allowed: a whole number 1..64"));
  CHECK(error_of(edited("", "[output2]\nx = 1")) == doctest::Contains("unknown key"));
  CHECK(error_of(edited("slope_deg = 30.0", "slope_deg = 95.0")) == doctest::Contains("gravity.slope_deg 95: allowed 0 <= value < 90"));
  CHECK(error_of(edited("x_m = 0.40", "x_m = 0.05")) == doctest::Contains("s.toml:26: barrier.x_m 0.05: must lie between reservoir.gate_x_m"));
  // A probe window off the flume would record nothing.
  CHECK(error_of(edited("x_min_m = 0.25\nx_max_m = 0.35", "x_min_m = 5.25\nx_max_m = 5.35")) ==
        doctest::Contains("s.toml:57: probe.x_min_m 5.25: allowed: 0 <= x_min_m < flume.length_m = 0.45 m"));
  CHECK(error_of(edited("x_max_m = 0.35", "x_max_m = 0.6")) == doctest::Contains("s.toml:58: probe.x_max_m 0.6: allowed: x_max_m <= flume.length_m"));
  CHECK(error_of(edited("distribution = \"uniform\"", "distribution = \"lognormal\"")) ==
        doctest::Contains("material.size.distribution \"lognormal\": allowed: monodisperse, uniform, grading"));
  CHECK(error_of("name = \"x\"\n[run]\nduration_s = 1\n[flume\n") == doctest::Contains("s.toml:4:"));
  CHECK(error_of(edited("count = 300\n[material.size]\ndistribution = \"uniform\"\nd_min_m = 0.0045\nd_max_m = 0.0055",
                        "packing_file = \"nope.dump\"")) == doctest::Contains("s.toml:34: material.packing_file \"nope.dump\": no such file"));
  CHECK(error_of(edited("count = 300", "count = 300\npacking_settle = true")) ==
        doctest::Contains("s.toml:35: material.packing_settle: allowed only with packing_file"));
  CHECK(error_of(edited("[reservoir]", "[reservoirs]")) == doctest::Contains("s.toml: missing required table [reservoir]"));
  CHECK(error_of(edited("[material.size]", "[material.sizes]")) == doctest::Contains("s.toml:30: [material]: missing required table [material.size]"));
  CHECK(error_of(edited("x_max_m = 0.35", "x_max_m = 0.2")) == doctest::Contains("probe.x_max_m 0.2: must exceed x_min_m = 0.25"));
  CHECK(error_of(edited("x_max_m = 0.35", "x_max_m = 0.35\nheight_m = 1")) == doctest::Contains("probe.height_m: unknown key"));
  CHECK(error_of(edited("[contact.particle]", "[[body_force]]\nlaw = \"air_drag\"\nscale = -1\n\n[contact.particle]")) ==
        doctest::Contains("[body_force]: body force 'air_drag'"));
  CHECK(error_of(edited("[output]", "[output]\nload_cell_rate_Hz = 50")) ==
        doctest::Contains("output.load_cell_rate_Hz 50: allowed 100 <= value <= 4800 Hz"));
}

TEST_CASE("a tiny scenario runs: the load cells see the deposit, the probe the flow, the record is complete") {
  const auto s = data::parse_scenario(tiny_text(), "tiny.toml");
  std::size_t snapshots = 0;
  data::RunControl control;
  control.snapshot = [&](const engine::Simulation&, std::size_t) { ++snapshots; };
  const auto run = data::run_scenario(s, 3, 1, control);
  CHECK_FALSE(run.partial);
  CHECK(run.n_particles == 300);
  CHECK(run.d_mean_m == doctest::Approx(0.005).epsilon(0.02));  // uniform 4.5–5.5 mm
  // t = 0, 0.2, … up to the run's end (the duration, or rest: the snapshots end there).
  CHECK(snapshots == 1 + static_cast<std::size_t>(std::floor(run.t_end_s / 0.2 + 1e-9)));
  const auto& f = run.record.force;
  CHECK(f.t_s.size() == 1000);
  CHECK(f.t_s.front() == doctest::Approx(0.001));
  CHECK(f.cell_N.size() == 2);
  CHECK(f.cell_height_m[1] == doctest::Approx(0.045));
  for (std::size_t i = 0; i < f.t_s.size(); ++i) REQUIRE(f.total_N[i] == doctest::Approx(f.cell_N[0][i] + f.cell_N[1][i]));
  // The retained mass rests against the barrier: its load lies between the limits of a rigid
  // block on the frictional base, m g (sin θ ∓ μ cos θ) (frictionless sides; SCENARIO.md §6).
  REQUIRE(run.record.m_retained_kg);
  const double m = *run.record.m_retained_kg;
  const double th = 30 * std::numbers::pi / 180;
  design::SummaryOptions options;
  options.late_window_s = 0.1;
  const auto summary = design::summarize(run.record, options);
  CHECK(summary.F_late_N < m * 9.81 * (std::sin(th) + 0.4 * std::cos(th)));
  CHECK(summary.F_late_N > m * 9.81 * (std::sin(th) - 0.4 * std::cos(th)));
  CHECK(summary.t_arrival_s.has_value());
  REQUIRE(summary.v_probe_mps.has_value());
  CHECK(*summary.v_probe_mps > 0.3);
  CHECK(*summary.h_flow_m > 0.004);
  // Bit-identical on a second run with the same seed and on 2 threads.
  const auto again = data::run_scenario(s, 3, 2);
  CHECK(again.record.force.total_N == f.total_N);
}

TEST_CASE("a run whose deposit comes to rest stops there and holds its records: the run to the end agrees") {
  const auto tiny = data::parse_scenario(tiny_text(), "tiny.toml");
  const auto held = data::run_scenario(tiny, 3, 1);
  const auto full = data::run_scenario(data::parse_scenario(edited("settle_max_time_s = 2.0", "settle_max_time_s = 2.0\nstop_at_rest = false"),
                                                            "tiny.toml"),
                                       3, 1);
  REQUIRE(held.rest_from_s.has_value());
  CHECK_FALSE(full.rest_from_s.has_value());
  CHECK_FALSE(held.partial);
  CHECK(*held.rest_from_s < 1.0 - 0.05);
  CHECK(held.t_end_s == doctest::Approx(*held.rest_from_s));
  // Rest is judged at ten times the settling threshold (docs/scenarios.md), over five checks.
  CHECK(held.rest_energy_J == doctest::Approx(10.0 * tiny.settle.kinetic_energy_J));
  CHECK(held.rest_window_s == doctest::Approx(5.0 * tiny.settle.check_interval_s));
  CHECK(held.flow_steps < full.flow_steps);
  const auto& h = held.record.force;
  const auto& f = full.record.force;
  REQUIRE(h.t_s.size() == f.t_s.size());
  CHECK(h.t_s.back() == doctest::Approx(1.0));
  // Identical up to rest, constant after it, and the late load the same to 0.1 %.
  std::size_t at_rest = 0;
  while (h.t_s[at_rest] < *held.rest_from_s - 1e-9) ++at_rest;
  for (std::size_t i = 0; i < at_rest; ++i) REQUIRE(h.total_N[i] == f.total_N[i]);
  for (std::size_t i = at_rest + 2; i < h.t_s.size(); ++i) REQUIRE(h.total_N[i] == h.total_N[at_rest + 1]);
  design::SummaryOptions options;
  options.late_window_s = 0.1;
  const auto sh = design::summarize(held.record, options), sf = design::summarize(full.record, options);
  CHECK(sh.F_late_N == doctest::Approx(sf.F_late_N).epsilon(1e-3));
  CHECK(*held.record.h_deposit_m == doctest::Approx(*full.record.h_deposit_m).epsilon(1e-3));
  CHECK(*held.record.m_retained_kg == *full.record.m_retained_kg);
  for (std::size_t k = 0; k < held.record.probes.size(); ++k) {
    CHECK(held.record.probes[k].t_s.size() == full.record.probes[k].t_s.size());
    CHECK(held.record.probes[k].h_flow_m.size() == held.record.probes[k].t_s.size());
  }
}

TEST_CASE("an interrupted run stops at the next slice and says partial") {
  const auto s = data::parse_scenario(tiny_text(), "tiny.toml");
  std::atomic<bool> stop{false};
  data::RunControl control;
  control.stop = &stop;
  control.progress_interval_wall_s = 0.0;
  control.progress = [&](std::string_view phase, double t, double, std::size_t, double) {
    if (phase == "flow" && t >= 0.1) stop = true;
  };
  const auto run = data::run_scenario(s, 3, 1, control);
  CHECK(run.partial);
  // Stopped within one probe interval (0.01 s) of the request.
  CHECK(run.t_end_s >= 0.1 - 1e-9);
  CHECK(run.t_end_s <= 0.12 + 1e-9);
  CHECK(run.record.force.t_s.size() == static_cast<std::size_t>(std::llround(run.t_end_s / 0.001)));
}

TEST_CASE("a varied scenario that goes unstable is run again at the suggested time step; the user's stops") {
  // The tiny flume at ten times its time step: an overlap passes 0.4 R within 0.06 s.
  const auto s = data::parse_scenario(edited("time_step_s = 4.0e-5", "time_step_s = 4.0e-4"), "tiny.toml");
  std::vector<std::pair<double, double>> reruns;
  const auto note = [&](const Instability& e) { reruns.emplace_back(e.time_step_s, e.suggested_time_step_s); };
  try {
    data::run_scenario_rerunning_unstable(s, 3, 1, {}, 0, note);
    FAIL("expected the run to stop");
  } catch (const Instability& e) {
    CHECK(e.time_step_s == doctest::Approx(4e-4));
    CHECK(e.suggested_time_step_s < 2e-4);
    CHECK(std::string(e.what()).find("suggested time step") != std::string::npos);
  }
  CHECK(reruns.empty());
  const auto run = data::run_scenario_rerunning_unstable(s, 3, 1, {}, 2, note);
  REQUIRE(reruns.size() == 1);
  CHECK(reruns[0].first == doctest::Approx(4e-4));
  CHECK(run.dt_s == doctest::Approx(reruns[0].second));
  CHECK_FALSE(run.partial);
  CHECK(run.record.m_retained_kg.has_value());
}

TEST_CASE("an explicit time step longer than the engine's automatic one is warned about, with the ratio and the limit") {
  CHECK_FALSE(data::time_step_warning(4.0e-5, 4.13e-5).has_value());
  CHECK_FALSE(data::time_step_warning(4.13e-5, 4.13e-5).has_value());
  const auto w = data::time_step_warning(2.0e-4, 4.13e-5);
  REQUIRE(w.has_value());
  CHECK(w->find("time step 0.0002 s is 4.84 times the engine's automatic step of 4.13e-05 s") != std::string::npos);
  CHECK(w->find("time_step_s = 0 (automatic) or at most 4.13e-05 s") != std::string::npos);
}

TEST_CASE("every embedded scenario builds and steps: particles inserted, no overlap, a finite time step") {
  for (const auto& name : data::embedded_scenario_names()) {
    CAPTURE(name);
    const auto s = data::load_scenario(name);
    auto sim = engine::Simulation::create(data::build_simulation_spec(s, 1, 0));
    CHECK(sim.particles().size() > 1000);
    CHECK(sim.time_step_s() > 1e-7);
    CHECK(sim.time_step_s() < 1e-3);
    // An embedded scenario's explicit step (flume-a: the peer's) is within the engine's own.
    CHECK_FALSE(data::time_step_warning(sim.time_step_s(), sim.recommended_time_step_s()).has_value());
    sim.step(5);
    // Inserted particles start apart; a settled packing keeps its own small overlaps.
    CHECK(sim.last_step().max_overlap_fraction < (s.packing_file.empty() ? 0.01 : 0.1));
    if (s.mass_kg) {
      double m = 0.0;
      for (std::size_t i = 0; i < sim.particles().size(); ++i) m += sim.mass_share_kg(i);
      CHECK(m == doctest::Approx(*s.mass_kg).epsilon(0.02));
    }
  }
}

TEST_CASE("jiang-towhata: Wu et al.'s clump 4 at the grain density, and sums over spheres count each clump's mass once") {
  const auto s = data::load_scenario("jiang-towhata-L34-H15-a45");
  auto sim = engine::Simulation::create(data::build_simulation_spec(s, 1, 1));
  CHECK(sim.particles().size() == 4 * 1861);
  double m = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) m += sim.mass_share_kg(i);
  // Wu et al. 2016: V4 = 14.7668 R³ with R = 6.6 mm, grain unit weight 26.5 kN/m³.
  const double R = 0.0066;
  CHECK(m == doctest::Approx(1861 * 2701.0 * 14.7668 * R * R * R).epsilon(0.005));
  // The barrier's six segments: five of 50 mm and one of 100 mm, from seven engine cells.
  CHECK(s.barrier.load_cells == 6);
  CHECK(s.barrier.engine_cells() == 7);
  CHECK(s.barrier.cell_of_engine_cell(5) == 5);
  CHECK(s.barrier.cell_of_engine_cell(6) == 5);
  CHECK(s.barrier.cell_of_engine_cell(4) == 4);
}

TEST_CASE("a release given by mass weighs exactly that mass, also when its diameters are drawn from a range") {
  // 300 grains of the tiny scenario's size range weigh about 0.0437 kg; ask for 0.05 kg.
  auto s = data::parse_scenario(edited("count = 300", "mass_kg = 0.05"), "s.toml");
  REQUIRE(s.size.kind == engine::SizeDistribution::Kind::uniform);
  for (std::uint64_t seed : {1, 2, 3}) {
    CAPTURE(seed);
    const auto spec = data::build_simulation_spec(s, seed, 1);
    double m = 0.0;
    for (double r : spec.radii) m += s.material.density_kg_per_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    CHECK(m == doctest::Approx(0.05).epsilon(1e-12));
    // The scale is small: the grains stay within a hair of the stated range.
    for (double r : spec.radii) {
      CHECK(2.0 * r >= s.size.d_min_m * (1.0 - 0.01));
      CHECK(2.0 * r <= s.size.d_max_m * (1.0 + 0.01));
    }
  }
}
