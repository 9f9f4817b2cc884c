#include "solver/dem/system.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <sstream>

#include "solver/core/error.hpp"

namespace suffosion::dem {

namespace {

std::string show(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::uint64_t pair_key(std::int32_t a, std::int32_t b) { return (std::uint64_t(a) << 32) | std::uint32_t(b); }

// Below this many grains a step is shorter than the cost of starting threads: run it on one.
constexpr std::ptrdiff_t parallel_grains = 1000;

// The largest f(k) over the grains k < n: on the threads for a large system, else on this thread without
// entering an OpenMP region (see compute_forces).
template <class F>
double max_over_grains(std::ptrdiff_t n, F&& f) {
  double m = 0.0;
  if (n >= parallel_grains) {
#pragma omp parallel for schedule(static) reduction(max : m)
    for (std::ptrdiff_t k = 0; k < n; ++k) m = std::max(m, f(std::size_t(k)));
  } else {
    for (std::ptrdiff_t k = 0; k < n; ++k) m = std::max(m, f(std::size_t(k)));
  }
  return m;
}

// f(k) for the grains k < n, on the threads for a large system (each k written by one thread only).
template <class F>
void for_each_grain(std::ptrdiff_t n, F&& f) {
  if (n >= parallel_grains) {
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) f(std::size_t(k));
  } else {
    for (std::ptrdiff_t k = 0; k < n; ++k) f(std::size_t(k));
  }
}

// The incidence lists of interactions a[p]-b[p] over n grains: begin[k] .. begin[k + 1] in inc are grain
// k's, in interaction order (a fixed summation order); an entry e >= 0 is interaction e with k = b[e],
// e < 0 is interaction -e-1 with k = a[-e-1].
void build_incidence(std::size_t n, const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b,
                     std::vector<std::int32_t>& begin, std::vector<std::int32_t>& inc) {
  begin.assign(n + 1, 0);
  for (std::size_t p = 0; p < a.size(); ++p) ++begin[std::size_t(a[p]) + 1], ++begin[std::size_t(b[p]) + 1];
  for (std::size_t k = 0; k < n; ++k) begin[k + 1] += begin[k];
  inc.assign(2 * a.size(), 0);
  std::vector<std::int32_t> fill(begin.begin(), begin.end() - 1);
  for (std::size_t p = 0; p < a.size(); ++p) {
    inc[std::size_t(fill[std::size_t(a[p])]++)] = -std::int32_t(p) - 1;
    inc[std::size_t(fill[std::size_t(b[p])]++)] = std::int32_t(p);
  }
}

// The two largest f(k) over the grains k < n (f is called once per grain), as max_over_grains does the
// largest. The pair does not depend on the order the threads' candidates are merged in.
template <class F>
std::array<double, 2> two_largest_over_grains(std::ptrdiff_t n, F&& f) {
  auto add = [](std::array<double, 2>& top, double v) {
    if (v > top[0])
      top = {v, top[0]};
    else if (v > top[1])
      top[1] = v;
  };
  std::array<double, 2> top = {0.0, 0.0};
  if (n >= parallel_grains) {
#pragma omp parallel
    {
      std::array<double, 2> mine = {0.0, 0.0};
#pragma omp for schedule(static) nowait
      for (std::ptrdiff_t k = 0; k < n; ++k) add(mine, f(std::size_t(k)));
#pragma omp critical(suffosion_two_largest)
      add(top, mine[0]), add(top, mine[1]);
    }
  } else {
    for (std::ptrdiff_t k = 0; k < n; ++k) add(top, f(std::size_t(k)));
  }
  return top;
}

// The point of a wall segment nearest to (x, y).
std::pair<double, double> nearest_point(const Wall& w, double x, double y) {
  const double ex = w.x1 - w.x0, ey = w.y1 - w.y0, len2 = ex * ex + ey * ey;
  const double s = std::clamp(len2 > 0 ? ((x - w.x0) * ex + (y - w.y0) * ey) / len2 : 0.0, 0.0, 1.0);
  return {w.x0 + s * ex, w.y0 + s * ey};
}

// Relative kinematics of the contact point of j seen from i.
struct Kinematics {
  double nx, ny, dist;  // unit normal i -> j, centre distance
  double vn, vt;        // separating normal and tangential relative velocity
};

Kinematics kinematics(const Grains& g, std::int32_t i, std::int32_t j) {
  Kinematics k;
  const double dx = g.x[std::size_t(j)] - g.x[std::size_t(i)], dy = g.y[std::size_t(j)] - g.y[std::size_t(i)];
  k.dist = std::sqrt(dx * dx + dy * dy);
  k.nx = dx / k.dist;
  k.ny = dy / k.dist;
  const double tx = -k.ny, ty = k.nx;
  const double dvx = g.vx[std::size_t(j)] - g.vx[std::size_t(i)], dvy = g.vy[std::size_t(j)] - g.vy[std::size_t(i)];
  k.vn = dvx * k.nx + dvy * k.ny;
  // omega z x (r n) = omega r t at i; at j the contact point is at -r_j n.
  k.vt = dvx * tx + dvy * ty - g.omega[std::size_t(i)] * g.r[std::size_t(i)] - g.omega[std::size_t(j)] * g.r[std::size_t(j)];
  return k;
}

}  // namespace

double DemSystem::max_time_step(const Grains& g, const DemConfig& c, bool bonded) {
  if (g.size() == 0) return 1e300;
  const double m_min = *std::min_element(g.mass.begin(), g.mass.end());
  const double k_max = bonded ? std::max(c.contact.kn, c.bond.kn) : c.contact.kn;
  return c.safety * 2.0 * std::sqrt(m_min / k_max);
}

DemSystem::DemSystem(Grains grains, std::vector<Wall> walls, const DemConfig& config)
    : config_(config), g_(std::move(grains)), walls_(std::move(walls)) {
  if (!(config_.time_step > 0.0))
    throw SceneError("dem.time_step", "the time step must be positive", "set a positive time step");
  if (!(config_.contact.kn > 0.0))
    throw SceneError("dem.normal_stiffness", "the normal stiffness must be positive", "set a positive stiffness");
  for (std::size_t k = 0; k < g_.size(); ++k)
    if (!(g_.r[k] > 0.0) || !std::isfinite(g_.x[k]) || !std::isfinite(g_.y[k]))
      throw SceneError("grains", "grain " + std::to_string(k) + " has a non-positive radius or a non-finite position",
                       "check the sample");
  const double dt_max = max_time_step(g_, config_, false);
  if (config_.time_step > dt_max) {
    const double m_min = *std::min_element(g_.mass.begin(), g_.mass.end());
    const double k_allowed = m_min * std::pow(2.0 * config_.safety / config_.time_step, 2);
    throw SceneError("dem.time_step",
                     "time step " + show(config_.time_step) + " s exceeds " + show(config_.safety) +
                         " x the critical step 2 sqrt(m_min/k_n) of the stiffest contact (" + show(dt_max) + " s allowed)",
                     "use a time step of at most " + show(dt_max) + " s, or lower the normal stiffness to at most " +
                         show(k_allowed) + " N/m");
  }
  min_radius_ = g_.size() ? *std::min_element(g_.r.begin(), g_.r.end()) : 1.0;
  skin_ = config_.skin > 0.0 ? config_.skin : 0.2 * min_radius_;
  wall_xi_.assign(g_.size() * walls_.size(), 0.0);
  rebuild_neighbours();
  std::size_t overlapping = 0;
  double worst = 0.0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto i = std::size_t(pairs_.i[p]), j = std::size_t(pairs_.j[p]);
    const double overlap = (g_.r[i] + g_.r[j] - std::hypot(g_.x[j] - g_.x[i], g_.y[j] - g_.y[i])) / std::min(g_.r[i], g_.r[j]);
    if (overlap > config_.max_initial_overlap) ++overlapping, worst = std::max(worst, overlap);
  }
  if (overlapping > 0)
    throw SceneError("grains", std::to_string(overlapping) + " pairs of grains overlap at start by up to " +
                                   show(100 * worst) + " % of the smaller radius (limit " +
                                   show(100 * config_.max_initial_overlap) + " %)",
                     "separate the grains (make the sample by deposition), or raise max_initial_overlap if the "
                     "overlap is intended");
  compute_forces(0.0);
}

