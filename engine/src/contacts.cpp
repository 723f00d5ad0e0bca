// The force passes of one step. Pairs are processed in fixed blocks of slots, walls in fixed
// blocks of particles; each block fills a ContactBatch, the contact model runs its laws over
// it, and the results are scattered to per-slot arrays (pairs) or straight to the particles of
// the block (walls). Each particle then sums its own contributions in a fixed order, so the
// result is the same bit for bit whatever the number of threads.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include <omp.h>

#include "simulation_state.h"
#include "walls.h"

namespace rampart::engine {

void Simulation::State::compute_forces() {
  const std::size_t n = p.size();
  const int stride = pair_model.history_stride();
  const double ly = spec.domain_max.y - spec.domain_min.y;
  const bool periodic = spec.periodic_y;
  const bool rolling = !reaction_torque.empty();
  double max_overlap = 0.0;
  std::size_t pair_contacts = 0, wall_contacts = 0;

  const std::size_t pair_blocks = pair_block_start.size() - 1;
#pragma omp parallel num_threads(threads) reduction(max : max_overlap) reduction(+ : pair_contacts)
  {
    ContactBatch& b = *batches[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 2)
    for (std::size_t blk = 0; blk < pair_blocks; ++blk) {
      const std::uint32_t owner_begin = pair_block_start[blk], owner_end = pair_block_start[blk + 1];
      // The block owns these particles' forces: start them from gravity.
      for (std::uint32_t i = owner_begin; i < owner_end; ++i) {
        const double mg = p.body[i] < 0 ? p.m[i] : 0.0;  // a clump's weight acts on the clump
        p.fx[i] = mg * g.x, p.fy[i] = mg * g.y, p.fz[i] = mg * g.z;
        p.tx[i] = p.ty[i] = p.tz[i] = 0.0;
      }
      const std::size_t slot_end = pair_off[owner_end];
      for (std::size_t chunk = pair_off[owner_begin]; chunk < slot_end; chunk += block_size) {
      b.n = 0;
      b.dt = dt;
      b.wall = false;
      std::uint32_t slot_of[block_size];
      const std::size_t end = std::min(slot_end, chunk + block_size);
      for (std::size_t k = chunk; k < end; ++k) {
        const std::uint32_t i = pair_i[k], j = pair_j[k];
        const double dx = p.x[i] - p.x[j], dz = p.z[i] - p.z[j];
        double dy = p.y[i] - p.y[j];
        if (periodic) dy -= ly * std::nearbyint(dy / ly);
        const double rs = p.r[i] + p.r[j];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (d2 >= rs * rs) {
          if (pair_active[k]) {  // just separated: forget the history
            pair_active[k] = 0;
            for (int c = 0; c < stride; ++c) pair_history[k * stride + c] = 0.0;
          }
          continue;
        }
        pair_active[k] = 1;
        const std::size_t e = b.n++;
        slot_of[e] = static_cast<std::uint32_t>(k);
        const double d = std::sqrt(d2);
        const double nx = dx / d, ny = dy / d, nz = dz / d;
        const double delta = rs - d;
        const double ai = p.r[i] - 0.5 * delta, aj = p.r[j] - 0.5 * delta;
        b.nx[e] = nx, b.ny[e] = ny, b.nz[e] = nz;
        b.delta[e] = delta;
        b.r_eff[e] = p.r[i] * p.r[j] / rs;
        b.m_eff[e] = p.m[i] * p.m[j] / (p.m[i] + p.m[j]);
        b.ai[e] = ai, b.aj[e] = aj;
        // Velocity of i's contact point relative to j's: v + ω × (contact point − centre).
        const double vrx = p.vx[i] - p.vx[j] - ai * (p.wy[i] * nz - p.wz[i] * ny) - aj * (p.wy[j] * nz - p.wz[j] * ny);
        const double vry = p.vy[i] - p.vy[j] - ai * (p.wz[i] * nx - p.wx[i] * nz) - aj * (p.wz[j] * nx - p.wx[j] * nz);
        const double vrz = p.vz[i] - p.vz[j] - ai * (p.wx[i] * ny - p.wy[i] * nx) - aj * (p.wx[j] * ny - p.wy[j] * nx);
        const double vn = -(vrx * nx + vry * ny + vrz * nz);
        b.vn[e] = vn;
        b.vtx[e] = vrx + vn * nx, b.vty[e] = vry + vn * ny, b.vtz[e] = vrz + vn * nz;
        b.wrx[e] = p.wx[i] - p.wx[j], b.wry[e] = p.wy[i] - p.wy[j], b.wrz[e] = p.wz[i] - p.wz[j];
        b.history[e] = stride ? &pair_history[k * stride] : nullptr;
        max_overlap = std::max(max_overlap, delta / std::min(p.r[i], p.r[j]));
      }
      pair_contacts += b.n;
      pair_model.apply(b);
      for (std::size_t e = 0; e < b.n; ++e) {
        const std::size_t k = slot_of[e];
        const std::uint32_t i = pair_i[k];
        const double nx = b.nx[e], ny = b.ny[e], nz = b.nz[e];
        const double ftx = b.ftx[e], fty = b.fty[e], ftz = b.ftz[e];
        const double fx = b.fn[e] * nx + ftx, fy = b.fn[e] * ny + fty, fz = b.fn[e] * nz + ftz;
        // Torque of the tangential force about each centre: (−a·n) × F_t for both bodies.
        const double cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;
        p.fx[i] += fx, p.fy[i] += fy, p.fz[i] += fz;
        p.tx[i] += -b.ai[e] * cx + b.mrx[e], p.ty[i] += -b.ai[e] * cy + b.mry[e], p.tz[i] += -b.ai[e] * cz + b.mrz[e];
        double* rj = &reaction[3 * k];
        rj[0] = -fx, rj[1] = -fy, rj[2] = -fz;
        if (rolling) {
          double* mj = &reaction_torque[3 * k];
          mj[0] = -b.mrx[e], mj[1] = -b.mry[e], mj[2] = -b.mrz[e];
        }
      }
      }
    }
  }

  // Each particle adds the reactions of the pairs in which it is the second, in slot order. The
  // reaction −F acts at the contact point, a_j·n from j's centre (n from j to i, as in the pair
  // pass): its torque about j is a_j·(n × −F); the tangential part alone has a moment, so this
  // is the pair pass's −a_j·(n × F_t).
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t j = 0; j < n; ++j) {
    double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
    for (std::uint32_t q = rev_off[j]; q < rev_off[j + 1]; ++q) {
      const std::uint32_t k = rev_slot[q];
      if (!pair_active[k]) continue;
      const std::uint32_t i = pair_i[k];
      const double dx = p.x[i] - p.x[j], dz = p.z[i] - p.z[j];
      double dy = p.y[i] - p.y[j];
      if (periodic) dy -= ly * std::nearbyint(dy / ly);
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      // a_j/d: the lever a_j = r_j − δ/2 with δ = r_i + r_j − d, over d to scale (dx, dy, dz) to a_j·n.
      const double s = 0.5 * (p.r[j] - p.r[i] + d) / d;
      const double* rj = &reaction[3 * k];
      fx += rj[0], fy += rj[1], fz += rj[2];
      tx += s * (dy * rj[2] - dz * rj[1]), ty += s * (dz * rj[0] - dx * rj[2]), tz += s * (dx * rj[1] - dy * rj[0]);
      if (rolling) {
        const double* mj = &reaction_torque[3 * k];
        tx += mj[0], ty += mj[1], tz += mj[2];
      }
    }
    p.fx[j] += fx, p.fy[j] += fy, p.fz[j] += fz;
    p.tx[j] += tx, p.ty[j] += ty, p.tz[j] += tz;
  }

