#include <rampart/engine/generation.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <fmt/format.h>
#include <rampart/engine/error.h>
#include <rampart/engine/clump.h>
#include <rampart/engine/random.h>

namespace rampart::engine {

namespace {
// (b⁴ − a⁴)/(4(b − a)): the mean of d³ for d uniform in [a, b].
double mean_d3(double a, double b) { return b > a ? (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a)) : a * a * a; }
}  // namespace

double mean_particle_volume_m3(const SizeDistribution& d) {
  constexpr double k = std::numbers::pi / 6.0;
  switch (d.kind) {
    case SizeDistribution::Kind::monodisperse: return k * d.d_min_m * d.d_min_m * d.d_min_m;
    case SizeDistribution::Kind::uniform: return k * mean_d3(d.d_min_m, d.d_max_m);
    case SizeDistribution::Kind::grading: {
      double f_sum = 0.0, n_sum = 0.0;
      for (std::size_t c = 0; c < d.mass_fractions.size(); ++c) {
        f_sum += d.mass_fractions[c];
        n_sum += d.mass_fractions[c] / mean_d3(d.class_bounds_m[c], d.class_bounds_m[c + 1]);
      }
      return n_sum > 0.0 ? k * f_sum / n_sum : 0.0;
    }
  }
  return 0.0;
}

double mass_median_diameter_m(const SizeDistribution& d) {
  const auto within = [](double a, double b, double u) { return std::pow(std::pow(a, 4) + u * (std::pow(b, 4) - std::pow(a, 4)), 0.25); };
  switch (d.kind) {
    case SizeDistribution::Kind::monodisperse: return d.d_min_m;
    case SizeDistribution::Kind::uniform: return within(d.d_min_m, d.d_max_m, 0.5);
    case SizeDistribution::Kind::grading: {
      double below = 0.0;
      for (std::size_t c = 0; c < d.mass_fractions.size(); ++c) {
        const double f = d.mass_fractions[c];
        if (f > 0.0 && below + f >= 0.5) return within(d.class_bounds_m[c], d.class_bounds_m[c + 1], (0.5 - below) / f);
        below += f;
      }
      return d.class_bounds_m.empty() ? 0.0 : d.class_bounds_m.back();
    }
  }
  return 0.0;
}

const char* kind_name(SizeDistribution::Kind kind) {
  switch (kind) {
    case SizeDistribution::Kind::monodisperse: return "monodisperse";
    case SizeDistribution::Kind::uniform: return "uniform";
    case SizeDistribution::Kind::grading: return "grading";
  }
  return "";
}

std::string describe(const SizeDistribution& d) {
  switch (d.kind) {
    case SizeDistribution::Kind::monodisperse: return fmt::format("{:.4g} m", d.d_min_m);
    case SizeDistribution::Kind::uniform: return fmt::format("uniform {:.4g}–{:.4g} m", d.d_min_m, d.d_max_m);
    case SizeDistribution::Kind::grading: {
      std::string s = "grading:";
      for (std::size_t c = 0; c < d.mass_fractions.size(); ++c) {
        s += fmt::format("{} {:.4g}–{:.4g} m {:.3g} %", c ? "," : "", d.class_bounds_m[c], d.class_bounds_m[c + 1], 100.0 * d.mass_fractions[c]);
      }
      return s;
    }
  }
  return {};
}

SizeDistribution scaled(SizeDistribution d, double factor) {
  d.d_min_m *= factor, d.d_max_m *= factor;
  for (auto& b : d.class_bounds_m) b *= factor;
  return d;
}

std::vector<double> sample_radii(const SizeDistribution& d, std::size_t n, std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<double> r(n);
  switch (d.kind) {
    case SizeDistribution::Kind::monodisperse:
      if (!(d.d_min_m > 0.0)) throw InputError(fmt::format("diameter {} m; allowed: > 0", d.d_min_m));
      std::fill(r.begin(), r.end(), 0.5 * d.d_min_m);
      break;
    case SizeDistribution::Kind::uniform:
      if (!(d.d_min_m > 0.0 && d.d_max_m >= d.d_min_m)) {
        throw InputError(fmt::format("diameters {}..{} m; allowed: 0 < d_min <= d_max", d.d_min_m, d.d_max_m));
      }
      for (auto& x : r) x = 0.5 * rng.uniform(d.d_min_m, d.d_max_m);
      break;
    case SizeDistribution::Kind::grading: {
      const auto& b = d.class_bounds_m;
      const auto& f = d.mass_fractions;
      if (b.size() != f.size() + 1 || f.empty()) {
        throw InputError(fmt::format("grading: {} class bounds for {} mass fractions; need one more bound than fractions",
                                     b.size(), f.size()));
      }
      for (std::size_t c = 0; c + 1 < b.size(); ++c) {
        if (!(b[c] > 0.0 && b[c + 1] > b[c])) throw InputError("grading: class bounds must be positive and ascending");
      }
      const double total = std::accumulate(f.begin(), f.end(), 0.0);
      if (std::abs(total - 1.0) > 1e-6) throw InputError(fmt::format("grading: mass fractions sum to {}; allowed: 1", total));
      // Number fraction of a class ∝ mass fraction / mean particle volume of the class.
      std::vector<double> weight(f.size());
      for (std::size_t c = 0; c < f.size(); ++c) {
        weight[c] = f[c] / mean_d3(b[c], b[c + 1]);
      }
      const double wsum = std::accumulate(weight.begin(), weight.end(), 0.0);
      std::size_t k = 0;
      for (std::size_t c = 0; c < f.size(); ++c) {
        const std::size_t count = c + 1 == f.size() ? n - k : static_cast<std::size_t>(std::llround(n * weight[c] / wsum));
        for (std::size_t q = 0; q < count && k < n; ++q) r[k++] = 0.5 * rng.uniform(b[c], b[c + 1]);
      }
      break;
    }
  }
  return r;
}

