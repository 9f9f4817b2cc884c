// The solid mask, the nodes a grain owns, its mapping momentum, and the refill of uncovered nodes.
// Part of lattice.cpp, included there: one translation unit, so that the sweep inlines its row helpers
// as before the split (the object code is the same). Not a header: include it nowhere else.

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
