#pragma once
// Two-relaxation-time (TRT) collision for D2Q9 on *shifted* populations g_i = f_i - w_i (reference density 1).
//
// Storing g instead of f keeps the O(1) part w_i out of the floating-point number, so that float storage
// resolves density and velocity perturbations about 100x better (the trick of FluidX3D, Lehmann 2022).
//
// Equilibrium (Qian et al. 1992): f_i^eq = w_i rho [1 + 3 c.u + 9/2 (c.u)^2 - 3/2 u.u], so
//   g_i^eq+ = w_i [(rho - 1) + rho (9/2 (c.u)^2 - 3/2 u.u)],   g_i^eq- = w_i rho 3 c.u.
// TRT (Ginzburg 2005; Talon et al. 2012):
//   g_i* = g_i - omega+ (g_i^+ - g_i^eq+) - omega- (g_i^- - g_i^eq-),  g_i^+- = (g_i +- g_opp(i)) / 2.
// Body force, Guo et al. 2002 in TRT form: u = (sum g c + F/2) / rho and the source
//   S_i = w_i [3 c.F + 9 (c.u)(c.F) - 3 u.F] is split into S+ = w_i [9 (c.u)(c.F) - 3 u.F], S- = 3 w_i c.F,
//   added as (1 - omega+/2) S+ + (1 - omega-/2) S-.
// Everything is in lattice units.
#include "lbm/d2q9.hpp"

namespace suffosion::lbm {

template <class T>
struct TrtRates {
  T omega_plus;
  T omega_minus;
};

// One TRT collision of the nine shifted populations g[] in place. Returns rho; writes u (the
// force-corrected velocity). With HasForce false the force terms vanish at compile time.
template <class T, bool HasForce>
inline T collide_trt(T (&g)[9], const TrtRates<T>& r, T fx, T fy, T& ux_out, T& uy_out) {
  constexpr T w0 = T(4.0 / 9), w1 = T(1.0 / 9), w5 = T(1.0 / 36);
  const T drho = g[0] + g[1] + g[2] + g[3] + g[4] + g[5] + g[6] + g[7] + g[8];
  const T rho = T(1) + drho;
  const T inv_rho = T(1) / rho;
  T jx = g[1] - g[3] + g[5] - g[6] - g[7] + g[8];
  T jy = g[2] - g[4] + g[5] + g[6] - g[7] - g[8];
  if constexpr (HasForce) {
    jx += T(0.5) * fx;
    jy += T(0.5) * fy;
  }
  const T ux = jx * inv_rho, uy = jy * inv_rho;
  ux_out = ux;
  uy_out = uy;
  const T usq = T(1.5) * (ux * ux + uy * uy);
  const T op = r.omega_plus, om = r.omega_minus;
  const T fp = T(1) - T(0.5) * op, fm = T(1) - T(0.5) * om;  // Guo prefactors

  // Rest population: purely symmetric.
  {
    T eq = w0 * (drho - rho * usq);
    T src = T(0);
    if constexpr (HasForce) src = fp * w0 * (T(-3) * (ux * fx + uy * fy));
    g[0] = g[0] - op * (g[0] - eq) + src;
  }
  // One opposite pair (a, b = opposite(a)) with projection cu = c_a.u, cf = c_a.F and weight wi.
  auto pair = [&](int a, int b, T cu, T cf, T wi) {
    const T gp = T(0.5) * (g[a] + g[b]);
    const T gm = T(0.5) * (g[a] - g[b]);
    const T eqp = wi * (drho + rho * (T(4.5) * cu * cu - usq));
    const T eqm = wi * rho * T(3) * cu;
    const T dp = op * (gp - eqp);
    const T dm = om * (gm - eqm);
    T sp = T(0), sm = T(0);
    if constexpr (HasForce) {
      sp = fp * wi * (T(9) * cu * cf - T(3) * (ux * fx + uy * fy));
      sm = fm * wi * T(3) * cf;
    }
    g[a] = g[a] - dp - dm + sp + sm;
    g[b] = g[b] - dp + dm + sp - sm;
  };
  pair(1, 3, ux, fx, w1);
  pair(2, 4, uy, fy, w1);
  pair(5, 7, ux + uy, fx + fy, w5);
  pair(6, 8, uy - ux, fy - fx, w5);
  return rho;
}

// Shifted equilibrium g_i^eq = f_i^eq - w_i for density rho and velocity (ux, uy).
template <class T>
inline T equilibrium_shifted(int i, T rho, T ux, T uy) {
  const T cu = T(d2q9::cx[i]) * ux + T(d2q9::cy[i]) * uy;
  const T usq = ux * ux + uy * uy;
  const T wi = T(d2q9::w[i]);
  return wi * ((rho - T(1)) + rho * (T(3) * cu + T(4.5) * cu * cu - T(1.5) * usq));
}

// omega- from omega+ and the magic parameter Lambda = (1/omega+ - 1/2)(1/omega- - 1/2).
inline double omega_minus_from_magic(double omega_plus, double magic) {
  return 1.0 / (0.5 + magic / (1.0 / omega_plus - 0.5));
}

}  // namespace suffosion::lbm
