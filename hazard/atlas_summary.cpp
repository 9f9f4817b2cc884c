#include "hazard/atlas_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

namespace suffosion::hazard {

namespace {

// Least squares of y on x: through the origin (y = s x, 2 runs or more) or a line (3 runs or more at two x or
// more); not fitted otherwise.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, bool through_origin) {
  LineFit f;
  f.runs = x.size();
  f.through_origin = through_origin;
  if (!x.empty()) f.x_min = *std::min_element(x.begin(), x.end()), f.x_max = *std::max_element(x.begin(), x.end());
  double sumsq = 0.0;
  if (through_origin) {
    if (x.size() < 2) return f;
    gsl_fit_mul(x.data(), 1, y.data(), 1, x.size(), &f.slope, &f.cov11, &sumsq);
    f.residual_sd = std::sqrt(sumsq / double(x.size() - 1));
  } else {
    const bool spread = x.size() >= 3 && *std::max_element(x.begin(), x.end()) > *std::min_element(x.begin(), x.end());
    if (!spread) return f;
    gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &f.intercept, &f.slope, &f.cov00, &f.cov01, &f.cov11, &sumsq);
    f.residual_sd = std::sqrt(sumsq / double(x.size() - 2));
  }
  f.slope_error = std::sqrt(f.cov11);
  f.fitted = true;
  return f;
}

}  // namespace

double LineFit::band95(double x) const {
  if (!fitted) return NAN;
  const double dof = double(runs) - (through_origin ? 1.0 : 2.0);
  if (!(dof >= 1.0)) return NAN;
  double y = 0.0, error = 0.0;
  if (through_origin)
    error = std::sqrt(cov11) * std::abs(x);
  else
    gsl_fit_linear_est(x, intercept, slope, cov00, cov01, cov11, &y, &error);
  return gsl_cdf_tdist_Pinv(0.975, dof) * error;
}

AtlasSummary summarise_atlas(const Atlas& atlas) {
  AtlasSummary s;
  const auto key = [](const AtlasRun& r) {
    return std::make_tuple(r.cover_thickness, r.sample_length, r.cohesion_number, r.inlet_pressure,
                           r.pi_delta * r.cover_thickness, r.duration, r.nodes_per_diameter, r.float_storage);
  };
  // The points hold the coarse runs too (the resolution check); the totals and the fits do not.
  std::vector<AtlasRun> runs = atlas.runs;
  runs.insert(runs.end(), atlas.coarse_runs.begin(), atlas.coarse_runs.end());
  std::sort(runs.begin(), runs.end(), [&](const AtlasRun& a, const AtlasRun& b) { return key(a) < key(b); });
  std::vector<double> lh, lw, lr, th, tw;
  for (const AtlasRun& r : runs) {
    const auto last = [&] {
      const AtlasPoint& p = s.points.back();
      return std::make_tuple(p.cover_thickness, p.sample_length, p.cohesion_number, p.inlet_pressure, p.orifice,
                             p.duration, p.nodes_per_diameter, p.float_storage);
    };
    // The orifice from Pi_Delta: the same product for the runs of one point, bit for bit.
    if (s.points.empty() || last() != key(r))
      s.points.push_back({r.cover_thickness, r.sample_length, r.cohesion_number, r.inlet_pressure,
                          r.pi_delta * r.cover_thickness, r.duration, r.nodes_per_diameter, r.float_storage, {}, 0.0, {}, {}});
    AtlasPoint& point = s.points.back();
    ++point.regimes[std::size_t(r.regime)];
    point.wall_s += r.wall_s;
    if (std::isfinite(r.t0)) point.onsets.push_back(r.t0);
    if (r.regime == analysis::Regime::dropout && std::isfinite(r.collapse_width))
      point.sizes.push_back({r.collapse_width, true, r.collapse_width_lower_bound});
    if (r.regime == analysis::Regime::subsidence && std::isfinite(r.trough_width))
      point.sizes.push_back({r.trough_width, false, r.trough_width_lower_bound});
    if (coarse_lattice(r)) continue;
    ++s.regimes[std::size_t(r.regime)];
    if (r.regime == analysis::Regime::dropout && std::isfinite(r.collapse_width)) {
      if (r.collapse_width_lower_bound) ++s.collapse_width_lower_bounds;
      else
        lh.push_back(r.cover_thickness), lw.push_back(r.collapse_width), lr.push_back(r.collapse_width / r.cover_thickness);
    }
    if (r.regime == analysis::Regime::subsidence && std::isfinite(r.trough_width)) {
      th.push_back(r.cover_thickness), tw.push_back(r.trough_width);
      if (r.trough_width_lower_bound) ++s.trough_width_lower_bounds;
    }
  }
  // The same point on two sample lengths or more: the troughs on the shortest and on the longest.
  std::map<std::tuple<double, double, double, double, double, double, bool>, std::map<double, std::vector<double>>> by_length;
  for (const AtlasRun& r : runs)
    if (r.regime == analysis::Regime::subsidence && std::isfinite(r.trough_width) && !r.trough_width_lower_bound &&
        !coarse_lattice(r))
      by_length[{r.cover_thickness, r.cohesion_number, r.inlet_pressure, r.pi_delta * r.cover_thickness, r.duration,
                 r.nodes_per_diameter, r.float_storage}][r.sample_length]
          .push_back(r.trough_width);
  SampleLengthCheck& c = s.trough_sample_length;
  double narrow_l = 0, wide_l = 0, narrow_w = 0, wide_w = 0;
  const auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    return sum / double(v.size());
  };
  for (const auto& [point, lengths] : by_length) {
    if (lengths.size() < 2) continue;
    ++c.points;
    const auto& [short_l, short_w] = *lengths.begin();
    const auto& [long_l, long_w] = *lengths.rbegin();
    narrow_l += short_l, wide_l += long_l, narrow_w += mean(short_w), wide_w += mean(long_w);
    c.narrow_runs += short_w.size(), c.wide_runs += long_w.size();
  }
  if (c.points > 0) {
    const double k = double(c.points);
    c.narrow_length = narrow_l / k, c.wide_length = wide_l / k, c.narrow_width = narrow_w / k, c.wide_width = wide_w / k;
  }
  s.collapse_width = fit_line(lh, lw, true);
  s.lambda_over_h = fit_line(lh, lr, false);
  s.trough_width = fit_line(th, tw, false);
  return s;
}

}  // namespace suffosion::hazard
