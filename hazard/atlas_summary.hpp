#pragma once
// What the regime atlas holds, as its own report needs it (reports/atlas_report.hpp): its runs grouped by
// point (H, L, Coh, P_inlet, run.duration) with the regimes of their packings, and the size laws fitted
// with GSL: a dropout's collapse width through the origin, lambda = s H (gsl_fit_mul), against the
// paper's s = 1 and Sowers' 2/3; a subsidence's trough width, W = a + b H (gsl_fit_linear), which tells
// whether the trough follows the cover or the sample.
#include <array>
#include <cstddef>
#include <vector>

#include "hazard/atlas.hpp"

namespace suffosion::hazard {

struct AtlasPoint {
  double cover_thickness = 0.0, sample_length = 0.0, cohesion_number = 0.0, inlet_pressure = 0.0, duration = 0.0;
  std::array<std::size_t, 4> regimes{};  // stable cavity, dropout, subsidence, undecided (analysis::Regime)
};

struct LineFit {
  std::size_t runs = 0;
  double intercept = 0.0, slope = 0.0;      // slope alone for a fit through the origin
  double slope_error = 0.0, residual_sd = 0.0;
  bool fitted = false;                      // enough runs (2 through the origin, 3 for a line)
};

struct AtlasSummary {
  std::vector<AtlasPoint> points;            // sorted by H, L, Coh, P, duration
  std::array<std::size_t, 4> regimes{};      // over every run
  LineFit collapse_width;                    // lambda = s H, dropouts with a measured lambda
  std::size_t collapse_width_lower_bounds = 0;
  LineFit trough_width;                      // W = a + b H, subsidences with a trough
  std::size_t trough_width_lower_bounds = 0;
};

AtlasSummary summarise_atlas(const Atlas& atlas);

}  // namespace suffosion::hazard
