#include "solver/lbm/lattice.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>
#include <span>
#include <sstream>
#include <string>

#include "solver/core/error.hpp"

namespace suffosion::lbm {

using d2q9::cx;
using d2q9::cy;
using d2q9::opposite;

namespace {

template <class T>
T* allocate_aligned(std::size_t count) {
  // 64-byte alignment: each direction's array starts on a cache line (n_ is a multiple of 16).
  void* p = std::aligned_alloc(64, ((count * sizeof(T) + 63) / 64) * 64);
  if (!p) throw std::bad_alloc();
  return static_cast<T*>(p);
}

template <class T>
void free_aligned(T* p) {
  std::free(p);
}

// The velocity set as doubles for the moving links, derived from d2q9: c_i, and 6 w_i c_i of the
// moving-wall term 6 w_i (c_i . u_w). (Converting the int tables per link, with the body reloaded after
// every store, was a fifth of a link's instructions; cachegrind, small sinkhole scene.)
template <class F>
constexpr std::array<double, 9> per_direction(F value) {
  std::array<double, 9> a{};
  for (int i = 0; i < 9; ++i) a[std::size_t(i)] = value(i);
  return a;
}
constexpr auto cx_real = per_direction([](int i) { return double(cx[i]); });
constexpr auto cy_real = per_direction([](int i) { return double(cy[i]); });
constexpr auto wall_cx = per_direction([](int i) { return 6.0 * d2q9::w[i] * cx[i]; });
constexpr auto wall_cy = per_direction([](int i) { return 6.0 * d2q9::w[i] * cy[i]; });
// A body a link names but `bodies` lacks: at rest, half-way; its load is dropped.
constexpr Body resting_body{};

// Inward normal and tangent of each side, indexed by Side.
constexpr int normal_x[4] = {1, -1, 0, 0};
constexpr int normal_y[4] = {0, 0, 1, -1};

}  // namespace

template <class T>
Lattice<T>::Lattice(const LatticeConfig& config)
    : config_(config),
      nx_(config.nx),
      ny_(config.ny),
      sx_(config.nx + 2),
      sy_(config.ny + 2),
      n_(0),
      f_(nullptr, free_aligned<T>) {
  if (nx_ < 1 || ny_ < 1)
    throw SceneError("domain", "the lattice needs at least 1 x 1 nodes, got " + std::to_string(nx_) + " x " +
                                   std::to_string(ny_),
                     "make the domain larger than one lattice spacing in each direction");
  if (!(config.omega_plus > 0.0 && config.omega_plus < 2.0) || !(config.omega_minus > 0.0 && config.omega_minus < 2.0))
    throw UnitsError("lattice", "relaxation rates must lie in (0, 2); got omega+ = " + std::to_string(config.omega_plus) +
                                    ", omega- = " + std::to_string(config.omega_minus),
                     "check the viscosity and the magic parameter (tau must exceed 1/2)");
  for (int a = 0; a < 2; ++a) {
    const auto& s0 = config.sides[2 * a];
    const auto& s1 = config.sides[2 * a + 1];
    if ((s0.type == SideType::periodic) != (s1.type == SideType::periodic))
      throw SceneError(a == 0 ? "boundary.west/east" : "boundary.south/north",
                       "a periodic side needs its opposite side periodic too",
                       "make both sides periodic or neither");
  }
  const bool x_pressure = config.sides[0].type == SideType::pressure || config.sides[1].type == SideType::pressure;
  const bool y_pressure = config.sides[2].type == SideType::pressure || config.sides[3].type == SideType::pressure;
  if (x_pressure && y_pressure)
    throw SceneError("boundary", "pressure sides on two adjacent sides meet in a corner the Zou-He scheme cannot close",
                     "hold the pressure on one side or on two opposite sides, and make the others walls");
  const std::size_t frame = std::size_t(sx_) * std::size_t(sy_);
  if (frame > std::size_t(INT32_MAX) / 9)
    throw SceneError("domain", "the lattice of " + std::to_string(frame) + " nodes is too large for 32-bit links",
                     "coarsen the resolution");
  n_ = (frame + 15) / 16 * 16;
  for (int i = 0; i < 9; ++i) offset_[i] = cx[i] + std::ptrdiff_t(cy[i]) * sx_;
  for (int i = 0; i < 9; ++i) there_shift_[i] = (std::ptrdiff_t(opposite[i]) - i) * std::ptrdiff_t(n_) - offset_[i];
  if (nx_ > 65535)
    throw SceneError("domain",
                     "the lattice is " + std::to_string(nx_) + " nodes wide; the links into grains hold a 16-bit column",
                     "coarsen the resolution to at most 65 535 nodes across");
  if (!(config.smagorinsky >= 0.0 && config.smagorinsky <= 1.0))
    throw SceneError("lattice.smagorinsky", "the Smagorinsky constant must lie in [0, 1], got " + std::to_string(config.smagorinsky),
                     "use 0 (no subgrid viscosity) or a value near 0.1 to 0.2");
  rates_ = trt_rates<T>(config.omega_plus, config.omega_minus, config.smagorinsky);
  f_.reset(allocate_aligned<T>(9 * n_));
  for (std::size_t k = 0; k < 9 * n_; ++k) f_[k] = T(0);
  flags_.assign(n_, ghost_flag);
  rows_.resize(std::size_t(ny_));
  dirty_words_ = (nx_ + 63) / 64;
  dirty_bits_.assign(std::size_t(ny_) * std::size_t(dirty_words_), 0);
  row_dirty_.assign(std::size_t(ny_), 0);
  spans_dirty_.assign(std::size_t(ny_), 0);
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x) flags_[node(x, y)] = fluid_flag;
}

template <class T>
void Lattice<T>::save(CheckpointWriter& out) const {
  out.put(std::int32_t(nx_)), out.put(std::int32_t(ny_));
  out.put_raw(f_.get(), 9 * n_ * sizeof(T));
  out.put(flags_), out.put(owner_), out.put(bodies_), out.put(swept_bodies_), out.put(pending_);
  out.put(turned_fluid_), out.put(turned_solid_), out.put(steps_);
  for (const SideCondition& side : config_.sides) out.put(side.density);
}

template <class T>
void Lattice<T>::load(CheckpointReader& in) {
  std::int32_t nx = 0, ny = 0;
  in.get(nx), in.get(ny);
  if (nx != nx_ || ny != ny_)
    throw IoError(in.path(), "the checkpoint's lattice is " + std::to_string(nx) + " x " + std::to_string(ny) +
                                 ", the scene's " + std::to_string(nx_) + " x " + std::to_string(ny_),
                  "resume with the scene that wrote the checkpoint");
  in.get_raw(f_.get(), 9 * n_ * sizeof(T));
  in.get(flags_), in.get(owner_), in.get(bodies_), in.get(swept_bodies_), in.get(pending_);
  in.get(turned_fluid_), in.get(turned_solid_), in.get(steps_);
  for (SideCondition& side : config_.sides) in.get(side.density);
  all_dirty_ = dirty_ = true;
  update_topology();
}

template <class T>
std::size_t Lattice<T>::incoming_slot(std::size_t nd, int i, bool odd) const {
  if (odd) return std::size_t(opposite[i]) * n_ + std::size_t(std::ptrdiff_t(nd) - offset_[i]);
  return std::size_t(i) * n_ + nd;
}