std::vector<Vec3> insert_random(const Vec3& lo, const Vec3& hi, const std::vector<double>& radii, std::uint64_t seed,
                                int attempts) {
  SplitMix64 rng(seed);
  const double r_max = radii.empty() ? 0.0 : *std::max_element(radii.begin(), radii.end());
  const double cell = 2.0 * r_max;
  std::vector<std::size_t> order(radii.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return radii[a] > radii[b]; });
  std::vector<Vec3> out(radii.size());
  // Cells of one largest diameter: a linked list of the spheres placed in each.
  const auto cells_along = [&](double lo_, double hi_) { return std::max<long>(1, static_cast<long>((hi_ - lo_) / cell) + 1); };
  const long gx = cells_along(lo.x, hi.x), gy = cells_along(lo.y, hi.y), gz = cells_along(lo.z, hi.z);
  if (static_cast<double>(gx) * gy * gz > 4e8) {
    throw InputError("insertion box is too large for its particles (more than 4e8 cells of one diameter)");
  }
  constexpr std::uint32_t none = UINT32_MAX;
  std::vector<std::uint32_t> head(static_cast<std::size_t>(gx * gy * gz), none), next(radii.size(), none);
  const auto cell_index = [&](long ix, long iy, long iz) { return static_cast<std::size_t>((iz * gy + iy) * gx + ix); };
  std::size_t placed = 0;
  for (std::size_t idx : order) {
    const double r = radii[idx];
    if (hi.x - lo.x < 2 * r || hi.y - lo.y < 2 * r || hi.z - lo.z < 2 * r) {
      throw InputError(fmt::format("insertion box is smaller than a particle of radius {} m", r));
    }
    bool ok = false;
    for (int a = 0; a < attempts && !ok; ++a) {
      const Vec3 c{rng.uniform(lo.x + r, hi.x - r), rng.uniform(lo.y + r, hi.y - r), rng.uniform(lo.z + r, hi.z - r)};
      const long ix = static_cast<long>(std::floor((c.x - lo.x) / cell));
      const long iy = static_cast<long>(std::floor((c.y - lo.y) / cell));
      const long iz = static_cast<long>(std::floor((c.z - lo.z) / cell));
      ok = true;
      for (long dz = -1; dz <= 1 && ok; ++dz) {
        for (long dy = -1; dy <= 1 && ok; ++dy) {
          for (long dx = -1; dx <= 1 && ok; ++dx) {
            const long x = ix + dx, y = iy + dy, z = iz + dz;
            if (x < 0 || y < 0 || z < 0 || x >= gx || y >= gy || z >= gz) continue;
            for (std::uint32_t o = head[cell_index(x, y, z)]; o != none; o = next[o]) {
              const Vec3 e = out[o] - c;
              const double s = radii[o] + r;
              if (dot(e, e) < s * s) {
                ok = false;
                break;
              }
            }
          }
        }
      }
      if (ok) {
        out[idx] = c;
        const std::size_t ci = cell_index(std::min(ix, gx - 1), std::min(iy, gy - 1), std::min(iz, gz - 1));
        next[idx] = head[ci];
        head[ci] = static_cast<std::uint32_t>(idx);
      }
    }
    if (!ok) {
      throw PhysicsError(fmt::format(
          "random insertion placed only {} of {} particles in the box ({} attempts each): the box is too full; "
          "allowed: a larger box or fewer particles (random loose packing reaches a solid fraction of ~0.3)",
          placed, radii.size(), attempts));
    }
    ++placed;
  }
  return out;
}

std::vector<ClumpPlacement> insert_random_clumps(const Vec3& lo, const Vec3& hi, const ClumpShape& shape,
                                                 std::size_t shape_index, std::size_t count, std::uint64_t seed,
                                                 int attempts) {
  const auto mp = union_mass_properties(shape, 400);
  double bound = 0.0;
  for (std::size_t k = 0; k < shape.radii.size(); ++k) bound = std::max(bound, norm(shape.centres[k] - mp.centre_m) + shape.radii[k]);
  // The bounding spheres are placed like spheres; the offset from the centre of volume to the
  // centre of mass is zero for a uniform density.
  const auto centres = insert_random(lo, hi, std::vector<double>(count, bound), seed, attempts);
  SplitMix64 rng(seed ^ 0x5DEECE66DULL);
  std::vector<ClumpPlacement> out;
  for (const auto& c : centres) {
    const double u1 = rng.uniform01(), u2 = rng.uniform01(), u3 = rng.uniform01();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1), t1 = 2 * std::numbers::pi * u2, t2 = 2 * std::numbers::pi * u3;
    out.push_back({shape_index, c, {a * std::sin(t1), a * std::cos(t1), b * std::sin(t2), b * std::cos(t2)}, {}, {}});
  }
  return out;
}

}  // namespace rampart::engine