double DemSystem::effective_gravity_factor() const {
  // Submerged weight (rho_s - rho_f) g when immersed, full weight when dry.
  return config_.fluid_density > 0.0 ? 1.0 - config_.fluid_density / config_.solid_density : 1.0;
}

std::size_t DemSystem::bond_contacts(double gap_fraction) {
  std::size_t made = 0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::int32_t i = pairs_.i[p], j = pairs_.j[p];
    if (pair_bond_[p] >= 0) continue;
    const Kinematics k = kinematics(g_, i, j);
    const double gap = k.dist - g_.r[std::size_t(i)] - g_.r[std::size_t(j)];
    if (gap <= gap_fraction * std::min(g_.r[std::size_t(i)], g_.r[std::size_t(j)])) {
      // Rest length: the contact distance for overlapping grains, so that the bond takes over the load the
      // contact carried (the packing stays in equilibrium); the actual distance across a small gap.
      bonds_.add(i, j, std::max(k.dist, g_.r[std::size_t(i)] + g_.r[std::size_t(j)]));
      ++made;
    }
  }
  if (made > 0) {
    const double dt_max = max_time_step(g_, config_, true);
    if (config_.time_step > dt_max)
      throw SceneError("dem.bond_normal_stiffness",
                       "the bond stiffness makes the critical step " + show(dt_max) + " s, below the time step " +
                           show(config_.time_step) + " s",
                       "lower the bond normal stiffness or use a time step of at most " + show(dt_max) + " s");
    index_bonds();
    rebuild_neighbours();
    compute_forces(0.0);
  }
  return made;
}

void DemSystem::rebuild_neighbours() {
  PairList fresh = build_pairs(g_, skin_);
  // Carry the tangential history of pairs that stay in the list (both lists are sorted by (i, j)).
  std::vector<double> xi(fresh.size(), 0.0);
  std::size_t o = 0;
  for (std::size_t p = 0; p < fresh.size(); ++p) {
    const std::uint64_t key = pair_key(fresh.i[p], fresh.j[p]);
    while (o < pairs_.size() && pair_key(pairs_.i[o], pairs_.j[o]) < key) ++o;
    if (o < pairs_.size() && pair_key(pairs_.i[o], pairs_.j[o]) == key) xi[p] = pair_xi_[o];
  }
  pairs_ = std::move(fresh);
  pair_xi_ = std::move(xi);
  x_at_build_ = g_.x;
  y_at_build_ = g_.y;
  walls_at_build_ = walls_;
  index_pairs();
  ++rebuilds_;
}

