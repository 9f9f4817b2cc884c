#pragma once
// The engineering rules for a cover-collapse sinkhole's size, evaluated on the same samples as the atlas's
// model (docs/model/hazard.md gives their sources and ranges). SI: m, Pa, N/m^3, degrees.
namespace suffosion::hazard {

// Sowers (1996): the potential collapse diameter of a ravelling dome in cohesive cover, D = 2/3 H.
double sowers_diameter(double cover_thickness);
// Luu et al. (2019), the paper's 2D dropouts: lambda = 1.0 H.
double paper_collapse_width(double cover_thickness);

// Terzaghi's trapdoor in plane strain: a strip void is bridged while gamma B < c, so the critical span is
// 2 B_c = 2 c / gamma_eff, with downward seepage gamma_eff = gamma' + i gamma_w (i the mean downward
// hydraulic gradient through the cover). Independent of the depth.
double terzaghi_span(double cohesion, double buoyant_unit_weight, double gradient, double water_unit_weight = 9810.0);

// Drumm, Akturk, Akgun & Tutluoglu (2009), as the USACE RMC Internal Erosion Suite's "Sinkhole" worksheet
// implements it: a spherical void of diameter D at the rock contact under H of soil, h = H - D/2,
// N = gamma h / c against N_cr(h/D) = a (h/D)^3 - b (h/D)^2 + c1 (h/D) + d, FS = N_cr / N. The critical
// diameter D_cr = H / ((h/D)_cr + 0.5), (h/D)_cr where FS = 1 as the void grows from small (the largest
// root). Coefficients interpolated linearly in alpha = c*/c (undrained, phi = 0) or in phi' (drained).
struct DrummCoefficients {
  double a, b, c1, d;
  double critical_number(double h_over_d) const {
    return ((a * h_over_d - b) * h_over_d + c1) * h_over_d + d;
  }
};
DrummCoefficients drumm_undrained(double alpha);       // alpha in [0.25, 1]
DrummCoefficients drumm_drained(double friction_deg);  // phi' in [0, 30] degrees (clamped, see the flag)

struct DrummResult {
  double diameter = 0.0;        // m, D_cr; 0 when stable for every void up to D = 2 H
  bool stable = false;          // FS >= 1 for every h/D down to 0.05: no critical void
  bool beyond_chart = false;    // (h/D)_cr > 10, outside the charts' range: the cubic extrapolated
  double h_over_d = 0.0;        // (h/D)_cr
};
// gamma: the unit weight that loads the roof (total for undrained, gamma' + i gamma_w for drained).
DrummResult drumm_critical_diameter(const DrummCoefficients& k, double cover_thickness, double unit_weight,
                                    double cohesion);

}  // namespace suffosion::hazard