template <class T>
bool Lattice<T>::change_flag(int x, int y, bool solid) {
  const std::size_t nd = node(x, y);
  const std::uint8_t want = solid ? solid_flag : fluid_flag;
  if (flags_[nd] == want) return false;
  if (!solid) turned_fluid_.push_back(nd);
  else turned_solid_.push_back(nd);
  flags_[nd] = want;
  dirty_ = true;
  // A span sweeps the solid nodes inside it harmlessly (rebuild_spans), so a node turning solid leaves its
  // row's spans as they are, and one turning fluid needs new spans only outside them: in a coupled run
  // almost every change happens inside a span, and a rebuild scans the whole row.
  if (!all_dirty_ && !spans_dirty_[std::size_t(y)]) {  // else the row's spans and count are rebuilt anyway
    Row& row = rows_[std::size_t(y)];
    const bool inside = std::any_of(row.spans.begin(), row.spans.end(), [nd](const Span& sp) {
      return std::size_t(sp.begin) <= nd && nd < std::size_t(sp.end);
    });
    if (solid) --row.fluid;
    else if (inside) ++row.fluid;
    else spans_dirty_[std::size_t(y)] = 1;
  }
  return true;
}

template <class T>
bool Lattice<T>::change_owner(int x, int y, std::int32_t body) {
  if (owner_.empty()) {
    if (body < 0) return false;
    owner_.assign(n_, -1);
  }
  const std::size_t nd = node(x, y);
  if (owner_[nd] == body) return false;
  owner_[nd] = body;
  dirty_ = true;
  return true;
}

template <class T>
void Lattice<T>::set_solid(int x, int y, bool solid) {
  if (change_flag(x, y, solid)) mark_rows(x, y);
}

template <class T>
void Lattice<T>::set_owner(int x, int y, std::int32_t body) {
  if (change_owner(x, y, body)) mark_rows(x, y);
}

template <class T>
void Lattice<T>::set_body_node(int x, int y, std::int32_t body) {
  const bool solid_changed = change_flag(x, y, true);
  if (change_owner(x, y, body) || solid_changed) mark_rows(x, y);
}

template <class T>
bool Lattice<T>::node_momentum(std::size_t nd, bool odd, BodyLoad& out) const {
  // Momentum of node nd's fluid (incoming populations), with its torque about the centre of the body
  // that owns the node.
  if (owner_.empty() || owner_[nd] < 0 || std::size_t(owner_[nd]) >= bodies_.size()) return false;
  double jx = 0.0, jy = 0.0;
  for (int i = 0; i < 9; ++i) {
    const double g = double(f_[incoming_slot(nd, i, odd)]);
    jx += cx[i] * g;
    jy += cy[i] * g;
  }
  const Body& b = bodies_[std::size_t(owner_[nd])];
  const double px = double(nd % std::size_t(sx_)) - 1.0, py = double(nd / std::size_t(sx_)) - 1.0;
  out = {jx, jy, (px - b.x) * jy - (py - b.y) * jx};
  return true;
}

template <class T>
void Lattice<T>::add_mapping_momentum(std::size_t nd, const BodyLoad& j, double sign) {
  // Handed to (sign +1) or taken from (sign -1) the body that covers or uncovers node nd.
  if (pending_.size() < bodies_.size()) pending_.resize(bodies_.size());
  BodyLoad& p = pending_[std::size_t(owner_[nd])];
  p.fx += sign * j.fx;
  p.fy += sign * j.fy;
  p.torque += sign * j.torque;
}

template <class T>
void Lattice<T>::initialise(double rho, double ux, double uy) {
  initialise_with([&](int, int, double& r, double& u, double& v) {
    r = rho;
    u = ux;
    v = uy;
  });
}

template <class T>
void Lattice<T>::refill(std::size_t nd, bool odd) {
  // Equilibrium at the mean density of the fluid neighbours, at rest [Krueger et al. 2017, sec. 11.4.2].
  double rho_sum = 0.0;
  int count = 0;
  for (int i = 1; i < 9; ++i) {
    const std::size_t nb = std::size_t(std::ptrdiff_t(nd) + offset_[i]);
    if (flags_[nb] != fluid_flag) continue;  // solid, ghost, or uncovered itself (refill_flag)
    double rho = 1.0;
    for (int k = 0; k < 9; ++k) rho += double(f_[incoming_slot(nb, k, odd)]);
    rho_sum += rho;
    ++count;
  }
  const T rho = T(count > 0 ? rho_sum / count : 1.0);
  // The velocity of the body that uncovered the node, at the node: U + omega z x (x - X).
  double ux = 0.0, uy = 0.0;
  if (!owner_.empty() && owner_[nd] >= 0 && std::size_t(owner_[nd]) < bodies_.size()) {
    const Body& b = bodies_[std::size_t(owner_[nd])];
    const double px = double(nd % std::size_t(sx_)) - 1.0, py = double(nd / std::size_t(sx_)) - 1.0;
    ux = b.ux - b.omega * (py - b.y);
    uy = b.uy + b.omega * (px - b.x);
  }
  // Both what the node receives next and what it emits: the slots where its post-collision populations of
  // the last sweep would lie (read by its neighbours and by the bounce-back of links into solids next to
  // it) get the same equilibrium. A solid node's own slots hold stale or, inside a merged span, swept values.
  for (int i = 0; i < 9; ++i) {
    const T feq = equilibrium_shifted<T>(i, rho, T(ux), T(uy));
    f_[incoming_slot(nd, i, odd)] = feq;
    // After an even sweep f_i* sits in slot(opp(i), x); after an odd one in slot(i, x + c_i).
    f_[odd ? std::size_t(opposite[i]) * n_ + nd : std::size_t(i) * n_ + std::size_t(std::ptrdiff_t(nd) + offset_[i])] = feq;
  }
  if (BodyLoad j; node_momentum(nd, odd, j)) add_mapping_momentum(nd, j, -1.0);
  if (!owner_.empty()) owner_[nd] = -1;
}

