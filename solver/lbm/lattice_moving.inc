// The moving bodies: their links, bounced with the wall velocity (half-way or Bouzidi), and their loads.
// Part of lattice.cpp, included there: one translation unit, so that the sweep inlines its row helpers
// as before the split (the object code is the same). Not a header: include it nowhere else.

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
