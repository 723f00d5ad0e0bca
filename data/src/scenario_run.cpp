#include <rampart/data/scenario_run.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include <rampart/engine/error.h>

namespace rampart::data {

using engine::Vec3;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void measure_deposit(const Scenario& sc, const engine::Simulation& sim, design::RunRecord& rec) {
  const FlumeGeometry geo = flume_geometry(sc);
  const Vec3 foot = geo.to_world(sc.barrier.x_m, 0.0, 0.0);
  const Vec3 t = geo.tangent_at(sc.barrier.x_m - 1e-9), n = geo.normal_at(sc.barrier.x_m - 1e-9);
  const auto& p = sim.particles();
  double h = 0.0, m_ret = 0.0, m_window = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 d = Vec3{p.x[i], p.y[i], p.z[i]} - foot;
    const double s_local = dot(d, t);
    if (s_local >= 0.0) continue;
    m_ret += sim.mass_share_kg(i);
    if (s_local >= -sc.deposit_window_m) {
      h = std::max(h, dot(d, n) + p.r[i]);
      m_window += sim.mass_share_kg(i);
    }
  }
  rec.h_deposit_m = h;
  rec.m_retained_kg = m_ret;
  if (h > 0.0) rec.deposit_bulk_density_kg_per_m3 = m_window / (sc.deposit_window_m * sc.width_m * h);
}

namespace {

// A deposit at rest records nothing new, and its steps are the dearest of a run (every grain in
// contact: flume-A's last 0.6 s, at rest, took a third of its wall time). The run is at rest when,
// after the flow has moved (kinetic energy above 100 times the settling threshold after the gate
// opened, so the settled bed at the gate's opening is not rest), the kinetic energy, translational
// and rotational, stays below rest_energy_factor times the settling threshold at rest_checks
// settling checks in a row, and the barrier's force along the flume agrees between the two halves
// of that window to steady_fraction of its value (flume-A at rest: the force's 1 ms samples
// scatter by 0.013 %; its seeds' late force by 2 %). Why ten times the threshold and not the
// threshold itself (SCENARIO.md §5.2's criterion of a settled bed): on flume-A, four of six runs
// (seeds 3 and 6, basal friction 0.25, sjkr cohesion 25 000 J/m³) never got below 1e-6 J in their
// 2.5 s — a few grains rocking on the deposit's surface — and ran to the end; below 1e-5 J the
// six rest at 1.69–2.45 s and the held late force is within 0.024 % of the runs' to the end
// (docs/scenarios.md).
class RestWatch {
 public:
  static constexpr int rest_checks = 5;
  static constexpr double rest_energy_factor = 10.0;
  static constexpr double moved_energy_factor = 100.0;
  static constexpr double steady_fraction = 1e-3;
  static constexpr double steady_floor_N = 1e-6;  // a barrier the flow never loaded is steady at 0

  RestWatch(const Scenario& sc, const engine::Simulation& sim, Vec3 t_barrier)
      : sim_(sim), barrier_(sim.wall("barrier")), t_barrier_(t_barrier), threshold_J_(sc.settle.kinetic_energy_J),
        check_s_(sc.settle.check_interval_s), gate_open_s_(sc.gate_open_s) {}

  double window_s() const { return rest_checks * check_s_; }
  double energy_J() const { return rest_energy_factor * threshold_J_; }

  // Called after each slice of the flow; checks at every settling interval.
  bool at_rest() {
    if (sim_.time_s() + 1e-9 < next_check_s_) return false;
    next_check_s_ = sim_.time_s() + check_s_;
    const double e = sim_.kinetic_energy_J() + sim_.rotational_energy_J();
    moved_ = moved_ || (e > moved_energy_factor * threshold_J_ && sim_.time_s() > gate_open_s_);
    quiet_checks_ = moved_ && e < energy_J() ? quiet_checks_ + 1 : 0;
    return quiet_checks_ >= rest_checks && force_steady();
  }

 private:
  bool force_steady() const {
    const auto& w = sim_.wall_samples(barrier_);
    const double t_from = sim_.time_s() - window_s(), t_mid = sim_.time_s() - 0.5 * window_s();
    double sum[2] = {0.0, 0.0};
    int n[2] = {0, 0};
    for (auto it = w.rbegin(); it != w.rend() && it->t_s > t_from; ++it) {
      const int half = it->t_s > t_mid ? 1 : 0;
      sum[half] += dot(it->force, t_barrier_);
      ++n[half];
    }
    if (n[0] == 0 || n[1] == 0) return false;
    const double a = sum[0] / n[0], b = sum[1] / n[1];
    return std::abs(a - b) <= steady_fraction * std::max(std::abs(a), std::abs(b)) + steady_floor_N;
  }

