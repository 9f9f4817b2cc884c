#include "solver/dem/neighbours.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace suffosion::dem {

namespace {
// Below this many grains the build is shorter than the cost of starting threads (as for a DEM step).
constexpr std::size_t parallel_build_grains = 1000;
}  // namespace

PairList build_pairs(const Grains& g, double skin) {
  PairList out;
  const std::size_t n = g.size();
  if (n < 2) return out;
  const auto [xmin, xmax] = std::minmax_element(g.x.begin(), g.x.end());
  const auto [ymin, ymax] = std::minmax_element(g.y.begin(), g.y.end());
  const double r_max = *std::max_element(g.r.begin(), g.r.end());
  // Cells of 2 r_max + skin, enlarged when grains spread far apart so that there are at most about 4
  // cells per grain (a few grains far away must not cost a huge grid).
  const double span_x = *xmax - *xmin, span_y = *ymax - *ymin;
  const double cell = std::max(2.0 * r_max + skin, std::sqrt(span_x * span_y / (4.0 * double(n))));
  const double x0 = *xmin, y0 = *ymin;
  const auto cx = std::size_t((*xmax - x0) / cell) + 1, cy = std::size_t((*ymax - y0) / cell) + 1;
  // Counting sort of the grains into cells (cell-major order), with their coordinates and radii copied
  // in that order: the three cells of a stencil row are one contiguous run of slots.
  std::vector<std::uint32_t> cell_of(n), start(cx * cy + 1, 0), order(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto ix = std::size_t((g.x[k] - x0) / cell), iy = std::size_t((g.y[k] - y0) / cell);
    cell_of[k] = std::uint32_t(std::min(iy, cy - 1) * cx + std::min(ix, cx - 1));
    ++start[cell_of[k] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) order[fill[cell_of[k]]++] = std::uint32_t(k);
  std::vector<double> slot_x(n), slot_y(n), slot_r(n);
  for (std::size_t s = 0; s < n; ++s) slot_x[s] = g.x[order[s]], slot_y[s] = g.y[order[s]], slot_r[s] = g.r[order[s]];

  // The pairs (k, m > k) of the grains k of [k0, k1), sorted, into keys[0, used). Each candidate is written
  // and kept or overwritten by the next (no branch on the test: about half the candidates fail each of its
  // two conditions, at random).
  auto pairs_of = [&](std::size_t k0, std::size_t k1, std::vector<std::uint64_t>& keys) {
    std::size_t used = 0;
    for (std::size_t k = k0; k < k1; ++k) {
      const std::size_t first = used;
      const std::size_t c = cell_of[k], ix = c % cx, iy = c / cx;
      const std::size_t jx0 = ix == 0 ? 0 : ix - 1, jx1 = std::min(cx - 1, ix + 1);
      const double xk = g.x[k], yk = g.y[k], rk = g.r[k];
      for (std::size_t jy = iy == 0 ? 0 : iy - 1; jy <= std::min(cy - 1, iy + 1); ++jy) {
        const std::uint32_t s0 = start[jy * cx + jx0], s1 = start[jy * cx + jx1 + 1];
        if (keys.size() < used + (s1 - s0)) keys.resize(2 * (used + (s1 - s0)));
        std::uint64_t* dst = keys.data();
        for (std::uint32_t s = s0; s < s1; ++s) {
          const std::uint32_t m = order[s];
          const double dx = slot_x[s] - xk, dy = slot_y[s] - yk, reach = rk + slot_r[s] + skin;
          dst[used] = (std::uint64_t(k) << 32) | m;
          used += std::size_t((m > k) & (dx * dx + dy * dy < reach * reach));
        }
      }
      // k's pairs: a short run (a few), sorted on its own by insertion; k ascends, so the list ends sorted.
      for (std::size_t a = first + 1; a < used; ++a)
        for (std::size_t b = a; b > first && keys[b] < keys[b - 1]; --b) std::swap(keys[b], keys[b - 1]);
    }
    keys.resize(used);
  };
  // A large system's grains in one contiguous block per thread, the blocks' lists joined in block order:
  // the list a single pass gives. (Serial, the build was a quarter of the DEM's time in a collapse.)
  const int blocks = n >= parallel_build_grains ? std::max(1, omp_get_max_threads()) : 1;
  std::vector<std::vector<std::uint64_t>> keys;
  keys.resize(std::size_t(blocks));
  std::vector<std::size_t> offset(std::size_t(blocks) + 1, 0);
#pragma omp parallel for schedule(static, 1) num_threads(blocks) if (blocks > 1)
  for (int b = 0; b < blocks; ++b) {
    std::vector<std::uint64_t>& mine = keys[std::size_t(b)];
    mine.resize(4 * n / std::size_t(blocks) + 16);  // room for about 4 pairs a grain; grown when short
    pairs_of(n * std::size_t(b) / std::size_t(blocks), n * std::size_t(b + 1) / std::size_t(blocks), mine);
  }
  for (int b = 0; b < blocks; ++b) offset[std::size_t(b) + 1] = offset[std::size_t(b)] + keys[std::size_t(b)].size();
  out.i.resize(offset.back());
  out.j.resize(offset.back());
#pragma omp parallel for schedule(static, 1) num_threads(blocks) if (blocks > 1)
  for (int b = 0; b < blocks; ++b)
    for (std::size_t p = 0; p < keys[std::size_t(b)].size(); ++p) {
      const std::uint64_t key = keys[std::size_t(b)][p];
      out.i[offset[std::size_t(b)] + p] = std::int32_t(key >> 32);
      out.j[offset[std::size_t(b)] + p] = std::int32_t(key & 0xffffffffu);
    }
  return out;
}

}  // namespace suffosion::dem
