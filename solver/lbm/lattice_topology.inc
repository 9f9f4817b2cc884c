// The topology: spans of fluid nodes per row and the bounce-back links, rebuilt for the rows that changed.
// Part of lattice.cpp, included there: one translation unit, so that the sweep inlines its row helpers
// as before the split (the object code is the same). Not a header: include it nowhere else.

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