template <class T>
void Lattice<T>::update_topology() {
  if (!dirty_) return;
  const bool odd = next_odd();
  // Momentum exchanged by the mapping (Ladd 1994; Wen et al. 2014): the fluid of a node a body covers goes
  // to the body, the fluid a body uncovers comes from it, so that fluid plus bodies keep their momentum.
  // Each covered node's momentum is read on the threads (a node reads its own slots only, nine cache lines),
  // then handed to the bodies in the list's order: the sums of one pass. (this and the refill
  // below, serial, were 0.15-0.18 ms of the 0.7-0.8 ms topology update in the paper dropout's collapse.)
  const auto covered = std::ptrdiff_t(turned_solid_.size());
  covered_momentum_.resize(turned_solid_.size());
  covered_owned_.resize(turned_solid_.size());
#pragma omp parallel for schedule(static) if (covered >= 256)
  for (std::ptrdiff_t k = 0; k < covered; ++k) {
    const std::size_t nd = turned_solid_[std::size_t(k)];
    covered_owned_[std::size_t(k)] =
        flags_[nd] == solid_flag && node_momentum(nd, odd, covered_momentum_[std::size_t(k)]);
  }
  for (std::size_t k = 0; k < turned_solid_.size(); ++k)
    if (covered_owned_[k]) add_mapping_momentum(turned_solid_[k], covered_momentum_[k], +1.0);
  turned_solid_.clear();
  // Uncovered nodes are flagged apart while they are refilled, so that none takes its density from another.
  for (std::size_t nd : turned_fluid_)
    if (flags_[nd] == fluid_flag) flags_[nd] = refill_flag;
  for (std::size_t nd : turned_fluid_)
    if (flags_[nd] == refill_flag) refill(nd, odd);
  for (std::size_t nd : turned_fluid_)
    if (flags_[nd] == refill_flag) flags_[nd] = fluid_flag;
  turned_fluid_.clear();

  // Rows whose spans or links may have changed are rebuilt; the others keep theirs.
  const bool everything = all_dirty_;
  std::vector<int> rebuilt;
  for (int y = 0; y < ny_; ++y)
    if (everything || row_dirty_[std::size_t(y)]) rebuilt.push_back(y);
  const auto count = std::ptrdiff_t(rebuilt.size());
#pragma omp parallel for schedule(dynamic, 8) if (count > 16)
  for (std::ptrdiff_t k = 0; k < count; ++k) {  // rows are independent
    const int y = rebuilt[std::size_t(k)];
    if (everything || spans_dirty_[std::size_t(y)]) rebuild_spans(y);
    thread_local std::vector<std::array<int, 2>> columns;
    if (!everything) dirty_columns(y, columns);
    rebuild_links(y, everything ? nullptr : &columns);
  }
  fluid_count_ = 0;
  moving_count_ = 0;
  for (const Row& r : rows_) fluid_count_ += r.fluid, moving_count_ += r.moving.size();
  row_work_.clear();

  // Periodic images: every ghost slot that an interior node reads and writes (slot(j, g) is owned by
  // node g - c_j), paired with the same slot of the wrapped ghost position.
  const bool px = config_.sides[0].type == SideType::periodic;
  const bool py = config_.sides[2].type == SideType::periodic;
  auto wrap = [](int v, int n, bool periodic) { return periodic ? (v % n + n) % n : v; };
  if (all_dirty_) periodic_.clear();
  if (all_dirty_ && (px || py)) {
    for (int gy = -1; gy <= ny_; ++gy)
      for (int gx = -1; gx <= nx_; ++gx) {
        if (gx >= 0 && gx < nx_ && gy >= 0 && gy < ny_) continue;
        const int wx = wrap(gx, nx_, px), wy = wrap(gy, ny_, py);
        if (wx < 0 || wx >= nx_ || wy < 0 || wy >= ny_) continue;  // outside through a non-periodic side
        for (int j = 1; j < 9; ++j) {
          const int ox = gx - cx[j], oy = gy - cy[j];
          if (ox < 0 || ox >= nx_ || oy < 0 || oy >= ny_) continue;
          periodic_.push_back({std::int32_t(std::size_t(j) * n_ + node(gx, gy)),
                               std::int32_t(std::size_t(j) * n_ + node(wx, wy))});
        }
      }
  }
  all_dirty_ = false;
  dirty_ = false;
  auto clear_dirty = [&] {
    for (int y : rebuilt) {
      std::fill_n(dirty_bits_.begin() + std::ptrdiff_t(y) * dirty_words_, dirty_words_, std::uint64_t(0));
      row_dirty_[std::size_t(y)] = 0, spans_dirty_[std::size_t(y)] = 0;
    }
  };
  if (everything) {
    clear_dirty();
    apply_boundaries(odd);
    return;
  }
  // Links outside the changed neighbourhoods, and those rebuilt as they were, were set at the end of the
  // last sweep; only the new or changed ones need setting (Row::new_links, new_moving), then the cheap edge
  // passes. The moving links take the bodies' velocities of the last sweep, as the links set at its end did.
  if (swept_bodies_.size() < bodies_.size()) swept_bodies_.resize(bodies_.size(), Body{});
  for (int y : rebuilt) bounce_new(y, odd);
  // Moving links of different rows write different slots and read none that a link writes: in parallel
  // (with the interpolated rule, each link computes its q).
  const auto rows_rebuilt = std::ptrdiff_t(rebuilt.size());
#pragma omp parallel for schedule(dynamic, 8) if (rows_rebuilt > 16)
  for (std::ptrdiff_t k = 0; k < rows_rebuilt; ++k) {
    moving_new(rebuilt[std::size_t(k)], odd);
  }
  // The edge links and pressure nodes of the rebuilt rows: the others are as the last step left them.
  apply_edges(odd, &rebuilt);
  clear_dirty();
}

template <class T>
void Lattice<T>::dirty_columns(int y, std::vector<std::array<int, 2>>& out) const {
  const std::uint64_t* w = dirty_bits_.data() + std::ptrdiff_t(y) * dirty_words_;
  // The first column from x on whose bit is `set` (dirty_words_ * 64 when none).
  auto next = [&](int x, bool set) {
    int k = x >> 6;
    if (k >= dirty_words_) return dirty_words_ * 64;
    std::uint64_t bits = (set ? w[k] : ~w[k]) & (~std::uint64_t(0) << (x & 63));
    while (bits == 0) {
      if (++k == dirty_words_) return dirty_words_ * 64;
      bits = set ? w[k] : ~w[k];
    }
    return k * 64 + __builtin_ctzll(bits);
  };
  out.clear();
  for (int x = next(0, true); x < nx_;) {
    const int end = std::min(next(x, false), nx_);
    out.push_back({x, end - 1});
    x = next(end, true);
  }
}

template <class T>
void Lattice<T>::rebuild_spans(int y) {
  Row& row = rows_[std::size_t(y)];
  // Sweep spans: runs of fluid nodes, where runs separated by a solid gap of at most merge_gap nodes are
  // joined across it. Skipping a gap shorter than a couple of cache lines saves almost no memory traffic,
  // while short spans cost the vector loop its efficiency (disks of 8 nodes in a packing leave fluid runs
  // of 3-6 nodes). Solid nodes swept this way only rewrite slots that no fluid node reads before the
  // boundary pass or a refill overwrites them (each slot is owned by one node per step), so they are
  // harmless; their values are never reported (see check_stability).
  constexpr int merge_gap = int(128 / sizeof(T));
  row.spans.clear();
  row.fluid = 0;
  int x = 0, open_end = -1;  // open_end: end (exclusive) of the last span of this row, -1 when none
  while (x < nx_) {
    while (x < nx_ && flags_[node(x, y)] != fluid_flag) ++x;
    const int begin = x;
    while (x < nx_ && flags_[node(x, y)] == fluid_flag) ++x;
    if (x == begin) break;
    row.fluid += std::uint32_t(x - begin);
    if (open_end >= 0 && begin - open_end <= merge_gap)
      row.spans.back().end = std::int32_t(node(x - 1, y) + 1);
    else
      row.spans.push_back({std::int32_t(node(begin, y)), std::int32_t(node(x - 1, y) + 1)});
    open_end = x;
  }
}

