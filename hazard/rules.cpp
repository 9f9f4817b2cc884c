#include "hazard/rules.hpp"

#include <algorithm>
#include <cmath>

namespace suffosion::hazard {

double sowers_diameter(double cover_thickness) { return 2.0 / 3.0 * cover_thickness; }

double paper_collapse_width(double cover_thickness) { return cover_thickness; }

double terzaghi_span(double cohesion, double buoyant_unit_weight, double gradient, double water_unit_weight) {
  return 2.0 * cohesion / (buoyant_unit_weight + std::max(0.0, gradient) * water_unit_weight);
}

namespace {
// USACE RMC Breach toolbox v1.1, "Sinkhole" worksheet (Drumm et al. 2009 fits, R^2 0.995-0.999).
constexpr DrummCoefficients undrained_table[3] = {
    {0.0006, 0.0400, 0.8339, 0.3145},   // alpha = 0.25
    {0.0014, 0.0826, 1.6923, 0.6220},   // alpha = 0.5
    {0.0013, 0.0766, 1.9944, 1.8914}};  // alpha = 1
constexpr double undrained_alpha[3] = {0.25, 0.5, 1.0};
constexpr DrummCoefficients drained_table[4] = {
    {0.0013, 0.0766, 1.9944, 1.8914},    // phi' = 0
    {0.0004, 0.0353, 2.0744, 0.6521},    // 10
    {-0.0008, -0.0101, 2.6131, 0.6484},  // 20
    {-0.0005, -0.0033, 3.2346, 0.6168}}; // 30
constexpr double drained_phi[4] = {0.0, 10.0, 20.0, 30.0};

template <int N>
DrummCoefficients interpolate(const DrummCoefficients (&table)[N], const double (&at)[N], double x) {
  x = std::clamp(x, at[0], at[N - 1]);
  int k = 0;
  while (k < N - 2 && x > at[k + 1]) ++k;
  const double w = (x - at[k]) / (at[k + 1] - at[k]);
  const DrummCoefficients &p = table[k], &q = table[k + 1];
  return {p.a + w * (q.a - p.a), p.b + w * (q.b - p.b), p.c1 + w * (q.c1 - p.c1), p.d + w * (q.d - p.d)};
}
}  // namespace

DrummCoefficients drumm_undrained(double alpha) { return interpolate(undrained_table, undrained_alpha, alpha); }
DrummCoefficients drumm_drained(double friction_deg) { return interpolate(drained_table, drained_phi, friction_deg); }

DrummResult drumm_critical_diameter(const DrummCoefficients& k, double cover_thickness, double unit_weight,
                                    double cohesion) {
  // FS(x) with x = h/D: D = H / (x + 1/2), h = D x, N = gamma h / c.
  const auto safety = [&](double x) {
    const double n = unit_weight * cover_thickness * x / ((x + 0.5) * cohesion);
    return k.critical_number(x) / n;
  };
  // The void grows from small (large x) until FS first falls to 1. Scanned down from h/D = 40 in steps of
  // 0.05, then bisected; a second root near x -> 0 (a void as wide as the cover) is never reached first.
  const double x_max = 40.0, x_min = 0.05, step = 0.05;
  DrummResult r;
  double hi = x_max;
  if (safety(hi) < 1.0) {
    r.h_over_d = x_max, r.beyond_chart = true;
    r.diameter = cover_thickness / (x_max + 0.5);
    return r;
  }
  for (double lo = x_max - step; lo >= x_min; hi = lo, lo -= step) {
    if (safety(lo) >= 1.0) continue;
    double a = lo, b = hi;  // FS(a) < 1 <= FS(b)
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (a + b);
      (safety(m) < 1.0 ? a : b) = m;
    }
    r.h_over_d = 0.5 * (a + b);
    r.beyond_chart = r.h_over_d > 10.0;
    r.diameter = cover_thickness / (r.h_over_d + 0.5);
    return r;
  }
  r.stable = true;
  return r;
}

}  // namespace suffosion::hazard
