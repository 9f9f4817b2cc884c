// The LBM-DEM coupling: a grain at rest feels nothing, the momentum exchange on a fixed array of
// grains balances the driving force and gives the permeability of Sangani & Acrivos, and fluid plus grains
// keep their momentum in a closed periodic box.
#include <catch2/catch.hpp>

#include <cmath>

#include "solver/coupling/coupler.hpp"
#include "solver/verify/coupling_cases.hpp"
#include "solver/verify/lbm_cases.hpp"

using namespace suffosion;

namespace {

// One grain of radius r_grain (m) at (cx, cy) in a periodic box of n x n nodes (dx = 1e-4 m, dt = 1e-5 s,
// so that the lattice speed is 10 m/s), water of viscosity nu_si; the grain is held fixed when `fixed`.
struct Box {
  lbm::Lattice<double> lattice;
  dem::DemSystem dem;
  coupling::Coupler<double> coupler;
};

lbm::LatticeConfig periodic(int n, double tau, double force_x) {
  lbm::LatticeConfig c;
  c.nx = c.ny = n;
  c.omega_plus = 1.0 / tau;
  c.omega_minus = lbm::omega_minus_from_magic(c.omega_plus, 3.0 / 16.0);
  for (auto& s : c.sides) s.type = lbm::SideType::periodic;
  c.force_x = force_x;
  return c;
}

dem::DemConfig weightless_dem(double dt) {
  dem::DemConfig d;
  d.gravity = {0.0, 0.0};
  d.time_step = dt;
  d.contact.kn = 1e3;
  d.safety = 1.0;
  return d;
}

constexpr double dx = 1e-4, dt = 1e-5, rho_f = 1000.0;

coupling::CouplingConfig coupling_config() {
  coupling::CouplingConfig c;
  c.dx_si = dx;
  c.dt_si = dt;
  c.fluid_density_si = rho_f;
  c.hydraulic_ratio = 1.0;
  c.dem_substeps = 2;
  return c;
}

}  // namespace

TEST_CASE("a grain at rest in fluid at rest feels no force", "[validation][coupling]") {
  const bool interpolated = GENERATE(false, true);
  INFO((interpolated ? "interpolated" : "half-way") << " bounce-back");
  lbm::LatticeConfig config = periodic(40, 0.8, 0.0);
  config.interpolated_bounce_back = interpolated;
  lbm::Lattice<double> lat(config);
  dem::Grains g;
  g.add(20.3 * dx, 19.6 * dx, 7.3 * dx, 2500.0);
  g.driven = {dem::drive_all};
  dem::DemSystem d(g, {}, weightless_dem(dt / 2));
  lat.initialise(1.0, 0.0, 0.0);
  coupling::Coupler<double> c(lat, d, coupling_config());
  for (int s = 0; s < 50; ++s) c.step();
  const auto& load = lat.body_loads().at(0);
  CHECK(std::abs(load.fx) < 1e-13);
  CHECK(std::abs(load.fy) < 1e-13);
  CHECK(std::abs(load.torque) < 1e-12);
  CHECK(std::abs(d.grains().ext_fx[0]) < 1e-12);  // N/m
}

