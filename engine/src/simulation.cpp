// Set-up checks, the velocity-Verlet step (LIGGGHTS nve/sphere: half kick, drift, forces, half
// kick, for translation and rotation, I = 0.4·m·R²), settling, records and the stability checks.
#include <rampart/engine/simulation.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <fmt/format.h>
#include <omp.h>
#include <rampart/engine/error.h>

#include "simulation_state.h"
#include "walls.h"

namespace rampart::engine {

double rayleigh_time_s(double radius, double density, double youngs, double poisson) {
  const double shear = youngs / (2.0 * (1.0 + poisson));
  return std::numbers::pi * radius * std::sqrt(density / shear) / (0.1631 * poisson + 0.8766);
}

namespace {

using Quat = std::array<double, 4>;  // (w, x, y, z)

Quat quat_mul(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Quat quat_normalized(const Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}

// R(q) as a row-major matrix, principal frame → world: built once per clump and orientation, it
// turns a vector in 15 operations where the quaternion form, v + 2w(u × v) + 2u × (u × v), takes 30.
Rotation rotation_of(const Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z),       2.0 * (x * z + w * y),
          2.0 * (x * y + w * z),       1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
          2.0 * (x * z - w * y),       2.0 * (y * z + w * x),       1.0 - 2.0 * (x * x + y * y)};
}

Vec3 times(const Rotation& r, const Vec3& v) {
  return {r[0] * v.x + r[1] * v.y + r[2] * v.z, r[3] * v.x + r[4] * v.y + r[5] * v.z, r[6] * v.x + r[7] * v.y + r[8] * v.z};
}

Vec3 transpose_times(const Rotation& r, const Vec3& v) {
  return {r[0] * v.x + r[3] * v.y + r[6] * v.z, r[1] * v.x + r[4] * v.y + r[7] * v.z, r[2] * v.x + r[5] * v.y + r[8] * v.z};
}

// World angular velocity of a body of orientation R: ω = R·I⁻¹·Rᵀ·L.
Vec3 omega_at(const Rotation& r, const Vec3& L, const Vec3& inv_inertia) {
  const Vec3 lb = transpose_times(r, L);
  return times(r, {lb.x * inv_inertia.x, lb.y * inv_inertia.y, lb.z * inv_inertia.z});
}

Vec3 clump_omega(const Clumps& c, std::size_t k) { return omega_at(c.rot[k], c.L[k], c.inv_inertia[k]); }

// q turned about the world axis of w by a = |w|·h: q' = (cos(a/2), ŵ·sin(a/2)) ⊗ q. A step turns a
// clump by about 1e-4 rad, so below a/2 = 0.01 the cosine and sin(a/2)/a come from their Taylor
// series (the first terms left out are below 1e-21, far under the rounding of a double), which
// needs neither the trigonometric functions nor the norm's square root; larger turns take them.
Quat turned(const Quat& q, const Vec3& w, double h) {
  const double theta2 = 0.25 * dot(w, w) * h * h;  // (a/2)²
  if (!(theta2 > 0.0)) return q;
  double c, s_over_a;
  if (theta2 < 1e-4) {
    c = 1.0 - theta2 * (1.0 / 2.0 - theta2 * (1.0 / 24.0 - theta2 * (1.0 / 720.0 - theta2 * (1.0 / 40320.0))));
    s_over_a = 0.5 * (1.0 - theta2 * (1.0 / 6.0 - theta2 * (1.0 / 120.0 - theta2 * (1.0 / 5040.0))));
  } else {
    const double theta = std::sqrt(theta2);
    c = std::cos(theta);
    s_over_a = std::sin(theta) / (2.0 * theta);
  }
  const double k = s_over_a * h;  // ŵ·sin(a/2) = w·h·sin(a/2)/a
  const Quat t = quat_mul({c, w.x * k, w.y * k, w.z * k}, q);
  // The product of two unit quaternions is off unit length by rounding only: n² = 1 + ε with ε
  // about 1e-16, where one Newton step for 1/√n² from 1, (3 − n²)/2, is exact to 3ε²/8 — no
  // square root or division. Anything further off takes the full normalisation.
  const double n2 = t[0] * t[0] + t[1] * t[1] + t[2] * t[2] + t[3] * t[3];
  if (std::abs(n2 - 1.0) > 1e-8) return quat_normalized(t);
  const double inv = 0.5 * (3.0 - n2);
  return {t[0] * inv, t[1] * inv, t[2] * inv, t[3] * inv};
}

// Bins a mesh's triangles on a grid over its box, cells the mean size of a triangle's box (at
// most about 8 cells per triangle); a triangle goes into every cell its box overlaps.
void bin_triangles(WallGeometry& g) {
  const std::size_t n = g.ta.size();
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  double mean_extent = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    lo = {std::min(lo.x, g.tmin[t].x), std::min(lo.y, g.tmin[t].y), std::min(lo.z, g.tmin[t].z)};
    hi = {std::max(hi.x, g.tmax[t].x), std::max(hi.y, g.tmax[t].y), std::max(hi.z, g.tmax[t].z)};
    const Vec3 e = g.tmax[t] - g.tmin[t];
    mean_extent += std::max({e.x, e.y, e.z}) / static_cast<double>(n);
  }
  double size = std::max(mean_extent, 1e-9 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}));
  const auto along = [&](double a, double b) { return std::max(1, static_cast<int>((b - a) / size) + 1); };
  while (static_cast<double>(along(lo.x, hi.x)) * along(lo.y, hi.y) * along(lo.z, hi.z) > 8.0 * static_cast<double>(n) + 64.0) {
    size *= 1.5;
  }
  g.bin_size = size, g.bin_min = lo;
  g.bnx = along(lo.x, hi.x), g.bny = along(lo.y, hi.y), g.bnz = along(lo.z, hi.z);
  const auto bin = [&](double x, double origin, int cells) {
    return std::clamp(static_cast<int>(std::floor((x - origin) / size)), 0, cells - 1);
  };
  const auto for_cells = [&](std::size_t t, auto&& f) {
    for (int z = bin(g.tmin[t].z, lo.z, g.bnz); z <= bin(g.tmax[t].z, lo.z, g.bnz); ++z) {
      for (int y = bin(g.tmin[t].y, lo.y, g.bny); y <= bin(g.tmax[t].y, lo.y, g.bny); ++y) {
        for (int x = bin(g.tmin[t].x, lo.x, g.bnx); x <= bin(g.tmax[t].x, lo.x, g.bnx); ++x) {
          f((static_cast<std::size_t>(z) * g.bny + y) * g.bnx + x);
        }
      }
    }
  };
  g.bin_start.assign(static_cast<std::size_t>(g.bnx) * g.bny * g.bnz + 1, 0);
  for (std::size_t t = 0; t < n; ++t) for_cells(t, [&](std::size_t c) { ++g.bin_start[c + 1]; });
  for (std::size_t c = 0; c + 1 < g.bin_start.size(); ++c) g.bin_start[c + 1] += g.bin_start[c];
  g.bin_triangle.resize(g.bin_start.back());
  std::vector<std::uint32_t> fill(g.bin_start.begin(), g.bin_start.end() - 1);
  for (std::size_t t = 0; t < n; ++t) for_cells(t, [&](std::size_t c) { g.bin_triangle[fill[c]++] = static_cast<std::uint32_t>(t); });
}

