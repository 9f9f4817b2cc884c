#pragma once
// Validation cases of the discrete elements. Tests assert on them; `suffosion verify dem` prints
// them as error-against-time-step tables. SI units.
#include "solver/verify/lbm_cases.hpp"

namespace suffosion::verify {

// Two equal disks (r = 1.5 mm, rho_s = 2500) colliding head-on at 0.1 m/s, spring-dashpot k_n = 4e6 N/m,
// restitution e: relative errors of the measured restitution and contact duration against
// e and t_c = pi / sqrt(k/m* - (gamma/2m*)^2), at dt = fraction x t_c.
struct ImpactResult {
  double dt_fraction = 0.0;
  double restitution_error = 0.0, duration_error = 0.0;
  CaseCost cost;
};
ImpactResult impact(double restitution, double dt_fraction);

// An undamped disk bouncing between two walls: relative change of its kinetic energy after `impacts`
// impacts, at dt = fraction x t_c.
double bouncing_energy_error(int impacts, double dt_fraction);

// A bonded, undamped hexagonal patch of 8 x 8 disks, set vibrating by random displacements: the position
// error at t = 1 ms (a few periods of its fastest mode) against the same run at a 16x finer step, at dt = fraction x the critical step
// 2 sqrt(m/k).
struct LatticeVibrationResult {
  double dt_fraction = 0.0;
  double position_error = 0.0;  // max |x - x_ref| / max |x(0) - x_rest|
  CaseCost cost;
};
LatticeVibrationResult lattice_vibration(double dt_fraction);

// An ideal bonded hexagonal lattice of equal disks (central forces: no tangential or rotational bond
// stiffness) pulled quasi-statically, its boundary grains moved with the affine field of uniaxial
// stress; the peak tensile stress on the moving grip (N/m per m, i.e. Pa) against the lattice formulas
// sigma_t = C/(sqrt(3) r) along a row and sqrt(3) C/(2 r) across the rows. Derivation: along a row, the
// Poisson ratio 1/3 of the central-force triangular lattice leaves the diagonal bonds unstrained
// (e/4 - (e/3)(3/4) = 0), so the row chains, one per sqrt(3) r of height, carry C each; across the rows,
// two diagonal bonds per 2 r of width carry C at 60 degrees: 2 C sin 60 / (2 r).
struct LatticeStrengthResult {
  bool along_row = true;
  double peak_stress = 0.0, reference = 0.0, relative_error = 0.0;
  CaseCost cost;
};
LatticeStrengthResult hexagonal_strength(bool along_row, int columns = 30, int rows = 16);

}  // namespace suffosion::verify
