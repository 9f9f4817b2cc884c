#include "solver/coupling/coupler.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <string>

#include "solver/core/error.hpp"
#include "solver/core/timer.hpp"

namespace suffosion::coupling {

namespace {
// The columns [first, last] of a row whose nodes pass `inside(x)`, a test on (x - cx)^2 + (the row's
// dy^2) that holds on an interval of x around cx (the rounded sum grows with |x - cx|); first > last when
// none passes. The interval is guessed from the circle's chord, half-width sqrt(chord2) with chord2 =
// rh^2 - dy^2, then corrected at its ends with the test itself, so that it holds exactly the nodes the test
// passes, as a test of every node of the row would find them.
template <class Inside>
std::array<int, 2> chord_columns(double cx, double chord2, Inside inside) {
  if (chord2 < 0.0) return {1, 0};
  const double half = std::sqrt(chord2);
  int first = int(std::ceil(cx - half)), last = int(std::floor(cx + half));
  while (inside(first - 1)) --first;
  while (inside(last + 1)) ++last;
  while (first <= last && !inside(first)) ++first;
  while (first <= last && !inside(last)) --last;
  return {first, last};
}
}  // namespace

template <class T>
Coupler<T>::Coupler(lbm::Lattice<T>& lattice, dem::DemSystem& dem, const CouplingConfig& config)
    : lattice_(lattice), dem_(dem), config_(config) {
  if (!(config_.force_relaxation > 0.0 && config_.force_relaxation <= 1.0))
    throw SceneError("dem.fluid_force_relaxation", "the relaxation weight must lie in (0, 1]",
                     "use 1 for none, or a smaller weight such as 0.2 to damp the coupling");
  const double dem_dt = dem_.config().time_step * config_.dem_substeps;
  if (config_.dem_substeps < 1 || std::abs(dem_dt - config_.dt_si) > 1e-9 * config_.dt_si)
    throw SceneError("coupling.dem_substeps",
                     "the DEM step x sub-steps (" + std::to_string(dem_dt) + " s) differs from the LBM step (" +
                         std::to_string(config_.dt_si) + " s)",
                     "set the DEM time step to the LBM step divided by the number of sub-steps");
  cover_.assign(std::size_t(lattice_.nx()) * std::size_t(lattice_.ny()), -1);
  dem::Grains& g = dem_.grains();
  body_of_.resize(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) body_of_[k] = std::int32_t(k);
  lattice_.bodies().assign(g.size(), lbm::Body{});
  g.ext_fx.assign(g.size(), 0.0);
  g.ext_fy.assign(g.size(), 0.0);
  g.ext_torque.assign(g.size(), 0.0);
  map_grains();
  lattice_.update_topology();
  lattice_.forget_mapping_momentum();  // placing the grains into the fluid is set-up, not an exchange
}

template <class T>
void Coupler<T>::save(CheckpointWriter& out) const {
  out.put(cover_), out.put(pockets_), out.put(body_of_), out.put(painted_x_), out.put(painted_y_), out.put(margin_);
  out.put(timing_);
  out.put(wall_vx_), out.put(wall_vy_), out.put(wall_omega_), out.put(last_vx_), out.put(last_vy_), out.put(last_omega_);
  // The fluid loads held on the grains (the relaxation's memory), which the constructor resets.
  const dem::Grains& g = dem_.grains();
  out.put(g.ext_fx), out.put(g.ext_fy), out.put(g.ext_torque);
}

template <class T>
void Coupler<T>::load(CheckpointReader& in) {
  const std::size_t nodes = cover_.size();
  in.get(cover_), in.get(pockets_), in.get(body_of_), in.get(painted_x_), in.get(painted_y_), in.get(margin_);
  in.get(timing_);
  in.get(wall_vx_), in.get(wall_vy_), in.get(wall_omega_), in.get(last_vx_), in.get(last_vy_), in.get(last_omega_);
  dem::Grains& g = dem_.grains();
  in.get(g.ext_fx), in.get(g.ext_fy), in.get(g.ext_torque);
  if (cover_.size() != nodes)
    throw IoError(in.path(), "the checkpoint's cover has " + std::to_string(cover_.size()) + " nodes, the scene's " +
                                 std::to_string(nodes),
                  "resume with the scene that wrote the checkpoint");
}

template <class T>
void Coupler<T>::update_bodies() {
  // Body states in lattice units, for the moving bounce-back and the refill: the positions of now, the
  // velocities the fluid is to see (wall_vx_ ..., set by advance_wall_velocities).
  const dem::Grains& g = dem_.grains();
  std::vector<lbm::Body>& bodies = lattice_.bodies();
  const double dx = config_.dx_si, to_lattice_velocity = config_.dt_si / dx;
  for (std::size_t k = 0; k < g.size(); ++k)
    bodies[std::size_t(body_of_[k])] = {(g.x[k] - config_.origin_x_si) / dx, (g.y[k] - config_.origin_y_si) / dx,
                                        wall_vx_[k] * to_lattice_velocity, wall_vy_[k] * to_lattice_velocity,
                                        wall_omega_[k] * config_.dt_si, config_.hydraulic_ratio * g.r[k] / dx};
}

template <class T>
void Coupler<T>::advance_wall_velocities() {
  const dem::Grains& g = dem_.grains();
  const std::size_t n = g.size();
  if (last_vx_.size() != n) last_vx_ = g.vx, last_vy_ = g.vy, last_omega_ = g.omega;  // the first step
  wall_vx_.resize(n), wall_vy_.resize(n), wall_omega_.resize(n);
  const double w = config_.average_wall_velocity ? 0.5 : 0.0;  // weight of the last step's velocity
  for (std::size_t k = 0; k < n; ++k) {
    wall_vx_[k] = (1.0 - w) * g.vx[k] + w * last_vx_[k];
    wall_vy_[k] = (1.0 - w) * g.vy[k] + w * last_vy_[k];
    wall_omega_[k] = (1.0 - w) * g.omega[k] + w * last_omega_[k];
  }
  last_vx_ = g.vx, last_vy_ = g.vy, last_omega_ = g.omega;
}

template <class T>
void Coupler<T>::map_grains() {
  const dem::Grains& g = dem_.grains();
  const int nx = lattice_.nx(), ny = lattice_.ny();
  advance_wall_velocities();
  update_bodies();
  const std::vector<lbm::Body>& bodies = lattice_.bodies();
  const std::size_t n = g.size();
  if (margin_.size() != n) painted_x_.assign(n, 0.0), painted_y_.assign(n, 0.0), margin_.assign(n, -1.0);
  const auto& sides = lattice_.config().sides;
  const bool periodic_x = sides[0].type == lbm::SideType::periodic, periodic_y = sides[2].type == lbm::SideType::periodic;
  std::vector<std::size_t> moved;
  for (std::size_t k = 0; k < n; ++k) {
    const lbm::Body& b = bodies[std::size_t(body_of_[k])];
    // A grain cut by a periodic side would see the fluid on one side only: the unbalanced pressure would
    // fling it. Periodic images of grains are not mapped (yet): stop with the reason.
    if ((periodic_x && (b.x - b.radius < 0.0 || b.x + b.radius > nx - 1)) ||
        (periodic_y && (b.y - b.radius < 0.0 || b.y + b.radius > ny - 1)))
      throw InstabilityError(lattice_.steps(), "grain " + std::to_string(k),
                             "the grain reached a periodic side of the lattice; periodic images of grains are not "
                             "mapped",
                             "enlarge the domain or keep the grains away from periodic sides (walls are fine)");
    const double sx = b.x - painted_x_[k], sy = b.y - painted_y_[k];
    if (margin_[k] < 0.0 || sx * sx + sy * sy >= margin_[k] * margin_[k]) moved.push_back(k);
  }
  // The pockets, and the nodes that a moved grain's disk leaves, are tagged -2 - body: released at the end
  // unless painted (or filled) again. The nodes inside both its old and its new disk keep their cover (its
  // painting skips them): most of a disk, when a grain moves by a fraction of a node. The lattice changes
  // only where the cover does.
  std::vector<std::int32_t> released;
  for (std::int32_t idx : pockets_) {
    cover_[std::size_t(idx)] = -2 - cover_[std::size_t(idx)];
    released.push_back(idx);
  }
  // Each moved grain gets room for its bounding box, for the nodes it releases, then for those it paints.
  // Both passes run in parallel (serial, they were a tenth of the step in the paper dropout's collapse) and
  // give what one pass in the grains' order gives:
  // - releasing, a grain touches its own nodes only;
  // - painting, two grains touch the same node only where their new disks overlap (the first to paint keeps
  //   it). The grains wholly below the median row of the moved grains' centres paint in one thread, those
  //   wholly above it in another, then those across it; each set in the grains' order. (Only overlapping
  //   disks across the median would be painted in another order than the grains': rare, and the same at
  //   every thread count.) The lattice's changes are then made in the grains' order.
  const auto m = std::ptrdiff_t(moved.size());
  std::vector<std::size_t> room(std::size_t(m) + 1, 0);
  for (std::ptrdiff_t i = 0; i < m; ++i)
    room[std::size_t(i) + 1] = room[std::size_t(i)] + box_nodes(moved[std::size_t(i)]);
  std::vector<std::size_t> count(std::size_t(m), 0);
  {
    std::vector<std::int32_t> left(room[std::size_t(m)]);
#pragma omp parallel for schedule(dynamic, 16) if (m >= 64)
    for (std::ptrdiff_t i = 0; i < m; ++i)
      if (margin_[moved[std::size_t(i)]] >= 0.0)
        count[std::size_t(i)] = release_grain(moved[std::size_t(i)], left.data() + room[std::size_t(i)]);
    for (std::ptrdiff_t i = 0; i < m; ++i)
      released.insert(released.end(), left.begin() + std::ptrdiff_t(room[std::size_t(i)]),
                      left.begin() + std::ptrdiff_t(room[std::size_t(i)] + count[std::size_t(i)]));
  }
  std::vector<PaintedNode> changes(room[std::size_t(m)]);
  std::vector<double> centre_rows(moved.size());
  for (std::ptrdiff_t i = 0; i < m; ++i)
    centre_rows[std::size_t(i)] = bodies[std::size_t(body_of_[moved[std::size_t(i)]])].y;
  double median = 0.0;
  if (m > 0) {
    std::nth_element(centre_rows.begin(), centre_rows.begin() + m / 2, centre_rows.end());
    median = centre_rows[std::size_t(m / 2)];
  }
  std::vector<std::size_t> band[3];  // below the median row, above it, across it: positions in `moved`
  for (std::ptrdiff_t i = 0; i < m; ++i) {
    const lbm::Body& b = bodies[std::size_t(body_of_[moved[std::size_t(i)]])];
    const double top = std::floor(b.y + b.radius), bottom = std::ceil(b.y - b.radius);  // rows of its disk
    band[top < std::floor(median) ? 0 : bottom > std::floor(median) ? 1 : 2].push_back(std::size_t(i));
  }
  auto paint_band = [&](const std::vector<std::size_t>& positions) {
    for (std::size_t i : positions) count[i] = paint_grain(moved[i], changes.data() + room[i]);
  };
#pragma omp parallel for schedule(static, 1) num_threads(std::min(2, omp_get_max_threads())) if (m >= 64)
  for (int half = 0; half < 2; ++half) paint_band(band[half]);
  paint_band(band[2]);
  for (std::ptrdiff_t i = 0; i < m; ++i) {
    const std::int32_t body = body_of_[moved[std::size_t(i)]];
    for (std::size_t c = 0; c < count[std::size_t(i)]; ++c) {
      const PaintedNode& p = changes[room[std::size_t(i)] + c];
      const int x = p.idx % nx, y = p.idx / nx;
      if (p.turns_solid)
        lattice_.set_body_node(x, y, body);
      else
        lattice_.set_owner(x, y, body);
    }
  }
  timing_.repainted += double(moved.size());
  if (config_.fill_dead_ends) fill_dead_ends();
  else pockets_.clear();
  for (std::int32_t idx : released) {
    if (cover_[std::size_t(idx)] > -2) continue;  // covered again
    const int x = idx % nx, y = idx / nx;
    // A node in the lens where two hydraulic disks overlap (hydraulic_ratio near 1) passes to the other
    // grain when its first owner leaves it (that grain, unmoved, would not paint it again).
    std::int32_t heir = -1;
    for (int i = 1; i < 9 && heir < 0; ++i) {
      const int ux = x + lbm::d2q9::cx[i], uy = y + lbm::d2q9::cy[i];
      if (ux < 0 || ux >= nx || uy < 0 || uy >= ny) continue;
      const std::int32_t c = cover_[std::size_t(uy) * std::size_t(nx) + std::size_t(ux)];
      if (c < 0) continue;
      const lbm::Body& b = bodies[std::size_t(c)];
      if ((x - b.x) * (x - b.x) + (y - b.y) * (y - b.y) <= b.radius * b.radius) heir = c;
    }
    cover_[std::size_t(idx)] = heir;
    if (heir >= 0) lattice_.set_owner(x, y, heir);
    else lattice_.set_solid(x, y, false);
  }
}

template <class T>
std::size_t Coupler<T>::box_nodes(std::size_t k) const {
  // A bounding box spans at most floor(2 rh) + 1 nodes a side (ceil(c - rh) to floor(c + rh)).
  const auto side = std::size_t(2.0 * lattice_.bodies()[std::size_t(body_of_[k])].radius) + 1;
  return side * side;
}

template <class T>
std::array<int, 2> Coupler<T>::disk_row(double cx, double cy, double rh, int y) const {
  const double dy2 = (y - cy) * (y - cy), rh2 = rh * rh;
  const auto [first, last] = chord_columns(cx, rh2 - dy2, [&](int x) { return (x - cx) * (x - cx) + dy2 <= rh2; });
  return {std::max({first, 0, int(std::ceil(cx - rh))}), std::min({last, lattice_.nx() - 1, int(std::floor(cx + rh))})};
}

template <class T>
std::size_t Coupler<T>::release_grain(std::size_t k, std::int32_t* left) {
  // The grain's nodes in a row lie on the chord of its disk where it was painted (painting, and an heir's
  // node, are inside it; its pockets are tagged already): those off the chord of its disk now leave it.
  // (Formerly every node of its bounding box was read, and each of its own tested against its new
  // disk: nearly the whole disk, where only the nodes near its circle can leave.)
  const std::int32_t body = body_of_[k];
  const lbm::Body& b = lattice_.bodies()[std::size_t(body)];
  const double px = painted_x_[k], py = painted_y_[k], rh = b.radius;
  const std::size_t nx = std::size_t(lattice_.nx());
  std::size_t n = 0;
  auto release = [&](int y, int from, int to) {
    for (int x = from; x <= to; ++x) {
      const std::size_t idx = std::size_t(y) * nx + std::size_t(x);
      // Read and written atomically (relaxed: plain moves on x86): the chord may hold other grains' nodes
      // (overlapping disks), which their threads may be tagging; such a node never reads as `body`.
      std::atomic_ref<std::int32_t> cover(cover_[idx]);
      if (cover.load(std::memory_order_relaxed) != body) continue;
      cover.store(-2 - body, std::memory_order_relaxed);
      left[n++] = std::int32_t(idx);
    }
  };
  const int y0 = std::max(0, int(std::ceil(py - rh))), y1 = std::min(lattice_.ny() - 1, int(std::floor(py + rh)));
  for (int y = y0; y <= y1; ++y) {
    const auto [was_first, was_last] = disk_row(px, py, rh, y);
    const auto [first, last] = disk_row(b.x, b.y, rh, y);
    if (first > last) {
      release(y, was_first, was_last);
    } else {
      release(y, was_first, std::min(was_last, first - 1));
      release(y, std::max(was_first, last + 1), was_last);
    }
  }
  return n;
}

template <class T>
std::size_t Coupler<T>::paint_grain(std::size_t k, PaintedNode* changes) {
  const int nx = lattice_.nx(), ny = lattice_.ny();
  const std::int32_t body = body_of_[k];
  const lbm::Body& b = lattice_.bodies()[std::size_t(body)];
  const double cx = b.x, cy = b.y, rh = b.radius, rh2 = rh * rh;
  const int y0 = std::max(0, int(std::ceil(cy - rh))), y1 = std::min(ny - 1, int(std::floor(cy + rh)));
  std::size_t n = 0;
  for (int y = y0; y <= y1; ++y) {
    const auto [first, last] = disk_row(cx, cy, rh, y);
    for (int x = first; x <= last; ++x) {
      const std::size_t idx = std::size_t(y) * std::size_t(nx) + std::size_t(x);
      const std::int32_t before = cover_[idx];
      if (before >= 0) continue;  // another grain's (overlapping disks), or its own
      if (before != -2 - body) {
        if (before == -1 && lattice_.is_solid(x, y)) continue;  // a fixed solid of the scene
        changes[n++] = {std::int32_t(idx), before == -1};
      }
      cover_[idx] = body;
    }
  }
  // Margin: nodes farther than rh + 1 from the centre along x or y are more than one node from the circle,
  // and the margin is capped at one node; the lattice's edges need no clipping here (no cover is read).
  // min |sqrt(r2) - rh| over the nodes is that of the nearest node outside (smallest r2 >= rh^2) or of the
  // farthest inside (largest r2 < rh^2): two square roots, not one per node (sqrt is monotonic). In a row,
  // r2 grows with |x - cx|, so the farthest inside is an end of the row's chord and the nearest outside is
  // beside one (or, in a row the disk misses, the node nearest the centre's column): four nodes a row.
  double nearest_outside = INFINITY, farthest_inside = -INFINITY;
  const int gx0 = int(std::ceil(cx - rh - 1.0)), gx1 = int(std::floor(cx + rh + 1.0));
  for (int y = int(std::ceil(cy - rh - 1.0)); y <= int(std::floor(cy + rh + 1.0)); ++y) {
    const double dy2 = (y - cy) * (y - cy);
    auto r2 = [&](int x) { return (x - cx) * (x - cx) + dy2; };
    auto [first, last] = chord_columns(cx, rh2 - dy2, [&](int x) { return r2(x) < rh2; });
    first = std::max(first, gx0), last = std::min(last, gx1);
    if (first <= last) {
      farthest_inside = std::max({farthest_inside, r2(first), r2(last)});
      if (first > gx0) nearest_outside = std::min(nearest_outside, r2(first - 1));
      if (last < gx1) nearest_outside = std::min(nearest_outside, r2(last + 1));
    } else {
      const int near = std::clamp(int(std::floor(cx)), gx0, gx1);
      nearest_outside = std::min(nearest_outside, r2(near));
      if (near < gx1) nearest_outside = std::min(nearest_outside, r2(near + 1));
    }
  }
  double margin = 1.0;
  if (nearest_outside < INFINITY) margin = std::min(margin, std::abs(std::sqrt(nearest_outside) - rh));
  if (farthest_inside >= 0.0) margin = std::min(margin, std::abs(rh - std::sqrt(farthest_inside)));
  painted_x_[k] = cx, painted_y_[k] = cy, margin_[k] = margin;
  return n;
}

template <class T>
template <class F>
void Coupler<T>::for_own_nodes(std::size_t k, F&& f) {
  const std::int32_t body = body_of_[k];
  const double px = painted_x_[k], py = painted_y_[k], rh = lattice_.bodies()[std::size_t(body)].radius;
  const std::size_t nx = std::size_t(lattice_.nx());
  const int y0 = std::max(0, int(std::ceil(py - rh))), y1 = std::min(lattice_.ny() - 1, int(std::floor(py + rh)));
  for (int y = y0; y <= y1; ++y) {
    const auto [first, last] = disk_row(px, py, rh, y);
    for (int x = first; x <= last; ++x)
      if (cover_[std::size_t(y) * nx + std::size_t(x)] == body) f(std::size_t(y) * nx + std::size_t(x));
  }
}

template <class T>
void Coupler<T>::fill_dead_ends() {
  // Candidates: the pockets of the last mapping (tagged by map_grains) and the dead ends of the lattice's
  // last topology update. Neither list is long (a few per wall-side grain), so this costs little.
  const int nx = lattice_.nx(), ny = lattice_.ny();
  std::vector<std::int32_t> candidates = pockets_;
  for (const auto& [x, y] : lattice_.dead_ends()) candidates.push_back(y * nx + x);
  const auto& sides = lattice_.config().sides;
  pockets_.clear();
  for (std::int32_t idx : candidates) {
    const std::int32_t before = cover_[std::size_t(idx)];
    const int x = idx % nx, y = idx / nx;
    if (before >= 0 || (before == -1 && lattice_.is_solid(x, y))) continue;  // covered already, or fixed solid
    // Open neighbours after this mapping (tagged ones included: they turn fluid unless covered again), and
    // the first grain beside the node.
    int open = 0;
    std::int32_t grain = -1;
    for (int i = 1; i < 9; ++i) {
      const int ux = x + lbm::d2q9::cx[i], uy = y + lbm::d2q9::cy[i];
      if (ux < 0 || ux >= nx || uy < 0 || uy >= ny) {
        const int side = ux < 0 ? 0 : ux >= nx ? 1 : uy < 0 ? 2 : 3;
        open += sides[std::size_t(side)].type != lbm::SideType::wall;
        continue;
      }
      const std::int32_t c = cover_[std::size_t(uy) * std::size_t(nx) + std::size_t(ux)];
      if (c >= 0) {
        if (grain < 0) grain = c;
      } else if (c < -1 || !lattice_.is_solid(ux, uy)) {
        ++open;
      }
    }
    if (open > 1 || grain < 0) continue;
    if (before != -2 - grain) {
      if (before == -1)
        lattice_.set_body_node(x, y, grain);
      else
        lattice_.set_owner(x, y, grain);
    }
    cover_[std::size_t(idx)] = grain;
    pockets_.push_back(idx);
  }
}

template <class T>
void Coupler<T>::apply_fluid_loads() {
  dem::Grains& g = dem_.grains();
  const auto& loads = lattice_.body_loads();
  const double fs = force_scale(), ts = fs * config_.dx_si;
  const double a = config_.force_relaxation, keep = 1.0 - a;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const auto b = std::size_t(body_of_[k]);
    const bool has = b < loads.size();
    g.ext_fx[k] = keep * g.ext_fx[k] + a * (has ? loads[b].fx * fs : 0.0);
    g.ext_fy[k] = keep * g.ext_fy[k] + a * (has ? loads[b].fy * fs : 0.0);
    g.ext_torque[k] = keep * g.ext_torque[k] + a * (has ? loads[b].torque * ts : 0.0);
  }
}