void DemSystem::index_pairs() {
  pair_bond_.assign(pairs_.size(), -1);
  std::size_t b = 0;  // the bonds' keys are sorted too: one merge
  for (std::size_t p = 0; p < pairs_.size() && b < bond_keys_.size(); ++p) {
    const std::uint64_t key = pair_key(pairs_.i[p], pairs_.j[p]);
    while (b < bond_keys_.size() && bond_keys_[b] < key) ++b;
    if (b < bond_keys_.size() && bond_keys_[b] == key) pair_bond_[p] = bond_order_[b];
  }
  const std::size_t np = pairs_.size();
  pair_fx_.assign(np, 0.0), pair_fy_.assign(np, 0.0), pair_ti_.assign(np, 0.0), pair_tj_.assign(np, 0.0);
  pair_fn_.assign(np, 0.0);
  build_wall_lists();
  build_incidence(g_.size(), pairs_.i, pairs_.j, inc_begin_, inc_);
}

void DemSystem::index_bonds() {
  const std::size_t nb = bonds_.size();
  std::vector<std::pair<std::uint64_t, std::int32_t>> keyed(nb);
  for (std::size_t b = 0; b < nb; ++b) keyed[b] = {pair_key(bonds_.i[b], bonds_.j[b]), std::int32_t(b)};
  std::sort(keyed.begin(), keyed.end());
  bond_keys_.resize(nb);
  bond_order_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) bond_keys_[b] = keyed[b].first, bond_order_[b] = keyed[b].second;
  set_bond_coefficients();
  build_incidence(g_.size(), bonds_.i, bonds_.j, bond_inc_begin_, bond_inc_);
  bond_fx_.assign(nb, 0.0), bond_fy_.assign(nb, 0.0), bond_ti_.assign(nb, 0.0), bond_tj_.assign(nb, 0.0);
}

void DemSystem::build_wall_lists() {
  // Until the next rebuild a grain and a wall move by at most the skin together (step() checks it), so a
  // grain that touches a wall before then (distance < r) was closer than r + skin at the build.
  // A grain left out cannot be touching: its tangential spring is released, as compute_forces would do.
  const std::size_t n = g_.size(), nw = walls_.size();
  std::vector<std::uint8_t> near(n * nw);  // tested on the threads, listed in grain order after
  for_each_grain(std::ptrdiff_t(n), [&](std::size_t k) {
    for (std::size_t w = 0; w < nw; ++w) {
      const auto [px, py] = nearest_point(walls_at_build_[w], x_at_build_[k], y_at_build_[k]);
      const double dx = x_at_build_[k] - px, dy = y_at_build_[k] - py, reach = g_.r[k] + skin_;
      near[k * nw + w] = dx * dx + dy * dy < reach * reach;
      if (!near[k * nw + w]) wall_xi_[k * nw + w] = 0.0;
    }
  });
  wall_near_begin_.assign(n + 1, 0);
  wall_near_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t w = 0; w < nw; ++w)
      if (near[k * nw + w]) wall_near_.push_back(std::int32_t(w));
    wall_near_begin_[k + 1] = std::int32_t(wall_near_.size());
  }
  wall_load_.assign(2 * wall_near_.size(), 0.0);
}

void DemSystem::set_bond_coefficients() {
  const BondLaw& bl = config_.bond;
  bond_coef_.resize(bonds_.size());
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    const auto i = std::size_t(bonds_.i[b]), j = std::size_t(bonds_.j[b]);
    const double m_star = g_.mass[i] * g_.mass[j] / (g_.mass[i] + g_.mass[j]);
    const double I_star = g_.inertia[i] * g_.inertia[j] / (g_.inertia[i] + g_.inertia[j]);
    const double kr = bl.kr > 0.0 ? bl.kr : 0.5 * bl.kn * g_.r[i] * g_.r[j];  // default: a bond as wide as the grains
    bond_coef_[b] = {kr, 2.0 * bl.zeta * std::sqrt(m_star * bl.kn), 2.0 * bl.zeta * std::sqrt(m_star * bl.kt),
                     2.0 * bl.zeta * std::sqrt(I_star * kr)};
  }
}

