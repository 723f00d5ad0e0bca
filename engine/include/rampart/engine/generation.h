#pragma once
// Particle generation: radii from a size distribution and random non-overlapping insertion in a
// box, both from a seed (SplitMix64), so a scenario plus a seed gives the same packing.
#include <cstdint>
#include <string>
#include <vector>

#include <rampart/engine/spec.h>
#include <rampart/engine/vec3.h>

namespace rampart::engine {

struct SizeDistribution {
  enum class Kind {
    monodisperse,  // every diameter = d_min
    uniform,       // diameters uniform in [d_min, d_max]
    grading,       // a grading curve: mass fractions per diameter class
  };
  Kind kind = Kind::monodisperse;
  double d_min_m = 0.005;
  double d_max_m = 0.005;
  // grading: class bounds (ascending diameters, m) and the mass fraction of each class (sum 1),
  // as in Wu et al. 2016 Table 3. Within a class the diameter is uniform.
  std::vector<double> class_bounds_m;
  std::vector<double> mass_fractions;
};

// The distribution's mean particle volume (m³) as sample_radii draws it (number fractions per
// class ∝ mass fraction / mean d³ of the class, d uniform within a class), and its mass-median
// diameter d50 (m): the cumulative mass within a class with d uniform is (d⁴ − a⁴)/(b⁴ − a⁴).
double mean_particle_volume_m3(const SizeDistribution& d);
double mass_median_diameter_m(const SizeDistribution& d);
// One line for reports: "0.08 m", "uniform 0.02–0.04 m", "grading: 0.04–0.08 m 50 %, …".
std::string describe(const SizeDistribution& d);
// The kind's name as scenarios spell it: "monodisperse", "uniform", "grading".
const char* kind_name(SizeDistribution::Kind kind);
// Every diameter × factor (a grading's shape kept: coarse-graining and geometric scaling).
SizeDistribution scaled(SizeDistribution d, double factor);

// n radii (m). For a grading, the number of particles per class is chosen so the mass fractions hold.
std::vector<double> sample_radii(const SizeDistribution& d, std::size_t n, std::uint64_t seed);

// Centres (m) for the given radii inside [box_min, box_max] (each sphere wholly inside), with no
// two overlapping. Largest first. Throws PhysicsError naming how many could be placed when the
// box is too full for random insertion (random loose packing is at most a solid fraction of ~0.3–0.4).
std::vector<Vec3> insert_random(const Vec3& box_min, const Vec3& box_max, const std::vector<double>& radii,
                                std::uint64_t seed, int attempts_per_particle = 2000);

// Clumps of `shape` at random positions and uniformly random orientations (Shoemake 1992) inside
// the box, no two bounding spheres overlapping (conservative: clumps are inserted as their
// bounding spheres about the shape's centre of volume). Velocities zero.
std::vector<ClumpPlacement> insert_random_clumps(const Vec3& box_min, const Vec3& box_max, const ClumpShape& shape,
                                                 std::size_t shape_index, std::size_t count, std::uint64_t seed,
                                                 int attempts_per_clump = 2000);

}  // namespace rampart::engine
