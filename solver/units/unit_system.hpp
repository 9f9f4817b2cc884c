#pragma once
// SI <-> lattice units for the D2Q9 lattice-Boltzmann solver (architecture.md rule 3: the solver core runs
// in lattice units; every SI quantity inside solver code ends in _si).
//
//   dx = d_grain / N                         [m]      (N = grain diameter in nodes)
//   dt = dx / c                              [s]      (c = lattice speed)
//   nu_lb = nu_si dt / dx^2                  [-]
//   tau = 3 nu_lb + 1/2,  omega+ = 1/tau     TRT symmetric rate (sets the viscosity)
//   1/omega- = 1/2 + Lambda / (1/omega+ - 1/2)   (Lambda = "magic" parameter, Ginzburg / Talon et al. 2012)
//   u_lb = U_si / c                          the paper's "Ma = V_max / c"; acoustic Mach = sqrt(3) u_lb
//   compressibility error = dP / (rho_f c_s^2), c_s^2 = c^2 / 3
//
//   grid Reynolds number = U dx / nu_si = u_lb / nu_lb (independent of c: refine dx to lower it)
//
// Which limit applies to what: max_lattice_velocity bounds u_lb (the paper's definition, Table 1:
// Ma = V_max/c < 0.1); the acoustic Mach number sqrt(3) u_lb is reported beside it.
#include <string>
#include <vector>

#include "solver/core/error.hpp"

namespace suffosion::units {

// The scene keys the unit checks talk about; a scene reader may rename them.
struct UnitKeys {
  std::string dx = "lattice.nodes_per_diameter";
  std::string speed = "lattice.lattice_speed";
  std::string viscosity = "fluid.viscosity";
  std::string velocity_scale = "fluid.velocity_scale";
  std::string pressure_scale = "fluid.pressure_scale";
  std::string magic = "lattice.magic";
};

struct UnitInputs {
  double grain_diameter_si = 3e-3;   // m, mean grain diameter
  double nodes_per_diameter = 10.0;  // grain diameter in lattice nodes (sets dx)
  double lattice_speed_si = 10.0;    // m/s, c = dx/dt (sets dt)
  double viscosity_si = 4e-5;        // m^2/s, kinematic viscosity
  double fluid_density_si = 1000.0;  // kg/m^3
  double velocity_scale_si = 0.0;    // m/s, largest fluid speed expected (0: not checked)
  double pressure_scale_si = 0.0;    // Pa, largest pressure difference in the scene (0: not checked)
  double magic = 3.0 / 16.0;         // TRT Lambda
};

struct UnitLimits {
  double max_lattice_velocity = 0.1;  // bound on u_lb = U/c
  double max_compressibility = 0.05;  // bound on dP / (rho c_s^2)
  double tau_warning = 0.51;          // warn below this relaxation time
  // Bound on the grid Reynolds number U dx / nu (= u_lb / nu_lb). Measured here: a Taylor-Green
  // vortex on 64^2 nodes ran 20 000-40 000 steps stably up to 90 at tau = 0.5001 ... 0.505 with Lambda =
  // 3/16 and 1/4, and blew up from 150 on; near tau = 1/2 this, not tau itself, decides stability.
  double max_grid_reynolds = 60.0;
};

class UnitSystem {
 public:
  explicit UnitSystem(const UnitInputs& in, UnitKeys keys = {});

  // Throws UnitsError (naming the key and the value that would pass) when tau <= 1/2, u_lb or the
  // compressibility error exceed their limits, or an input is not positive. Warnings go to warnings().
  void check(const UnitLimits& limits = {}) const;

  // The smallest lattice speed that meets the Mach and compressibility limits (m/s).
  double min_lattice_speed_si(const UnitLimits& limits = {}) const;
  // The largest lattice speed that keeps tau at or above tau_min (m/s).
  double max_lattice_speed_si(double tau_min) const;

  // A copy with the lattice speed raised to the smallest value that passes (unchanged when it passes);
  // `note` says what was chosen and what it costs in steps.
  UnitSystem with_raised_speed(const UnitLimits& limits, std::string& note) const;

  // What to change after a run passed the lattice's hard velocity limit (excess.reached > 0): the speed the
  // fluid reached in m/s, and the lattice speed that keeps it at 1/1.5 of the limit with what that costs in
  // steps, or, when that speed would push tau below limits.tau_warning, a finer resolution instead.
  std::string speed_advice(const LatticeSpeedExcess& excess, const UnitLimits& limits = {}) const;

  std::vector<std::string> warnings(const UnitLimits& limits = {}) const;
  std::string report(const UnitLimits& limits = {}) const;  // human-readable table

  const UnitInputs& inputs() const { return in_; }
  double dx_si() const { return dx_si_; }
  double dt_si() const { return dt_si_; }
  double nu_lb() const { return nu_lb_; }
  double tau() const { return tau_; }
  double omega_plus() const { return 1.0 / tau_; }
  double omega_minus() const;
  double lattice_velocity() const { return in_.velocity_scale_si / in_.lattice_speed_si; }
  double acoustic_mach() const;
  double grid_reynolds() const { return in_.velocity_scale_si * dx_si_ / in_.viscosity_si; }
  double compressibility() const;  // dP / (rho c_s^2)

  // Conversions (lattice quantities are per node, per step, in units of the reference density).
  double length_to_lattice(double l_si) const { return l_si / dx_si_; }
  double time_to_steps(double t_si) const { return t_si / dt_si_; }
  double velocity_to_lattice(double u_si) const { return u_si / in_.lattice_speed_si; }
  double velocity_to_si(double u_lb) const { return u_lb * in_.lattice_speed_si; }
  // Pressure difference -> lattice density difference: d_rho = dP / (rho_f c_s^2) with c_s^2 = c^2/3.
  double pressure_to_density(double p_si) const;
  double density_to_pressure(double d_rho) const;
  // Body acceleration (m/s^2) -> lattice force density per unit reference density: a dt^2 / dx.
  double acceleration_to_lattice(double a_si) const { return a_si * dt_si_ * dt_si_ / dx_si_; }

 private:
  UnitInputs in_;
  UnitKeys keys_;
  double dx_si_, dt_si_, nu_lb_, tau_;
};

// An instability's message, followed for a velocity excess by the scene's own fix (speed_advice).
std::string describe_instability(const InstabilityError& e, const UnitSystem& units, const UnitLimits& limits = {});

}  // namespace suffosion::units