WallGeometry make_geometry(const WallSpec& w) {
  WallGeometry g;
  g.shape = w.shape;
  g.p = w.point;
  const auto fail = [&](const std::string& what) {
    throw InputError(fmt::format("wall '{}': {}", w.name, what));
  };
  switch (w.shape) {
    case WallShape::plane:
      if (norm(w.normal) == 0.0) fail("normal (0, 0, 0); allowed: any non-zero vector");
      g.n = normalized(w.normal);
      break;
    case WallShape::rectangle: {
      g.lu = norm(w.edge_u);
      g.lv = norm(w.edge_v);
      if (g.lu == 0.0 || g.lv == 0.0) fail("a rectangle edge has zero length");
      g.uh = w.edge_u * (1.0 / g.lu);
      g.vh = w.edge_v * (1.0 / g.lv);
      if (std::abs(dot(g.uh, g.vh)) > 1e-9) fail("edge_u and edge_v must be perpendicular");
      g.n = cross(g.uh, g.vh);
      break;
    }
    case WallShape::box:
      if (!(w.box_max.x > w.point.x && w.box_max.y > w.point.y && w.box_max.z > w.point.z)) {
        fail("box_max must exceed point (the min corner) in x, y and z");
      }
      g.bmin = w.point;
      g.bmax = w.box_max;
      break;
    case WallShape::mesh:
      if (w.triangles.empty()) fail("a mesh wall has no triangles");
      for (std::size_t t = 0; t < w.triangles.size(); ++t) {
        const auto& [a, b, c] = w.triangles[t];
        if (norm(cross(b - a, c - a)) <= 0.0) fail(fmt::format("triangle {} has zero area", t));
        g.ta.push_back(a);
        g.tab.push_back(b - a);
        g.tac.push_back(c - a);
        g.tmin.push_back({std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})});
        g.tmax.push_back({std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})});
      }
      if (g.ta.size() > 16) bin_triangles(g);
      if (w.load_cells > 1) {
        g.lv = norm(w.edge_v);
        if (g.lv == 0.0) fail("load cells on a mesh need edge_v, the direction and length they are stacked along");
        g.vh = w.edge_v * (1.0 / g.lv);
      }
      break;
  }
  if (w.load_cells < 1) fail(fmt::format("load_cells = {}; allowed: >= 1", w.load_cells));
  if (w.load_cells > 1 && w.shape != WallShape::rectangle && w.shape != WallShape::mesh) {
    fail("load cells are only for rectangles and meshes");
  }
  g.cells = w.load_cells;
  const auto enclose = [&](const Vec3& q) {
    g.lo = {std::min(g.lo.x, q.x), std::min(g.lo.y, q.y), std::min(g.lo.z, q.z)};
    g.hi = {std::max(g.hi.x, q.x), std::max(g.hi.y, q.y), std::max(g.hi.z, q.z)};
  };
  g.lo = {1e300, 1e300, 1e300}, g.hi = {-1e300, -1e300, -1e300};
  switch (w.shape) {
    case WallShape::plane: break;
    case WallShape::rectangle:
      for (const Vec3& q : {g.p, g.p + w.edge_u, g.p + w.edge_v, g.p + w.edge_u + w.edge_v}) enclose(q);
      break;
    case WallShape::box: enclose(g.bmin), enclose(g.bmax); break;
    case WallShape::mesh:
      for (std::size_t t = 0; t < g.tmin.size(); ++t) enclose(g.tmin[t]), enclose(g.tmax[t]);
      break;
  }
  return g;
}

}  // namespace

