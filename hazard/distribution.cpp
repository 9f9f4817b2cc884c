#include "hazard/distribution.hpp"

#include <cmath>
#include <sstream>

#include <gsl/gsl_cdf.h>

namespace suffosion::hazard {

namespace {
std::string plain(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}
}  // namespace

double Distribution::quantile(double u) const {
  switch (kind) {
    case DistributionKind::value: return a;
    case DistributionKind::uniform: return a + u * (b - a);
    case DistributionKind::triangular: {
      // CDF F(x) = (x - a)^2 / ((b - a)(c - a)) below the mode c, 1 - (b - x)^2 / ((b - a)(b - c)) above.
      const double at_mode = (c - a) / (b - a);
      return u < at_mode ? a + std::sqrt(u * (b - a) * (c - a)) : b - std::sqrt((1.0 - u) * (b - a) * (b - c));
    }
    case DistributionKind::normal: return a + b * gsl_cdf_ugaussian_Pinv(u);
    case DistributionKind::lognormal: return a * std::pow(b, gsl_cdf_ugaussian_Pinv(u));
    case DistributionKind::log_uniform: return std::pow(10.0, a + u * (b - a));
  }
  return a;
}

std::string Distribution::describe() const {
  switch (kind) {
    case DistributionKind::value: return plain(a);
    case DistributionKind::uniform: return "uniform(" + plain(a) + ", " + plain(b) + ")";
    case DistributionKind::triangular: return "triangular(" + plain(a) + ", " + plain(c) + ", " + plain(b) + ")";
    case DistributionKind::normal: return "normal(mean " + plain(a) + ", sd " + plain(b) + ")";
    case DistributionKind::lognormal: return "lognormal(median " + plain(a) + ", gsd " + plain(b) + ")";
    case DistributionKind::log_uniform: return "log-uniform(" + plain(std::pow(10.0, a)) + ", " + plain(std::pow(10.0, b)) + ")";
  }
  return "";
}

std::string describe_problem(const Distribution& d, double min, double max, bool open_min, bool open_max) {
  const auto finite = [](double x) { return std::isfinite(x); };
  if (!finite(d.a) || !finite(d.b) || !finite(d.c)) return "a parameter is not a finite number";
  switch (d.kind) {
    case DistributionKind::value: break;
    case DistributionKind::uniform:
      if (!(d.a < d.b)) return "min (" + plain(d.a) + ") must be below max (" + plain(d.b) + ")";
      break;
    case DistributionKind::triangular:
      if (!(d.a < d.b)) return "min (" + plain(d.a) + ") must be below max (" + plain(d.b) + ")";
      if (d.c < d.a || d.c > d.b) return "mode (" + plain(d.c) + ") must lie in [min, max]";
      break;
    case DistributionKind::normal:
      if (!(d.b > 0.0)) return "sd (" + plain(d.b) + ") must be > 0";
      break;
    case DistributionKind::lognormal:
      if (!(d.a > 0.0)) return "median (" + plain(d.a) + ") must be > 0";
      if (!(d.b > 1.0)) return "gsd (" + plain(d.b) + ") must be > 1 (the geometric standard deviation)";
      break;
    case DistributionKind::log_uniform:
      if (!(d.a < d.b)) return "log10_min (" + plain(d.a) + ") must be below log10_max (" + plain(d.b) + ")";
      break;
  }
  const double lo = d.quantile(0.001), hi = d.quantile(0.999);
  const bool below = open_min ? lo <= min : lo < min, above = open_max ? hi >= max : hi > max;
  if (below || above) {
    std::string range = open_min ? "(" : "[";
    range += plain(min);
    range += ", ";
    range += plain(max);
    range += open_max ? ")" : "]";
    std::string what = d.uncertain() ? "its 0.1-99.9 % range " + plain(lo) + " to " + plain(hi) : "the value " + plain(lo);
    return what + " leaves the physical range " + range;
  }
  return "";
}

}  // namespace suffosion::hazard
