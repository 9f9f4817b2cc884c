#include "solver/lbm/reference_kernel.hpp"

#include <cmath>

namespace suffosion::lbm {

using d2q9::cx;
using d2q9::cy;
using d2q9::opposite;
using d2q9::w;

ReferenceLattice::ReferenceLattice(const LatticeConfig& config)
    : config_(config),
      n_(std::size_t(config.nx) * std::size_t(config.ny)),
      f_(9 * n_, 0.0),
      post_(9 * n_, 0.0),
      solid_(n_, 0) {}

void ReferenceLattice::initialise(double rho, double ux, double uy) {
  for (std::size_t k = 0; k < n_; ++k)
    for (int i = 0; i < 9; ++i) {
      const double cu = cx[i] * ux + cy[i] * uy;
      f_[std::size_t(i) * n_ + k] = w[i] * rho * (1 + 3 * cu + 4.5 * cu * cu - 1.5 * (ux * ux + uy * uy));
    }
}

void ReferenceLattice::step() {
  const int nx = config_.nx, ny = config_.ny;
  const double Fx = config_.force_x, Fy = config_.force_y;
  const double tau0 = 1.0 / config_.omega_plus;
  const double magic = (tau0 - 0.5) * (1.0 / config_.omega_minus - 0.5);
  // Collision: f* = f - op (f+ - feq+) - om (f- - feq-) + (1 - op/2) S+ + (1 - om/2) S-.
  for (std::size_t k = 0; k < n_; ++k) {
    if (solid_[k]) continue;
    double f[9], rho = 0, jx = 0, jy = 0;
    for (int i = 0; i < 9; ++i) {
      f[i] = f_[std::size_t(i) * n_ + k];
      rho += f[i];
      jx += cx[i] * f[i];
      jy += cy[i] * f[i];
    }
    const double ux = (jx + 0.5 * Fx) / rho, uy = (jy + 0.5 * Fy) / rho;
    double feq[9], src[9];
    for (int i = 0; i < 9; ++i) {
      const double cu = cx[i] * ux + cy[i] * uy, cf = cx[i] * Fx + cy[i] * Fy;
      feq[i] = w[i] * rho * (1 + 3 * cu + 4.5 * cu * cu - 1.5 * (ux * ux + uy * uy));
      src[i] = w[i] * (3 * cf + 9 * cu * cf - 3 * (ux * Fx + uy * Fy));
    }
    double op = config_.omega_plus, om = config_.omega_minus;
    if (config_.smagorinsky > 0.0) {
      // Smagorinsky (Hou et al. 1996): tau = (tau0 + sqrt(tau0^2 + 18 sqrt(2) C^2 |Pi| / rho)) / 2 with
      // Pi_ab = sum_i c_ia c_ib (f_i - feq_i); omega- from the magic parameter.
      double pxx = 0, pyy = 0, pxy = 0;
      for (int i = 0; i < 9; ++i) {
        const double d = f[i] - feq[i];
        pxx += cx[i] * cx[i] * d, pyy += cy[i] * cy[i] * d, pxy += cx[i] * cy[i] * d;
      }
      const double pi_norm = std::sqrt(pxx * pxx + pyy * pyy + 2 * pxy * pxy);
      const double c = config_.smagorinsky;
      const double tau = 0.5 * (tau0 + std::sqrt(tau0 * tau0 + 18 * std::sqrt(2.0) * c * c * pi_norm / rho));
      op = 1 / tau;
      om = 1 / (0.5 + magic / (tau - 0.5));
    }
    for (int i = 0; i < 9; ++i) {
      const int o = opposite[i];
      const double fp = 0.5 * (f[i] + f[o]), fm = 0.5 * (f[i] - f[o]);
      const double ep = 0.5 * (feq[i] + feq[o]), em = 0.5 * (feq[i] - feq[o]);
      const double sp = 0.5 * (src[i] + src[o]), sm = 0.5 * (src[i] - src[o]);
      post_[std::size_t(i) * n_ + k] = f[i] - op * (fp - ep) - om * (fm - em) + (1 - 0.5 * op) * sp + (1 - 0.5 * om) * sm;
    }
  }
  // Streaming (push) with the boundary of each link.
  const bool px = config_.sides[0].type == SideType::periodic, py = config_.sides[2].type == SideType::periodic;
  auto side_of = [&](int x, int y) -> int {  // which side a position outside the box belongs to
    const int sx = x < 0 ? 0 : (x >= nx ? 1 : -1), sy = y < 0 ? 2 : (y >= ny ? 3 : -1);
    if (sx >= 0 && config_.sides[std::size_t(sx)].type == SideType::pressure) return sx;
    if (sy >= 0 && config_.sides[std::size_t(sy)].type == SideType::pressure) return sy;
    return sy >= 0 ? sy : sx;
  };
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const std::size_t k = index(x, y);
      if (solid_[k]) continue;
      for (int i = 0; i < 9; ++i) {
        int tx = x + cx[i], ty = y + cy[i];
        if (px) tx = (tx + nx) % nx;
        if (py) ty = (ty + ny) % ny;
        const double v = post_[std::size_t(i) * n_ + k];
        const bool inside = tx >= 0 && tx < nx && ty >= 0 && ty < ny;
        if (inside && !solid_[index(tx, ty)]) {
          f_[std::size_t(i) * n_ + index(tx, ty)] = v;
          continue;
        }
        double ux = 0, uy = 0;
        if (!inside) {
          const SideCondition& sc = config_.sides[std::size_t(side_of(tx, ty))];
          if (sc.type == SideType::pressure) continue;  // Zou-He supplies it below
          ux = sc.wall_ux, uy = sc.wall_uy;
        }
        const int o = opposite[i];
        f_[std::size_t(o) * n_ + k] = v + 6 * w[o] * (cx[o] * ux + cy[o] * uy);
      }
    }
  // Zou-He on every fluid node with a link from a pressure side.
  static constexpr int normal[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const std::size_t k = index(x, y);
      if (solid_[k]) continue;
      int side = -1;
      for (int i = 1; i < 9; ++i) {
        int sx = x - cx[i], sy = y - cy[i];
        if (px) sx = (sx + nx) % nx;
        if (py) sy = (sy + ny) % ny;
        if (sx >= 0 && sx < nx && sy >= 0 && sy < ny) continue;
        const int s = side_of(sx, sy);
        if (config_.sides[std::size_t(s)].type == SideType::pressure) side = s;
      }
      if (side < 0) continue;
      const int n0 = normal[side][0], n1 = normal[side][1], t0 = -n1, t1 = n0;
      const double rho = config_.sides[std::size_t(side)].density;
      double f[9], known = 0;
      for (int i = 0; i < 9; ++i) {
        f[i] = f_[std::size_t(i) * n_ + k];
        const int cn = cx[i] * n0 + cy[i] * n1;
        known += cn == 0 ? f[i] : (cn < 0 ? 2 * f[i] : 0.0);
      }
      double ft = 0, fmt = 0;
      for (int i = 0; i < 9; ++i) {
        if (cx[i] == t0 && cy[i] == t1) ft = f[i];
        if (cx[i] == -t0 && cy[i] == -t1) fmt = f[i];
      }
      const double rho_un = rho - known;
      for (int i = 1; i < 9; ++i) {
        if (cx[i] * n0 + cy[i] * n1 != 1) continue;
        const int ct = cx[i] * t0 + cy[i] * t1;
        f_[std::size_t(i) * n_ + k] =
            f[opposite[i]] + (ct == 0 ? 2.0 / 3.0 * rho_un : -0.5 * ct * (ft - fmt) + rho_un / 6.0);
      }
    }
}

}  // namespace suffosion::lbm
