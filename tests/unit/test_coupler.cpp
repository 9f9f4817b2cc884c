// The coupler's mapping: dead-end nodes (a pocket between a grain and a wall) are found by the lattice and
// join the grain beside them; open fluid nodes do not.
#include <catch2/catch.hpp>

#include "coupling/coupler.hpp"

using namespace suffosion;

namespace {
constexpr double dx = 3e-4, dt = 3e-5;

// A 20 x 30 box with walls at west and east, pressure sides south and north, and one grain whose hydraulic
// disk (radius 3.24 nodes) reaches the last column at row 15: nodes (19, 14) and (19, 16) are then pockets
// with one open neighbour each (above or below).
struct Pocket {
  lbm::Lattice<double> lattice;
  dem::DemSystem dem;
  Pocket(double grain_x_nodes, bool fill)
      : lattice(config()), dem(grains(grain_x_nodes), {}, dem_config()), coupler(lattice, dem, coupling(fill)) {}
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
  static dem::DemConfig dem_config() {
    dem::DemConfig d;
    d.gravity = {0.0, 0.0};
    d.time_step = dt / 2;
    return d;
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
