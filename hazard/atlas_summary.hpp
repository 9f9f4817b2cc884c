#pragma once
// What the regime atlas holds, as its own report needs it (reports/atlas_report.hpp): its runs grouped by
// point (H, L, Coh, P_inlet, orifice, run.duration, resolution, storage) with the regimes of their packings, and the
// size laws fitted with GSL: a dropout's collapse width through the origin, lambda = s H (gsl_fit_mul),
// against the paper's s = 1 and Sowers' 2/3, and lambda / H = a + b H (gsl_fit_linear: does the ratio
// move with the cover?, the paper's Fig. 15); a subsidence's trough width, W = a + b H, which tells whether
// the trough follows the cover, and the troughs of the points run on two sample lengths, which tell whether
// it follows the sample.
#include <array>
#include <cstddef>
#include <vector>

#include "hazard/atlas.hpp"

namespace suffosion::hazard {

struct AtlasPoint {
  double cover_thickness = 0.0, sample_length = 0.0, cohesion_number = 0.0, inlet_pressure = 0.0, orifice = 0.0;
  double duration = 0.0, nodes_per_diameter = 0.0;  // resolution 0: not exported
  bool float_storage = false;                       // the populations in float
  std::array<std::size_t, 4> regimes{};  // stable cavity, dropout, subsidence, undecided (analysis::Regime)
  double wall_s = 0.0;                   // the runs' wall time, summed
  // The collapses' numbers, run by run in the atlas's order, to set lattices side by side: t0 of every run
  // with an onset; lambda of every dropout and the trough's width of every subsidence, where measured.
  std::vector<double> onsets;  // s
  struct Size {
    double width = 0.0;  // m
    bool dropout = false, lower_bound = false;
  };
  std::vector<Size> sizes;
};

struct LineFit {
  std::size_t runs = 0;
  double intercept = 0.0, slope = 0.0;      // slope alone for a fit through the origin
  double slope_error = 0.0, residual_sd = 0.0;
  double cov00 = 0.0, cov01 = 0.0, cov11 = 0.0;  // the coefficients' covariance (GSL's)
  double x_min = NAN, x_max = NAN;          // the span of the fitted x
  bool fitted = false;                      // enough runs (2 through the origin, 3 for a line)
  bool through_origin = false;
  double at(double x) const { return intercept + slope * x; }
  // Half-width of the 95 % confidence band of the fitted line at x: Student's t (n - 1 or n - 2 degrees
  // of freedom, gsl_cdf_tdist_Pinv) times the standard error of the fit there (gsl_fit_linear_est).
  double band95(double x) const;
};

// The subsidence troughs of the points run on more than one sample length (the same H, Coh, P_inlet,
// orifice, duration and lattice): the mean measured width on the shortest and on the longest sample of each
// such point, averaged over the points (the widths the side walls cut short left out).
struct SampleLengthCheck {
  std::size_t points = 0, narrow_runs = 0, wide_runs = 0;
  double narrow_length = NAN, wide_length = NAN;  // m, the mean over the points
  double narrow_width = NAN, wide_width = NAN;    // m, the mean trough width on each
};

struct AtlasSummary {
  std::vector<AtlasPoint> points;            // sorted by H, L, Coh, P, duration
  std::array<std::size_t, 4> regimes{};      // over every run
  LineFit collapse_width;                    // lambda = s H, dropouts with a measured lambda
  LineFit lambda_over_h;                     // lambda / H = a + b H, the same dropouts (two H or more)
  std::size_t collapse_width_lower_bounds = 0;
  LineFit trough_width;                      // W = a + b H, subsidences with a trough
  std::size_t trough_width_lower_bounds = 0;
  SampleLengthCheck trough_sample_length;
};

AtlasSummary summarise_atlas(const Atlas& atlas);

}  // namespace suffosion::hazard