template <class T>
void Lattice<T>::rebuild_links(int y, const std::vector<std::array<int, 2>>* columns) {
  Row& row = rows_[std::size_t(y)];
  // Where does the link into fluid node (x, y) along c_i come from?  Periodic sides wrap first; a source
  // still outside the box belongs to a side: a pressure side where one is involved (its corners too), else
  // a wall side (the y side at a corner of two walls).
  auto wrap = [](int v, int n, bool periodic) { return periodic ? (v % n + n) % n : v; };
  const bool px = config_.sides[0].type == SideType::periodic;
  const bool py = config_.sides[2].type == SideType::periodic;
  auto outside_side = [&](int ox, int oy) -> int {
    const int sxi = ox < 0 ? 0 : (ox >= nx_ ? 1 : -1);
    const int syi = oy < 0 ? 2 : (oy >= ny_ ? 3 : -1);
    if (sxi >= 0 && config_.sides[std::size_t(sxi)].type == SideType::pressure) return sxi;
    if (syi >= 0 && config_.sides[std::size_t(syi)].type == SideType::pressure) return syi;
    return syi >= 0 ? syi : sxi;
  };
  // Links and pressure nodes of the fluid nodes in `columns`, in node order, into `out`: the row itself for
  // the whole row, else a scratch row kept per thread (a fresh one allocated its lists at every call,
  // thousands of times a step in a coupled run), merged into the row's lists below.
  thread_local Row fresh;
  const std::array<int, 2> whole_row[1] = {{0, nx_ - 1}};
  const std::span<const std::array<int, 2>> intervals =
      columns ? std::span<const std::array<int, 2>>(*columns) : std::span<const std::array<int, 2>>(whole_row);
  Row& out = columns ? fresh : row;
  out.links.clear();
  out.edges.clear();
  out.moving.clear();
  out.pressure.clear();
  out.dead_ends.clear();
  Row& row_out = out;
  for (const auto& [x0, x1] : intervals) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t nd = node(x, y);
      if (flags_[nd] != fluid_flag) continue;
      int pressure_side = -1;
      int blocked = 0;  // directions whose source is a solid or a wall
      for (int i = 1; i < 9; ++i) {
        const auto here = std::uint32_t(std::size_t(i) * n_ + nd);
        const auto there = std::uint32_t(std::size_t(opposite[i]) * n_ + std::size_t(std::ptrdiff_t(nd) - offset_[i]));
        const int ux = x - cx[i], uy = y - cy[i];
        if (ux >= 0 && ux < nx_ && uy >= 0 && uy < ny_) {
          const std::size_t src = node(ux, uy);
          if (flags_[src] != solid_flag) continue;
          ++blocked;
          if (!owner_.empty() && owner_[src] >= 0) {
            const int bxn = x + cx[i], byn = y + cy[i];
            const bool behind_fluid =
                bxn >= 0 && bxn < nx_ && byn >= 0 && byn < ny_ && flags_[node(bxn, byn)] == fluid_flag;
            row_out.moving.push_back({here, owner_[src], std::uint16_t(x), std::int8_t(i), behind_fluid});
          } else {
            row_out.links.push_back({here, there});
          }
          continue;
        }
        const int sxn = wrap(ux, nx_, px), syn = wrap(uy, ny_, py);
        if (sxn >= 0 && sxn < nx_ && syn >= 0 && syn < ny_) {  // periodic image
          if (flags_[node(sxn, syn)] == solid_flag) row_out.edges.push_back({here, there, T(0)}), ++blocked;
          continue;
        }
        const int side = outside_side(sxn, syn);
        const SideCondition& sc = config_.sides[std::size_t(side)];
        if (sc.type == SideType::pressure) {
          pressure_side = side;
        } else {
          const double cu = cx[i] * sc.wall_ux + cy[i] * sc.wall_uy;
          row_out.edges.push_back({here, there, T(6.0 * d2q9::w[i] * cu)});
          ++blocked;
        }
      }
      if (pressure_side >= 0) row_out.pressure.push_back({std::int32_t(nd), std::int8_t(pressure_side)});
      if (blocked >= 7) row_out.dead_ends.push_back(std::int32_t(nd));
    }
  }
  row.new_links.clear();
  row.new_moving.clear();
  if (!columns) return;  // the whole row: every link is set afterwards (apply_boundaries)
  auto link_node = [this](const auto& e) { return this->link_node(e); };
  merge_rebuilt(row.links, fresh.links, y, *columns, link_node, &row.new_links);
  merge_rebuilt(row.edges, fresh.edges, y, *columns, link_node, nullptr);
  merge_rebuilt(row.moving, fresh.moving, y, *columns, link_node, &row.new_moving);
  merge_rebuilt(row.pressure, fresh.pressure, y, *columns, [](const PressureNode& p) { return std::size_t(p.node); },
                nullptr);
  merge_rebuilt(row.dead_ends, fresh.dead_ends, y, *columns, [](std::int32_t nd) { return std::size_t(nd); }, nullptr);
}

namespace {
// The same link in the same state: what the last sweep set it for holds (see merge_rebuilt).
template <class L>
bool same_link(const L& a, const L& b) {
  if constexpr (requires { a.body; })
    return a.here == b.here && a.body == b.body && a.behind_fluid == b.behind_fluid;
  else
    return a.here == b.here && a.there == b.there;
}
}  // namespace

template <class T>
template <class E, class NodeOf>
void Lattice<T>::merge_rebuilt(std::vector<E>& list, const std::vector<E>& fresh, int y,
                               const std::vector<std::array<int, 2>>& columns, NodeOf node_of,
                               std::vector<std::uint32_t>* added) const {
  // Per interval of columns: the entries it replaces in `list` [0, 1) and its own in `fresh` [2, 3), found
  // by bisection (both lists are in node order).
  thread_local std::vector<std::array<std::size_t, 4>> parts;
  parts.clear();
  bool same_sizes = true;
  std::size_t kept = 0, taken = 0;
  for (const auto& [x0, x1] : columns) {
    const std::size_t first = node(x0, y), last = node(x1, y);
    auto at = [&](const std::vector<E>& v, std::size_t from, auto in_front) {
      return std::size_t(std::partition_point(v.begin() + std::ptrdiff_t(from), v.end(), in_front) - v.begin());
    };
    const std::size_t r0 = at(list, kept, [&](const E& e) { return node_of(e) < first; });
    const std::size_t r1 = at(list, r0, [&](const E& e) { return node_of(e) <= last; });
    const std::size_t f1 = at(fresh, taken, [&](const E& e) { return node_of(e) <= last; });
    parts.push_back({r0, r1, taken, f1});
    same_sizes = same_sizes && r1 - r0 == f1 - taken;
    kept = r1, taken = f1;
  }
  // A link rebuilt as it was keeps the value the last sweep set; only the others are new. (A node's links
  // are in direction order, so `here` orders them within the node.)
  if constexpr (requires(const E& e) { e.here; }) {
    if (added) {
      std::ptrdiff_t shift = 0;  // where the merged list puts this interval's entries, against the old one
      for (const auto& [r0, r1, f0, f1] : parts) {
        std::size_t was = r0;
        for (std::size_t k = f0; k < f1; ++k) {
          const E& e = fresh[k];
          while (was < r1 && (node_of(list[was]) < node_of(e) ||
                              (node_of(list[was]) == node_of(e) && list[was].here < e.here)))
            ++was;
          if (was == r1 || !same_link(list[was], e))
            added->push_back(std::uint32_t(std::ptrdiff_t(r0 + (k - f0)) + shift));
        }
        shift += std::ptrdiff_t(f1 - f0) - std::ptrdiff_t(r1 - r0);
      }
    }
  }
  if (same_sizes) {  // in place: the common case of a grain that moved by a fraction of a node
    for (const auto& [r0, r1, f0, f1] : parts)
      std::copy(fresh.begin() + std::ptrdiff_t(f0), fresh.begin() + std::ptrdiff_t(f1),
                list.begin() + std::ptrdiff_t(r0));
    return;
  }
  thread_local std::vector<E> merged;  // swapped with `list`: the two buffers are reused row after row
  merged.clear();
  const std::size_t need = list.size() + fresh.size();
  if (merged.capacity() < need) merged.reserve(need + need / 2);
  std::size_t from = 0;
  for (const auto& [r0, r1, f0, f1] : parts) {
    merged.insert(merged.end(), list.begin() + std::ptrdiff_t(from), list.begin() + std::ptrdiff_t(r0));
    merged.insert(merged.end(), fresh.begin() + std::ptrdiff_t(f0), fresh.begin() + std::ptrdiff_t(f1));
    from = r1;
  }
  merged.insert(merged.end(), list.begin() + std::ptrdiff_t(from), list.end());
  list.swap(merged);
}

