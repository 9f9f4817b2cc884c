#include "solver/verify/lbm_cases.hpp"

#include <cmath>

#include "solver/core/timer.hpp"
#include "solver/lbm/lattice.hpp"

namespace suffosion::verify {

namespace {

lbm::LatticeConfig base_config(int nx, int ny, double tau, double magic) {
  lbm::LatticeConfig c;
  c.nx = nx;
  c.ny = ny;
  c.omega_plus = 1.0 / tau;
  c.omega_minus = lbm::omega_minus_from_magic(c.omega_plus, magic);
  return c;
}

// Runs `steps` steps and returns their cost; MFLUPS counts the lattice's fluid nodes.
template <class T>
CaseCost run_steps(lbm::Lattice<T>& lat, long long steps) {
  Stopwatch clock;
  for (long long s = 0; s < steps; ++s) lat.step();
  CaseCost cost;
  cost.wall_s = clock.seconds();
  cost.steps = steps;
  cost.mflups = double(lat.fluid_nodes()) * double(steps) / cost.wall_s / 1e6;
  return cost;
}

template <class T>
TaylorGreenResult taylor_green_impl(int n, double magic, double tau) {
  lbm::LatticeConfig c = base_config(n, n, tau, magic);
  for (auto& s : c.sides) s.type = lbm::SideType::periodic;
  lbm::Lattice<T> lat(c);
  const double k = 2.0 * M_PI / n, u0 = 0.64 / n, nu = (tau - 0.5) / 3.0;
  // Initial pressure p = -u0^2/4 (cos 2kx + cos 2ky) (rho = 1), as density rho = 1 + 3 p.
  lat.initialise_with([&](int x, int y, double& rho, double& ux, double& uy) {
    ux = -u0 * std::cos(k * x) * std::sin(k * y);
    uy = u0 * std::sin(k * x) * std::cos(k * y);
    rho = 1.0 - 3.0 * u0 * u0 / 4.0 * (std::cos(2 * k * x) + std::cos(2 * k * y));
  });
  const auto steps = (long long)std::llround(std::log(2.0) / (2.0 * nu * k * k));
  TaylorGreenResult r;
  r.n = n;
  r.cost = run_steps(lat, steps);
  const double decay = std::exp(-2.0 * nu * k * k * double(steps));
  double num = 0, den = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const lbm::Moments m = lat.moments(x, y);
      const double ue = -u0 * std::cos(k * x) * std::sin(k * y) * decay;
      const double ve = u0 * std::sin(k * x) * std::cos(k * y) * decay;
      num += (m.ux - ue) * (m.ux - ue) + (m.uy - ve) * (m.uy - ve);
      den += ue * ue + ve * ve;
    }
  r.l2_error = std::sqrt(num / den);
  return r;
}

template <class T>
PoiseuilleResult poiseuille_impl(int h, bool pressure, double magic, double tau, double u_max) {
  const double nu = (tau - 0.5) / 3.0;
  const int nx = pressure ? 8 * h : 4;
  lbm::LatticeConfig c = base_config(nx, h, tau, magic);
  c.sides[2].type = c.sides[3].type = lbm::SideType::wall;
  // Gradient G for the centre-line velocity u_max: u_max = G h^2 / (8 rho nu).
  const double G = 8.0 * nu * u_max / (double(h) * h);
  if (pressure) {
    // dp = G L over the length between the inlet and outlet nodes, p = rho / 3.
    c.sides[0].type = c.sides[1].type = lbm::SideType::pressure;
    c.sides[0].density = 1.0 + 1.5 * G * (nx - 1);
    c.sides[1].density = 1.0 - 1.5 * G * (nx - 1);
  } else {
    c.sides[0].type = c.sides[1].type = lbm::SideType::periodic;
    c.force_x = G;
  }
  lbm::Lattice<T> lat(c);
  lat.initialise(1.0, 0.0, 0.0);
  const auto steps = (long long)std::llround(12.0 * double(h) * h / nu) + (pressure ? 40LL * nx : 0LL);
  PoiseuilleResult r;
  r.h = h;
  r.cost = run_steps(lat, steps);
  const int x = nx / 2;
  // Pressure-driven: compare with the local gradient, read off the density (compressibility makes it vary).
  double g_local = G, rho_local = 1.0;
  if (pressure) {
    const double drho = lat.moments(x + 1, h / 2).rho - lat.moments(x - 1, h / 2).rho;
    g_local = -drho / 3.0 / 2.0;
    rho_local = lat.moments(x, h / 2).rho;
  }
  double num = 0, den = 0, worst = 0;
  const double peak = g_local * double(h) * h / (8.0 * rho_local * nu);
  for (int j = 0; j < h; ++j) {
    const double y = j + 0.5;
    const lbm::Moments m = lat.moments(x, j);
    // Mass flux rho u is uniform along the channel; the parabola is for rho u / rho_local.
    const double exact = g_local * y * (h - y) / (2.0 * rho_local * nu);
    const double err = m.rho * m.ux / rho_local - exact;
    worst = std::max(worst, std::abs(err) / peak);
    num += err * err;
    den += exact * exact;
  }
  r.max_error = worst;
  r.l2_error = std::sqrt(num / den);
  return r;
}

template <class T>
PermeabilityResult cylinder_array_impl(double d_target, double c, double magic, double tau) {
  const int L = std::max(4, int(std::lround(0.5 * d_target / std::sqrt(c / M_PI))));
  const double a = L * std::sqrt(c / M_PI);
  lbm::LatticeConfig cfg = base_config(L, L, tau, magic);
  for (auto& s : cfg.sides) s.type = lbm::SideType::periodic;
  const double nu = (tau - 0.5) / 3.0;
  // Force for a superficial velocity near 1e-4: Stokes flow (pore Reynolds number well under 0.1).
  cfg.force_x = 1e-4 * nu / (a * a * sangani_acrivos_formula(c));
  lbm::Lattice<T> lat(cfg);
  const double centre = 0.5 * L;  // cylinder centred between nodes
  for (int y = 0; y < L; ++y)
    for (int x = 0; x < L; ++x) {
      const double dx = x + 0.5 - centre, dy = y + 0.5 - centre;
      if (dx * dx + dy * dy <= a * a) lat.set_solid(x, y, true);
    }
  lat.initialise(1.0, 0.0, 0.0);
  auto superficial = [&]() {
    double sum = 0;
    for (int y = 0; y < L; ++y)
      for (int x = 0; x < L; ++x)
        if (!lat.is_solid(x, y)) {
          const lbm::Moments m = lat.moments(x, y);
          sum += m.rho * m.ux;
        }
    return sum / (double(L) * L);
  };
  Stopwatch clock;
  double previous = 0.0, U = 0.0;
  const long long check = std::max(100LL, (long long)(0.05 * L * L / nu));
  long long steps = 0;
  for (int round = 0; round < 400; ++round) {
    for (long long s = 0; s < check; ++s) lat.step();
    steps += check;
    U = superficial();
    if (round > 2 && std::abs(U - previous) < (sizeof(T) == 4 ? 1e-5 : 1e-8) * std::abs(U)) break;
    previous = U;
  }
  PermeabilityResult r;
  r.diameter_nodes = 2.0 * a;
  r.solid_fraction = c;
  r.cost.wall_s = clock.seconds();
  r.cost.steps = steps;
  r.cost.mflups = double(lat.fluid_nodes()) * double(steps) / r.cost.wall_s / 1e6;
  r.k_over_a2 = U * nu / cfg.force_x / (a * a);
  r.exact = sangani_acrivos_exact(c);
  r.formula = sangani_acrivos_formula(c);
  r.error_exact = (r.k_over_a2 - r.exact) / r.exact;
  r.error_formula = (r.k_over_a2 - r.formula) / r.formula;
  return r;
}

}  // namespace