Instability Simulation::State::instability(const std::string& cause) const {
  const double suggested = std::min(0.5 * dt, dt_recommended);
  return Instability(fmt::format(
      "DEM run unstable at t = {:.6g} s (step {}): {}. Time step {:.4g} s; the stable estimate for this set-up is "
      "{:.4g} s (safety {} x the Rayleigh time, and at most a tenth of the Hertz contact time at {} m/s); suggested "
      "time step: {:.3g} s",
      t, steps, cause, dt, dt_recommended, spec.time_step_safety, spec.impact_speed_mps, suggested), dt, suggested);
}

void Simulation::State::kick_clumps(double h) {
  // Velocity-Verlet half kick of each clump from the sum of its members' contact forces and
  // torques (about the centre of mass, with the lever arms the forces were computed at) plus its
  // weight; the angular momentum is kept in the world frame, so the kick needs no frame change.
  auto& c = clumps;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.alive[k]) continue;
    Vec3 f = g * c.mass[k], t{};
    for (std::uint32_t id = c.member_begin[k]; id < c.member_begin[k + 1]; ++id) {
      const std::size_t i = index_of_id[id];
      const Vec3 fi{p.fx[i], p.fy[i], p.fz[i]};
      f += fi;
      t += Vec3{p.tx[i], p.ty[i], p.tz[i]} + cross(c.arm[id - c.first_member_id], fi);
    }
    c.v[k] += f * (h / c.mass[k]);
    c.L[k] += t * h;
  }
}

int Simulation::State::move_clump_members(bool positions, double moved_limit2) {
  // With positions: drift the centre, and turn the orientation over the step with the angular
  // momentum the half kick left (the drift of the splitting, torque-free), by the explicit
  // midpoint rule on the rotation group: a trial half turn by ω(q)·dt/2, then the whole turn
  // from q by the ω of that trial orientation (Crouch & Grossman 1993, second order; exact for a
  // spherical top, whose ω does not depend on q). Then place the members. Always: give the
  // members the rigid-body velocity v + ω × r and spin ω. Returns 1 when a member placed has
  // moved more than √moved_limit2 since the last neighbour rebuild. (Fused with the kick into
  // one pass over the clumps it ran about 5 % slower on the clump bench, so the two stay apart.)
  // First the bodies and their members' lever arms, clump by clump:
  auto& c = clumps;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.alive[k]) continue;
    if (positions) {
      const Vec3 w = clump_omega(c, k);
      c.x[k] += c.v[k] * dt;
      const Vec3 w_mid = omega_at(rotation_of(turned(c.q[k], w, 0.5 * dt)), c.L[k], c.inv_inertia[k]);
      c.q[k] = turned(c.q[k], w_mid, dt);
      c.rot[k] = rotation_of(c.q[k]);
      for (std::uint32_t m = c.member_begin[k] - c.first_member_id; m < c.member_begin[k + 1] - c.first_member_id; ++m) {
        c.arm[m] = times(c.rot[k], c.offset[m]);
      }
    }
    c.w[k] = clump_omega(c, k);
  }
  // then the members, in the particles' order (by cell), so that each thread writes its own
  // stretch of the particle arrays: written clump by clump, two threads wrote members that sit
  // side by side in the arrays, on each other's cache lines (on the clump bench at two threads
  // the placement took 3.4 s of CPU this way against 4.7 s; the same bits either way).
  int moved = 0;
  const std::size_t n = p.size();