template <class T>
std::vector<std::array<int, 2>> Lattice<T>::dead_ends() const {
  std::vector<std::array<int, 2>> out;
  for (const Row& r : rows_)
    for (std::int32_t nd : r.dead_ends) out.push_back({int(nd % sx_) - 1, int(nd / sx_) - 1});
  return out;
}

template <class T>
void Lattice<T>::mark_rows(int x, int y) {
  // A node's change alters its own row's spans and the links of the nodes around it (x - 1 .. x + 1 in
  // rows y - 1 .. y + 1, periodic wrap included: a node on a periodic x side marks whole rows).
  const bool whole = config_.sides[0].type == SideType::periodic && (x == 0 || x == nx_ - 1);
  const int lo = whole ? 0 : std::max(0, x - 1), hi = whole ? nx_ - 1 : std::min(nx_ - 1, x + 1);
  for (int d = -1; d <= 1; ++d) {
    int r = y + d;
    if (config_.sides[2].type == SideType::periodic) r = (r % ny_ + ny_) % ny_;
    if (r < 0 || r >= ny_) continue;
    std::uint64_t* w = dirty_bits_.data() + std::ptrdiff_t(r) * dirty_words_;
    for (int c = lo; c <= hi; ++c) w[c >> 6] |= std::uint64_t(1) << (c & 63);
    row_dirty_[std::size_t(r)] = 1;
  }
}

// Half-way bounce-back: the incoming f_i at node x is the f_opp(i)* that x sent towards the wall in the
// previous step (plus the moving-wall term). After an even sweep it sits in `here` = slot(i, x) and the
// odd sweep reads `there` = slot(opp(i), x - c_i); after an odd sweep it sits in `there` and the even
// sweep reads `here`.
template <class T>
void Lattice<T>::bounce_rows(int y0, int y1, bool next_odd) {
  T* f = f_.get();
  for (int y = y0; y < y1; ++y) {
    const std::vector<Link>& links = rows_[std::size_t(y)].links;
    const Link* l = links.data();
    const std::size_t e = links.size();
    // No link reads a slot another writes (a link writes a slot of a fluid node's own direction and reads one
    // of a solid node's, or the reverse), so the copies may run in any order: GCC gathers and scatters them
    // (AVX-512). Measured with bench_lbm's packing at 1 thread: float 322 -> 388 MFLUPS, double 217 -> 227;
    // at 2 threads within 1 %.
    if (next_odd) {
#pragma GCC ivdep
      for (std::size_t k = 0; k < e; ++k) f[l[k].there] = f[l[k].here];
    } else {
#pragma GCC ivdep
      for (std::size_t k = 0; k < e; ++k) f[l[k].here] = f[l[k].there];
    }
  }
}

template <class T>
void Lattice<T>::apply_edges(bool odd, const std::vector<int>* only_rows) {
  T* f = f_.get();
  // Periodic images first: an edge link or a Zou-He node may read or write a ghost slot.
  if (odd)
    for (const PeriodicPair& p : periodic_) f[p.ghost_slot] = f[p.interior_slot];
  auto edges_of = [&](const Row& row) {
    for (const EdgeLink& b : row.edges) {
      if (odd)
        f[b.there] = f[b.here] + b.wall_term;
      else
        f[b.here] = f[b.there] + b.wall_term;
    }
  };
  if (only_rows)
    for (int y : *only_rows) edges_of(rows_[std::size_t(y)]);
  else
    for (const Row& row : rows_) edges_of(row);
  apply_pressure(odd, only_rows);
}

template <class T>
void Lattice<T>::apply_pressure(bool odd, const std::vector<int>* only_rows) {
  if (only_rows) {
    for (int y : *only_rows)
      for (const PressureNode& p : rows_[std::size_t(y)].pressure) zou_he(p, odd);
    return;
  }
  for (const Row& row : rows_)
    for (const PressureNode& p : row.pressure) zou_he(p, odd);
}

template <class T>
void Lattice<T>::moving_row(int y, bool next_odd, ThreadLoads& sums, const std::vector<Body>& bodies) {
  if (config_.interpolated_bounce_back)
    next_odd ? moving_row_links<true, true>(y, sums, bodies) : moving_row_links<false, true>(y, sums, bodies);
  else
    next_odd ? moving_row_links<true, false>(y, sums, bodies) : moving_row_links<false, false>(y, sums, bodies);
}

template <class T>
template <bool NextOdd, bool Interpolated>
void Lattice<T>::moving_row_links(int y, ThreadLoads& sums, const std::vector<Body>& bodies) {
  const int block = y / load_block_rows;
  BlockLoadSum* sum = &sums.held;
  if (block != sums.held_block) {
    if (block != sums.rolling_block) {
      if (sums.rolling_block >= 0) sums.rolling.emit(block_partials_[std::size_t(sums.rolling_block)]);
      sums.rolling_block = block;
    }
    sum = &sums.rolling;
  }
  const BlockPart part = block_part(y, ny_);
  // The links of a row are in node order, so the links into one body come in runs: a run's load is summed
  // in registers and added to the block's sums once. (Adding every link to the sum in memory chained each
  // link on the round trip of the one before.) The run's sums are three scalars whose address is never
  // taken: a BodyLoad handed to add() by reference was kept on the stack and stored at every link.
  const auto nbodies = std::int32_t(bodies.size());
  // The body is copied: through a reference, every store into f (which may alias it as far as the compiler
  // knows) reloaded it.
  std::int32_t body = -1;
  Body b = resting_body;
  double run_fx = 0.0, run_fy = 0.0, run_torque = 0.0;
  auto flush = [&] {
    if (body >= 0 && body < nbodies) sum->add(part, body, BodyLoad{run_fx, run_fy, run_torque});
  };
  T* f = f_.get();
  for (const MovingLink& l : rows_[std::size_t(y)].moving) {
    if (l.body != body) {
      flush();
      body = l.body, run_fx = run_fy = run_torque = 0.0;
      b = body < nbodies ? bodies[std::size_t(body)] : resting_body;
    }
    const BodyLoad load = moving_link<NextOdd, Interpolated>(f, l, y, b);
    run_fx += load.fx, run_fy += load.fy, run_torque += load.torque;
  }
  flush();
}

template <class T>
void Lattice<T>::emit_loads(ThreadLoads& sums) {
  if (sums.held_block >= 0) sums.held.emit(block_partials_[std::size_t(sums.held_block)]);
  if (sums.rolling_block >= 0) sums.rolling.emit(block_partials_[std::size_t(sums.rolling_block)]);
  sums.held_block = sums.rolling_block = -1;
}

template <class T>
void Lattice<T>::sum_block_partials() {
  loads_.assign(bodies_.size(), BodyLoad{});
  for (std::vector<BodyPartial>& partials : block_partials_) {
    for (const BodyPartial& p : partials) loads_[std::size_t(p.body)] += p.load;
    partials.clear();
  }
}