void DemSystem::compute_forces(double dt) {
  const ContactLaw& c = config_.contact;
  const BondLaw& bl = config_.bond;
  const auto np = std::ptrdiff_t(pairs_.size()), nb = std::ptrdiff_t(bonds_.size()), n = std::ptrdiff_t(g_.size());
  const auto nw = std::ptrdiff_t(walls_.size());
  const double gfac = effective_gravity_factor();
  const bool has_external = !g_.ext_fx.empty();
  // A bond that breaks in pass 1b is marked 2 (broken, not logged yet) and logged after the passes, in bond
  // order, so that the log is the same at any thread count.
  std::atomic<bool> some_broke{false};
  // Pass 1a: contacts. Bonded pairs interact through their bond only.
  auto contact = [&](std::ptrdiff_t p) {
    const auto up = std::size_t(p);
    pair_fx_[up] = pair_fy_[up] = pair_ti_[up] = pair_tj_[up] = pair_fn_[up] = 0.0;
    const std::int32_t b = pair_bond_[up];
    if (b >= 0 && !bonds_.broken[std::size_t(b)]) return;
    const std::int32_t i = pairs_.i[up], j = pairs_.j[up];
    const double ri = g_.r[std::size_t(i)], rj = g_.r[std::size_t(j)];
    const double dx = g_.x[std::size_t(j)] - g_.x[std::size_t(i)], dy = g_.y[std::size_t(j)] - g_.y[std::size_t(i)];
    const double reach = ri + rj;
    if (dx * dx + dy * dy >= reach * reach) {
      pair_xi_[up] = 0.0;  // out of contact: the tangential spring is released
      return;
    }
    const Kinematics k = kinematics(g_, i, j);
    const double mi = g_.mass[std::size_t(i)], mj = g_.mass[std::size_t(j)];
    const double m_star = mi * mj / (mi + mj);
    const double fn = normal_force(c, reach - k.dist, k.vn, m_star);
    const double ft = tangential_force(c, fn, k.vt, dt, pair_xi_[up]);
    pair_fx_[up] = fn * k.nx - ft * k.ny;  // force on j: fn n + ft t, t = (-n_y, n_x)
    pair_fy_[up] = fn * k.ny + ft * k.nx;
    pair_ti_[up] = -ri * ft;
    pair_tj_[up] = -rj * ft;
    pair_fn_[up] = fn;
  };
  // Pass 1b: bonds.
  auto bond = [&](std::ptrdiff_t b) {
    const auto ub = std::size_t(b);
    bond_fx_[ub] = bond_fy_[ub] = bond_ti_[ub] = bond_tj_[ub] = 0.0;
    if (bonds_.broken[ub]) return;
    const std::int32_t i = bonds_.i[ub], j = bonds_.j[ub];
    const Kinematics k = kinematics(g_, i, j);
    const double ri = g_.r[std::size_t(i)], rj = g_.r[std::size_t(j)];
    const BondCoefficients& co = bond_coef_[ub];
    // Normal: tension positive, T = kn (d - d0) + gamma v_n. (The three sums are written dashpot first: so
    // GCC fuses them into the same multiply-adds as before the coefficients were stored, and the brittle,
    // chaotic peaks of the shipped virtual labs stay the bits they were made with.)
    const double tension = co.gamma_n * k.vn + bl.kn * (k.dist - bonds_.rest_length[ub]);
    // Tangential spring and rotation, each with its dashpot.
    bonds_.xi[ub] += k.vt * dt;
    const double ft = -(co.gamma_t * k.vt + bl.kt * bonds_.xi[ub]);
    const double w_rel = g_.omega[std::size_t(j)] - g_.omega[std::size_t(i)];
    bonds_.theta[ub] += w_rel * dt;
    const double moment = -(co.gamma_r * w_rel + co.kr * bonds_.theta[ub]);
    bonds_.fn[ub] = tension;
    bonds_.ft[ub] = ft;
    bonds_.moment[ub] = moment;
    if (bl.damage_rate > 0.0)
      bonds_.damage[ub] = std::min(1.0, bonds_.damage[ub] + dt * damage_rate(bl, tension, ft, moment));
    if (bond_yield(bl, tension, ft, moment, bonds_.damage[ub]) >= 0.0 || bonds_.damage[ub] >= 1.0) {
      bonds_.broken[ub] = 2;  // irreversible: from the next evaluation on, a frictional contact
      some_broke.store(true, std::memory_order_relaxed);
      return;
    }
    bond_fx_[ub] = -tension * k.nx - ft * k.ny;  // force on j
    bond_fy_[ub] = -tension * k.ny + ft * k.nx;
    bond_ti_[ub] = -ri * ft - moment;
    bond_tj_[ub] = -rj * ft + moment;
  };
  // Pass 2: each grain sums its interactions in a fixed order, then walls and weight.
  auto sum = [&](std::ptrdiff_t kk) {
    const auto k = std::size_t(kk);
    double fx = 0.0, fy = 0.0, tq = 0.0;
    // Interactions in their slots: entry e >= 0 is slot e with k as j, e < 0 slot -e-1 with k as i.
    auto gather = [&](const std::vector<std::int32_t>& begin, const std::vector<std::int32_t>& inc,
                      const std::vector<double>& sx, const std::vector<double>& sy, const std::vector<double>& ti,
                      const std::vector<double>& tj) {
      for (std::int32_t e = begin[k]; e < begin[k + 1]; ++e) {
        const std::int32_t id = inc[std::size_t(e)];
        if (id >= 0) {
          fx += sx[std::size_t(id)], fy += sy[std::size_t(id)], tq += tj[std::size_t(id)];
        } else {
          const auto q = std::size_t(-id - 1);
          fx -= sx[q], fy -= sy[q], tq += ti[q];
        }
      }
    };
    gather(inc_begin_, inc_, pair_fx_, pair_fy_, pair_ti_, pair_tj_);
    if (nb > 0) gather(bond_inc_begin_, bond_inc_, bond_fx_, bond_fy_, bond_ti_, bond_tj_);
    // Walls near the grain: the grain (as j) against the nearest point of each segment (as a fixed,
    // infinitely heavy i). Its force on the wall goes to the entry's slot, summed in entry order afterwards
    // (deterministic at any thread count).
    for (std::int32_t e = wall_near_begin_[k]; e < wall_near_begin_[k + 1]; ++e) {
      const auto w = std::size_t(wall_near_[std::size_t(e)]);
      const Wall& wl = walls_[w];
      const auto [px, py] = nearest_point(wl, g_.x[k], g_.y[k]);
      const double dx = g_.x[k] - px, dy = g_.y[k] - py, d2 = dx * dx + dy * dy;
      double& xi = wall_xi_[k * std::size_t(nw) + w];
      double* load = &wall_load_[2 * std::size_t(e)];
      if (d2 >= g_.r[k] * g_.r[k] || d2 == 0.0) {
        xi = 0.0;
        load[0] = load[1] = 0.0;
        continue;
      }
      const double d = std::sqrt(d2), nxw = dx / d, nyw = dy / d, txw = -nyw, tyw = nxw;
      const double dvx = g_.vx[k] - wl.vx, dvy = g_.vy[k] - wl.vy;
      const double vn = dvx * nxw + dvy * nyw;
      const double vt = dvx * txw + dvy * tyw - g_.omega[k] * g_.r[k];
      const double fn = normal_force(c, g_.r[k] - d, vn, g_.mass[k]);
      const double ft = tangential_force(c, fn, vt, dt, xi);
      const double gx = fn * nxw + ft * txw, gy = fn * nyw + ft * tyw;
      fx += gx, fy += gy, tq += -g_.r[k] * ft;
      load[0] = -gx;
      load[1] = -gy;
    }
    if (has_external) fx += g_.ext_fx[k], fy += g_.ext_fy[k], tq += g_.ext_torque[k];
    g_.fx[k] = fx + g_.mass[k] * gfac * config_.gravity[0];
    g_.fy[k] = fy + g_.mass[k] * gfac * config_.gravity[1];
    g_.torque[k] = tq;
  };
  // A small system runs on this thread without entering an OpenMP region (entering one costs a futex wake
  // per region even for a team of one: a tenth of a 365-grain shear test).
  if (n >= parallel_grains) {
#pragma omp parallel
    {
#pragma omp for schedule(static)
      for (std::ptrdiff_t p = 0; p < np; ++p) contact(p);
#pragma omp for schedule(static)
      for (std::ptrdiff_t b = 0; b < nb; ++b) bond(b);
#pragma omp for schedule(static)
      for (std::ptrdiff_t k = 0; k < n; ++k) sum(k);
    }
  } else {
    for (std::ptrdiff_t p = 0; p < np; ++p) contact(p);
    for (std::ptrdiff_t b = 0; b < nb; ++b) bond(b);
    for (std::ptrdiff_t k = 0; k < n; ++k) sum(k);
  }
  if (some_broke.load(std::memory_order_relaxed)) {
    const double t = time() + dt;  // the positions are those of the end of the step being evaluated
    for (std::size_t b = 0; b < bonds_.size(); ++b) {
      if (bonds_.broken[b] != 2) continue;
      bonds_.broken[b] = 1;
      const auto i = std::size_t(bonds_.i[b]), j = std::size_t(bonds_.j[b]);
      breaks_.push_back({t, 0.5 * (g_.x[i] + g_.x[j]), 0.5 * (g_.y[i] + g_.y[j])});
    }
  }
  for (auto& wl : walls_) wl.fx = wl.fy = 0.0;
  for (std::size_t e = 0; e < wall_near_.size(); ++e) {
    Wall& wl = walls_[std::size_t(wall_near_[e])];
    wl.fx += wall_load_[2 * e];
    wl.fy += wall_load_[2 * e + 1];
  }
}

