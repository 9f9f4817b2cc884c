// The LBM-DEM coupling (issue 4): a grain at rest feels nothing, the momentum exchange on a fixed array of
// grains balances the driving force and gives the permeability of Sangani & Acrivos, and fluid plus grains
// keep their momentum in a closed periodic box.
#include <catch2/catch.hpp>

#include <cmath>

#include "coupling/coupler.hpp"
#include "verify/coupling_cases.hpp"
#include "verify/lbm_cases.hpp"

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
  lbm::Lattice<double> lat(periodic(40, 0.8, 0.0));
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

TEST_CASE("the drag on a fixed grain array balances the driving force and gives the permeability",
          "[validation][coupling]") {
  // A square array (periodic cell L = 56 nodes) of grains of diameter 20 nodes at solid fraction
  // pi a^2 / L^2 = 0.1 (a set so), held fixed, force-driven. At steady state the momentum exchange on the
  // grain equals the body force on the fluid (to round-off), and K = U nu / F lies within 3 % of Sangani &
  // Acrivos's exact value, as the fixed-obstacle test of the fluid solver does.
  const int L = 56;
  const double c = 0.1, a = L * std::sqrt(c / M_PI), tau = 1.0, nu = (tau - 0.5) / 3.0;
  const double force = 1e-4 * nu / (a * a * verify::sangani_acrivos_formula(c));
  lbm::Lattice<double> lat(periodic(L, tau, force));
  dem::Grains g;
  g.add((0.5 * L - 0.5) * dx, (0.5 * L - 0.5) * dx, a * dx, 2500.0);  // centred between nodes
  g.driven = {dem::drive_all};
  dem::DemSystem d(g, {}, weightless_dem(dt / 2));
  lat.initialise(1.0, 0.0, 0.0);
  coupling::Coupler<double> cp(lat, d, coupling_config());
  double previous = 0.0;
  for (int round = 0; round < 200; ++round) {
    for (int s = 0; s < 500; ++s) cp.step();
    const double drag = lat.body_loads().at(0).fx;
    if (round > 2 && std::abs(drag - previous) < 1e-9 * std::abs(drag)) break;
    previous = drag;
  }
  const double drag = lat.body_loads().at(0).fx;
  const double driving = force * double(lat.fluid_nodes());
  INFO("drag " << drag << ", driving " << driving);
  CHECK(drag == Approx(driving).epsilon(1e-6));
  double jx = 0.0;
  for (int y = 0; y < L; ++y)
    for (int x = 0; x < L; ++x)
      if (!lat.is_solid(x, y)) jx += lat.moments(x, y).rho * lat.moments(x, y).ux;
  const double k_over_a2 = jx / (double(L) * L) * nu / force / (a * a);
  INFO("K/a^2 = " << k_over_a2 << ", exact " << verify::sangani_acrivos_exact(c));
  CHECK(std::abs(k_over_a2 / verify::sangani_acrivos_exact(c) - 1.0) < 0.03);
  // The SI force on the grain is the lattice one times rho_f dx^3 / dt^2.
  CHECK(d.grains().ext_fx[0] == Approx(drag * rho_f * dx * dx * dx / (dt * dt)).epsilon(1e-12));
}

TEST_CASE("fluid and a free grain keep their total momentum in a closed periodic box", "[validation][coupling]") {
  // Fluid moving at u = 0.01 (lattice) past a free grain initially at rest: the grain is dragged along.
  // The momentum of the fluid the grain covers goes to it and that of the refilled nodes comes from it;
  // what is left (the refill's density) must stay below 1 % of the grain's gain (measured 0.36 %; 1.4 %
  // without the mapping's momentum transfer).
  const int n = 48;
  lbm::Lattice<double> lat(periodic(n, 0.8, 0.0));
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