template <class T>
void Lattice<T>::bounce_new(int y, bool next_odd) {
  T* f = f_.get();
  const Row& row = rows_[std::size_t(y)];
  for (std::uint32_t k : row.new_links) {
    const Link& l = row.links[k];
    if (next_odd) f[l.there] = f[l.here];
    else f[l.here] = f[l.there];
  }
}

template <class T>
void Lattice<T>::moving_new(int y, bool next_odd) {
  const Row& row = rows_[std::size_t(y)];
  const auto nbodies = std::int32_t(swept_bodies_.size());
  T* f = f_.get();
  for (std::uint32_t k : row.new_moving) {  // its load was counted in the sweep already
    const MovingLink& l = row.moving[k];
    const Body& b = l.body < nbodies ? swept_bodies_[std::size_t(l.body)] : resting_body;
    if (config_.interpolated_bounce_back)
      next_odd ? moving_link<true, true>(f, l, y, b) : moving_link<false, true>(f, l, y, b);
    else
      next_odd ? moving_link<true, false>(f, l, y, b) : moving_link<false, false>(f, l, y, b);
  }
}

// Inlined by force: since the loads went into the block sums (body_loads.hpp), GCC 12 called it out of line
// from moving_row, and the moving links took 60 % longer (perf, the paper dropout's collapse at 2 threads).
template <class T>
template <bool NextOdd, bool Interpolated>
[[gnu::always_inline]] inline BodyLoad Lattice<T>::moving_link(T* f, const MovingLink& l, int y, const Body& b) {
  const int i = l.dir;
  const auto k = std::size_t(i);
  // The midpoint x - c_i / 2 from the body centre, and the surface velocity there.
  const double rx = double(l.x) - 0.5 * cx_real[k] - b.x, ry = double(y) - 0.5 * cy_real[k] - b.y;
  const double wx = b.ux - b.omega * ry, wy = b.uy + b.omega * rx;
  const double term = wall_cx[k] * wx + wall_cy[k] * wy;  // 6 w_i (c_i . u_w)
  const std::uint32_t there = there_of(l);
  const std::uint32_t from = NextOdd ? l.here : there, to = NextOdd ? there : l.here;
  const double sent = double(f[from]);  // f_o* - w_o, shifted (w_o = w_i)
  // Shifted populations (f - w) interpolate as the populations do: the weights of a rule sum to 1.
  double returned = sent + term;
  if (Interpolated && b.radius > 0.0) {
    const double q = wall_fraction(l, y, b);
    // After a sweep of parity p = !NextOdd, f_j*(y) is in slot(j, y + c_j) (p odd) or slot(opp(j), y):
    // f_o*(x + c_i) and f_i*(x) are the two slots of direction i and o at x and x + c_i.
    const std::size_t x_node = std::size_t(l.here) - std::size_t(i) * n_;
    const std::size_t at_x = std::size_t(opposite[i]) * n_ + x_node;
    const std::size_t ahead = std::size_t(i) * n_ + std::size_t(std::ptrdiff_t(x_node) + offset_[i]);
    const std::size_t f_o_behind = NextOdd ? ahead : at_x, f_i_here = NextOdd ? at_x : ahead;
    if (q < 0.5 && l.behind_fluid)
      returned = 2.0 * q * sent + (1.0 - 2.0 * q) * double(f[f_o_behind]) + term;
    else if (q >= 0.5)
      returned = (sent + term) / (2.0 * q) + (1.0 - 0.5 / q) * double(f[f_i_here]);
  }
  f[to] = T(returned);
  // F = (c_o - u_w) f_o* - (c_i - u_w) f_i with c_o = -c_i: -c_i (f_o* + f_i) + u_w (f_i - f_o*), where
  // f_o* + f_i = sent + returned + 2 w_i and f_i - f_o* = returned - sent (unshifted).
  const double sum = sent + returned + 2.0 * d2q9::w[i], difference = returned - sent;
  const double fx = -cx_real[k] * sum + wx * difference, fy = -cy_real[k] * sum + wy * difference;
  return {fx, fy, rx * fy - ry * fx};
}

template <class T>
double Lattice<T>::wall_fraction(const MovingLink& l, int y, const Body& b) const {
  // The link runs from the fluid node x along c_o = -c_i to the solid node. The first t in [0, 1] with
  // |x - t c_i - X| = R: a t^2 - 2 (d . c_i) t + |d|^2 - R^2 = 0, d = x - X.
  const int i = l.dir;
  const double dx = double(l.x) - b.x, dy = double(y) - b.y;
  const bool diagonal = cx[i] != 0 && cy[i] != 0;
  const double a = diagonal ? 2.0 : 1.0, inv_a = diagonal ? 0.5 : 1.0, half_b = -(dx * cx[i] + dy * cy[i]);
  const double c = dx * dx + dy * dy - b.radius * b.radius;
  if (c <= 0.0) return 0.0;  // x inside the disk: the mask is one step behind the body
  const double disc = half_b * half_b - a * c;
  if (disc < 0.0) return 0.5;  // the line misses the disk (a pocket joined to the grain): half-way
  const double t = (-half_b - std::sqrt(disc)) * inv_a;
  return t >= 0.0 && t <= 1.0 ? t : 0.5;
}

template <class T>
void Lattice<T>::apply_moving_links(bool odd) {
  // One pass over the rows in order, with the sums of the sweep (body_loads.hpp): the same loads.
  block_partials_.resize(std::size_t(load_blocks(ny_)));
  thread_loads_.resize(std::max<std::size_t>(thread_loads_.size(), 1));
  ThreadLoads& sums = thread_loads_[0];
  sums.held.resize(bodies_.size()), sums.rolling.resize(bodies_.size());
  for (int y = 0; y < ny_; ++y) moving_row(y, odd, sums, bodies_);
  emit_loads(sums);
  sum_block_partials();
  swept_bodies_ = bodies_;
}

template <class T>
void Lattice<T>::apply_boundaries(bool odd) {
  bounce_rows(0, ny_, odd);
  if (moving_count_ > 0) apply_moving_links(odd);
  apply_edges(odd);
}

template <class T>
void Lattice<T>::partition_rows(int threads) {
  if (row_work_.empty()) {
    // Modelled work of a row: the nodes its spans sweep, plus the bounce-back links it fixes (each moves
    // one value between two scattered slots: counted as half a node update); a moving link also computes
    // the surface velocity and its load, the interpolated rule adds q (a square root) and two more reads:
    // counted as 1 and 3 node updates. Estimates: the measured sweep times correct them (rebalance).
    row_work_.assign(std::size_t(ny_) + 1, 0.0);
    for (int y = 0; y < ny_; ++y) {
      const Row& row = rows_[std::size_t(y)];
      double w = 8.0;  // per-row overhead
      for (const Span& sp : row.spans) w += double(sp.end - sp.begin);
      w += 0.5 * double(row.links.size());
      w += (config_.interpolated_bounce_back ? 3.0 : 1.0) * double(row.moving.size());
      row_work_[std::size_t(y) + 1] = row_work_[std::size_t(y)] + w;
    }
  }
  if (int(shares_.size()) != threads) shares_.assign(std::size_t(threads), 1.0 / threads);
  // Thread t starts at the block boundary nearest to where the shares of threads 0 .. t-1 end.
  const int blocks = load_blocks(ny_);
  auto boundary_work = [&](int k) { return row_work_[std::size_t(std::min(ny_, k * load_block_rows))]; };
  block_begin_.assign(std::size_t(threads) + 1, ny_);
  block_begin_[0] = 0;
  double before = 0.0;
  int k = 0;
  for (int t = 1; t < threads; ++t) {
    before += shares_[std::size_t(t - 1)];
    const double target = before * row_work_[std::size_t(ny_)];
    while (k < blocks && boundary_work(k + 1) < target) ++k;
    if (k < blocks && boundary_work(k + 1) - target < target - boundary_work(k)) ++k;
    block_begin_[std::size_t(t)] = std::min(ny_, k * load_block_rows);
  }
}

