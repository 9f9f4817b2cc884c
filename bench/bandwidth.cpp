#include "bandwidth.hpp"

#include <omp.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "core/timer.hpp"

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

}  // namespace suffosion::bench
