// The boundaries: static bounce-back, the domain's edges and its pressure sides, applied per row.
// Part of lattice.cpp, included there: one translation unit, so that the sweep inlines its row helpers
// as before the split (the object code is the same). Not a header: include it nowhere else.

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
void Lattice<T>::apply_boundaries(bool odd) {
  bounce_rows(0, ny_, odd);
  if (moving_count_ > 0) apply_moving_links(odd);
  apply_edges(odd);
}