void DemSystem::half_kick(std::size_t k, double half) {
  // v += F/m dt/2 and omega += T/I dt/2, except for the prescribed components.
  const std::uint8_t d = g_.driven[k];
  if (!(d & drive_x)) g_.vx[k] += half * g_.fx[k] / g_.mass[k];
  if (!(d & drive_y)) g_.vy[k] += half * g_.fy[k] / g_.mass[k];
  if (!(d & drive_rotation)) g_.omega[k] += half * g_.torque[k] / g_.inertia[k];
}

void DemSystem::step() {
  const double dt = config_.time_step, half = 0.5 * dt;
  const auto n = std::ptrdiff_t(g_.size());
  // The two largest displacements of a grain since the lists were built, squared.
  const std::array<double, 2> moved2 = two_largest_over_grains(n, [&](std::size_t k) {
    half_kick(k, half);
    g_.x[k] += dt * g_.vx[k];
    g_.y[k] += dt * g_.vy[k];
    const double dx = g_.x[k] - x_at_build_[k], dy = g_.y[k] - y_at_build_[k];
    return dx * dx + dy * dy;
  });
  double wall_moved2 = 0.0;  // the largest displacement of a wall's end, squared
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    Wall& wl = walls_[w];
    wl.x0 += dt * wl.vx, wl.x1 += dt * wl.vx;
    wl.y0 += dt * wl.vy, wl.y1 += dt * wl.vy;
    const Wall& b = walls_at_build_[w];
    for (const auto& [ex, ey] : {std::pair{wl.x0 - b.x0, wl.y0 - b.y0}, std::pair{wl.x1 - b.x1, wl.y1 - b.y1}})
      wall_moved2 = std::max(wall_moved2, ex * ex + ey * ey);
  }
  // The lists hold every pair closer than r_i + r_j + skin and every grain closer than r + skin to a wall
  // at the build. A pair has closed in by at most the sum of its grains' displacements, a grain and a wall
  // by the sum of theirs: the lists are complete while the two largest grain displacements, and the
  // largest grain and wall displacements, each sum to at most the skin. (Formerly each grain was
  // held to skin/2. Which pairs the list holds beyond those in contact changes no force: the trajectory is
  // the same, bit for bit, whenever the lists are rebuilt.)
  const double d1 = std::sqrt(moved2[0]), d2 = std::sqrt(moved2[1]), dw = std::sqrt(wall_moved2);
  if (d1 + d2 > skin_ || d1 + dw > skin_) rebuild_neighbours();
  compute_forces(dt);
  const double speed2 = max_over_grains(n, [&](std::size_t k) {
    half_kick(k, half);
    return g_.vx[k] * g_.vx[k] + g_.vy[k] * g_.vy[k];
  });
  ++steps_;
  // A grain that crosses a quarter of the smallest radius in one step has left the model's validity
  // (contacts would be missed or met at huge overlaps): this is how an unstable step shows first.
  if (!(std::sqrt(speed2) * dt < 0.25 * min_radius_))
    throw InstabilityError(steps_, "grains",
                           "a grain moves " + show(std::sqrt(speed2) * dt) + " m in one step, more than a quarter of the "
                           "smallest radius",
                           "lower dem.time_step (the critical step is " +
                               show(max_time_step(g_, config_, bonds_.size() > 0)) + " s at the safety factor " +
                               show(config_.safety) + "), or the stiffness, or the driving velocities");
}

