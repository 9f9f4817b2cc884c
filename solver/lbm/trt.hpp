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
#include <cmath>

#include "solver/lbm/d2q9.hpp"

namespace suffosion::lbm {

// Optional Smagorinsky subgrid viscosity (Hou, Sterling, Chen & Doolen 1996), for jets and gaps the lattice
// does not resolve (grid Reynolds number U dx / nu well above 10): nu_t = (C_s dx)^2 |S| with
// |S| = sqrt(2 S:S), the strain rate read locally from the non-equilibrium momentum flux
// Pi_ab = sum_i c_ia c_ib (f_i - f_i^eq) (S = -3 Pi / (2 rho tau) in lattice units). Then
//   tau = tau0 + 3 nu_t  gives  tau = (tau0 + sqrt(tau0^2 + 18 sqrt(2) C_s^2 |Pi| / rho)) / 2,  |Pi| = sqrt(Pi:Pi),
// and omega- follows from the magic parameter, 1/omega- = 1/2 + Lambda / (tau - 1/2), so that TRT keeps its
// wall placement. Only Pi's symmetric (+) part is non-zero: each opposite pair adds 2 c_a c_b (g+ - g^eq+).
template <class T>
struct TrtRates {
  T omega_plus;
  T omega_minus;
  T tau0 = T(0);       // 1 / omega_plus, the molecular relaxation time (LES only)
  T magic = T(0);      // Lambda = (1/omega+ - 1/2)(1/omega- - 1/2) (LES only)
  T smagorinsky = T(0);  // 18 sqrt(2) C_s^2 (LES only)
};

template <class T>
inline TrtRates<T> trt_rates(double omega_plus, double omega_minus, double smagorinsky_constant) {
  TrtRates<T> r{T(omega_plus), T(omega_minus)};
  r.tau0 = T(1.0 / omega_plus);
  r.magic = T((1.0 / omega_plus - 0.5) * (1.0 / omega_minus - 0.5));
  r.smagorinsky = T(18.0 * std::sqrt(2.0) * smagorinsky_constant * smagorinsky_constant);
  return r;
}

// One TRT collision of the nine shifted populations g[] in place. Returns rho; writes u (the
// force-corrected velocity). With HasForce false the force terms vanish at compile time; with Les the rates
// come from the local strain rate (above), otherwise they are r's constants.
template <class T, bool HasForce, bool Les = false>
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
  // The four opposite pairs (a, b = opposite(a)): projection cu = c_a.u, cf = c_a.F, weight wi.
  constexpr int pa[4] = {1, 2, 5, 6}, pb[4] = {3, 4, 7, 8};
  const T cu[4] = {ux, uy, ux + uy, uy - ux};
  const T cf[4] = {fx, fy, fx + fy, fy - fx};
  constexpr T wp[4] = {w1, w1, w5, w5};
  T neq_plus[4];  // g+ - g^eq+ of each pair
  for (int k = 0; k < 4; ++k)
    neq_plus[k] = T(0.5) * (g[pa[k]] + g[pb[k]]) - wp[k] * (drho + rho * (T(4.5) * cu[k] * cu[k] - usq));
  T op = r.omega_plus, om = r.omega_minus;
  if constexpr (Les) {
    const T pxx = T(2) * (neq_plus[0] + neq_plus[2] + neq_plus[3]);
    const T pyy = T(2) * (neq_plus[1] + neq_plus[2] + neq_plus[3]);
    const T pxy = T(2) * (neq_plus[2] - neq_plus[3]);
    const T pi_norm = std::sqrt(pxx * pxx + pyy * pyy + T(2) * pxy * pxy);
    const T tau = T(0.5) * (r.tau0 + std::sqrt(r.tau0 * r.tau0 + r.smagorinsky * pi_norm * inv_rho));
    op = T(1) / tau;
    om = T(1) / (T(0.5) + r.magic / (tau - T(0.5)));
  }
  const T fp = T(1) - T(0.5) * op, fm = T(1) - T(0.5) * om;  // Guo prefactors

  // Rest population: purely symmetric.
  {
    T eq = w0 * (drho - rho * usq);
    T src = T(0);
    if constexpr (HasForce) src = fp * w0 * (T(-3) * (ux * fx + uy * fy));
    g[0] = g[0] - op * (g[0] - eq) + src;
  }
  for (int k = 0; k < 4; ++k) {
    const int a = pa[k], b = pb[k];
    const T gm = T(0.5) * (g[a] - g[b]);
    const T eqm = wp[k] * rho * T(3) * cu[k];
    const T dp = op * neq_plus[k];
    const T dm = om * (gm - eqm);
    T sp = T(0), sm = T(0);
    if constexpr (HasForce) {
      sp = fp * wp[k] * (T(9) * cu[k] * cf[k] - T(3) * (ux * fx + uy * fy));
      sm = fm * wp[k] * T(3) * cf[k];
    }
    g[a] = g[a] - dp - dm + sp + sm;
    g[b] = g[b] - dp + dm + sp - sm;
  }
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
