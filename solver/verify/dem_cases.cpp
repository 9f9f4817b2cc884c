#include "solver/verify/dem_cases.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "solver/core/timer.hpp"
#include "solver/dem/system.hpp"

namespace suffosion::verify {

namespace {

constexpr double r0 = 1.5e-3, rho_s = 2500.0, kn = 4e6;

dem::DemConfig weightless(double dt) {
  dem::DemConfig c;
  c.gravity = {0.0, 0.0};
  c.time_step = dt;
  c.safety = 1.0;  // these cases sweep the step up to the critical one on purpose
  c.contact.kn = kn;
  c.contact.mu = 0.0;
  c.contact.tangential = dem::TangentialModel::viscous_coulomb;
  return c;
}

CaseCost cost_of(const Stopwatch& clock, std::int64_t steps, std::size_t grains) {
  CaseCost c;
  c.wall_s = clock.seconds();
  c.steps = steps;
  c.mflups = double(grains) * double(steps) / c.wall_s / 1e6;  // here: million grain-steps per second
  return c;
}

// Hexagonal patch: rows along x, spacing 2r along a row, sqrt(3) r between rows.
dem::Grains hexagonal(int columns, int rows) {
  dem::Grains g;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) g.add((2 * i + (j % 2)) * r0, j * std::sqrt(3.0) * r0, r0, rho_s);
  return g;
}

}  // namespace

ImpactResult impact(double restitution, double dt_fraction) {
  const double m_star = 0.5 * rho_s * M_PI * r0 * r0;
  const double zeta = dem::damping_ratio_from_restitution(restitution);
  const double t_c = dem::contact_duration(kn, m_star, zeta);
  dem::DemConfig c = weightless(dt_fraction * t_c);
  c.contact.zeta_n = zeta;
  dem::Grains g;
  g.add(0.0, 0.0, r0, rho_s);
  g.add(2 * r0 + 1e-7, 0.0, r0, rho_s);
  g.vx = {0.05, -0.05};
  dem::DemSystem s(g, {}, c);
  Stopwatch clock;
  std::int64_t in_contact = 0;
  while (s.grains().vx[0] > 0.0 || s.contacts() > 0) {
    s.step();
    in_contact += s.contacts() > 0;
  }
  ImpactResult r;
  r.dt_fraction = dt_fraction;
  r.cost = cost_of(clock, s.steps(), 2);
  r.restitution_error = ((s.grains().vx[1] - s.grains().vx[0]) / 0.1 - restitution) / restitution;
  r.duration_error = (double(in_contact) * c.time_step - t_c) / t_c;
  return r;
}

double bouncing_energy_error(int impacts, double dt_fraction) {
  const double m = rho_s * M_PI * r0 * r0;
  const double t_c = dem::contact_duration(kn, m, 0.0);
  dem::DemConfig c = weightless(dt_fraction * t_c);
  dem::Grains g;
  g.add(0.0025, 0.005, r0, rho_s);
  g.vx = {0.2};
  std::vector<dem::Wall> walls(2);  // 5 mm apart: 2 mm of flight between impacts
  walls[0] = {0.0, 0.0, 0.0, 0.01};
  walls[1] = {0.005, 0.0, 0.005, 0.01};
  dem::DemSystem s(g, walls, c);
  const double e0 = s.kinetic_energy();
  int count = 0;
  bool touching = false;
  while (count < impacts) {
    s.step();
    const bool now = std::abs(s.grains().fx[0]) > 0.0;
    if (touching && !now) ++count;
    touching = now;
  }
  while (std::abs(s.grains().fx[0]) > 0.0) s.step();
  return (s.kinetic_energy() - e0) / e0;
}

LatticeVibrationResult lattice_vibration(double dt_fraction) {
  const double m = rho_s * M_PI * r0 * r0;
  const double dt_crit = 2.0 * std::sqrt(m / kn);
  auto run = [&](double dt, CaseCost* cost) {
    dem::DemConfig c = weightless(dt);
    c.bond.kn = kn;
    c.bond.kt = 0.25 * kn;
    c.bond.zeta = 0.0;
    c.bond.strength = 1e9;  // never breaks
    dem::DemSystem s(hexagonal(8, 8), {}, c);
    s.bond_contacts(0.01);
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t k = 0; k < s.grains().size(); ++k) s.grains().x[k] += 1e-6 * u(rng), s.grains().y[k] += 1e-6 * u(rng);
    s.moved();
    const auto steps = std::int64_t(std::llround(1e-3 / dt));
    Stopwatch clock;
    s.run(steps);
    if (cost) *cost = cost_of(clock, steps, s.grains().size());
    return s.grains();
  };
  LatticeVibrationResult r;
  r.dt_fraction = dt_fraction;
  // Steps that divide 1 ms exactly, so that both runs end at the same time.
  const double dt = 1e-3 / std::round(1e-3 / (dt_fraction * dt_crit));
  const dem::Grains coarse = run(dt, &r.cost);
  const dem::Grains fine = run(dt / 16, nullptr);
  double worst = 0.0;
  for (std::size_t k = 0; k < coarse.size(); ++k)
    worst = std::max(worst, std::hypot(coarse.x[k] - fine.x[k], coarse.y[k] - fine.y[k]));
  r.position_error = worst / 1e-6;
  return r;
}