#pragma omp parallel for num_threads(threads) schedule(static) reduction(| : moved)
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t k = p.body[i];
    if (k < 0 || !c.alive[k]) continue;
    const std::size_t m = p.id[i] - c.first_member_id;
    if (positions) {
      p.x[i] = c.x[k].x + c.arm[m].x, p.y[i] = c.x[k].y + c.arm[m].y, p.z[i] = c.x[k].z + c.arm[m].z;
      const double dx = p.x[i] - x_ref[i], dy = p.y[i] - y_ref[i], dz = p.z[i] - z_ref[i];
      moved |= (dx * dx + dy * dy + dz * dz > moved_limit2) ? 1 : 0;
    }
    const Vec3 w = c.w[k];
    const Vec3 v = c.v[k] + cross(w, c.arm[m]);
    p.vx[i] = v.x, p.vy[i] = v.y, p.vz[i] = v.z;
    p.wx[i] = w.x, p.wy[i] = w.y, p.wz[i] = w.z;
  }
  return moved;
}

Simulation::Simulation(std::unique_ptr<State> s) : s_(std::move(s)) {}
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

Simulation Simulation::create(const SimulationSpec& spec, const LawRegistry& registry) {
  auto s = std::make_unique<State>();
  s->spec = spec;
  const auto& mat = spec.material;
  if (!(mat.density_kg_per_m3 > 0.0)) {
    throw InputError(fmt::format("particle density {} kg/m^3; allowed: > 0", format_value(mat.density_kg_per_m3)));
  }
  if (spec.positions.size() != spec.radii.size()) {
    throw InputError(fmt::format("{} positions for {} radii; they must match", spec.positions.size(), spec.radii.size()));
  }
  if (!spec.velocities.empty() && spec.velocities.size() != spec.positions.size()) {
    throw InputError(fmt::format("{} velocities for {} particles", spec.velocities.size(), spec.positions.size()));
  }
  if (spec.time_step_s < 0.0 || !std::isfinite(spec.time_step_s)) {
    throw InputError(fmt::format("time step {} s; allowed: > 0, or 0 for automatic", format_value(spec.time_step_s)));
  }
  if (!(spec.time_step_safety > 0.0 && spec.time_step_safety <= 1.0)) {
    throw InputError(fmt::format("time step safety {}; allowed: 0 < safety <= 1", format_value(spec.time_step_safety)));
  }
  if (!(spec.wall_sample_interval_s > 0.0)) {
    throw InputError(fmt::format("wall sample interval {} s; allowed: > 0", format_value(spec.wall_sample_interval_s)));
  }
  if (!(spec.max_overlap_fraction > 0.0 && spec.max_overlap_fraction < 1.0)) {
    throw InputError(fmt::format("max overlap fraction {}; allowed: 0 < value < 1", format_value(spec.max_overlap_fraction)));
  }
  if (spec.periodic_y && !(spec.domain_max.y > spec.domain_min.y && spec.domain_max.y - spec.domain_min.y < 1e8)) {
    throw InputError("periodic_y needs a finite domain across y (domain_min.y < domain_max.y)");
  }
  s->threads = spec.threads > 0 ? spec.threads : omp_get_max_threads();
  s->g = spec.gravity_mps2;

  // Particles.
  const std::size_t n = spec.positions.size();
  auto& p = s->p;
  p.resize(n);
  double r_min = 1e300, r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = spec.radii[i];
    if (!(r > 0.0) || !std::isfinite(r)) {
      throw InputError(fmt::format("particle {}: radius {} m; allowed: > 0", i, format_value(r)));
    }
    const auto& x = spec.positions[i];
    if (!std::isfinite(x.x + x.y + x.z)) throw InputError(fmt::format("particle {}: position is not finite", i));
    p.x[i] = x.x, p.y[i] = x.y, p.z[i] = x.z;
    if (!spec.velocities.empty()) p.vx[i] = spec.velocities[i].x, p.vy[i] = spec.velocities[i].y, p.vz[i] = spec.velocities[i].z;
    p.r[i] = r;
    p.m[i] = mat.density_kg_per_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    p.inv_m[i] = 1.0 / p.m[i];
    // A locked sphere has no rotational mobility: 1/I = 0 keeps ω at 0 without a branch.
    const bool locked = !spec.rotation_locked.empty() && spec.rotation_locked.at(i);
    p.inv_I[i] = locked ? 0.0 : 1.0 / (0.4 * p.m[i] * r * r);
    p.id[i] = static_cast<std::uint32_t>(i);
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
    p.body[i] = -1;
  }
  // Clumps: mass properties of the union, principal axes (Eigen), members after the free spheres.
  auto& cl = s->clumps;
  cl.first_member_id = static_cast<std::uint32_t>(n);
  std::vector<MassProperties> props;
  std::vector<Quat> principal;                      // principal frame → shape frame
  std::vector<std::vector<Vec3>> principal_offsets;  // members in the principal frame
  for (const auto& shape : spec.clump_shapes) {
    const auto mp = union_mass_properties(shape);
    Eigen::Matrix3d inertia;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) inertia(a, b) = mp.inertia[a][b];
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) *= -1.0;
    const Eigen::Quaterniond qa(axes);
    principal.push_back(quat_normalized({qa.w(), qa.x(), qa.y(), qa.z()}));
    std::vector<Vec3> offs;
    for (const auto& c : shape.centres) offs.push_back(transpose_times(rotation_of(principal.back()), c - mp.centre_m));
    principal_offsets.push_back(std::move(offs));
    MassProperties scaled = mp;
    for (int a = 0; a < 3; ++a) scaled.inertia[a][a] = eig.eigenvalues()[a];  // principal moments, m⁵
    props.push_back(scaled);
  }
  for (std::size_t c = 0; c < spec.clumps.size(); ++c) {
    const auto& place = spec.clumps[c];
    if (place.shape >= spec.clump_shapes.size()) {
      throw InputError(fmt::format("clump {}: shape {} does not exist ({} shapes)", c, place.shape, spec.clump_shapes.size()));
    }
    const auto& shape = spec.clump_shapes[place.shape];
    const auto& mp = props[place.shape];
    const double mass = mat.density_kg_per_m3 * mp.volume_m3;
    const Quat q = quat_normalized(quat_mul(quat_normalized(place.orientation), principal[place.shape]));
    cl.x.push_back(place.position);
    cl.v.push_back(place.velocity);
    cl.q.push_back(q);
    cl.rot.push_back(rotation_of(q));
    cl.mass.push_back(mass);
    cl.inv_inertia.push_back({1.0 / (mat.density_kg_per_m3 * mp.inertia[0][0]), 1.0 / (mat.density_kg_per_m3 * mp.inertia[1][1]),
                              1.0 / (mat.density_kg_per_m3 * mp.inertia[2][2])});
    // L = R·I·Rᵀ·ω from the initial spin.
    const Vec3 wb = transpose_times(cl.rot.back(), place.angular_velocity);
    cl.L.push_back(times(cl.rot.back(), {wb.x / cl.inv_inertia.back().x, wb.y / cl.inv_inertia.back().y, wb.z / cl.inv_inertia.back().z}));
    cl.w.push_back(place.angular_velocity);
    cl.alive.push_back(1);
    cl.member_begin.push_back(static_cast<std::uint32_t>(p.size()));
    for (std::size_t k = 0; k < shape.radii.size(); ++k) {
      const std::size_t i = p.size();
      p.resize(i + 1);
      const Vec3 arm = times(cl.rot.back(), principal_offsets[place.shape][k]);
      const Vec3 x = place.position + arm;
      p.x[i] = x.x, p.y[i] = x.y, p.z[i] = x.z;
      p.vx[i] = place.velocity.x, p.vy[i] = place.velocity.y, p.vz[i] = place.velocity.z;
      p.r[i] = shape.radii[k];
      p.m[i] = mass;  // contacts see the clump's mass (m*), as multisphere codes do
      p.inv_m[i] = 0.0;
      p.inv_I[i] = 0.0;
      p.id[i] = static_cast<std::uint32_t>(i);
      p.body[i] = static_cast<std::int32_t>(c);
      cl.offset.push_back(principal_offsets[place.shape][k]);
      cl.arm.push_back(arm);
      r_min = std::min(r_min, shape.radii[k]);
      r_max = std::max(r_max, shape.radii[k]);
    }
  }
  cl.member_begin.push_back(static_cast<std::uint32_t>(p.size()));
  if (p.size() == 0) r_min = r_max = 1e-3;

  // Contact models: particle–particle and one per wall.
  s->pair_model = ContactModel::build(spec.particle_laws,
                                      {mat.youngs_modulus_Pa, mat.poisson_ratio, mat.youngs_modulus_Pa, mat.poisson_ratio},
                                      registry, "particle-particle");
  for (const auto& w : spec.walls) {
    for (const auto& other : s->walls) {
      if (other.spec.name == w.name) throw InputError(fmt::format("two walls are named '{}'", w.name));
    }
    WallState ws;
    ws.spec = w;
    ws.g = make_geometry(w);
    const double e = w.youngs_modulus_Pa > 0.0 ? w.youngs_modulus_Pa : mat.youngs_modulus_Pa;
    const double nu = w.poisson_ratio >= -1.0 ? w.poisson_ratio : mat.poisson_ratio;
    ws.model = ContactModel::build(w.laws, {mat.youngs_modulus_Pa, mat.poisson_ratio, e, nu}, registry,
                                   fmt::format("wall '{}'", w.name));
    ws.history.assign(p.size() * ws.model.history_stride(), 0.0);
    ws.touching.assign(p.size(), 0);
    ws.window_cell_force.assign(ws.g.cells, Vec3{});
    // A particle must not start inside a wall.
    for (std::size_t i = 0; i < p.size(); ++i) {
      WallHit h;
      if (wall_contact(ws.g, p.x[i], p.y[i], p.z[i], p.r[i], h) && h.delta > spec.max_overlap_fraction * p.r[i]) {
        throw InputError(fmt::format(
            "particle {} at ({}, {}, {}) m overlaps wall '{}' by {:.3g} of its radius (allowed: up to {}); it is placed "
            "inside the wall",
            i, p.x[i], p.y[i], p.z[i], w.name, h.delta / p.r[i], spec.max_overlap_fraction));
      }
    }
    s->walls.push_back(std::move(ws));
  }
  for (const auto& choice : spec.body_forces) {
    const auto& entry = registry.find_body_force(choice.name);
    auto law = entry.make(check_params(fmt::format("body force '{}'", choice.name), entry.params, choice.params));
    (law->stage() == BodyForceLaw::Stage::additive ? s->additive_forces : s->force_modifiers).push_back(std::move(law));
  }

  // Time step from the stiffest contact: a fraction of the Rayleigh time of the smallest sphere
  // and at most a tenth of the shortest contact.
  const double m_min = mat.density_kg_per_m3 * 4.0 / 3.0 * std::numbers::pi * r_min * r_min * r_min;
  double t_contact = s->pair_model.normal().contact_time(0.5 * m_min, 0.5 * r_min, spec.impact_speed_mps);
  for (const auto& w : s->walls) {
    t_contact = std::min(t_contact, w.model.normal().contact_time(m_min, r_min, spec.impact_speed_mps));
  }
  double dt_rec = t_contact / 10.0;
  if (spec.particle_laws.normal.name == "hertz") {
    dt_rec = std::min(dt_rec, spec.time_step_safety *
                                  rayleigh_time_s(r_min, mat.density_kg_per_m3, mat.youngs_modulus_Pa, mat.poisson_ratio));
  } else {
    dt_rec = std::min(dt_rec, spec.time_step_safety * t_contact);
  }
  s->dt_recommended = dt_rec;
  s->dt = spec.time_step_s > 0.0 ? spec.time_step_s : dt_rec;
  s->wall_window_steps = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(spec.wall_sample_interval_s / s->dt)));
  for (const auto& pr : spec.probes) {
    if (!(pr.interval_s > 0.0)) throw InputError(fmt::format("probe '{}': interval {} s; allowed: > 0", pr.name, pr.interval_s));
    ProbeState ps;
    ps.spec = pr;
    ps.every_steps = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(pr.interval_s / s->dt)));
    s->probes.push_back(std::move(ps));
  }

  s->skin = spec.neighbor_skin_m > 0.0 ? spec.neighbor_skin_m : 0.3 * r_max;
  s->cell_size = 2.0 * r_max + s->skin;
  for (int t = 0; t < s->threads; ++t) s->batches.push_back(std::make_unique<ContactBatch>());
  // The particles now live in s->p; the spec keeps only the set-up.
  s->spec.positions = {};
  s->spec.velocities = {};
  s->spec.radii = {};
  s->spec.rotation_locked = {};
  s->index_of_id.resize(s->p.size());  // ids are the indices until the first sort
  for (std::size_t i = 0; i < s->p.size(); ++i) s->index_of_id[i] = static_cast<std::uint32_t>(i);
  s->rebuild_neighbors();
  s->measure_strain = true;
  s->compute_forces();
  s->measure_strain = false;
  if (s->stats.max_overlap_fraction > spec.max_overlap_fraction) {
    throw InputError(fmt::format("particles overlap by {:.3g} of a radius at the start; allowed: up to {}",
                                 s->stats.max_overlap_fraction, spec.max_overlap_fraction));
  }
  for (auto& w : s->walls) {
    std::fill(w.window_cell_force.begin(), w.window_cell_force.end(), Vec3{});
    w.window_moment = {};
  }
  Simulation sim(std::move(s));
  sim.s_->energy_ref = sim.kinetic_energy_J() + sim.rotational_energy_J() + sim.s_->stats.strain_energy_bound_J;
  sim.s_->potential_ref = sim.potential_energy_J();
  return sim;
}

