// Engine throughput: particle-steps per second and wall time for (a) a settled bed of 10 000
// spheres, (b) the flume-A flow of SCENARIO.md (62 500 steps of 8000 spheres from the peer's
// settled packing), each on 1 and 2 threads; (c) the cost per particle-step from 2 000 to
// 200 000 particles; (d) clumps: the Jiang–Towhata gravel's four-sphere clumps falling into the
// reservoir; and the peak memory per particle. A benchmark, not a test.
//
//   bench_engine [all|bed|flume|clumps|scaling] [--flume-steps N] [--threads N] [--skin M]
//   (--threads N: only that thread count; --skin M: the neighbour skin of the bed and the flume, m)
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <rampart/engine/generation.h>
#include <rampart/engine/simulation.h>

#include <rampart/data/scenario.h>

using namespace rampart;
using namespace rampart::engine;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Resident set now (MiB), from /proc/self/statm (pages).
double current_rss_mib() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0.0;
  unsigned long size = 0, resident = 0;
  const int got = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  return got == 2 ? static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0 : 0.0;
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

ContactModelSpec flume_laws(double mu) {
  ContactModelSpec m;
  m.damping = {"restitution", {{"restitution", 0.5}}};
  m.tangential = {"mindlin", {{"friction", mu}}};
  return m;
}

// A bed of n spheres (d = 5 mm, flume-A material) poured into a box and let fall for 0.25 s.
// skin_m = 0 uses the engine's default skin (0.3 × the largest radius).
Simulation poured_bed(std::size_t n, int threads, double skin_m = 0.0015) {
  // The spec dies with the lambda, as `rampart simulate`'s does: the initial packing is not
  // held beside the engine's own copy while it runs (peak memory is the engine's).
  auto sim = [&] {
  SimulationSpec s;
  s.material = {2500.0, 5.0e6, 0.3};
  s.particle_laws = flume_laws(0.4);
  const double side = std::cbrt(static_cast<double>(n) * 6.5e-8 / 0.25 / 2.0);  // box twice as long as wide
  s.radii.assign(n, 0.0025);
  s.positions = insert_random({0, 0, 0}, {2 * side, side, side}, s.radii, 1);
  const auto plane = [&](const char* name, Vec3 p, Vec3 nrm) {
    WallSpec w;
    w.name = name;
    w.point = p;
    w.normal = nrm;
    w.laws = flume_laws(0.4);
    return w;
  };
  s.walls = {plane("base", {0, 0, 0}, {0, 0, 1}), plane("x0", {0, 0, 0}, {1, 0, 0}), plane("x1", {2 * side, 0, 0}, {-1, 0, 0}),
             plane("y0", {0, 0, 0}, {0, 1, 0}), plane("y1", {0, side, 0}, {0, -1, 0})};
  s.time_step_s = 4e-5;
  s.neighbor_skin_m = skin_m;
  s.threads = threads;
  return Simulation::create(s);
  }();
  sim.advance_to(0.25);
  return sim;
}

// The sum of the positions (x + z) tells two builds' trajectories apart to the last bit.
double position_checksum(const Simulation& sim) {
  double sum = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) sum += sim.particles().x[i] + sim.particles().z[i];
  return sum;
}

