#pragma once
// Closest point of a sphere centre on each wall shape, and the contact it makes.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "simulation_state.h"

namespace rampart::engine {

struct WallHit {
  double nx, ny, nz;  // unit normal from the wall to the sphere centre
  double delta;       // overlap, m
  int cell;           // load cell (rectangles), by the centre's position along edge_v
};

// Closest point of triangle (a, a + ab, a + ac) to p (Ericson 2005, Real-Time Collision Detection, §5.1.5).
inline Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& ab, const Vec3& ac) {
  const Vec3 ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = ap - ab;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return a + ab;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = ap - ac;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return a + ac;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return a + ab + (ac - ab) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Whether any sphere of radius ≤ r_max with its centre in the box [lo, hi] can touch the wall:
// a conservative test that lets a block of particles far from a wall skip it whole.
inline bool wall_may_touch(const WallGeometry& g, const Vec3& lo, const Vec3& hi, double r_max) {
  if (g.shape == WallShape::plane) {
    // The box's corner deepest along −n has the smallest signed distance.
    const double d = ((g.n.x >= 0 ? lo.x : hi.x) - g.p.x) * g.n.x + ((g.n.y >= 0 ? lo.y : hi.y) - g.p.y) * g.n.y +
                     ((g.n.z >= 0 ? lo.z : hi.z) - g.p.z) * g.n.z;
    return d < r_max;
  }
  return !(hi.x + r_max < g.lo.x || lo.x - r_max > g.hi.x || hi.y + r_max < g.lo.y || lo.y - r_max > g.hi.y ||
           hi.z + r_max < g.lo.z || lo.z - r_max > g.hi.z);
}

// The shape is a template parameter so the hot loop over particles is specialised per shape.
template <WallShape shape>
inline bool wall_contact_as(const WallGeometry& g, double cx, double cy, double cz, double r, WallHit& h) {
  switch (shape) {
    case WallShape::plane: {
      const double d = (cx - g.p.x) * g.n.x + (cy - g.p.y) * g.n.y + (cz - g.p.z) * g.n.z;
      if (d >= r) return false;
      h = {g.n.x, g.n.y, g.n.z, r - d, 0};
      return true;
    }
    case WallShape::rectangle: {
      const double rx = cx - g.p.x, ry = cy - g.p.y, rz = cz - g.p.z;
      const double s = rx * g.uh.x + ry * g.uh.y + rz * g.uh.z;
      const double t = rx * g.vh.x + ry * g.vh.y + rz * g.vh.z;
      const double sc = std::clamp(s, 0.0, g.lu), tc = std::clamp(t, 0.0, g.lv);
      const double dx = rx - sc * g.uh.x - tc * g.vh.x;
      const double dy = ry - sc * g.uh.y - tc * g.vh.y;
      const double dz = rz - sc * g.uh.z - tc * g.vh.z;
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 >= r * r) return false;
      const double d = std::sqrt(d2);
      const int cell = std::clamp(static_cast<int>(t / g.lv * g.cells), 0, g.cells - 1);
      if (d > 1e-12 * r) {
        h = {dx / d, dy / d, dz / d, r - d, cell};
      } else {
        h = {g.n.x, g.n.y, g.n.z, r, cell};
      }
      return true;
    }
    case WallShape::box: {
      const double qx = std::clamp(cx, g.bmin.x, g.bmax.x);
      const double qy = std::clamp(cy, g.bmin.y, g.bmax.y);
      const double qz = std::clamp(cz, g.bmin.z, g.bmax.z);
      const double dx = cx - qx, dy = cy - qy, dz = cz - qz;
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 > 0.0) {
        if (d2 >= r * r) return false;
        const double d = std::sqrt(d2);
        h = {dx / d, dy / d, dz / d, r - d, 0};
        return true;
      }
      // Centre inside the block: push out through the nearest face.
      const double faces[6] = {cx - g.bmin.x, g.bmax.x - cx, cy - g.bmin.y, g.bmax.y - cy, cz - g.bmin.z, g.bmax.z - cz};
      const int f = static_cast<int>(std::min_element(faces, faces + 6) - faces);
      const double sign = (f % 2 == 0) ? -1.0 : 1.0;
      h = {f / 2 == 0 ? sign : 0.0, f / 2 == 1 ? sign : 0.0, f / 2 == 2 ? sign : 0.0, r + faces[f], 0};
      return true;
    }
    case WallShape::mesh: {
      const Vec3 c{cx, cy, cz};
      double best = r * r;
      std::size_t best_t = SIZE_MAX;
      Vec3 q;
      // The nearest triangle within r; of equal distances the lowest index, so that the bins
      // give what testing every triangle in order gives.
      const auto test = [&](std::size_t t) {
        if (cx + r < g.tmin[t].x || cx - r > g.tmax[t].x || cy + r < g.tmin[t].y || cy - r > g.tmax[t].y ||
            cz + r < g.tmin[t].z || cz - r > g.tmax[t].z) {
          return;
        }
        const Vec3 candidate = closest_on_triangle(c, g.ta[t], g.tab[t], g.tac[t]);
        const Vec3 d = c - candidate;
        const double d2 = dot(d, d);
        if (d2 < best || (d2 == best && t < best_t && d2 < r * r)) best = d2, best_t = t, q = candidate;
      };
      if (g.bin_size > 0.0) {
        const auto bin = [&](double x, double lo, int n) {
          return std::clamp(static_cast<int>(std::floor((x - lo) / g.bin_size)), 0, n - 1);
        };
        const int x0 = bin(cx - r, g.bin_min.x, g.bnx), x1 = bin(cx + r, g.bin_min.x, g.bnx);
        const int y0 = bin(cy - r, g.bin_min.y, g.bny), y1 = bin(cy + r, g.bin_min.y, g.bny);
        const int z0 = bin(cz - r, g.bin_min.z, g.bnz), z1 = bin(cz + r, g.bin_min.z, g.bnz);
        for (int z = z0; z <= z1; ++z) {
          for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
              const std::size_t cell = (static_cast<std::size_t>(z) * g.bny + y) * g.bnx + x;
              for (std::uint32_t k = g.bin_start[cell]; k < g.bin_start[cell + 1]; ++k) test(g.bin_triangle[k]);
            }
          }
        }
      } else {
        for (std::size_t t = 0; t < g.ta.size(); ++t) test(t);
      }
      if (best >= r * r) return false;
      const double d = std::sqrt(best);
      int cell = 0;
      if (g.cells > 1) {
        const double t = (cx - g.p.x) * g.vh.x + (cy - g.p.y) * g.vh.y + (cz - g.p.z) * g.vh.z;
        cell = std::clamp(static_cast<int>(t / g.lv * g.cells), 0, g.cells - 1);
      }
      if (d <= 1e-12 * r) return false;  // centre on the surface: no direction to push
      h = {(cx - q.x) / d, (cy - q.y) / d, (cz - q.z) / d, r - d, cell};
      return true;
    }
  }
  return false;
}

inline bool wall_contact(const WallGeometry& g, double cx, double cy, double cz, double r, WallHit& h) {
  switch (g.shape) {
    case WallShape::plane: return wall_contact_as<WallShape::plane>(g, cx, cy, cz, r, h);
    case WallShape::rectangle: return wall_contact_as<WallShape::rectangle>(g, cx, cy, cz, r, h);
    case WallShape::box: return wall_contact_as<WallShape::box>(g, cx, cy, cz, r, h);
    case WallShape::mesh: return wall_contact_as<WallShape::mesh>(g, cx, cy, cz, r, h);
  }
  return false;
}

}  // namespace rampart::engine
