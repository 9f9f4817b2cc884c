// The fused sweep and the step: collide and stream in place, the periodic copies, Zou-He, the
// stability check, and the observables.
// Part of lattice.cpp, included there: one translation unit, so that the sweep inlines its row helpers
// as before the split (the object code is the same). Not a header: include it nowhere else.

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