void report(const char* name, int threads, std::size_t particles, std::uint64_t steps, double wall_s) {
  const double rate = static_cast<double>(particles) * static_cast<double>(steps) / wall_s;
  std::printf("%-28s threads=%d particles=%zu steps=%llu wall_s=%.2f Mparticle_steps_per_s=%.2f ns_per_particle_step=%.1f\n",
              name, threads, particles, static_cast<unsigned long long>(steps), wall_s, rate / 1e6, 1e9 / rate);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string what = "all";
  std::uint64_t flume_steps = 62500;
  std::vector<int> thread_counts{1, 2};
  double skin_m = 0.0015;  // flume-A's (SCENARIO.md §7)
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--flume-steps") && i + 1 < argc) {
      flume_steps = std::stoull(argv[++i]);
    } else if (!std::strcmp(argv[i], "--skin") && i + 1 < argc) {
      skin_m = std::stod(argv[++i]);
    } else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
      thread_counts = {std::stoi(argv[++i])};
    } else {
      what = argv[i];
    }
  }
  if (what == "all" || what == "bed") {
    for (int threads : thread_counts) {
      auto sim = poured_bed(10000, threads, skin_m);
      const auto t0 = std::chrono::steady_clock::now();
      sim.step(2500);
      report("settled-bed-10k", threads, sim.particles().size(), 2500, seconds_since(t0));
    }
  }
  if (what == "all" || what == "flume") {
    for (int threads : thread_counts) {
      // The embedded scenario flume-a-peer-packing: SCENARIO.md from the peer's settled packing,
      // stepped from the recorded state without settling, as the LIGGGHTS bench deck runs it.
      auto sc = data::load_scenario("flume-a-peer-packing");
      sc.packing_settle = false;
      auto spec = data::build_simulation_spec(sc, 1, threads);
      spec.neighbor_skin_m = skin_m;
      auto sim = Simulation::create(spec);
      const auto t0 = std::chrono::steady_clock::now();
      sim.step(flume_steps);
      const double wall = seconds_since(t0);
      report("flume-a", threads, 8000, flume_steps, wall);
      const auto& f = sim.wall_samples(sim.wall("barrier"));
      double peak = 0;
      for (const auto& s : f) peak = std::max(peak, s.force.x);
      std::printf("  flume-a check: barrier samples=%zu peak_Fx_N=%.3f final_Fx_N=%.3f particles_left=%zu sum_xz_m=%.17g "
                  "neighbour_rebuilds=%llu pair_slots=%zu pair_contacts=%zu\n",
                  f.size(), peak, f.empty() ? 0.0 : f.back().force.x, sim.particles().size(), position_checksum(sim),
                  static_cast<unsigned long long>(sim.last_step().rebuilds), sim.last_step().pair_slots,
                  sim.last_step().pair_contacts);
    }
  }
  if (what == "all" || what == "clumps") {
    for (int threads : thread_counts) {
      // The embedded scenario jiang-towhata-L34-H15-a45 as generated (seed 1): its clumps fall and
      // pack in the reservoir, the phase where their rigid-body kinematics costs most per contact.
      auto sc = data::load_scenario("jiang-towhata-L34-H15-a45");
      auto spec = data::build_simulation_spec(sc, 1, threads);
      auto sim = Simulation::create(spec);
      const std::uint64_t steps = 20000;
      const auto t0 = std::chrono::steady_clock::now();
      sim.step(steps);
      const double wall = seconds_since(t0);
      report("jiang-clumps", threads, sim.particles().size(), steps, wall);
      std::printf("  jiang-clumps check: member spheres=%zu sum_xz_m=%.17g\n", sim.particles().size(), position_checksum(sim));
    }
  }
  if (what == "all" || what == "scaling") {
    // The engine's default skin (0.75 mm here), as a user would run a large bed.
    double before_mib = 0.0;
    for (std::size_t n : {2000, 20000, 200000}) {
      if (n == 200000) before_mib = current_rss_mib();
      auto sim = poured_bed(n, 2, 0.0);
      const std::uint64_t steps = n >= 200000 ? 100 : 500;
      const auto t0 = std::chrono::steady_clock::now();
      sim.step(steps);
      report(("scaling-bed-" + std::to_string(n)).c_str(), 2, n, steps, seconds_since(t0));
    }
    std::printf("peak_rss_MiB=%.1f (whole process, generation included, after the 200000-particle bed: %.0f bytes per "
                "particle; the process held %.1f MiB before the bed, so the bed's own share is %.0f bytes per particle)\n",
                peak_rss_mib(), peak_rss_mib() * 1048576.0 / 200000.0, before_mib,
                (peak_rss_mib() - before_mib) * 1048576.0 / 200000.0);
  }
  return 0;
}