template <class T>
void Coupler<T>::step() {
  Stopwatch clock;
  map_grains();
  timing_.mapping += clock.seconds();
  clock.restart();
  lattice_.update_topology();
  timing_.topology += clock.seconds();
  clock.restart();
  lattice_.step();
  timing_.fluid += clock.seconds();
  clock.restart();
  apply_fluid_loads();
  timing_.forces += clock.seconds();
  clock.restart();
  dem_.run(config_.dem_substeps);
  timing_.grains += clock.seconds();
}

template <class T>
std::size_t Coupler<T>::remove_grains(const std::vector<std::uint8_t>& keep) {
  Stopwatch clock;
  const std::size_t n = dem_.grains().size();
  std::vector<std::uint8_t> body_gone(lattice_.bodies().size(), 0);
  for (std::size_t k = 0; k < n; ++k)
    if (!keep[k]) body_gone[std::size_t(body_of_[k])] = 1;
  if (std::find(body_gone.begin(), body_gone.end(), 1) == body_gone.end()) return 0;
  // The removed grains' nodes (their disks and their pockets) turn fluid, refilled at those grains' velocity.
  std::vector<std::size_t> gone;
  for (std::size_t k = 0; k < n; ++k)
    if (!keep[k] && margin_[k] >= 0.0) for_own_nodes(k, [&](std::size_t idx) { gone.push_back(idx); });
  std::vector<std::int32_t> kept_pockets;
  for (std::int32_t idx : pockets_) {
    if (body_gone[std::size_t(cover_[std::size_t(idx)])]) gone.push_back(std::size_t(idx));
    else kept_pockets.push_back(idx);
  }
  pockets_ = std::move(kept_pockets);
  const int nx = lattice_.nx();
  for (std::size_t idx : gone) {
    cover_[idx] = -1;
    lattice_.set_solid(int(idx % std::size_t(nx)), int(idx / std::size_t(nx)), false);
  }
  lattice_.update_topology();
  std::vector<lbm::Body>& bodies = lattice_.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (body_gone[b]) bodies[b] = lbm::Body{};  // no node is its any more, no link reads it
  const std::size_t removed = dem_.remove_grains(keep);
  for (auto* v : {&wall_vx_, &wall_vy_, &wall_omega_, &last_vx_, &last_vy_, &last_omega_, &painted_x_, &painted_y_,
                  &margin_}) {
    std::size_t to = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (keep[k]) (*v)[to++] = (*v)[k];
    v->resize(to);
  }
  std::size_t to = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) body_of_[to++] = body_of_[k];
  body_of_.resize(to);
  timing_.removal += clock.seconds();
  timing_.removals += 1.0;
  return removed;
}

template class Coupler<float>;
template class Coupler<double>;

}  // namespace suffosion::coupling
