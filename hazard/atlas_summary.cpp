#include "hazard/atlas_summary.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <gsl/gsl_fit.h>

namespace suffosion::hazard {

AtlasSummary summarise_atlas(const Atlas& atlas) {
  AtlasSummary s;
  const auto key = [](const AtlasRun& r) {
    return std::make_tuple(r.cover_thickness, r.sample_length, r.cohesion_number, r.inlet_pressure, r.duration);
  };
  std::vector<AtlasRun> runs = atlas.runs;
  std::sort(runs.begin(), runs.end(), [&](const AtlasRun& a, const AtlasRun& b) { return key(a) < key(b); });
  std::vector<double> lh, lw, th, tw;
  for (const AtlasRun& r : runs) {
    const auto last = [&] {
      const AtlasPoint& p = s.points.back();
      return std::make_tuple(p.cover_thickness, p.sample_length, p.cohesion_number, p.inlet_pressure, p.duration);
    };
    if (s.points.empty() || last() != key(r))
      s.points.push_back({r.cover_thickness, r.sample_length, r.cohesion_number, r.inlet_pressure, r.duration, {}});
    ++s.points.back().regimes[std::size_t(r.regime)];
    ++s.regimes[std::size_t(r.regime)];
    if (r.regime == analysis::Regime::dropout && std::isfinite(r.collapse_width)) {
      if (r.collapse_width_lower_bound) ++s.collapse_width_lower_bounds;
      else lh.push_back(r.cover_thickness), lw.push_back(r.collapse_width);
    }
    if (r.regime == analysis::Regime::subsidence && std::isfinite(r.trough_width)) {
      th.push_back(r.cover_thickness), tw.push_back(r.trough_width);
      if (r.trough_width_lower_bound) ++s.trough_width_lower_bounds;
    }
  }
  s.collapse_width.runs = lh.size();
  if (lh.size() >= 2) {
    double c1 = 0.0, cov11 = 0.0, sumsq = 0.0;
    gsl_fit_mul(lh.data(), 1, lw.data(), 1, lh.size(), &c1, &cov11, &sumsq);
    s.collapse_width = {lh.size(), 0.0, c1, std::sqrt(cov11), std::sqrt(sumsq / double(lh.size() - 1)), true};
  }
  s.trough_width.runs = th.size();
  // A line needs two distinct thicknesses.
  const bool spread = th.size() >= 3 && *std::max_element(th.begin(), th.end()) > *std::min_element(th.begin(), th.end());
  if (spread) {
    double c0 = 0.0, c1 = 0.0, cov00 = 0.0, cov01 = 0.0, cov11 = 0.0, sumsq = 0.0;
    gsl_fit_linear(th.data(), 1, tw.data(), 1, th.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    s.trough_width = {th.size(), c0, c1, std::sqrt(cov11), std::sqrt(sumsq / double(th.size() - 2)), true};
  }
  return s;
}

}  // namespace suffosion::hazard