LatticeStrengthResult hexagonal_strength(bool along_row, int columns, int rows) {
  const double C = 10.0;
  dem::DemConfig c = weightless(0.1 * 2.0 * std::sqrt(rho_s * M_PI * r0 * r0 / kn));
  c.bond.kn = kn;
  c.bond.kt = 0.0;  // central forces: the lattice formulas hold for them
  c.bond.kr = 1e-12;
  c.bond.zeta = 0.5;
  c.bond.strength = C;
  c.bond.moment_arm = r0;
  dem::Grains g = hexagonal(columns, rows);
  // Grips: the first and last column (along a row) or the first and last row (across the rows), moved
  // with the affine field of a uniaxial strain rate e' (along: e' x; across: -nu e' y with nu = 1/3, the
  // Poisson ratio of a central-force triangular lattice), the uniform state the interior then follows.
  const double x_max = *std::max_element(g.x.begin(), g.x.end()), y_max = *std::max_element(g.y.begin(), g.y.end());
  const double length = along_row ? x_max : y_max;
  // Failure strain C / (k 2r) = 8.3e-4 reached in 60 passes of a sound wave along the patch.
  const double wave = 2 * r0 * std::sqrt(kn / (rho_s * M_PI * r0 * r0));
  const double rate = 8.3e-4 / (60.0 * length / wave);
  std::vector<std::uint8_t> far(g.size(), 0);
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double along = along_row ? g.x[k] : g.y[k], across = along_row ? g.y[k] : g.x[k];
    const double across_centre = 0.5 * (along_row ? y_max : x_max);
    const bool low = along < (along_row ? 1.5 * r0 : 0.5 * r0);
    const bool high = along > length - (along_row ? 1.5 * r0 : 0.5 * r0);
    // Pulled across the rows, the staggered side edges are not free in the uniform state (the diagonal
    // tension and the horizontal compression do not balance there): the end grains of every row follow
    // the affine field too.
    const bool side = !along_row && (across < 1.5 * r0 || across > x_max - 1.5 * r0);
    if (!(low || high || side)) continue;
    g.driven[k] = dem::drive_x | dem::drive_y;
    far[k] = high;
    const double v_along = rate * (along - 0.5 * length);  // the affine field: grips in staggered rows differ
    const double v_across = -rate / 3.0 * (across - across_centre);
    (along_row ? g.vx[k] : g.vy[k]) = v_along;
    (along_row ? g.vy[k] : g.vx[k]) = v_across;
  }
  dem::DemSystem s(g, {}, c);
  s.bond_contacts(0.01);
  Stopwatch clock;
  double peak = 0.0;
  // The section under the moving grip: `rows` row chains along a row (sqrt(3) r of height each); across
  // the rows, 2 columns - 1 diagonal bonds, two per 2 r of width.
  const double width = along_row ? rows * std::sqrt(3.0) * r0 : (2.0 * columns - 1.0) * r0;
  std::size_t intact = s.intact_bonds();
  while (intact == s.bonds().size() || s.time() < 1e-3) {
    s.step();
    double pull = 0.0;  // force of the sample on the moving grip
    for (std::size_t k = 0; k < s.grains().size(); ++k)
      if (far[k]) pull -= along_row ? s.grains().fx[k] : s.grains().fy[k];
    peak = std::max(peak, pull / width);
    intact = s.intact_bonds();
    if (intact < s.bonds().size()) break;
  }
  LatticeStrengthResult r;
  r.along_row = along_row;
  r.cost = cost_of(clock, s.steps(), s.grains().size());
  r.peak_stress = peak;
  r.reference = along_row ? C / (std::sqrt(3.0) * r0) : std::sqrt(3.0) * C / (2.0 * r0);
  r.relative_error = (peak - r.reference) / r.reference;
  return r;
}

}  // namespace suffosion::verify
