#pragma once
// The paper's cohesion number, a granular Bond number: the bond strength C (N per metre of thickness) over
// the submerged weight of a grain of the mean radius r in 2D (Luu et al. 2019; ../shared/design/hazard.md
// §4.1: S = pi r^2, so C is in N/m):
//   Coh = C / ((rho_s - rho_f) g pi r^2)
// The one conversion of the program, both ways; the densities and gravity are the scene's.
#include <cmath>

namespace suffosion::units {

inline double cohesion_number(double bond_strength, double solid_density, double fluid_density, double gravity,
                              double mean_radius) {
  return bond_strength / ((solid_density - fluid_density) * gravity * M_PI * mean_radius * mean_radius);
}

inline double bond_strength_for(double cohesion_number, double solid_density, double fluid_density, double gravity,
                                double mean_radius) {
  return cohesion_number * (solid_density - fluid_density) * gravity * M_PI * mean_radius * mean_radius;
}

}  // namespace suffosion::units
