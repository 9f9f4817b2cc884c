#pragma once
// Validation cases of the lattice-Boltzmann solver against analytic and published results. Tests
// (tests/validation) assert on them; `suffosion verify lbm` prints them as error-against-run-time tables.
// All in lattice units.
#include <string>
#include <vector>

namespace suffosion::verify {

enum class Precision { single, dual };  // float or double storage

struct CaseCost {
  double wall_s = 0.0;
  double mflups = 0.0;
  long long steps = 0;
};

// Taylor-Green vortex on an n x n periodic box, diffusive scaling (u0 = 0.64 / n, nu fixed), run until the
// amplitude has decayed by half: u = -u0 cos(kx) sin(ky) exp(-2 nu k^2 t), v = u0 sin(kx) cos(ky) exp(...).
struct TaylorGreenResult {
  int n = 0;
  double l2_error = 0.0;  // ||u - u_exact||_2 / ||u_exact||_2 over the box at the final time
  CaseCost cost;
};
TaylorGreenResult taylor_green(int n, Precision p, double magic = 3.0 / 16.0, double tau = 0.8);

// Plane Poiseuille flow between half-way walls (width h nodes) driven by a body force (periodic in x)
// or by Zou-He densities on west/east; errors against u(y) = G y (h - y) / (2 rho nu), y = j + 1/2.
struct PoiseuilleResult {
  int h = 0;
  double max_error = 0.0;  // max |u - u_exact| / u_max over the cross-section
  double l2_error = 0.0;
  CaseCost cost;
};
// u_max is the centre-line velocity the driving is set for (lattice units). The pressure-driven flow carries
// the weakly compressible inertia term rho u du/dx (u grows as rho falls along the channel), an error of
// order u_max^2 relative to the pressure gradient that no resolution removes.
PoiseuilleResult poiseuille_force(int h, Precision p, double magic = 3.0 / 16.0, double tau = 0.9,
                                  double u_max = 0.02);
PoiseuilleResult poiseuille_pressure(int h, Precision p, double magic = 3.0 / 16.0, double tau = 0.9,
                                     double u_max = 0.02);

// Transverse Stokes flow through a square array of cylinders, force-driven in one periodic cell of L x L
// nodes with L chosen for about `diameter_nodes` across the cylinder and the radius a = L sqrt(c/pi) set so
// that the solid fraction is exactly c. Permeability K = U nu / F (U superficial velocity) against
//   - Sangani & Acrivos 1982, exact drag F/(mu U) tabulated at c = 0.05 ... 0.7 (K/a^2 = (pi/c) / (F/mu U)),
//   - their low-concentration formula K/a^2 = (1/(8c)) (-ln c - 1.476 + 2c - 1.774 c^2 + 4.076 c^3).
// The formula drifts from the exact values as c grows (+0.0 % at 0.1, +1.5 % at 0.2, +14 % at 0.3), so
// the exact table is the reference where it has a value.
struct PermeabilityResult {
  double diameter_nodes = 0.0;
  double solid_fraction = 0.0;
  double k_over_a2 = 0.0;
  double exact = 0.0;     // from the tabulated drag (NaN where c is not tabulated)
  double formula = 0.0;   // low-concentration formula
  double error_exact = 0.0, error_formula = 0.0;  // relative
  CaseCost cost;
};
PermeabilityResult cylinder_array(double diameter_nodes, double solid_fraction, Precision p,
                                  double magic = 3.0 / 16.0, double tau = 1.0);
double sangani_acrivos_formula(double c);
double sangani_acrivos_exact(double c);  // NaN unless c is one of the tabulated fractions

// Least-squares slope of log(error) against log(resolution): the observed order is minus the slope.
double observed_order(const std::vector<double>& resolution, const std::vector<double>& error);

}  // namespace suffosion::verify
