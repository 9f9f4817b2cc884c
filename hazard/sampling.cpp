#include "hazard/sampling.hpp"

#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

namespace suffosion::hazard {

LatinHypercube::LatinHypercube(std::size_t n, std::size_t dims, std::uint64_t seed, std::size_t replicates)
    : n_(n), dims_(dims), replicates_(replicates), u_(n * dims) {
  if (replicates == 0 || n == 0 || n % replicates != 0 || dims == 0)
    throw std::invalid_argument("a Latin hypercube needs n > 0, a multiple of the " + std::to_string(replicates) +
                                " replicates, and one input or more");
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
  const std::size_t m = n / replicates;
  std::vector<std::size_t> strata(m);
  for (std::size_t r = 0; r < replicates; ++r)
    for (std::size_t j = 0; j < dims; ++j) {
      std::iota(strata.begin(), strata.end(), std::size_t(0));
      gsl_ran_shuffle(rng.get(), strata.data(), m, sizeof(std::size_t));
      for (std::size_t k = 0; k < m; ++k)
        u_[(r * m + k) * dims + j] = (double(strata[k]) + gsl_rng_uniform_pos(rng.get())) / double(m);
    }
}

MonteCarloEstimate estimate(const std::vector<double>& values, std::size_t replicates) {
  MonteCarloEstimate e;
  if (values.empty() || replicates == 0) return e;
  const std::size_t m = values.size() / replicates;
  std::vector<double> means(replicates, 0.0);
  for (std::size_t r = 0; r < replicates; ++r) {
    for (std::size_t k = 0; k < m; ++k) means[r] += values[r * m + k];
    means[r] /= double(m);
  }
  e.mean = std::accumulate(means.begin(), means.end(), 0.0) / double(replicates);
  if (replicates > 1) {
    double ss = 0.0;
    for (double v : means) ss += (v - e.mean) * (v - e.mean);
    e.standard_error = std::sqrt(ss / double(replicates - 1) / double(replicates));
  }
  return e;
}

}  // namespace suffosion::hazard