namespace {
// The fields of a system, in checkpoint order; `io` is a writer's put or a reader's get.
template <class Io, class Grains_, class Bonds_>
void grain_and_bond_fields(Io&& io, Grains_& g, Bonds_& b) {
  io(g.x), io(g.y), io(g.vx), io(g.vy), io(g.omega), io(g.r), io(g.mass), io(g.inertia);
  io(g.fx), io(g.fy), io(g.torque), io(g.driven), io(g.ext_fx), io(g.ext_fy), io(g.ext_torque);
  io(b.i), io(b.j), io(b.rest_length), io(b.xi), io(b.theta), io(b.damage), io(b.broken), io(b.fn), io(b.ft);
  io(b.moment);
}
}  // namespace

void DemSystem::save(CheckpointWriter& out) const {
  auto put = [&](const auto& v) { out.put(v); };
  grain_and_bond_fields(put, g_, bonds_);
  put(walls_), put(bond_keys_), put(bond_order_), put(skin_), put(min_radius_);
  put(pairs_.i), put(pairs_.j), put(pair_xi_), put(pair_bond_), put(pair_fx_), put(pair_fy_), put(pair_ti_);
  put(pair_tj_), put(pair_fn_), put(bond_fx_), put(bond_fy_), put(bond_ti_), put(bond_tj_), put(wall_xi_);
  put(walls_at_build_), put(inc_begin_), put(inc_), put(bond_inc_begin_), put(bond_inc_), put(x_at_build_);
  put(y_at_build_), put(steps_), put(std::uint64_t(rebuilds_)), put(breaks_);
}

void DemSystem::load(CheckpointReader& in) {
  auto get = [&](auto& v) { in.get(v); };
  grain_and_bond_fields(get, g_, bonds_);
  const std::size_t walls = walls_.size();
  get(walls_);
  if (walls_.size() != walls)
    throw IoError(in.path(), "the checkpoint has " + std::to_string(walls_.size()) + " walls, the scene " +
                                 std::to_string(walls),
                  "resume with the scene that wrote the checkpoint");
  get(bond_keys_), get(bond_order_), get(skin_), get(min_radius_);
  get(pairs_.i), get(pairs_.j), get(pair_xi_), get(pair_bond_), get(pair_fx_), get(pair_fy_), get(pair_ti_);
  get(pair_tj_), get(pair_fn_), get(bond_fx_), get(bond_fy_), get(bond_ti_), get(bond_tj_), get(wall_xi_);
  get(walls_at_build_), get(inc_begin_), get(inc_), get(bond_inc_begin_), get(bond_inc_), get(x_at_build_);
  get(y_at_build_), get(steps_);
  std::uint64_t rebuilds = 0;
  get(rebuilds);
  rebuilds_ = std::size_t(rebuilds);
  get(breaks_);
  check_loaded(in.path());
  build_wall_lists();  // the lists of the last build, as the uninterrupted run has them
  set_bond_coefficients();
}

