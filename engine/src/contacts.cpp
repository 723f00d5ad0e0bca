// The force passes of one step. Pairs are processed in fixed blocks of slots, walls in fixed
// blocks of particles; each block fills a ContactBatch, the contact model runs its laws over
// it, and the results are scattered: to the pair's owner, to the partner's reaction sums, or
// straight to the particles of the block (walls). Every particle's contributions are summed in
// a fixed order, so the result is the same bit for bit whatever the number of threads.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include <omp.h>

#include "simulation_state.h"
#include "walls.h"

namespace rampart::engine {

namespace {

// A batch's share of StepStats::strain_energy_bound_J, after its law has set F_n.
double strain_bound_J(const ContactBatch& b) {
  double s = 0.0;
  for (std::size_t e = 0; e < b.n; ++e) s += std::max(0.0, b.fn[e]) * b.delta[e];
  return s;
}

}  // namespace

void Simulation::State::compute_forces() {
  const std::size_t n = p.size();
  const int stride = pair_model.history_stride();
  const double ly = spec.domain_max.y - spec.domain_min.y;
  // Adds a reaction to its partner's sums: the force, its torque, then the rolling torque (when
  // the model has a rolling law) — the order the sums had when the partner gathered them itself.
  const bool rolling = pair_model.spec().rolling.has_value();
  const auto add_reaction = [this, rolling](const DeferredReaction& r) {
    reaction_fx[r.j] += r.f[0], reaction_fy[r.j] += r.f[1], reaction_fz[r.j] += r.f[2];
    reaction_tx[r.j] += r.t[0], reaction_ty[r.j] += r.t[1], reaction_tz[r.j] += r.t[2];
    if (rolling) reaction_tx[r.j] += r.m[0], reaction_ty[r.j] += r.m[1], reaction_tz[r.j] += r.m[2];
  };
  const bool periodic = spec.periodic_y;
  // The arrays of the pair pass as raw pointers: its byte stores (the contact flags) would
  // otherwise make the compiler reload every array's address after each one.
  const double *const px = p.x.data(), *const py = p.y.data(), *const pz = p.z.data();
  const double *const pvx = p.vx.data(), *const pvy = p.vy.data(), *const pvz = p.vz.data();
  const double *const pwx = p.wx.data(), *const pwy = p.wy.data(), *const pwz = p.wz.data();
  const double *const pr = p.r.data(), *const pm = p.m.data();
  const std::uint32_t *const pair_off_ = pair_off.data(), *const pair_j_ = pair_j.data();
  std::uint8_t* const active = pair_active.data();
  double* const history = pair_history.data();
  double max_overlap = 0.0, strain = 0.0;
  std::size_t pair_contacts = 0, wall_contacts = 0;

#pragma omp parallel num_threads(threads) reduction(max : max_overlap) reduction(+ : pair_contacts, strain)
  {
    const int thread = omp_get_thread_num(), team = omp_get_num_threads();
    ContactBatch& b = *batches[thread];
    std::vector<DeferredReaction>* deferred = nullptr;  // the list of the run being processed
    std::uint32_t slot_of[block_size], owner_of[block_size];
    // Per contact: d = x_i − x_j and the lever a_j/|d| for the partner's torque.
    double sep_x[block_size], sep_y[block_size], sep_z[block_size], lever_j[block_size];
    // The owner's force and torque go to the particle, the partner's reaction to its reaction
    // sums (or, for a partner whose pairs span two runs, to the run's deferred list).
    std::size_t queued = 0;  // contacts found since the last batch ran
    double sep_d2[block_size];
    const auto fill_batch = [&] {
      for (std::size_t e = 0; e < queued; ++e) {
        const std::uint32_t i = owner_of[e], k = slot_of[e], j = pair_j_[k];
        const double dx = sep_x[e], dy = sep_y[e], dz = sep_z[e];
        const double rs = pr[i] + pr[j];
        const double d = std::sqrt(sep_d2[e]);
        const double nx = dx / d, ny = dy / d, nz = dz / d;
        const double delta = rs - d;
        const double ai = pr[i] - 0.5 * delta, aj = pr[j] - 0.5 * delta;
        b.nx[e] = nx, b.ny[e] = ny, b.nz[e] = nz;
        b.delta[e] = delta;
        b.r_eff[e] = pr[i] * pr[j] / rs;
        b.m_eff[e] = pm[i] * pm[j] / (pm[i] + pm[j]);
        b.a_contact[e] = std::sqrt(b.r_eff[e] * delta);
        // a_j/|d|: the lever a_j = r_j − δ/2 with δ = r_i + r_j − |d|, over |d| to scale d to a_j·n.
        lever_j[e] = 0.5 * (pr[j] - pr[i] + d) / d;
        b.ai[e] = ai, b.aj[e] = aj;
        // Velocity of i's contact point relative to j's: v + ω × (contact point − centre).
        const double vrx = pvx[i] - pvx[j] - ai * (pwy[i] * nz - pwz[i] * ny) - aj * (pwy[j] * nz - pwz[j] * ny);
        const double vry = pvy[i] - pvy[j] - ai * (pwz[i] * nx - pwx[i] * nz) - aj * (pwz[j] * nx - pwx[j] * nz);
        const double vrz = pvz[i] - pvz[j] - ai * (pwx[i] * ny - pwy[i] * nx) - aj * (pwx[j] * ny - pwy[j] * nx);
        const double vn = -(vrx * nx + vry * ny + vrz * nz);
        b.vn[e] = vn;
        b.vtx[e] = vrx + vn * nx, b.vty[e] = vry + vn * ny, b.vtz[e] = vrz + vn * nz;
        b.wrx[e] = pwx[i] - pwx[j], b.wry[e] = pwy[i] - pwy[j], b.wrz[e] = pwz[i] - pwz[j];
        b.history[e] = stride ? &history[static_cast<std::size_t>(k) * stride] : nullptr;
        const double r_min = std::min(pr[i], pr[j]);
        if (delta > max_overlap * r_min) max_overlap = delta / r_min;
      }
      b.n = queued;
      queued = 0;
    };
    const auto run_batch = [&] {
      fill_batch();
      pair_contacts += b.n;
      pair_model.apply(b);
      for (std::size_t e = 0; e < b.n; ++e) {
        const std::uint32_t i = owner_of[e], j = pair_j[slot_of[e]];
        const double nx = b.nx[e], ny = b.ny[e], nz = b.nz[e];
        const double ftx = b.ftx[e], fty = b.fty[e], ftz = b.ftz[e];
        const double fx = b.fn[e] * nx + ftx, fy = b.fn[e] * ny + fty, fz = b.fn[e] * nz + ftz;
        // Torque of the tangential force about i's centre: (−a_i·n) × F_t.
        const double cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;
        p.fx[i] += fx, p.fy[i] += fy, p.fz[i] += fz;
        p.tx[i] += -b.ai[e] * cx + b.mrx[e], p.ty[i] += -b.ai[e] * cy + b.mry[e], p.tz[i] += -b.ai[e] * cz + b.mrz[e];
        // The reaction −F acts at a_j·n from j's centre: its torque about j is (a_j/|d|)·(d × −F)
        // (only the tangential part has a moment); the rolling torque's reaction comes after it.
        const double rx = -fx, ry = -fy, rz = -fz, s = lever_j[e];
        const double dx = sep_x[e], dy = sep_y[e], dz = sep_z[e];
        const DeferredReaction r{j, {rx, ry, rz}, {s * (dy * rz - dz * ry), s * (dz * rx - dx * rz), s * (dx * ry - dy * rx)},
                                 {-b.mrx[e], -b.mry[e], -b.mrz[e]}};
        if (reaction_shared[j]) {
          deferred->push_back(r);
        } else {
          add_reaction(r);
        }
      }
      if (measure_strain) strain += strain_bound_J(b);
      b.n = 0;
    };
    b.n = 0;
    b.dt = dt;
    b.wall = false;
    // Each run of blocks is taken by one thread, in order, so that every partner's reactions are
    // summed in slot order (see reaction_shared). There is one run per configured thread; should
    // OpenMP give fewer, a thread takes several runs.
    for (int run = thread; run < threads; run += team) {
      deferred = &deferred_reactions[run];
      deferred->clear();
      for (std::uint32_t blk = run_block_start[run]; blk < run_block_start[run + 1]; ++blk) {
        const std::uint32_t owner_begin = pair_block_start[blk], owner_end = pair_block_start[blk + 1];
        // The block owns these particles' forces: start them from gravity.
        for (std::uint32_t i = owner_begin; i < owner_end; ++i) {
          const double mg = p.body[i] < 0 ? p.m[i] : 0.0;  // a clump's weight acts on the clump
          p.fx[i] = mg * g.x, p.fy[i] = mg * g.y, p.fz[i] = mg * g.z;
          p.tx[i] = p.ty[i] = p.tz[i] = 0.0;
        }
        for (std::uint32_t i = owner_begin; i < owner_end; ++i) {
          const double xi = px[i], yi = py[i], zi = pz[i], ri = pr[i];
          for (std::uint32_t k = pair_off_[i], k_end = pair_off_[i + 1]; k < k_end; ++k) {
            const std::uint32_t j = pair_j_[k];
            const double dx = xi - px[j], dz = zi - pz[j];
            double dy = yi - py[j];
            if (periodic) dy -= ly * std::nearbyint(dy / ly);
            const double rs = ri + pr[j];
            const double d2 = dx * dx + dy * dy + dz * dz;
            const bool touching = d2 < rs * rs;
            // Recorded without a branch (about one slot in five is in contact, too irregular
            // to predict); the geometry is filled for the whole batch when it runs.
            slot_of[queued] = k, owner_of[queued] = i;
            sep_x[queued] = dx, sep_y[queued] = dy, sep_z[queued] = dz, sep_d2[queued] = d2;
            queued += touching;
            if (active[k] & !touching) [[unlikely]] {  // just separated (rare): forget the history
              for (int c = 0; c < stride; ++c) history[static_cast<std::size_t>(k) * stride + c] = 0.0;
            }
            active[k] = touching;
            if (queued == block_size) run_batch();
          }
        }
      }
      run_batch();  // the run's last contacts, before the next run's list is chosen
    }
    // A batch may span the blocks of a run (each owner's forces were started from gravity in
    // its own block before any of its contacts is scattered); the laws act contact by contact,
    // so where a batch ends does not change any result.
  }
  // The partners whose pairs span runs: their reactions in run order, which is slot order, so
  // each is the same sum as on one thread.
  for (const auto& list : deferred_reactions) {
    for (const auto& r : list) add_reaction(r);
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
#pragma omp parallel num_threads(threads) reduction(max : max_overlap) reduction(+ : wall_contacts, strain)
  {
    ContactBatch& b = *batches[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 1)
    for (std::size_t blk = 0; blk < particle_blocks; ++blk) {
      const std::size_t begin = blk * block_size, end = std::min(n, begin + block_size);
      // The reactions of the pairs in which these particles are the partner join their own
      // contact forces, and the sums are emptied for the next step.
      for (std::size_t i = begin; i < end; ++i) {
        p.fx[i] += reaction_fx[i], p.fy[i] += reaction_fy[i], p.fz[i] += reaction_fz[i];
        p.tx[i] += reaction_tx[i], p.ty[i] += reaction_ty[i], p.tz[i] += reaction_tz[i];
        reaction_fx[i] = reaction_fy[i] = reaction_fz[i] = reaction_tx[i] = reaction_ty[i] = reaction_tz[i] = 0.0;
      }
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
          b.a_contact[e] = std::sqrt(p.r[i] * h.delta);
          b.ai[e] = ai, b.aj[e] = 0.0;
          const double vrx = p.vx[i] - ai * (p.wy[i] * nz - p.wz[i] * ny);
          const double vry = p.vy[i] - ai * (p.wz[i] * nx - p.wx[i] * nz);
          const double vrz = p.vz[i] - ai * (p.wx[i] * ny - p.wy[i] * nx);
          const double vn = -(vrx * nx + vry * ny + vrz * nz);
          b.vn[e] = vn;
          b.vtx[e] = vrx + vn * nx, b.vty[e] = vry + vn * ny, b.vtz[e] = vrz + vn * nz;
          b.wrx[e] = p.wx[i], b.wry[e] = p.wy[i], b.wrz[e] = p.wz[i];
          b.history[e] = ws ? &wall.history[i * ws] : nullptr;
          if (h.delta > max_overlap * p.r[i]) max_overlap = h.delta / p.r[i];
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
        if (measure_strain) strain += strain_bound_J(b);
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
  stats.strain_energy_bound_J = strain;
  stats.pair_contacts = pair_contacts;
  stats.wall_contacts = wall_contacts;
  stats.pair_slots = pair_j.size();
  stats.rebuilds = rebuilds;
}

}  // namespace rampart::engine
