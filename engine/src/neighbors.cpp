// Cell lists and the Verlet pair list with a skin: rebuilt when any particle has moved more
// than half the skin since the last build, so every pair that can touch before the next build
// is in the list. At each rebuild the particles are re-sorted by cell (locality for the hot
// loops), particles outside the domain are deleted, and contact histories follow their pairs by
// particle id. Everything here is deterministic and independent of the thread count.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <rampart/engine/error.h>

#include "simulation_state.h"

namespace rampart::engine {

namespace {

bool row_is_zero(const double* row, int stride) {
  for (int c = 0; c < stride; ++c) {
    if (row[c] != 0.0) return false;
  }
  return true;
}

}  // namespace

void Simulation::State::rebuild_neighbors() {
  ++rebuilds;
  const auto& dmin = spec.domain_min;
  const auto& dmax = spec.domain_max;
  const double ly = dmax.y - dmin.y;
  const std::size_t n_old = p.size();

  // Contact histories of the old pairs, keyed by the particle ids.
  const int stride = pair_model.history_stride();
  struct OldContact {
    std::uint32_t id_a, id_b;  // its history is row k of old_history for old_contacts[k]
  };
  std::vector<OldContact> old_contacts;
  std::vector<double> old_history;  // only the rows of the old contacts, compactly
  if (stride > 0) {
    std::size_t active = 0;
    for (std::size_t k = 0; k < pair_j.size(); ++k) active += pair_active[k];
    old_contacts.reserve(active);
    old_history.reserve(active * static_cast<std::size_t>(stride));
    for (std::size_t i = 0; i + 1 < pair_off.size(); ++i) {
      for (std::size_t k = pair_off[i]; k < pair_off[i + 1]; ++k) {
        if (pair_active[k] && !row_is_zero(&pair_history[k * stride], stride)) {
          old_contacts.push_back({p.id[i], p.id[pair_j[k]]});
          old_history.insert(old_history.end(), &pair_history[k * stride], &pair_history[k * stride] + stride);
        }
      }
    }
  }
  // The old list's arrays are not needed past this point: freed now, so that they do not
  // coexist with the new ones at the peak of the rebuild (docs/benchmarks.md, memory).
  const std::size_t old_pairs = pair_j.size();
  pair_history = {}, pair_j = {}, pair_active = {};

  const auto in_domain = [&](double x, double y, double z) {
    return x >= dmin.x && x <= dmax.x && y >= dmin.y && y <= dmax.y && z >= dmin.z && z <= dmax.z && std::isfinite(x + y + z);
  };
  // A clump goes with its centre of mass: it leaves the domain (all its members are deleted)
  // when the centre does. Across a periodic width its centre is wrapped and its members placed
  // around it, so they may lie outside the width by less than the clump's size — within the
  // edge cell, where the wrapped stencil and the minimum image find their partners — and keep
  // the positions the next step gives them (no jump against the reference positions).
  auto& cl = clumps;
  for (std::size_t k = 0; k < cl.size(); ++k) {
    if (!cl.alive[k]) continue;
    if (spec.periodic_y) {
      const double shift = ly * std::floor((cl.x[k].y - dmin.y) / ly);
      if (shift != 0.0) {
        cl.x[k].y -= shift;
        for (std::uint32_t id = cl.member_begin[k]; id < cl.member_begin[k + 1]; ++id) p.y[index_of_id[id]] -= shift;
      }
    }
    if (!in_domain(cl.x[k].x, cl.x[k].y, cl.x[k].z)) {
      cl.alive[k] = 0;
      deleted += cl.member_begin[k + 1] - cl.member_begin[k];
      deleted_mass += cl.mass[k];
    }
  }
  // Keep the particles inside the domain; wrap the periodic direction.
  std::vector<std::uint32_t> keep;
  keep.reserve(n_old);
  double xlo = 1e300, ylo = 1e300, zlo = 1e300, xhi = -1e300, yhi = -1e300, zhi = -1e300;
  for (std::size_t i = 0; i < n_old; ++i) {
    const bool member = p.body[i] >= 0;
    if (member) {
      if (!cl.alive[p.body[i]]) continue;  // counted with its clump above
    } else {
      if (spec.periodic_y) p.y[i] -= ly * std::floor((p.y[i] - dmin.y) / ly);
    }
    // A member of a clump still in the domain stays (its clump's centre was tested above).
    const bool inside = member || in_domain(p.x[i], p.y[i], p.z[i]);
    if (!inside) {
      ++deleted;
      deleted_mass += p.m[i];
      continue;
    }
    keep.push_back(static_cast<std::uint32_t>(i));
    xlo = std::min(xlo, p.x[i]), xhi = std::max(xhi, p.x[i]);
    ylo = std::min(ylo, p.y[i]), yhi = std::max(yhi, p.y[i]);
    zlo = std::min(zlo, p.z[i]), zhi = std::max(zhi, p.z[i]);
  }
  const std::size_t n = keep.size();

  // Grid over the particles' bounding box (the domain across y when periodic).
  double cs = cell_size;
  if (spec.periodic_y) {
    ylo = dmin.y;
    yhi = dmax.y;
  }
  if (n == 0) xlo = ylo = zlo = 0, xhi = yhi = zhi = 0;
  const auto cells_along = [&](double lo, double hi) { return std::max(1, static_cast<int>((hi - lo) / cs) + 1); };
  // Keep the grid at most a few cells per particle even when a few particles fly far.
  while (static_cast<double>(cells_along(xlo, xhi)) * cells_along(ylo, yhi) * cells_along(zlo, zhi) >
         8.0 * static_cast<double>(n) + 64.0) {
    cs *= 1.5;
  }
  grid_min = {xlo, ylo, zlo};
  ncx = cells_along(xlo, xhi);
  ncz = cells_along(zlo, zhi);
  if (spec.periodic_y) {
    // Across a periodic width the cells keep the interaction size: the coarsening above is for
    // particles spread far along x and z, and must not leave fewer than 3 cells across y.
    ncy = std::max(1, static_cast<int>(ly / cell_size));
    if (ncy < 3) {
      throw InputError(fmt::format(
          "periodic width {} m is less than 3 neighbour cells of {} m (2 x largest radius + skin); allowed: a "
          "periodic width of at least {} m",
          format_value(ly), format_value(cell_size), format_value(3 * cell_size)));
    }
  } else {
    ncy = cells_along(ylo, yhi);
  }
  const double csy = spec.periodic_y ? ly / ncy : cs;
  const auto cell_of = [&](std::size_t i) {
    const int cx = std::clamp(static_cast<int>((p.x[i] - grid_min.x) / cs), 0, ncx - 1);
    const int cy = std::clamp(static_cast<int>((p.y[i] - grid_min.y) / csy), 0, ncy - 1);
    const int cz = std::clamp(static_cast<int>((p.z[i] - grid_min.z) / cs), 0, ncz - 1);
    return (static_cast<std::size_t>(cz) * ncy + cy) * ncx + cx;
  };
  const std::size_t n_cells = static_cast<std::size_t>(ncx) * ncy * ncz;

  // Counting sort of the kept particles by cell.
  std::vector<std::uint32_t> cell_start(n_cells + 1, 0);
  std::vector<std::uint32_t> cell_idx(n);
  for (std::size_t k = 0; k < n; ++k) {
    cell_idx[k] = static_cast<std::uint32_t>(cell_of(keep[k]));
    ++cell_start[cell_idx[k] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_start[c + 1] += cell_start[c];
  std::vector<std::uint32_t> order(n);
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t k = 0; k < n; ++k) order[fill[cell_idx[k]]++] = keep[k];
  }
  p.permute(order);
  for (auto& w : walls) {
    const int ws = w.model.history_stride();
    std::vector<std::uint8_t> touching(n);
    for (std::size_t k = 0; k < n; ++k) touching[k] = w.touching[order[k]];
    w.touching.swap(touching);
    if (ws == 0) continue;
    std::vector<double> h(n * ws);
    for (std::size_t k = 0; k < n; ++k) std::copy_n(&w.history[order[k] * ws], ws, &h[k * ws]);
    w.history.swap(h);
  }
  keep = {}, cell_idx = {}, order = {};  // scratch of the sort, freed before the pair list grows

  // Half pair list with a half stencil: each particle meets the later particles of its own cell
  // and every particle of the 13 cells "ahead" of it, so each pair is found once, in one
  // distance pass.
  const double reach = skin;
  static constexpr int ahead[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0},  {-1, -1, 1}, {0, -1, 1}, {1, -1, 1},
                                       {-1, 0, 1}, {0, 0, 1},  {1, 0, 1},  {-1, 1, 1}, {0, 1, 1},   {1, 1, 1}};
  // Raw pointers and the owner's values in locals: the pushes of the found pairs would otherwise
  // make the compiler reload every array's address for each candidate.
  const double *const px = p.x.data(), *const py = p.y.data(), *const pz = p.z.data(), *const pr = p.r.data();
  const std::int32_t* const pbody = p.body.data();
  const std::uint32_t* const cstart = cell_start.data();
  const bool periodic = spec.periodic_y;
  // The cells a particle meets: its own (from the next particle on) and the 13 ahead of it.
  // The particles are in cell order, so the 13 ranges are found once per cell, not per particle.
  struct Ranges {
    std::uint32_t begin[14], end[14];
    int n = 0;
    std::uint32_t candidates = 0;
  };
  const auto ahead_of = [=, gx = ncx, gy = ncy, gz = ncz](std::size_t cell) {
    Ranges rg;
    rg.n = 1;  // slot 0: the particle's own cell, set per particle
    const int cx = static_cast<int>(cell % static_cast<std::size_t>(gx));
    const int cy = static_cast<int>(cell / static_cast<std::size_t>(gx) % static_cast<std::size_t>(gy));
    const int cz = static_cast<int>(cell / (static_cast<std::size_t>(gx) * static_cast<std::size_t>(gy)));
    for (const auto& o : ahead) {
      const int x = cx + o[0], z = cz + o[2];
      int y = cy + o[1];
      if (x < 0 || x >= gx || z < 0 || z >= gz) continue;
      if (periodic) {
        y = (y + gy) % gy;
      } else if (y < 0 || y >= gy) {
        continue;
      }
      const std::size_t c = (static_cast<std::size_t>(z) * gy + y) * gx + x;
      if (cstart[c] >= cstart[c + 1]) continue;
      rg.begin[rg.n] = cstart[c], rg.end[rg.n] = cstart[c + 1], ++rg.n;
      rg.candidates += cstart[c + 1] - cstart[c];
    }
    return rg;
  };
  // Writes i's partners within reach to out (room for the ranges' candidates), in scan order,
  // without a branch per candidate (a hit is about one candidate in five, too irregular to
  // predict).
  const auto partners_of = [=](std::size_t i, const Ranges& rg, std::uint32_t* out) {
    const double xi = px[i], yi = py[i], zi = pz[i], ri = pr[i];
    const std::int32_t bi = pbody[i];
    std::uint32_t found = 0;
    for (int c = 0; c < rg.n; ++c) {
      for (std::uint32_t j = rg.begin[c]; j < rg.end[c]; ++j) {
        const double ex = xi - px[j], ez = zi - pz[j];
        double ey = yi - py[j];
        if (periodic) ey -= ly * std::nearbyint(ey / ly);
        const double lim = ri + pr[j] + reach;
        const bool same_clump = bi >= 0 && bi == pbody[j];  // spheres of one clump never touch
        out[found] = j;
        found += static_cast<std::uint32_t>((ex * ex + ey * ey + ez * ez < lim * lim) & !same_clump);
      }
    }
    return found;
  };
  // The particles are scanned in chunks taken by the threads as they come free (the dense bed
  // has more candidates per particle than the dilute flow above it); each chunk keeps its pairs
  // in particle order and the chunks are joined in order, so the list does not depend on the
  // thread count.
  constexpr std::size_t scan_chunk = 256;
  const std::size_t n_chunks = (n + scan_chunk - 1) / scan_chunk;
  std::vector<std::vector<std::uint32_t>> found(n_chunks);
  std::vector<std::uint32_t> count(n);
  // Size from the last list's density so the buffers do not grow by doubling.
  const double per_particle = n_old ? static_cast<double>(old_pairs) / static_cast<double>(n_old) : 8.0;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::size_t chunk = 0; chunk < n_chunks; ++chunk) {
    const std::size_t lo = chunk * scan_chunk, hi = std::min(n, lo + scan_chunk);
    auto& mine = found[chunk];
    mine.resize(static_cast<std::size_t>(1.1 * per_particle * static_cast<double>(hi - lo)) + 64);
    std::size_t used = 0;
    // The cell of particle lo: the last cell that starts at or before it.
    std::size_t cell = static_cast<std::size_t>(std::upper_bound(cstart, cstart + n_cells + 1, static_cast<std::uint32_t>(lo)) - cstart) - 1;
    Ranges rg = ahead_of(cell);
    for (std::size_t i = lo; i < hi; ++i) {
      if (cstart[cell + 1] <= i) {
        while (cstart[cell + 1] <= i) ++cell;
        rg = ahead_of(cell);
      }
      rg.begin[0] = static_cast<std::uint32_t>(i + 1), rg.end[0] = cstart[cell + 1];
      const std::size_t candidates = rg.candidates + (rg.end[0] - rg.begin[0]);
      if (used + candidates > mine.size()) mine.resize(std::max(2 * mine.size(), used + candidates));
      count[i] = partners_of(i, rg, mine.data() + used);
      used += count[i];
    }
    mine.resize(used);
  }
  cell_start = {};
  pair_off.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) pair_off[i + 1] = pair_off[i] + count[i];
  count = {};
  const std::size_t n_pairs = pair_off[n];
  pair_j.resize(n_pairs);
  {
    std::size_t k = 0;
    for (auto& mine : found) {
      std::copy(mine.begin(), mine.end(), pair_j.begin() + static_cast<std::ptrdiff_t>(k));
      k += mine.size();
      mine = {};
    }
  }

  // Histories follow their pairs: each old contact is looked up by its particle ids in the
  // (short) new rows of the two particles. A slot that got a history is marked in contact, so
  // the next force pass forgets it if the pair has separated meanwhile.
  pair_history.assign(n_pairs * stride, 0.0);
  pair_active.assign(n_pairs, 0);
  std::uint32_t max_id = 0;
  for (std::size_t i = 0; i < n; ++i) max_id = std::max(max_id, p.id[i]);
  index_of_id.assign(n ? max_id + 1 : 0, UINT32_MAX);
  for (std::size_t i = 0; i < n; ++i) index_of_id[p.id[i]] = static_cast<std::uint32_t>(i);
  if (!old_contacts.empty()) {
    for (std::size_t old_row = 0; old_row < old_contacts.size(); ++old_row) {
      const auto [ida, idb] = old_contacts[old_row];
      if (ida > max_id || idb > max_id) continue;
      const std::uint32_t a = index_of_id[ida], b = index_of_id[idb];
      if (a == UINT32_MAX || b == UINT32_MAX) continue;  // one of them was deleted
      const auto find_in_row = [&](std::uint32_t owner, std::uint32_t other) -> std::int64_t {
        for (std::uint32_t k = pair_off[owner]; k < pair_off[owner + 1]; ++k) {
          if (pair_j[k] == other) return k;
        }
        return -1;
      };
      std::int64_t k = find_in_row(a, b);
      if (k < 0) k = find_in_row(b, a);
      if (k < 0) continue;  // no longer within reach: the contact has ended
      std::copy_n(&old_history[static_cast<std::size_t>(old_row) * stride], stride, &pair_history[k * stride]);
      pair_active[k] = 1;
    }
  }

  // Pair blocks: runs of owner particles whose slots fit one ContactBatch (a particle with more
  // slots than a batch holds gets a block of its own and is processed in several batches).
  pair_block_start.clear();
  for (std::size_t i = 0; i < n;) {
    pair_block_start.push_back(static_cast<std::uint32_t>(i));
    const std::uint32_t first = pair_off[i];
    ++i;
    while (i < n && pair_off[i + 1] - first <= block_size) ++i;
  }
  pair_block_start.push_back(static_cast<std::uint32_t>(n));
  // One run of blocks per configured thread, and the partners whose pairs span two runs
  // (simulation_state.h).
  const std::size_t n_blocks = pair_block_start.size() - 1;
  // The runs are cut by cost, not by block count: a slot in contact costs the laws and the
  // scatter, several times the distance test of one that is not, and the bed at the bottom of
  // the cell order has far more contacts per slot than the flow above it. The contacts carried
  // over from the last list are the estimate. Where the runs are cut changes no result.
  constexpr double contact_cost = 6.0;  // in slot tests: a rough ratio (a contact runs the fill, the laws, the scatter)
  std::vector<double> cost_before(n_blocks + 1, 0.0);
  for (std::size_t blk = 0; blk < n_blocks; ++blk) {
    const std::uint32_t k0 = pair_off[pair_block_start[blk]], k1 = pair_off[pair_block_start[blk + 1]];
    std::uint32_t contacts = 0;
    for (std::uint32_t k = k0; k < k1; ++k) contacts += pair_active[k];
    cost_before[blk + 1] = cost_before[blk] + static_cast<double>(k1 - k0) + contact_cost * contacts;
  }
  run_block_start.assign(threads + 1, 0);
  for (int t = 1; t < threads; ++t) {
    const double target = cost_before[n_blocks] * t / threads;
    run_block_start[t] = static_cast<std::uint32_t>(std::lower_bound(cost_before.begin(), cost_before.end(), target) - cost_before.begin());
    run_block_start[t] = std::max(run_block_start[t], run_block_start[t - 1]);
  }
  run_block_start[threads] = static_cast<std::uint32_t>(n_blocks);
  reaction_shared.assign(n, 0);
  if (threads > 1) {
    std::vector<std::int32_t> first_run(n, -1);
    for (int t = 0; t < threads; ++t) {
      const std::uint32_t owner_begin = pair_block_start[run_block_start[t]];
      const std::uint32_t owner_end = pair_block_start[run_block_start[t + 1]];
      for (std::uint32_t k = pair_off[owner_begin]; k < pair_off[owner_end]; ++k) {
        const std::uint32_t j = pair_j[k];
        if (first_run[j] < 0) {
          first_run[j] = t;
        } else if (first_run[j] != t) {
          reaction_shared[j] = 1;
        }
      }
    }
  }
  deferred_reactions.resize(threads);
  for (auto* sums : {&reaction_fx, &reaction_fy, &reaction_fz, &reaction_tx, &reaction_ty, &reaction_tz}) sums->assign(n, 0.0);
  x_ref = p.x;
  y_ref = p.y;
  z_ref = p.z;
}

}  // namespace rampart::engine