void Simulation::step(std::uint64_t n_steps) {
  State& s = *s_;
  auto& p = s.p;
  const double h = 0.5 * s.dt;
  for (std::uint64_t it = 0; it < n_steps; ++it) {
    for (auto& w : s.walls) {
      if (w.active && w.spec.removed_at_s && s.t >= *w.spec.removed_at_s) {
        w.active = false;
        std::fill(w.history.begin(), w.history.end(), 0.0);
        std::fill(w.touching.begin(), w.touching.end(), 0);
      }
    }
    const std::size_t n = p.size();
    const double limit2 = 0.25 * s.skin * s.skin;  // rebuild once a particle has moved half the skin
    int moved = 0;
#pragma omp parallel for simd num_threads(s.threads) schedule(static) reduction(| : moved)
    for (std::size_t i = 0; i < n; ++i) {
      p.vx[i] += h * p.fx[i] * p.inv_m[i], p.vy[i] += h * p.fy[i] * p.inv_m[i], p.vz[i] += h * p.fz[i] * p.inv_m[i];
      p.x[i] += s.dt * p.vx[i], p.y[i] += s.dt * p.vy[i], p.z[i] += s.dt * p.vz[i];
      p.wx[i] += h * p.tx[i] * p.inv_I[i], p.wy[i] += h * p.ty[i] * p.inv_I[i], p.wz[i] += h * p.tz[i] * p.inv_I[i];
      const double dx = p.x[i] - s.x_ref[i], dy = p.y[i] - s.y_ref[i], dz = p.z[i] - s.z_ref[i];
      moved |= (p.body[i] < 0 && dx * dx + dy * dy + dz * dz > limit2) ? 1 : 0;  // members: when placed
    }
    if (s.clumps.size()) {
      s.kick_clumps(h);
      moved |= s.move_clump_members(true, limit2);
    }
    if (moved) s.rebuild_neighbors();
    s.compute_forces();
    const std::size_t m = p.size();
    int bad = 0;
#pragma omp parallel for simd num_threads(s.threads) schedule(static) reduction(| : bad)
    for (std::size_t i = 0; i < m; ++i) {
      p.vx[i] += h * p.fx[i] * p.inv_m[i], p.vy[i] += h * p.fy[i] * p.inv_m[i], p.vz[i] += h * p.fz[i] * p.inv_m[i];
      p.wx[i] += h * p.tx[i] * p.inv_I[i], p.wy[i] += h * p.ty[i] * p.inv_I[i], p.wz[i] += h * p.tz[i] * p.inv_I[i];
      bad |= std::isfinite(p.vx[i] + p.vy[i] + p.vz[i] + p.wx[i] + p.wy[i] + p.wz[i]) ? 0 : 1;
    }
    if (s.clumps.size()) {
      s.kick_clumps(h);
      s.move_clump_members(false, limit2);
    }
    s.t += s.dt;
    ++s.steps;
    if (bad) throw s.instability("a particle velocity became infinite or NaN");
    if (s.stats.max_overlap_fraction > s.spec.max_overlap_fraction) {
      throw s.instability(fmt::format("an overlap reached {:.3g} of the particle radius (limit {})", s.stats.max_overlap_fraction,
                                      s.spec.max_overlap_fraction));
    }
    // Energy may not grow without input: the kinetic energy cannot exceed twice what the start
    // (its motion and its contacts' strain) plus the work of gravity could supply (walls are
    // fixed and do no work).
    if (s.steps % 500 == 0) {
      const double ke = kinetic_energy_J() + rotational_energy_J();
      const double supplied = s.energy_ref + std::max(0.0, s.potential_ref - potential_energy_J());
      // Tolerance: the work of gravity over a micrometre on the whole mass (a clump's member
      // spheres share its mass, so clumps count once).
      double scale = 0.0;
      for (std::size_t i = 0; i < m; ++i) scale += p.body[i] < 0 ? p.m[i] : 0.0;
      for (std::size_t k = 0; k < s.clumps.size(); ++k) scale += s.clumps.alive[k] ? s.clumps.mass[k] : 0.0;
      scale *= norm(s.g) * 1e-6;
      if (ke > 2.0 * supplied + scale) {
        throw s.instability(fmt::format(
            "the kinetic energy grew to {:.4g} J with only {:.4g} J supplied (the start's motion and contact strain plus the work of gravity)", ke, supplied));
      }
    }
    // Records.
    for (auto& w : s.walls) {
      if (++w.window_steps < static_cast<int>(s.wall_window_steps)) continue;
      WallSample sample{s.t, {}, {}, w.window_moment * (1.0 / w.window_steps)};
      for (auto& f : w.window_cell_force) {
        sample.cell_force.push_back(f * (1.0 / w.window_steps));
        sample.force += sample.cell_force.back();
        f = {};
      }
      w.samples.push_back(std::move(sample));
      w.window_moment = {};
      w.window_steps = 0;
    }
    for (auto& pr : s.probes) {
      if (s.steps % pr.every_steps != 0) continue;
      ProbeSample ps{s.t, 0, {}, 0.0, 0.0};
      for (std::size_t i = 0; i < m; ++i) {
        if (p.x[i] < pr.spec.min.x || p.x[i] > pr.spec.max.x || p.y[i] < pr.spec.min.y || p.y[i] > pr.spec.max.y ||
            p.z[i] < pr.spec.min.z || p.z[i] > pr.spec.max.z) {
          continue;
        }
        ++ps.n_particles;
        ps.v_mean += Vec3{p.vx[i], p.vy[i], p.vz[i]};
        ps.h_max_m = std::max(ps.h_max_m, p.z[i] + p.r[i]);
        ps.mass_kg += s.mass_share(i);
      }
      if (ps.n_particles) ps.v_mean *= 1.0 / static_cast<double>(ps.n_particles);
      pr.samples.push_back(ps);
    }
  }
}

