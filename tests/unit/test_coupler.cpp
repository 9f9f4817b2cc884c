// The coupler's mapping: dead-end nodes (a pocket between a grain and a wall) are found by the lattice and
// join the grain beside them; open fluid nodes do not.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>

#include "solver/coupling/coupler.hpp"

using namespace suffosion;

namespace {
constexpr double dx = 3e-4, dt = 3e-5;

dem::DemConfig weightless() {  // two DEM steps per LBM step, no gravity
  dem::DemConfig d;
  d.gravity = {0.0, 0.0};
  d.time_step = dt / 2;
  return d;
}

// A 20 x 30 box with walls at west and east, pressure sides south and north, and one grain whose hydraulic
// disk (radius 3.24 nodes) reaches the last column at row 15: nodes (19, 14) and (19, 16) are then pockets
// with one open neighbour each (above or below).
struct Pocket {
  lbm::Lattice<double> lattice;
  dem::DemSystem dem;
  Pocket(double grain_x_nodes, bool fill)
      : lattice(config()), dem(grains(grain_x_nodes), {}, weightless()), coupler(lattice, dem, coupling(fill)) {}
  coupling::Coupler<double> coupler;

  static lbm::LatticeConfig config() {
    lbm::LatticeConfig c;
    c.nx = 20, c.ny = 30;
    c.sides[2].type = c.sides[3].type = lbm::SideType::pressure;
    return c;
  }
  static dem::Grains grains(double x_nodes) {
    dem::Grains g;
    g.add(x_nodes * dx, 15.0 * dx, 4.05 * dx, 2500.0);  // node (i, j) sits at (i, j) dx
    return g;
  }
  static coupling::CouplingConfig coupling(bool fill) {
    coupling::CouplingConfig c;
    c.dx_si = dx, c.dt_si = dt;
    c.fill_dead_ends = fill;
    return c;
  }
};
}  // namespace

TEST_CASE("a pocket between a grain and a wall is a dead end, and joins the grain", "[unit][coupling]") {
  Pocket open(15.8, false);
  const auto ends = open.lattice.dead_ends();
  const auto has = [&](int x, int y) {
    for (const auto& e : ends)
      if (e[0] == x && e[1] == y) return true;
    return false;
  };
  CHECK(has(19, 14));
  CHECK(has(19, 16));
  CHECK_FALSE(has(19, 17));  // the channel above the pocket has two open neighbours
  CHECK_FALSE(open.lattice.is_solid(19, 16));

  Pocket filled(15.8, true);
  filled.coupler.step();  // the mapping of the step fills what the set-up's topology found
  CHECK(filled.lattice.is_solid(19, 14));
  CHECK(filled.lattice.is_solid(19, 16));
  CHECK(filled.lattice.owner(19, 16) == 0);
  CHECK_FALSE(filled.lattice.is_solid(19, 17));
  filled.coupler.step();  // still dead ends: they stay filled (no refill churn)
  CHECK(filled.lattice.is_solid(19, 16));
  CHECK(filled.lattice.dead_ends().size() <= ends.size());

  // A grain away from the wall leaves no pocket: nothing is filled.
  Pocket free(10.0, true);
  free.coupler.step();
  CHECK_FALSE(free.lattice.is_solid(19, 15));
  CHECK_FALSE(free.lattice.is_solid(14, 15));  // 4 nodes from the centre: outside the hydraulic disk
}

namespace {
// Every node's owner as painting every hydraulic disk afresh gives it (-1: fluid), for grains at (x, y).
std::vector<std::int32_t> painted_afresh(const std::vector<double>& x, const std::vector<double>& y,
                                         const std::vector<double>& r, int nx, int ny, double ratio) {
  std::vector<std::int32_t> owner(std::size_t(nx) * std::size_t(ny), -1);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double cx = x[k] / dx, cy = y[k] / dx, rh = ratio * r[k] / dx;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if ((i - cx) * (i - cx) + (j - cy) * (j - cy) <= rh * rh && owner[std::size_t(j * nx + i)] < 0)
          owner[std::size_t(j * nx + i)] = std::int32_t(k);
  }
  return owner;
}

// Weightless grains in a closed box of n x n nodes, mapped without dead-end filling (pockets are not
// part of a fresh painting).
struct FreeGrains {
  lbm::Lattice<double> lattice;
  dem::DemSystem dem;
  coupling::Coupler<double> coupler;
  FreeGrains(int n, dem::Grains g)
      : lattice(box(n)), dem(std::move(g), {}, weightless()), coupler(lattice, dem, unfilled()) {}