void DemSystem::check_loaded(const std::string& path) const {
  // The checksum guards against damage; these checks against a file that passes it but was not written by
  // this program (its records then disagree, and an index would point past its array).
  const auto refuse = [&](const std::string& what) {
    throw IoError(path, "the checkpoint's grain records disagree: " + what,
                  "this checkpoint was not written by this build of suffosion: run the scene again without --resume");
  };
  const std::size_t n = g_.size(), nb = bonds_.size(), np = pairs_.size(), nw = walls_.size();
  for (const std::vector<double>* v : {&g_.x, &g_.y, &g_.vx, &g_.vy, &g_.omega, &g_.r, &g_.mass, &g_.inertia, &g_.fx,
                                       &g_.fy, &g_.torque, &x_at_build_, &y_at_build_})
    if (v->size() != n) refuse("a grain field of " + std::to_string(v->size()) + " values for " + std::to_string(n) + " grains");
  for (const std::vector<double>* v : {&g_.ext_fx, &g_.ext_fy, &g_.ext_torque})
    if (!v->empty() && v->size() != n) refuse("an external load of " + std::to_string(v->size()) + " grains");
  if (!g_.driven.empty() && g_.driven.size() != n) refuse("the driven flags of " + std::to_string(g_.driven.size()) + " grains");
  for (const std::size_t size : {bonds_.j.size(), bonds_.rest_length.size(), bonds_.xi.size(), bonds_.theta.size(),
                                 bonds_.damage.size(), bonds_.broken.size(), bonds_.fn.size(), bonds_.ft.size(),
                                 bonds_.moment.size(), bond_keys_.size(), bond_order_.size(), bond_fx_.size(),
                                 bond_fy_.size(), bond_ti_.size(), bond_tj_.size()})
    if (size != nb) refuse("a bond field of " + std::to_string(size) + " values for " + std::to_string(nb) + " bonds");
  for (std::size_t b = 0; b < nb; ++b)
    if (std::size_t(bonds_.i[b]) >= n || std::size_t(bonds_.j[b]) >= n || std::size_t(bond_order_[b]) >= nb)
      refuse("bond " + std::to_string(b) + " names a grain or a bond that does not exist");
  for (const std::size_t size : {pairs_.j.size(), pair_xi_.size(), pair_bond_.size(), pair_fx_.size(), pair_fy_.size(),
                                 pair_ti_.size(), pair_tj_.size(), pair_fn_.size()})
    if (size != np) refuse("a contact field of " + std::to_string(size) + " values for " + std::to_string(np) + " contacts");
  for (std::size_t p = 0; p < np; ++p)
    if (std::size_t(pairs_.i[p]) >= n || std::size_t(pairs_.j[p]) >= n || pair_bond_[p] < -1 ||
        (pair_bond_[p] >= 0 && std::size_t(pair_bond_[p]) >= nb))
      refuse("contact " + std::to_string(p) + " names a grain or a bond that does not exist");
  if (wall_xi_.size() != n * nw || walls_at_build_.size() != nw) refuse("the wall histories do not match the walls");
  const auto check_incidence = [&](const std::vector<std::int32_t>& begin, const std::vector<std::int32_t>& inc,
                                   std::size_t items, const char* what) {
    if (begin.size() != n + 1 || begin.front() != 0 || std::size_t(begin.back()) != inc.size())
      refuse(std::string("the ") + what + " incidence lists do not match the grains");
    for (std::size_t k = 0; k < n; ++k)
      if (begin[k + 1] < begin[k]) refuse(std::string("the ") + what + " incidence lists are not in order");
    for (const std::int32_t e : inc)
      if ((e >= 0 ? std::size_t(e) : std::size_t(-(std::int64_t(e) + 1))) >= items)
        refuse(std::string("a ") + what + " incidence entry names one that does not exist");
  };
  check_incidence(inc_begin_, inc_, np, "contact");
  check_incidence(bond_inc_begin_, bond_inc_, nb, "bond");
}

std::size_t DemSystem::remove_grains(const std::vector<std::uint8_t>& keep) {
  const std::size_t n = g_.size();
  std::vector<std::int32_t> new_index(n, -1);
  std::int32_t next = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) new_index[k] = next++;
  const std::size_t removed = n - std::size_t(next);
  if (removed == 0) return 0;
  std::vector<double> wall_xi;
  wall_xi.reserve(std::size_t(next) * walls_.size());
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k])
      for (std::size_t w = 0; w < walls_.size(); ++w) wall_xi.push_back(wall_xi_[k * walls_.size() + w]);
  wall_xi_ = std::move(wall_xi);
  g_.keep(keep);
  Bonds kept;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    const std::int32_t i = new_index[std::size_t(bonds_.i[b])], j = new_index[std::size_t(bonds_.j[b])];
    if (i < 0 || j < 0) continue;
    kept.add(i, j, bonds_.rest_length[b]);
    const std::size_t nb = kept.size() - 1;
    kept.xi[nb] = bonds_.xi[b], kept.theta[nb] = bonds_.theta[b], kept.damage[nb] = bonds_.damage[b];
    kept.broken[nb] = bonds_.broken[b];
  }
  bonds_ = std::move(kept);
  index_bonds();
  // The pairs of the kept grains, renumbered, with their tangential springs (the numbering keeps the order,
  // so the list stays sorted by (i, j)), and their positions at the last build: the list is as complete as
  // it was, and is kept. (Formerly the list was dropped, and every removal released the tangential
  // spring of every contact in the sample; formerly it was built afresh, serially: in the paper
  // dropout's collapse every fourth LBM step, 0.8 ms a build.)
  PairList kept_pairs;
  std::vector<double> kept_xi;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::int32_t i = new_index[std::size_t(pairs_.i[p])], j = new_index[std::size_t(pairs_.j[p])];
    if (i < 0 || j < 0) continue;
    kept_pairs.i.push_back(i), kept_pairs.j.push_back(j), kept_xi.push_back(pair_xi_[p]);
  }
  pairs_ = std::move(kept_pairs);
  pair_xi_ = std::move(kept_xi);
  std::size_t to = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) x_at_build_[to] = x_at_build_[k], y_at_build_[to] = y_at_build_[k], ++to;
  x_at_build_.resize(to), y_at_build_.resize(to);
  index_pairs();
  compute_forces(0.0);
  return removed;
}