void Simulation::advance_to(double t_end) {
  const double dt = s_->dt;
  if (t_end <= s_->t) return;
  step(static_cast<std::uint64_t>(std::ceil((t_end - s_->t) / dt - 1e-9)));
}

double Simulation::settle(const std::function<bool(double t_s)>& on_check) {
  State& s = *s_;
  const auto& st = s.spec.settle;
  const std::uint64_t every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(st.check_interval_s / s.dt)));
  const double t0 = s.t;
  while (kinetic_energy_J() >= st.kinetic_energy_J || s.t == t0) {
    if (s.t - t0 > st.max_time_s) {
      throw SettlingTimeout(fmt::format("settling did not end within {} s: kinetic energy {:.3g} J, threshold {:.3g} J",
                                        st.max_time_s, kinetic_energy_J(), st.kinetic_energy_J));
    }
    // The last step of each check measures the contacts' strain: the reference if it ends here.
    if (every > 1) step(every - 1);
    s.measure_strain = true;
    step(1);
    s.measure_strain = false;
    if (on_check && !on_check(s.t - t0)) return s.t - t0;
  }
  const double settle_time = s.t - t0;
  for (auto& w : s.walls) {
    if (w.spec.removed_when_settled) {
      w.active = false;
      std::fill(w.history.begin(), w.history.end(), 0.0);
      std::fill(w.touching.begin(), w.touching.end(), 0);
    }
    w.samples.clear();
    std::fill(w.window_cell_force.begin(), w.window_cell_force.end(), Vec3{});
    w.window_moment = {};
    w.window_steps = 0;
  }
  for (auto& pr : s.probes) pr.samples.clear();
  s.t = 0.0;
  s.steps = 0;
  // The settled pile's contacts hold strain energy that the gate's removal sets free (a
  // polydisperse pile w = ±60 % released about as much again as gravity's work in its first
  // 8 ms and was stopped as unstable): it counts as supplied.
  s.energy_ref = kinetic_energy_J() + rotational_energy_J() + s.stats.strain_energy_bound_J;
  s.potential_ref = potential_energy_J();
  return settle_time;
}