template <class T>
void Lattice<T>::rebalance() {
  // A thread that took longer per unit of modelled work gets less of it: shares towards the measured
  // speeds, a tenth of the way each sweep and by at most a fifth of a share (one slow sweep, a thread
  // that the host stole, moves the boundary little). The shares change only where rows are swept, never
  // a result (body_loads.hpp).
  const std::size_t threads = shares_.size();
  if (threads < 2 || thread_busy_.size() != threads) return;
  std::vector<double> speed(threads);
  double total = 0.0;
  for (std::size_t t = 0; t < threads; ++t) {
    const double work = row_work_[std::size_t(block_begin_[t + 1])] - row_work_[std::size_t(block_begin_[t])];
    if (work <= 0.0 || thread_busy_[t] <= 0.0) return;
    speed[t] = work / thread_busy_[t];
    total += speed[t];
  }
  double sum = 0.0;
  for (std::size_t t = 0; t < threads; ++t) {
    const double wanted = std::clamp(speed[t] / total, 0.8 * shares_[t], 1.25 * shares_[t]);
    shares_[t] += 0.1 * (wanted - shares_[t]);
    sum += shares_[t];
  }
  for (double& s : shares_) s /= sum;
}

template <class T>
void Lattice<T>::copy_back_periodic() {
  T* f = f_.get();
  for (const PeriodicPair& p : periodic_) f[p.interior_slot] = f[p.ghost_slot];
}

template <class T>
void Lattice<T>::zou_he(const PressureNode& p, bool odd) {
  // Zou & He 1997 with inward normal n and tangent t, tangential velocity 0, density rho held:
  //   u_n = 1 - (sum_{c.n=0} f + 2 sum_{c.n<0} f) / rho
  //   f_i = f_opp(i) + 2/3 rho u_n                                   (c_i = n)
  //   f_i = f_opp(i) - 1/2 (c_i.t)(f_t - f_-t) + 1/6 rho u_n         (diagonal c_i, c_i.n = 1)
  // The differences are the same for shifted populations g = f - w (w_i = w_opp(i)); rho = 1 + sum g.
  T* f = f_.get();
  const int side = p.side;
  const int nxs = normal_x[side], nys = normal_y[side];
  const int tx = -nys, ty = nxs;  // tangent: n rotated by +90 degrees
  std::size_t slot[9];
  double g[9];
  for (int i = 0; i < 9; ++i) {
    slot[i] = incoming_slot(std::size_t(p.node), i, odd);
    g[i] = double(f[slot[i]]);
  }
  const double rho = config_.sides[std::size_t(side)].density;
  double known = 0.0;
  int dir_n = 0, dir_t = 0, dir_mt = 0;
  for (int i = 0; i < 9; ++i) {
    const int cn = cx[i] * nxs + cy[i] * nys;
    const double fi = g[i] + d2q9::w[i];
    if (cn == 0) known += fi;
    if (cn < 0) known += 2.0 * fi;
    if (cn == 1 && cx[i] * tx + cy[i] * ty == 0) dir_n = i;
    if (cx[i] == tx && cy[i] == ty) dir_t = i;
    if (cx[i] == -tx && cy[i] == -ty) dir_mt = i;
  }
  const double rho_un = rho - known;  // rho u_n
  const double dt = g[dir_t] - g[dir_mt];
  for (int i = 1; i < 9; ++i) {
    const int cn = cx[i] * nxs + cy[i] * nys;
    if (cn != 1) continue;
    const int ct = cx[i] * tx + cy[i] * ty;
    double gi = g[opposite[i]];
    gi += (i == dir_n) ? (2.0 / 3.0) * rho_un : (-0.5 * ct * dt + rho_un / 6.0);
    f[slot[i]] = T(gi);
  }
}

template <class T>
template <bool Odd, bool Force, bool Les>
bool Lattice<T>::sweep() {
  T* __restrict f = f_.get();
  const std::ptrdiff_t n = std::ptrdiff_t(n_);
  std::ptrdiff_t off[9];
  for (int i = 0; i < 9; ++i) off[i] = offset_[i];
  const TrtRates<T> r = rates_;
  const T fx = T(config_.force_x), fy = T(config_.force_y);
  const T u2_max = T(config_.max_lattice_velocity * config_.max_lattice_velocity);
  const Row* rows = rows_.data();
  const int threads = omp_get_max_threads();
  partition_rows(threads);
  const int* block = block_begin_.data();
  thread_busy_.assign(std::size_t(threads), 0.0);
  const bool moving = moving_count_ > 0;
  thread_loads_.resize(std::size_t(threads));
  if (moving) {
    for (ThreadLoads& sums : thread_loads_) sums.held.resize(bodies_.size()), sums.rolling.resize(bodies_.size());
    block_partials_.resize(std::size_t(load_blocks(ny_)));
  }
  T bad = 0;
  // Each thread sweeps a block of rows and, one row behind, fixes the bounce-back links of the rows whose
  // neighbours it has swept (a link writes slots of its solid neighbour, which a merged span may sweep).
  // The first and last row of each block wait for the neighbouring blocks (barrier).
#pragma omp parallel num_threads(threads) reduction(+ : bad)
  {
    const int t = omp_get_thread_num();
    const int y0 = block[t], y1 = block[t + 1];
    ThreadLoads& sums = thread_loads_[std::size_t(t)];
    sums.held_block = y1 > y0 ? y0 / load_block_rows : -1;
    const double started = omp_get_wtime();
    for (int y = y0; y < y1; ++y) {
      for (const Span& span : rows[y].spans) {
        const std::ptrdiff_t b = span.begin, e = span.end;
#pragma GCC ivdep
        for (std::ptrdiff_t nd = b; nd < e; ++nd) {
          T g[9];
          if constexpr (Odd) {
            g[0] = f[nd];
            g[1] = f[3 * n + nd - off[1]];
            g[2] = f[4 * n + nd - off[2]];
            g[3] = f[1 * n + nd - off[3]];
            g[4] = f[2 * n + nd - off[4]];
            g[5] = f[7 * n + nd - off[5]];
            g[6] = f[8 * n + nd - off[6]];
            g[7] = f[5 * n + nd - off[7]];
            g[8] = f[6 * n + nd - off[8]];
          } else {
            for (int i = 0; i < 9; ++i) g[i] = f[i * n + nd];
          }
          T ux, uy;
          const T rho = collide_trt<T, Force, Les>(g, r, fx, fy, ux, uy);
          // Counted in T with selects (a short-circuit &&, a bool or an integer counter stops GCC's
          // vectorisation); NaN fails both comparisons. A float count saturates at 2^24 but never returns to 0.
          bad += (rho > T(0) ? T(0) : T(1)) + (ux * ux + uy * uy < u2_max ? T(0) : T(1));
          if constexpr (Odd) {
            f[nd] = g[0];
            for (int i = 1; i < 9; ++i) f[i * n + nd + off[i]] = g[i];
          } else {
            f[nd] = g[0];
            f[3 * n + nd] = g[1];
            f[4 * n + nd] = g[2];
            f[1 * n + nd] = g[3];
            f[2 * n + nd] = g[4];
            f[7 * n + nd] = g[5];
            f[8 * n + nd] = g[6];
            f[5 * n + nd] = g[7];
            f[6 * n + nd] = g[8];
          }
        }
      }
      if (y >= y0 + 2) {
        bounce_rows(y - 1, y, !Odd);
        if (moving) moving_row(y - 1, !Odd, sums, bodies_);
      }
    }
    thread_busy_[std::size_t(t)] = omp_get_wtime() - started;
#pragma omp barrier
    auto fix_row = [&](int yr) {
      bounce_rows(yr, yr + 1, !Odd);
      if (moving) moving_row(yr, !Odd, sums, bodies_);
    };
    if (y1 > y0) fix_row(y0);
    if (y1 - 1 > y0) fix_row(y1 - 1);
    if (moving) emit_loads(sums);
  }
  rebalance();
  if (moving) {  // the same sums whichever thread swept which rows (body_loads.hpp)
    swept_bodies_ = bodies_;
    sum_block_partials();
  }
  return bad > T(0);
}

