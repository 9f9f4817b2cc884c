// Threading: the rows split into blocks of equal work, corrected by each thread's measured sweep time.
// Part of lattice.cpp, included there: one translation unit, so that the sweep inlines its row helpers
// as before the split (the object code is the same). Not a header: include it nowhere else.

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
