#pragma once
// Validation cases of the LBM-DEM coupling, shared by the tests and `suffosion verify coupling`.
#include "solver/verify/lbm_cases.hpp"

namespace suffosion::verify {

// A grain (r = 1.5 mm, rho_s = 2500 kg/m^3, fluid sees 0.8 r) settling from rest in a closed box of water
// 40x more viscous (nu = 4e-5 m^2/s, the paper's) 3 cm wide and 6 cm high, at `nodes` lattice nodes per
// grain diameter and c = 10 m/s. Reports the velocity when the grain has fallen to 0.35 of the height,
// the Reynolds number and drag coefficient of the hydraulic disk there: C_D = (rho_s - rho_f) g pi r^2 /
// (rho_f U^2 r_h), Re = 2 U r_h / nu.
struct SettlingResult {
  double nodes = 0.0;
  double velocity = 0.0;  // m/s, downwards positive
  double reynolds = 0.0, drag_coefficient = 0.0;
  int dem_substeps = 0;
  CaseCost cost;
};
// interpolated: Bouzidi bounce-back on the grain's links (else half-way).
SettlingResult settling_grain(double nodes_per_diameter, bool interpolated = false);

}  // namespace suffosion::verify
