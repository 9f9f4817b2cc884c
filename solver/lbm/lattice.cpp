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

// The lattice's concerns, in one translation unit (see each part's head):
#include "solver/lbm/lattice_mask.inc"
#include "solver/lbm/lattice_topology.inc"
#include "solver/lbm/lattice_boundaries.inc"
#include "solver/lbm/lattice_moving.inc"
#include "solver/lbm/lattice_threading.inc"
#include "solver/lbm/lattice_sweep.inc"

template class Lattice<float>;
template class Lattice<double>;

}  // namespace suffosion::lbm