namespace {
// A fixed square array, force-driven to steady state: a periodic cell of L nodes holding one grain at solid
// fraction c = pi a^2 / L^2, its centre at (L/2 + offset) nodes; half-way or interpolated bounce-back.
struct ArrayResult {
  double drag = 0.0, driving = 0.0;  // lattice units: the momentum exchange on the grain, force x fluid nodes
  double k_over_a2 = 0.0;            // K / a^2 = U nu / (F a^2)
  double grain_fx_si = 0.0;          // N/m, the force the DEM grain received
};
ArrayResult fixed_array(int L, double c, double offset_x, double offset_y, bool interpolated) {
  const double a = L * std::sqrt(c / M_PI), tau = 1.0, nu = (tau - 0.5) / 3.0;
  const double force = 1e-4 * nu / (a * a * verify::sangani_acrivos_formula(c));
  lbm::LatticeConfig config = periodic(L, tau, force);
  config.interpolated_bounce_back = interpolated;
  lbm::Lattice<double> lat(config);
  dem::Grains g;
  g.add((0.5 * L + offset_x) * dx, (0.5 * L + offset_y) * dx, a * dx, 2500.0);
  g.driven = {dem::drive_all};
  dem::DemSystem d(g, {}, weightless_dem(dt / 2));
  lat.initialise(1.0, 0.0, 0.0);
  coupling::Coupler<double> cp(lat, d, coupling_config());
  double previous = 0.0;
  for (int round = 0; round < 400; ++round) {
    for (int s = 0; s < 250; ++s) cp.step();
    const double drag = lat.body_loads().at(0).fx;
    if (round > 2 && std::abs(drag - previous) < 1e-9 * std::abs(drag)) break;
    previous = drag;
  }
  ArrayResult r;
  r.drag = lat.body_loads().at(0).fx;
  r.driving = force * double(lat.fluid_nodes());
  double jx = 0.0;
  for (int y = 0; y < L; ++y)
    for (int x = 0; x < L; ++x)
      if (!lat.is_solid(x, y)) jx += lat.moments(x, y).rho * lat.moments(x, y).ux;
  r.k_over_a2 = jx / (double(L) * L) * nu / force / (a * a);
  r.grain_fx_si = d.grains().ext_fx[0];
  return r;
}
// K/a^2 with the grain off the cell's centre by (0.23 + shift_x, 0.31) node from the node-centred position.
double array_permeability(int L, bool interpolated, double shift_x = 0.0, double c = 0.1) {
  return fixed_array(L, c, -0.27 + shift_x, -0.19, interpolated).k_over_a2;
}
}  // namespace

TEST_CASE("the drag on a fixed grain array balances the driving force and gives the permeability",
          "[validation][coupling]") {
  // A square array (periodic cell L = 56 nodes) of grains of diameter 20 nodes at solid fraction 0.1, held
  // fixed, centred between nodes, force-driven. At steady state the momentum exchange on the grain equals
  // the body force on the fluid (to round-off), and K = U nu / F lies within 3 % of Sangani & Acrivos's
  // exact value, as the fixed-obstacle test of the fluid solver does.
  const ArrayResult r = fixed_array(56, 0.1, -0.5, -0.5, false);
  INFO("drag " << r.drag << ", driving " << r.driving);
  CHECK(r.drag == Approx(r.driving).epsilon(1e-6));
  INFO("K/a^2 = " << r.k_over_a2 << ", exact " << verify::sangani_acrivos_exact(0.1));
  CHECK(std::abs(r.k_over_a2 / verify::sangani_acrivos_exact(0.1) - 1.0) < 0.03);
  // The SI force on the grain is the lattice one times rho_f dx^3 / dt^2.
  CHECK(r.grain_fx_si == Approx(r.drag * rho_f * dx * dx * dx / (dt * dt)).epsilon(1e-12));
}

TEST_CASE("interpolated bounce-back: second-order permeability and a drag that no longer jumps with the grain's position",
          "[validation][coupling]") {
  // Half-way bounce-back sees the grain as the staircase of its nodes: K jumps as the grain moves by a
  // fraction of a node. Bouzidi's rule sees the circle. Measured: at L = 20 (diameter 7.1 nodes) K/K_exact
  // - 1 spans -1.42 .. +1.18 % over ten shifts of 0.1 node for half-way, +2.16 .. +2.55 % interpolated;
  // errors at diameters 5.0 / 7.1 / 10.0 / 14.3 nodes: half-way +4.0 / +1.0 / -0.56 / -0.05 % (no order),
  // interpolated +5.3 / +2.5 / +1.1 / +0.75 % (order 1.7 from 7.1 to 14.3 nodes).
  const double exact = verify::sangani_acrivos_exact(0.1);
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (int k = 0; k < 10; ++k)
    for (int m = 0; m < 2; ++m) {
      const double e = array_permeability(20, m == 1, 0.1 * k) / exact - 1.0;
      lo[m] = std::min(lo[m], e), hi[m] = std::max(hi[m], e);
    }
  INFO("over 10 shifts: half-way " << 100 * lo[0] << " .. " << 100 * hi[0] << " %, interpolated " << 100 * lo[1]
                                   << " .. " << 100 * hi[1] << " %");
  CHECK(hi[1] - lo[1] < (hi[0] - lo[0]) / 3.0);
  const double e20 = array_permeability(20, true) / exact - 1.0, e40 = array_permeability(40, true) / exact - 1.0;
  const double order = std::log(std::abs(e20 / e40)) / std::log(2.0);
  INFO("interpolated: " << 100 * e20 << " % at L = 20, " << 100 * e40 << " % at L = 40, order " << order);
  CHECK(std::abs(e40) < 0.03);  // the tolerance of the permeability test of the fluid solver
  CHECK(order > 1.5);
  // The dense case of the fluid solver's permeability test, c = 0.3, at 20 nodes per diameter (L = 32,
  // d = 19.8): the rasterised cylinder of that test was 5.4 % low. Measured here: interpolated +0.86 %,
  // half-way -1.42 %; at d = 27.8 +0.26 / -3.05 %, at d = 39.6 +0.39 / -0.38 %.
  const double dense = array_permeability(32, true, 0.0, 0.3) / verify::sangani_acrivos_exact(0.3) - 1.0;
  INFO("c = 0.3, d = 19.8 nodes: interpolated " << 100 * dense << " %");
  CHECK(std::abs(dense) < 0.03);
}

