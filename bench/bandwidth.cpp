#include "bench/bandwidth.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "solver/core/timer.hpp"

namespace suffosion::bench {

Bandwidth measure_bandwidth(int threads, double megabytes, int repeats) {
  const auto n = std::size_t(megabytes * 1024 * 1024 / sizeof(double));
  std::unique_ptr<double[]> a(new double[n]), b(new double[n]), c(new double[n]);
  double* __restrict pa = a.get();
  double* __restrict pb = b.get();
  double* __restrict pc = c.get();
  const auto count = std::ptrdiff_t(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) pa[i] = 1.0, pb[i] = 2.0, pc[i] = 0.5;  // first touch
  Bandwidth best;
  for (int r = 0; r < repeats; ++r) {
    Stopwatch t;
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) pa[i] = pb[i] + 0.5 * pc[i];
    best.triad_gb_s = std::max(best.triad_gb_s, 3.0 * double(n) * sizeof(double) / t.seconds() / 1e9);
    t.restart();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) pa[i] = 0.999 * pa[i];
    best.in_place_gb_s = std::max(best.in_place_gb_s, 2.0 * double(n) * sizeof(double) / t.seconds() / 1e9);
  }
  volatile double sink = pa[n / 2];  // keep the results alive
  (void)sink;
  return best;
}

Latency measure_latency(int threads, double megabytes) {
  constexpr std::size_t line = 64 / sizeof(std::uint64_t);  // 8 words a cache line; word 0 holds the next line
  const auto lines = std::size_t(megabytes * 1024 * 1024 / 64);
  // One cycle through every line in a random order (Sattolo's shuffle), per chain.
  auto chain = [&](std::uint64_t seed) {
    std::vector<std::uint64_t> next(lines);
    std::iota(next.begin(), next.end(), std::uint64_t(0));
    std::mt19937_64 rng(seed);
    for (std::size_t k = lines - 1; k > 0; --k)
      std::swap(next[k], next[std::uniform_int_distribution<std::size_t>(0, k - 1)(rng)]);
    std::unique_ptr<std::uint64_t[]> mem(new std::uint64_t[lines * line]());
    for (std::size_t k = 0; k < lines; ++k) mem[k * line] = next[k] * line;
    return mem;
  };
  const std::size_t loads = std::min<std::size_t>(lines, 2'000'000);
  auto chase = [&](const std::uint64_t* mem) {
    std::uint64_t at = 0;
    Stopwatch t;
    for (std::size_t k = 0; k < loads; ++k) at = mem[at];
    const double ns = 1e9 * t.seconds() / double(loads);
    volatile std::uint64_t sink = at;  // keep the chain alive
    (void)sink;
    return ns;
  };
  std::vector<std::unique_ptr<std::uint64_t[]>> chains;
  for (int c = 0; c < std::max(1, threads); ++c) chains.push_back(chain(std::uint64_t(c) + 1));
  Latency out;
  out.one_thread_ns = chase(chains[0].get());
  std::vector<double> each(chains.size());
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int c = 0; c < int(chains.size()); ++c) each[std::size_t(c)] = chase(chains[std::size_t(c)].get());
  out.loaded_ns = *std::max_element(each.begin(), each.end());
  return out;
}

}  // namespace suffosion::bench