DemSystem::BondAgeing DemSystem::bond_ageing(double x_min, double x_max) const {
  BondAgeing a;
  const BondLaw& bl = config_.bond;
  if (!(bl.damage_rate > 0.0)) return a;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    if (bonds_.broken[b]) continue;
    const double mx = 0.5 * (g_.x[std::size_t(bonds_.i[b])] + g_.x[std::size_t(bonds_.j[b])]);
    if (!(mx > x_min && mx < x_max)) continue;
    const double life = bond_remaining_life(bl, bonds_.fn[b], bonds_.ft[b], bonds_.moment[b], bonds_.damage[b]);
    if (std::isinf(life)) continue;
    ++a.bonds;
    a.failure_rate = std::max(a.failure_rate, 1.0 / std::max(life, config_.time_step));  // 0: fails this step
  }
  return a;
}

double DemSystem::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t k = 0; k < g_.size(); ++k)
    e += 0.5 * g_.mass[k] * (g_.vx[k] * g_.vx[k] + g_.vy[k] * g_.vy[k]) + 0.5 * g_.inertia[k] * g_.omega[k] * g_.omega[k];
  return e;
}

double DemSystem::elastic_energy() const {
  const ContactLaw& c = config_.contact;
  double e = 0.0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::int32_t b = pair_bond_[p];
    if (b >= 0 && !bonds_.broken[std::size_t(b)]) continue;
    const std::size_t i = std::size_t(pairs_.i[p]), j = std::size_t(pairs_.j[p]);
    const double d = std::hypot(g_.x[j] - g_.x[i], g_.y[j] - g_.y[i]), overlap = g_.r[i] + g_.r[j] - d;
    if (overlap > 0) e += 0.5 * c.kn * overlap * overlap + 0.5 * c.kt * pair_xi_[p] * pair_xi_[p];
  }
  const BondLaw& bl = config_.bond;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    if (bonds_.broken[b]) continue;
    const std::size_t i = std::size_t(bonds_.i[b]), j = std::size_t(bonds_.j[b]);
    const double ext = std::hypot(g_.x[j] - g_.x[i], g_.y[j] - g_.y[i]) - bonds_.rest_length[b];
    const double kr = bond_coef_[b].kr;
    e += 0.5 * bl.kn * ext * ext + 0.5 * bl.kt * bonds_.xi[b] * bonds_.xi[b] + 0.5 * kr * bonds_.theta[b] * bonds_.theta[b];
  }
  for (std::size_t k = 0; k < g_.size(); ++k)
    for (const Wall& wl : walls_) {
      const auto [px, py] = nearest_point(wl, g_.x[k], g_.y[k]);
      const double d = std::hypot(g_.x[k] - px, g_.y[k] - py), overlap = g_.r[k] - d;
      if (overlap > 0) e += 0.5 * c.kn * overlap * overlap;
    }
  return e;
}

double DemSystem::gravity_energy() const {
  const double gfac = effective_gravity_factor();
  double e = 0.0;
  for (std::size_t k = 0; k < g_.size(); ++k)
    e -= g_.mass[k] * gfac * (config_.gravity[0] * g_.x[k] + config_.gravity[1] * g_.y[k]);
  return e;
}

std::size_t DemSystem::intact_bonds() const {
  return std::size_t(std::count(bonds_.broken.begin(), bonds_.broken.end(), std::uint8_t(0)));
}

std::size_t DemSystem::contacts() const {
  std::size_t count = 0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) count += pair_fn_[p] != 0.0;
  return count;
}

std::vector<DemSystem::Interaction> DemSystem::interactions() const {
  std::vector<Interaction> out;
  for (std::size_t p = 0; p < pairs_.size(); ++p)
    if (pair_fn_[p] != 0.0)
      out.push_back({pairs_.i[p], pairs_.j[p], pair_fx_[p], pair_fy_[p], pair_fn_[p], false});
  for (std::size_t b = 0; b < bonds_.size(); ++b)
    if (!bonds_.broken[b]) out.push_back({bonds_.i[b], bonds_.j[b], bond_fx_[b], bond_fy_[b], -bonds_.fn[b], true});
  return out;
}

void Grains::keep(const std::vector<std::uint8_t>& flag) {
  std::size_t out = 0;
  for (std::size_t k = 0; k < size(); ++k) {
    if (!flag[k]) continue;
    x[out] = x[k], y[out] = y[k], vx[out] = vx[k], vy[out] = vy[k], omega[out] = omega[k];
    r[out] = r[k], mass[out] = mass[k], inertia[out] = inertia[k];
    fx[out] = fx[k], fy[out] = fy[k], torque[out] = torque[k], driven[out] = driven[k];
    if (!ext_fx.empty()) ext_fx[out] = ext_fx[k], ext_fy[out] = ext_fy[k], ext_torque[out] = ext_torque[k];
    ++out;
  }
  for (auto* v : {&x, &y, &vx, &vy, &omega, &r, &mass, &inertia, &fx, &fy, &torque}) v->resize(out);
  if (!ext_fx.empty()) ext_fx.resize(out), ext_fy.resize(out), ext_torque.resize(out);
  driven.resize(out);
}

}  // namespace suffosion::dem