  // One coupled step; returns how many nodes then differ, in mask or owner, from a fresh painting of every
  // disk at the positions the step mapped.
  int step_and_compare() {
    const dem::Grains& now = dem.grains();
    const int nx = lattice.nx(), ny = lattice.ny();
    const auto want = painted_afresh(now.x, now.y, now.r, nx, ny, unfilled().hydraulic_ratio);
    coupler.step();
    int mismatches = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::int32_t w = want[std::size_t(j * nx + i)];
        mismatches += lattice.is_solid(i, j) != (w >= 0) ||
                      (w >= 0 && lattice.owner(i, j) != coupler.body_of(std::size_t(w)));
      }
    return mismatches;
  }
  static lbm::LatticeConfig box(int n) {
    lbm::LatticeConfig c;
    c.nx = c.ny = n;
    return c;
  }
  static coupling::CouplingConfig unfilled() {
    coupling::CouplingConfig c;
    c.dx_si = dx, c.dt_si = dt;
    c.fill_dead_ends = false;
    return c;
  }
};
}  // namespace

TEST_CASE("grains left unpainted while within their margin keep the nodes a fresh painting gives", "[unit][coupling]") {
  // Five grains in a closed 48 x 48 box, from nearly at rest (1e-4 m/s: 1e-5 node per step, inside the
  // margin for many steps) to fast (0.6 m/s: 0.06 node per step); one is removed half-way. After every
  // step the mask and owners must equal a fresh painting of every disk at the positions the step mapped.
  dem::Grains g;
  const double speeds[] = {1e-4, 3e-3, 0.05, 0.2, 0.6};
  for (int k = 0; k < 5; ++k) {
    g.add((8.0 + 8.0 * k + 0.37 * k) * dx, (10.0 + 7.0 * k + 0.21 * k) * dx, (3.9 + 0.2 * k) * dx, 2500.0);
    g.vx.back() = speeds[k] * std::cos(1.3 * k), g.vy.back() = speeds[k] * std::sin(1.3 * k);
  }
  FreeGrains box(48, std::move(g));
  int mismatches = 0, moved_nodes = 0;
  std::vector<std::int32_t> last;
  for (int step = 0; step < 300; ++step) {
    if (step == 150) {
      std::vector<std::uint8_t> keep(box.dem.grains().size(), 1);
      keep[2] = 0;
      REQUIRE(box.coupler.remove_grains(keep) == 1);
    }
    const dem::Grains& now = box.dem.grains();
    const auto want = painted_afresh(now.x, now.y, now.r, 48, 48, FreeGrains::unfilled().hydraulic_ratio);
    mismatches += box.step_and_compare();
    if (!last.empty())
      for (std::size_t n = 0; n < want.size(); ++n) moved_nodes += want[n] != last[n];
    last = want;
  }
  CHECK(mismatches == 0);
  CHECK(moved_nodes > 100);  // the grains did cross nodes: the comparison tested repainting, not only skipping
}

TEST_CASE("many grains moving at once are mapped as one grain at a time would be", "[unit][coupling]") {
  // 196 grains at 0.15 to 0.45 m/s (up to 0.045 node per step) in a closed 172 x 172 box: most repaint often,
  // so the mapping's passes run in parallel (from 64 moved grains on), at 2 threads here. After every step
  // the mask and owners must equal a fresh painting of every disk.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
  dem::Grains g;
  for (int j = 0; j < 14; ++j)
    for (int i = 0; i < 14; ++i) {
      const int k = j * 14 + i;
      g.add((12.0 + 11.0 * i + 0.13 * (k % 7)) * dx, (12.0 + 11.0 * j + 0.29 * (k % 5)) * dx,
            (3.9 + 0.02 * (k % 11)) * dx, 2500.0);
      const double speed = 0.15 + 0.3 * double(k % 13) / 12.0, angle = 0.7 * k;
      g.vx.back() = speed * std::cos(angle), g.vy.back() = speed * std::sin(angle);
    }
  FreeGrains box(172, std::move(g));
  const double repainted_at_start = box.coupler.timing().repainted;
  int mismatches = 0;
  const int steps = 40;
  for (int step = 0; step < steps; ++step) mismatches += box.step_and_compare();
  omp_set_num_threads(threads);
  CHECK(mismatches == 0);
  CHECK((box.coupler.timing().repainted - repainted_at_start) / steps > 64.0);  // the parallel passes ran
}