  // Walls, per block of particles: forces go to the block's own particles; the wall's share is
  // summed per block and reduced in block order below.
  std::size_t partial_stride = 0;
  std::vector<std::size_t> wall_offset(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) {
    wall_offset[w] = partial_stride;
    partial_stride += 3 * walls[w].g.cells + 3;
  }
  const std::size_t particle_blocks = (n + block_size - 1) / block_size;
  wall_partials.assign(particle_blocks * partial_stride, 0.0);
#pragma omp parallel num_threads(threads) reduction(max : max_overlap) reduction(+ : wall_contacts)
  {
    ContactBatch& b = *batches[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 1)
    for (std::size_t blk = 0; blk < particle_blocks; ++blk) {
      const std::size_t begin = blk * block_size, end = std::min(n, begin + block_size);
      Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
      double r_max = 0.0;
      for (std::size_t i = begin; i < end; ++i) {
        lo = {std::min(lo.x, p.x[i]), std::min(lo.y, p.y[i]), std::min(lo.z, p.z[i])};
        hi = {std::max(hi.x, p.x[i]), std::max(hi.y, p.y[i]), std::max(hi.z, p.z[i])};
        r_max = std::max(r_max, p.r[i]);
      }
      for (std::size_t w = 0; w < walls.size(); ++w) {
        WallState& wall = walls[w];
        if (!wall.active) continue;
        const int ws = wall.model.history_stride();
        if (!wall_may_touch(wall.g, lo, hi, r_max)) {
          // No particle of this block reaches the wall: only forget the histories of those
          // that touched it in the last step, as the full test would.
          for (std::size_t i = begin; i < end; ++i) {
            if (wall.touching[i]) {
              wall.touching[i] = 0;
              for (int c = 0; c < ws; ++c) wall.history[i * ws + c] = 0.0;
            }
          }
          continue;
        }
        b.n = 0;
        b.dt = dt;
        b.wall = true;
        std::uint32_t particle_of[block_size];
        int cell_of[block_size];
        const auto gather = [&](auto shape) {
        for (std::size_t i = begin; i < end; ++i) {
          WallHit h;
          if (!wall_contact_as<decltype(shape)::value>(wall.g, p.x[i], p.y[i], p.z[i], p.r[i], h)) {
            if (wall.touching[i]) {  // just separated: forget the history
              wall.touching[i] = 0;
              for (int c = 0; c < ws; ++c) wall.history[i * ws + c] = 0.0;
            }
            continue;
          }
          wall.touching[i] = 1;
          const std::size_t e = b.n++;
          particle_of[e] = static_cast<std::uint32_t>(i);
          cell_of[e] = h.cell;
          const double nx = h.nx, ny = h.ny, nz = h.nz, ai = p.r[i] - 0.5 * h.delta;
          b.nx[e] = nx, b.ny[e] = ny, b.nz[e] = nz;
          b.delta[e] = h.delta;
          b.r_eff[e] = p.r[i];
          b.m_eff[e] = p.m[i];
          b.ai[e] = ai, b.aj[e] = 0.0;
          const double vrx = p.vx[i] - ai * (p.wy[i] * nz - p.wz[i] * ny);
          const double vry = p.vy[i] - ai * (p.wz[i] * nx - p.wx[i] * nz);
          const double vrz = p.vz[i] - ai * (p.wx[i] * ny - p.wy[i] * nx);
          const double vn = -(vrx * nx + vry * ny + vrz * nz);
          b.vn[e] = vn;
          b.vtx[e] = vrx + vn * nx, b.vty[e] = vry + vn * ny, b.vtz[e] = vrz + vn * nz;
          b.wrx[e] = p.wx[i], b.wry[e] = p.wy[i], b.wrz[e] = p.wz[i];
          b.history[e] = ws ? &wall.history[i * ws] : nullptr;
          max_overlap = std::max(max_overlap, h.delta / p.r[i]);
        }
        };
        switch (wall.g.shape) {
          case WallShape::plane: gather(std::integral_constant<WallShape, WallShape::plane>{}); break;
          case WallShape::rectangle: gather(std::integral_constant<WallShape, WallShape::rectangle>{}); break;
          case WallShape::box: gather(std::integral_constant<WallShape, WallShape::box>{}); break;
          case WallShape::mesh: gather(std::integral_constant<WallShape, WallShape::mesh>{}); break;
        }
        wall_contacts += b.n;
        wall.model.apply(b);
        double* part = &wall_partials[blk * partial_stride + wall_offset[w]];
        double* moment = part + 3 * wall.g.cells;
        for (std::size_t e = 0; e < b.n; ++e) {
          const std::size_t i = particle_of[e];
          const double nx = b.nx[e], ny = b.ny[e], nz = b.nz[e];
          const double fx = b.fn[e] * nx + b.ftx[e], fy = b.fn[e] * ny + b.fty[e], fz = b.fn[e] * nz + b.ftz[e];
          p.fx[i] += fx, p.fy[i] += fy, p.fz[i] += fz;
          const double cx = ny * b.ftz[e] - nz * b.fty[e], cy = nz * b.ftx[e] - nx * b.ftz[e],
                       cz = nx * b.fty[e] - ny * b.ftx[e];
          p.tx[i] += -b.ai[e] * cx + b.mrx[e], p.ty[i] += -b.ai[e] * cy + b.mry[e], p.tz[i] += -b.ai[e] * cz + b.mrz[e];
          // The wall gets the reaction, at the contact point.
          double* cell = part + 3 * cell_of[e];
          cell[0] -= fx, cell[1] -= fy, cell[2] -= fz;
          const double qx = p.x[i] - b.ai[e] * nx - wall.g.p.x, qy = p.y[i] - b.ai[e] * ny - wall.g.p.y,
                       qz = p.z[i] - b.ai[e] * nz - wall.g.p.z;
          moment[0] -= qy * fz - qz * fy, moment[1] -= qz * fx - qx * fz, moment[2] -= qx * fy - qy * fx;
        }
      }
      for (const auto& law : additive_forces) law->apply(p, begin, end);
      for (const auto& law : force_modifiers) law->apply(p, begin, end);
    }
  }
  for (std::size_t w = 0; w < walls.size(); ++w) {
    WallState& wall = walls[w];
    for (std::size_t blk = 0; blk < particle_blocks; ++blk) {
      const double* part = &wall_partials[blk * partial_stride + wall_offset[w]];
      for (int c = 0; c < wall.g.cells; ++c) {
        wall.window_cell_force[c] += Vec3{part[3 * c], part[3 * c + 1], part[3 * c + 2]};
      }
      wall.window_moment += Vec3{part[3 * wall.g.cells], part[3 * wall.g.cells + 1], part[3 * wall.g.cells + 2]};
    }
  }
  stats.max_overlap_fraction = max_overlap;
  stats.pair_contacts = pair_contacts;
  stats.wall_contacts = wall_contacts;
}

}  // namespace rampart::engine