template <class T>
void Lattice<T>::step() {
  update_topology();
  const bool odd = next_odd();
  if (pressure_changed_) apply_pressure(odd), pressure_changed_ = false;  // the new density acts from this sweep on
  const bool force = config_.force_x != 0.0 || config_.force_y != 0.0;
  bool bad;
  if (config_.smagorinsky > 0.0) {
    if (odd)
      bad = force ? sweep<true, true, true>() : sweep<true, false, true>();
    else
      bad = force ? sweep<false, true, true>() : sweep<false, false, true>();
  } else if (odd) {
    bad = force ? sweep<true, true, false>() : sweep<true, false, false>();
  } else {
    bad = force ? sweep<false, true, false>() : sweep<false, false, false>();
  }
  if (odd) copy_back_periodic();
  if (bad) {
    check_stability();         // throws for a fluid node; else it cleared the slots of swept solid nodes
    bounce_rows(0, ny_, !odd);  // and the inner links are set again
    if (moving_count_ > 0) apply_moving_links(!odd);
  }
  ++steps_;
  apply_edges(next_odd());
  if (!pending_.empty()) {  // the mapping's momentum of this step joins the link exchange
    loads_.resize(std::max(loads_.size(), pending_.size()));
    for (std::size_t b = 0; b < pending_.size(); ++b) {
      loads_[b].fx += pending_[b].fx, loads_[b].fy += pending_[b].fy, loads_[b].torque += pending_[b].torque;
    }
    pending_.clear();
  }
}

template <class T>
void Lattice<T>::check_stability() {
  // The sweep flagged a node. Find the first fluid node whose post-collision moments are bad (moments are
  // conserved by the collision, so they are the ones the sweep tested) and throw. A flag raised only by a
  // solid node swept inside a merged span is not an instability of the fluid: the solid-owned slots are
  // reset to rest and the run goes on.
  const bool odd = next_odd();  // the parity of the sweep just done (steps_ is not yet incremented)
  const double u_max = config_.max_lattice_velocity;
  auto post_slot = [&](std::size_t nd, int i) {
    // Where the sweep wrote f_i*: slot(opp(i), x) after an even sweep, slot(i, x + c_i) after an odd one.
    return odd ? std::size_t(i) * n_ + std::size_t(std::ptrdiff_t(nd) + offset_[i])
               : std::size_t(opposite[i]) * n_ + nd;
  };
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x) {
      const std::size_t nd = node(x, y);
      if (flags_[nd] != fluid_flag) continue;
      double rho = 1.0, jx = 0.0, jy = 0.0;
      for (int i = 0; i < 9; ++i) {
        const double g = double(f_[post_slot(nd, i)]);
        rho += g;
        jx += cx[i] * g;
        jy += cy[i] * g;
      }
      const double ux = (jx + 0.5 * config_.force_x) / rho, uy = (jy + 0.5 * config_.force_y) / rho;
      const double speed = std::sqrt(ux * ux + uy * uy);
      if (rho > 0.0 && speed < u_max) continue;
      std::ostringstream what;
      what.precision(6);
      LatticeSpeedExcess excess;
      if (!std::isfinite(rho) || !std::isfinite(speed)) {
        what << "the fluid state became NaN or infinite";
      } else if (!(rho > 0.0)) {
        what << "the fluid density became non-positive (rho = " << rho << ")";
      } else {
        what << "the lattice velocity |u| = " << speed << " exceeded the hard limit " << u_max;
        excess = {speed, u_max};
      }
      throw InstabilityError(
          steps_, "lattice node (" + std::to_string(x) + ", " + std::to_string(y) + ")", what.str(),
          std::string("raise the lattice speed (smaller u = U/c), raise tau (viscosity or resolution), ") +
              (config_.smagorinsky > 0.0 ? ""
                                         : "add a subgrid viscosity for jets the grid does not resolve "
                                           "(lattice.smagorinsky = 0.1), ") +
              "use the magic parameter 1/4, or lower the driving pressure or force",
          excess);
    }
  for (std::size_t nd = 0; nd < flags_.size(); ++nd)
    if (flags_[nd] == solid_flag)
      for (int i = 0; i < 9; ++i) f_[post_slot(nd, i)] = T(0);
}

template <class T>
Moments Lattice<T>::moments(int x, int y) const {
  const std::size_t nd = node(x, y);
  if (flags_[nd] != fluid_flag) return {1.0, 0.0, 0.0};
  const bool odd = next_odd();
  double rho = 1.0, jx = 0.0, jy = 0.0;
  for (int i = 0; i < 9; ++i) {
    const double g = double(f_[incoming_slot(nd, i, odd)]);
    rho += g;
    jx += cx[i] * g;
    jy += cy[i] * g;
  }
  return {rho, (jx + 0.5 * config_.force_x) / rho, (jy + 0.5 * config_.force_y) / rho};
}

template <class T>
double Lattice<T>::population(int x, int y, int i) const {
  return double(f_[incoming_slot(node(x, y), i, next_odd())]) + d2q9::w[i];
}

template <class T>
void Lattice<T>::set_population(int x, int y, int i, double value) {
  f_[incoming_slot(node(x, y), i, next_odd())] = T(value - d2q9::w[i]);
}

template <class T>
double Lattice<T>::total_mass() const {
  double m = 0.0;
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x)
      if (!is_solid(x, y)) m += moments(x, y).rho;
  return m;
}

template <class T>
std::array<double, 2> Lattice<T>::total_momentum() const {
  const bool odd = next_odd();
  std::array<double, 2> j{0.0, 0.0};
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x) {
      const std::size_t nd = node(x, y);
      if (flags_[nd] != fluid_flag) continue;
      for (int i = 0; i < 9; ++i) {
        const double g = double(f_[incoming_slot(nd, i, odd)]);
        j[0] += cx[i] * g;
        j[1] += cy[i] * g;
      }
    }
  return j;
}

template class Lattice<float>;
template class Lattice<double>;

}  // namespace suffosion::lbm