double Simulation::time_s() const { return s_->t; }
double Simulation::mass_share_kg(std::size_t i) const { return s_->mass_share(i); }
double Simulation::time_step_s() const { return s_->dt; }
double Simulation::recommended_time_step_s() const { return s_->dt_recommended; }
std::uint64_t Simulation::steps() const { return s_->steps; }
int Simulation::threads() const { return s_->threads; }
const ParticleArrays& Simulation::particles() const { return s_->p; }
std::size_t Simulation::deleted_particles() const { return s_->deleted; }
double Simulation::deleted_mass_kg() const { return s_->deleted_mass; }
const StepStats& Simulation::last_step() const { return s_->stats; }

double Simulation::kinetic_energy_J() const {
  const auto& p = s_->p;
  const auto& c = s_->clumps;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] < 0) e += 0.5 * p.m[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  }
  for (std::size_t k = 0; k < c.size(); ++k) e += c.alive[k] ? 0.5 * c.mass[k] * dot(c.v[k], c.v[k]) : 0.0;
  return e;
}

double Simulation::rotational_energy_J() const {
  const auto& p = s_->p;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] >= 0) continue;
    e += 0.5 * 0.4 * p.m[i] * p.r[i] * p.r[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
  }
  const auto& c = s_->clumps;
  for (std::size_t k = 0; k < c.size(); ++k) e += c.alive[k] ? 0.5 * dot(clump_omega(c, k), c.L[k]) : 0.0;
  return e;
}

double Simulation::potential_energy_J() const {
  const auto& p = s_->p;
  const auto& g = s_->g;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] < 0) e -= p.m[i] * (g.x * p.x[i] + g.y * p.y[i] + g.z * p.z[i]);
  }
  const auto& c = s_->clumps;
  for (std::size_t k = 0; k < c.size(); ++k) e -= c.alive[k] ? c.mass[k] * dot(g, c.x[k]) : 0.0;
  return e;
}

WallId Simulation::wall(const std::string& name) const {
  for (std::size_t w = 0; w < s_->walls.size(); ++w) {
    if (s_->walls[w].spec.name == name) return {w};
  }
  throw InputError(fmt::format("no wall named '{}'", name));
}

const std::vector<WallSample>& Simulation::wall_samples(WallId id) const { return s_->walls.at(id.index).samples; }

ProbeId Simulation::probe(const std::string& name) const {
  for (std::size_t k = 0; k < s_->probes.size(); ++k) {
    if (s_->probes[k].spec.name == name) return {k};
  }
  throw InputError(fmt::format("no probe named '{}'", name));
}

const std::vector<ProbeSample>& Simulation::probe_samples(ProbeId id) const { return s_->probes.at(id.index).samples; }

}  // namespace rampart::engine
