#pragma once
// The dimensionless groups that carry a simulated cover to a field site and back (docs/model/analysis.md,
// "Groups"; the groups of ../shared/design/hazard.md §4.2). One function for a sinkhole scene with its
// packing and for a site: all inputs SI, per unit thickness in 2D.
//   gamma'  = (1 - n) (rho_s - rho_f) g           buoyant unit weight of the cover, N/m^3
//   Pi_P    = dP / (gamma' H)                     seepage force over buoyant weight (i / i_c)
//   Pi_D    = Delta / H                           conduit (orifice) width over cover thickness
//   c       = kappa C / d                         macroscopic cohesion of a bonded packing, Pa
//   Pi_c    = c / (gamma' H)                      inverse stability number (N = gamma H / c)
//   Pi_T    = c / (gamma' Delta) = Pi_c / Pi_D    Terzaghi's trapdoor criterion
//   Coh     = C / ((rho_s - rho_f) g pi r^2)      the paper's cohesion number, r = d / 2 (grain scale)
//   H / d, and the paper's P H (Pa m, its Fig. 12a grouping) with P H / C, the same made dimensionless.
// kappa is the ratio of the macroscopic cohesion to C / d that the calibration's simulated tests measure
// (calibration/traction_test.hpp: the tensile kappa = sigma_t d / C of random packings is 0.3-0.6).

namespace suffosion::analysis {

struct CoverQuantities {
  double cover_thickness = 0.0;   // m, H
  double porosity = 0.0;          // n, of the cover (a packing's measured one)
  double solid_density = 0.0;     // kg/m^3
  double fluid_density = 0.0;     // kg/m^3
  double gravity = 9.81;          // m/s^2
  double excess_pressure = 0.0;   // Pa, dP across the cover (inlet minus outlet; a head of h m: rho_f g h)
  double conduit_width = 0.0;     // m, Delta (the orifice)
  double grain_diameter = 0.0;    // m, d
  double bond_strength = 0.0;     // N/m, C (a site's: bond_strength_for_cohesion)
  double kappa = 0.0;             // c / (C / d)
};

struct Groups {
  double buoyant_unit_weight = 0.0;  // N/m^3, gamma'
  double macro_cohesion = 0.0;       // Pa, c
  double pressure = 0.0;             // Pi_P
  double conduit = 0.0;              // Pi_D
  double cohesion = 0.0;             // Pi_c
  double trapdoor = 0.0;             // Pi_T
  double cohesion_number = 0.0;      // Coh
  double thickness_in_grains = 0.0;  // H / d
  double pressure_thickness = 0.0;   // P H, Pa m
  double pressure_thickness_per_bond = 0.0;  // P H / C
};

// Throws std::invalid_argument naming the quantity when one is not finite or out of its physical range
// (H, d, Delta, C, kappa > 0; 0 <= n < 1; rho_s > rho_f; g > 0; dP finite).
Groups groups(const CoverQuantities& q);

// c = kappa C / d and its inverse, the bond strength a site's cohesion c stands for.
double macro_cohesion(double bond_strength, double kappa, double grain_diameter);
double bond_strength_for_cohesion(double macro_cohesion, double kappa, double grain_diameter);

}  // namespace suffosion::analysis
