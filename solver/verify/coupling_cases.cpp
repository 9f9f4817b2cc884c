#include "solver/verify/coupling_cases.hpp"

#include <cmath>

#include "solver/core/timer.hpp"
#include "solver/coupling/coupler.hpp"
#include "solver/units/unit_system.hpp"

namespace suffosion::verify {

SettlingResult settling_grain(double nodes_per_diameter, bool interpolated) {
  units::UnitInputs in;
  in.grain_diameter_si = 3e-3;
  in.nodes_per_diameter = nodes_per_diameter;
  in.lattice_speed_si = 10.0;
  in.viscosity_si = 4e-5;
  in.fluid_density_si = 1000.0;
  const units::UnitSystem u(in);
  const double width = 0.03, height = 0.06, r = 1.5e-3;
  lbm::LatticeConfig c;
  c.nx = int(std::lround(width / u.dx_si()));
  c.ny = int(std::lround(height / u.dx_si()));
  c.omega_plus = u.omega_plus();
  c.omega_minus = u.omega_minus();
  c.interpolated_bounce_back = interpolated;
  lbm::Lattice<double> lattice(c);  // four resting walls
  lattice.initialise(1.0, 0.0, 0.0);
  dem::Grains g;
  g.add(0.5 * width, 0.8 * height, r, 2500.0);
  dem::DemConfig d;
  d.fluid_density = 1000.0;
  d.contact.kn = 4e6;
  // As many DEM sub-steps as the critical step needs.
  const int substeps = int(std::ceil(u.dt_si() / dem::DemSystem::max_time_step(g, d, false)));
  d.time_step = u.dt_si() / substeps;
  dem::DemSystem dem(g, {}, d);
  coupling::CouplingConfig cc;
  cc.dx_si = u.dx_si();
  cc.dt_si = u.dt_si();
  cc.origin_x_si = cc.origin_y_si = 0.5 * u.dx_si();  // node centres
  cc.dem_substeps = substeps;
  coupling::Coupler<double> coupler(lattice, dem, cc);
  Stopwatch clock;
  long long steps = 0;
  while (dem.grains().y[0] > 0.35 * height) {
    coupler.step();
    ++steps;
  }
  SettlingResult s;
  s.nodes = nodes_per_diameter;
  s.velocity = -dem.grains().vy[0];
  s.dem_substeps = substeps;
  const double rh = cc.hydraulic_ratio * r;
  s.reynolds = 2.0 * s.velocity * rh / in.viscosity_si;
  s.drag_coefficient = 1500.0 * 9.81 * M_PI * r * r / (1000.0 * s.velocity * s.velocity * rh);
  s.cost.wall_s = clock.seconds();
  s.cost.steps = steps;
  s.cost.mflups = double(lattice.fluid_nodes()) * double(steps) / s.cost.wall_s / 1e6;
  return s;
}

}  // namespace suffosion::verify