  const engine::Simulation& sim_;
  engine::WallId barrier_;
  Vec3 t_barrier_;
  double threshold_J_, check_s_, gate_open_s_;
  double next_check_s_ = 0.0;
  bool moved_ = false;
  int quiet_checks_ = 0;
};

// Holds the records of a run stopped at rest to the scenario's duration: each load cell at its mean
// over the rest window, each probe at its last sample, at their own intervals.
void hold_at_rest(const Scenario& sc, double window_s, design::RunRecord& rec) {
  const double t_stop = sc.duration_s + 1e-9;
  const auto extend_times = [&](std::vector<double>& t, double every_s) {
    const std::size_t n0 = t.size();
    const double t_last = t.back();
    for (int k = 1; t_last + k * every_s <= t_stop; ++k) t.push_back(std::round((t_last + k * every_s) * 1e9) / 1e9);
    return t.size() - n0;
  };
  auto& f = rec.force;
  if (f.t_s.size() >= 2) {
    const double every_s = f.t_s.back() - f.t_s[f.t_s.size() - 2];
    std::size_t from = f.t_s.size();
    while (from > 0 && f.t_s[from - 1] > f.t_s.back() - window_s) --from;
    const std::size_t added = extend_times(f.t_s, every_s);
    const auto hold = [&](std::vector<double>& v) {
      double mean = 0.0;
      for (std::size_t i = from; i < v.size(); ++i) mean += v[i] / static_cast<double>(v.size() - from);
      v.insert(v.end(), added, mean);
    };
    for (auto& c : f.cell_N) hold(c);
    hold(f.total_N);
  }
  for (auto& p : rec.probes) {
    if (p.t_s.size() < 2) continue;
    const std::size_t added = extend_times(p.t_s, p.t_s.back() - p.t_s[p.t_s.size() - 2]);
    for (auto* v : {&p.v_mps, &p.h_flow_m, &p.n_particles, &p.mass_kg}) v->insert(v->end(), added, v->back());
  }
}

}  // namespace

std::optional<std::string> time_step_warning(double dt_s, double dt_recommended_s) {
  // A relative margin for the rounding of a step written with few digits.
  if (!(dt_s > dt_recommended_s * (1.0 + 1e-6))) return std::nullopt;
  return fmt::format("time step {:.3g} s is {:.3g} times the engine's automatic step of {:.3g} s for this scenario (from its "
                     "stiffest contact and [run] time_step_safety, docs/engine.md): contacts are resolved by fewer steps than the "
                     "engine asks for, and an impact may lose accuracy or go unstable; set [run] time_step_s = 0 (automatic) or at "
                     "most {:.3g} s",
                     dt_s, dt_s / dt_recommended_s, dt_recommended_s, dt_recommended_s);
}

RunResult run_scenario_rerunning_unstable(const Scenario& scenario, std::uint64_t seed, int threads, const RunControl& control,
                                          int max_reruns, const std::function<void(const Instability&)>& on_rerun) {
  std::optional<Scenario> smaller;  // the scenario at the suggested step, once it was needed
  for (int attempt = 0;; ++attempt) {
    try {
      return run_scenario(smaller ? *smaller : scenario, seed, threads, control);
    } catch (const Instability& e) {
      if (attempt >= max_reruns) throw;
      if (on_rerun) on_rerun(e);
      if (!smaller) smaller = scenario;
      smaller->time_step_s = e.suggested_time_step_s;
    }
  }
}

