#pragma once
// An uncertain site input: a fixed value or a probability distribution, drawn through its quantile
// function so that a stratified sample of [0, 1) (sampling.hpp) becomes a stratified sample of the input.
//   value      {value = x} or a bare number              x for every u
//   uniform    {min = a, max = b}                         a + u (b - a)
//   triangular {min = a, mode = m, max = b}               inverse of the piecewise-quadratic CDF
//   normal     {mean = mu, sd = s}                        mu + s Phi^-1(u)
//   lognormal  {median = m, gsd = g}                      m g^(Phi^-1(u)), g the geometric sd (> 1)
//   log-uniform {log10_min = a, log10_max = b}            10^(a + u (b - a))
// A normal or lognormal reaches every value, so a site input with a physical range is checked at its
// 0.1 % and 99.9 % quantiles (describe_problem), and drawn values are never clipped.
#include <string>

namespace suffosion::hazard {

enum class DistributionKind { value, uniform, triangular, normal, lognormal, log_uniform };

struct Distribution {
  DistributionKind kind = DistributionKind::value;
  double a = 0.0, b = 0.0, c = 0.0;  // value: a; uniform: [a, b]; triangular: a, mode c, b; normal: mean a,
                                     // sd b; lognormal: median a, gsd b; log-uniform: log10 a .. log10 b
  static Distribution fixed(double x) { return {DistributionKind::value, x, x, x}; }

  // The input at cumulative probability u in (0, 1).
  double quantile(double u) const;
  double median() const { return quantile(0.5); }
  bool uncertain() const { return kind != DistributionKind::value; }
  // "triangular(5, 8, 15)", "normal(mean 19.5, sd 0.5)", "8": as the report shows it (plain numbers).
  std::string describe() const;
};

// "" when the distribution is proper and its 0.1-99.9 % range lies in [min, max] (open at an end where
// `open_min` / `open_max`); otherwise what is wrong, for the site reader's message.
std::string describe_problem(const Distribution& d, double min, double max, bool open_min, bool open_max);

}  // namespace suffosion::hazard