TaylorGreenResult taylor_green(int n, Precision p, double magic, double tau) {
  return p == Precision::single ? taylor_green_impl<float>(n, magic, tau) : taylor_green_impl<double>(n, magic, tau);
}

PoiseuilleResult poiseuille_force(int h, Precision p, double magic, double tau, double u_max) {
  return p == Precision::single ? poiseuille_impl<float>(h, false, magic, tau, u_max)
                                : poiseuille_impl<double>(h, false, magic, tau, u_max);
}

PoiseuilleResult poiseuille_pressure(int h, Precision p, double magic, double tau, double u_max) {
  return p == Precision::single ? poiseuille_impl<float>(h, true, magic, tau, u_max)
                                : poiseuille_impl<double>(h, true, magic, tau, u_max);
}

PermeabilityResult cylinder_array(double d, double c, Precision p, double magic, double tau) {
  return p == Precision::single ? cylinder_array_impl<float>(d, c, magic, tau)
                                : cylinder_array_impl<double>(d, c, magic, tau);
}

double sangani_acrivos_formula(double c) {
  return (1.0 / (8.0 * c)) * (-std::log(c) - 1.476 + 2.0 * c - 1.774 * c * c + 4.076 * c * c * c);
}

double sangani_acrivos_exact(double c) {
  // Sangani & Acrivos 1982, square arrays, transverse flow: F/(mu U) at solid fraction c.
  static constexpr double fraction[] = {0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  static constexpr double drag[] = {15.56, 24.83, 51.53, 102.90, 217.89, 532.55, 1763.0, 13520.0};
  for (int k = 0; k < 8; ++k)
    if (std::abs(c - fraction[k]) < 1e-12) return (M_PI / c) / drag[k];
  return std::nan("");
}

double observed_order(const std::vector<double>& resolution, const std::vector<double>& error) {
  const std::size_t n = resolution.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = std::log(resolution[i]), y = std::log(error[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return -(double(n) * sxy - sx * sy) / (double(n) * sxx - sx * sx);
}

}  // namespace suffosion::verify
