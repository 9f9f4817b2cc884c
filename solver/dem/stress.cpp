#include "solver/dem/stress.hpp"

#include <cmath>

namespace suffosion::dem {

GrainStress grain_stress(const DemSystem& s) {
  const Grains& g = s.grains();
  GrainStress out;
  out.xx.assign(g.size(), 0.0);
  out.yy.assign(g.size(), 0.0);
  out.xy.assign(g.size(), 0.0);
  auto add = [&](std::size_t k, double lx, double ly, double fx, double fy) {
    out.xx[k] += lx * fx;
    out.yy[k] += ly * fy;
    out.xy[k] += 0.5 * (lx * fy + ly * fx);
  };
  for (const auto& c : s.interactions()) {
    const auto i = std::size_t(c.i), j = std::size_t(c.j);
    const double dx = g.x[j] - g.x[i], dy = g.y[j] - g.y[i], d = std::hypot(dx, dy);
    const double nx = dx / d, ny = dy / d;
    add(j, -g.r[j] * nx, -g.r[j] * ny, c.fx, c.fy);   // on j, at -r_j n
    add(i, g.r[i] * nx, g.r[i] * ny, -c.fx, -c.fy);   // on i, at +r_i n
  }
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double area = M_PI * g.r[k] * g.r[k];
    out.xx[k] /= area, out.yy[k] /= area, out.xy[k] /= area;
  }
  return out;
}

}  // namespace suffosion::dem