TEST_CASE("fluid and a free grain keep their total momentum in a closed periodic box", "[validation][coupling]") {
  // Fluid moving at u = 0.01 (lattice) past a free grain initially at rest: the grain is dragged along.
  // The momentum of the fluid the grain covers goes to it and that of the refilled nodes comes from it;
  // what is left (the refill's density) must stay below 1 % of the grain's gain (measured 0.36 %; 1.4 %
  // without the mapping's momentum transfer).
  const bool interpolated = GENERATE(false, true);
  INFO((interpolated ? "interpolated" : "half-way") << " bounce-back");
  const int n = 48;
  lbm::LatticeConfig config = periodic(n, 0.8, 0.0);
  config.interpolated_bounce_back = interpolated;
  lbm::Lattice<double> lat(config);
  dem::Grains g;
  g.add(24.2 * dx, 23.7 * dx, 6.0 * dx, 1200.0);
  dem::DemSystem d(g, {}, weightless_dem(dt / 2));
  lat.initialise(1.0, 0.01, 0.0);
  coupling::Coupler<double> cp(lat, d, coupling_config());
  auto fluid_momentum = [&] {
    double j = 0.0;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        if (!lat.is_solid(x, y)) j += lat.moments(x, y).rho * lat.moments(x, y).ux;
    return j * rho_f * dx * dx * (dx / dt);  // kg m/s per m
  };
  const double total0 = fluid_momentum() + d.grains().mass[0] * d.grains().vx[0];
  for (int s = 0; s < 1500; ++s) cp.step();  // the grain drifts 12 nodes: still clear of the periodic sides
  const double grain = d.grains().mass[0] * d.grains().vx[0];
  const double total = fluid_momentum() + grain;
  INFO("grain momentum " << grain << ", total drift " << total - total0 << " of " << total0);
  CHECK(grain > 0.01 * total0);
  CHECK(std::abs(total - total0) < 0.01 * grain);
  // Left to run on, it reaches the periodic side, which stops the run with the reason.
  CHECK_THROWS_WITH([&] { for (int s = 0; s < 2000; ++s) cp.step(); }(), Catch::Contains("periodic side"));
}

TEST_CASE("a settling grain reaches a velocity that converges with resolution", "[validation][coupling]") {
  // Reference: the drag of a cylinder at Re = 10, C_D = 2.9 unconfined (Tritton 1959), higher in a box
  // 12.5 hydraulic diameters wide: C_D must lie in [2.8, 4.0]; the velocities at 10 and 16 nodes per
  // diameter within 3 % of each other (measured 0.1665 and 0.1647 m/s).
  const auto coarse = verify::settling_grain(10), fine = verify::settling_grain(16);
  INFO("velocity " << coarse.velocity << " / " << fine.velocity << " m/s, C_D " << coarse.drag_coefficient << " / "
                   << fine.drag_coefficient << ", Re " << fine.reynolds);
  CHECK(std::abs(coarse.velocity / fine.velocity - 1.0) < 0.03);
  CHECK(fine.drag_coefficient > 2.8);
  CHECK(fine.drag_coefficient < 4.0);
}