RunResult run_scenario(const Scenario& sc, std::uint64_t seed, int threads, const RunControl& control) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto sim = engine::Simulation::create(build_simulation_spec(sc, seed, threads));
  RunResult out;
  out.seed = seed;
  out.threads = sim.threads();
  out.dt_s = sim.time_step_s();
  out.dt_recommended_s = sim.recommended_time_step_s();
  const auto stopped = [&] { return control.stop && control.stop->load(); };
  double last_progress = -1e9;
  const auto report = [&](std::string_view phase, double t, double t_end) {
    if (!control.progress) return;
    const double w = seconds_since(wall0);
    if (w - last_progress < control.progress_interval_wall_s) return;
    last_progress = w;
    control.progress(phase, t, t_end, sim.particles().size(), w);
  };

  bool settled = true;
  if (sc.settles_first()) {
    report("settling", 0.0, sc.settle.max_time_s);
    try {
      out.settle_time_s = sim.settle([&](double t) {
        report("settling", t, sc.settle.max_time_s);
        return !stopped();
      });
    } catch (const SettlingTimeout& e) {
      // The engine names the cause; the keys that set the limits are the scenario's.
      throw SettlingTimeout(fmt::format("{}: {}; allowed: a longer [run] settle_max_time_s (now {} s) or a higher "
                                        "settle_kinetic_energy_J (now {:.3g} J)",
                                        sc.origin, e.what(), sc.settle.max_time_s, sc.settle.kinetic_energy_J));
    }
    settled = !stopped();
    out.settle_steps = static_cast<std::uint64_t>(std::llround(out.settle_time_s / out.dt_s));
  }
  const FlumeGeometry geo = flume_geometry(sc);
  const Vec3 t_barrier = geo.tangent_at(sc.barrier.x_m - 1e-9);
  out.record.slope_deg = sc.slope_deg ? *sc.slope_deg : std::asin(-t_barrier.z) * 180.0 / std::numbers::pi;
  out.record.g_mps2 = sc.g_mps2;
  out.record.barrier_width_m = sc.barrier.width_m;
  out.n_particles = sim.particles().size();
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    out.total_mass_kg += sim.mass_share_kg(i);
    out.d_mean_m += 2.0 * sim.particles().r[i] / static_cast<double>(sim.particles().size());
  }

  std::size_t snapshot_index = 0;
  double next_snapshot = 0.0;
  const auto maybe_snapshot = [&] {
    if (!control.snapshot || !(sc.snapshot_interval_s > 0)) return;
    while (sim.time_s() + 0.5 * out.dt_s >= next_snapshot) {
      control.snapshot(sim, snapshot_index++);
      next_snapshot += sc.snapshot_interval_s;
    }
  };
  if (!settled) out.partial = true;
  if (settled) maybe_snapshot();
  // Advance in slices of one probe interval: small enough to stop promptly, large enough to cost nothing.
  const double slice = std::min(sc.probe_interval_s, sc.snapshot_interval_s > 0 ? sc.snapshot_interval_s : 1e9);
  RestWatch rest(sc, sim, t_barrier);
  while (settled && sim.time_s() < sc.duration_s - 0.5 * out.dt_s) {
    if (stopped()) {
      out.partial = true;
      break;
    }
    sim.advance_to(std::min(sc.duration_s, sim.time_s() + slice));
    maybe_snapshot();
    report("flow", sim.time_s(), sc.duration_s);
    if (sc.stop_at_rest && rest.at_rest()) {
      out.rest_from_s = sim.time_s();
      out.rest_window_s = rest.window_s();
      out.rest_energy_J = rest.energy_J();
      break;
    }
  }
  out.t_end_s = sim.time_s();
  out.flow_steps = sim.steps();
  out.n_deleted = sim.deleted_particles();

  // Load cells: the force component along the flume at the barrier (downstream +).
  const auto& samples = sim.wall_samples(sim.wall("barrier"));
  const bool wall = sc.barrier.kind == ScenarioBarrier::Kind::wall;
  const int cells = wall ? sc.barrier.load_cells : 1;
  const int engine_cells = wall ? sc.barrier.engine_cells() : 1;
  auto& f = out.record.force;
  f.cell_N.assign(cells, {});
  for (int c = 0; c < cells; ++c) {
    const auto& cb = sc.barrier.cell_bounds_m;
    f.cell_height_m.push_back(cb.empty() ? (c + 0.5) * sc.barrier.height_m / cells : 0.5 * (cb[c] + cb[c + 1]));
  }
  std::vector<double> cell_force(cells);
  for (const auto& w : samples) {
    f.t_s.push_back(std::round(w.t_s * 1e9) / 1e9);  // the clock sums dt: drop its round-off
    std::fill(cell_force.begin(), cell_force.end(), 0.0);
    for (int e = 0; e < engine_cells; ++e) cell_force[wall ? sc.barrier.cell_of_engine_cell(e) : 0] += dot(w.cell_force[e], t_barrier);
    double total = 0.0;
    for (int c = 0; c < cells; ++c) {
      f.cell_N[c].push_back(cell_force[c]);
      total += cell_force[c];
    }
    f.total_N.push_back(total);
  }
  for (std::size_t k = 0; k < sc.probes.size(); ++k) {
    design::ProbeRecord pr;
    pr.name = sc.probes[k].name;
    pr.length_m = sc.probes[k].x_max_m - sc.probes[k].x_min_m;
    const double s_mid = 0.5 * (sc.probes[k].x_min_m + sc.probes[k].x_max_m);
    const Vec3 base = geo.to_world(s_mid, 0.0, 0.0), tp = geo.tangent_at(s_mid), np = geo.normal_at(s_mid);
    for (const auto& ps : sim.probe_samples(sim.probe(sc.probes[k].name))) {
      pr.t_s.push_back(std::round(ps.t_s * 1e9) / 1e9);
      pr.n_particles.push_back(static_cast<double>(ps.n_particles));
      pr.v_mps.push_back(ps.n_particles ? dot(ps.v_mean, tp) : 0.0);
      // Flow height normal to the base (for one slope the frame is the base's own: z + r).
      pr.h_flow_m.push_back(ps.n_particles ? (ps.h_max_m - base.z) * np.z : 0.0);
      pr.mass_kg.push_back(ps.mass_kg);
    }
    out.record.probes.push_back(std::move(pr));
  }
  if (out.rest_from_s) hold_at_rest(sc, out.rest_window_s, out.record);
  measure_deposit(sc, sim, out.record);
  out.wall_s = seconds_since(wall0);
  return out;
}

design::SummaryOptions summary_options(const Scenario& sc) {
  design::SummaryOptions o;
  o.late_window_s = sc.late_window_s;
  o.arrival_threshold_N = sc.arrival_threshold_N;
  return o;
}

}  // namespace rampart::data
