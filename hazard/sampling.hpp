#pragma once
// Latin-hypercube samples of the unit cube (McKay, Beckman & Conover 1979): for each input, the n strata
// [k/n, (k+1)/n) are each drawn once, at a uniform point inside, in an order shuffled per input. GSL's
// Mersenne twister (gsl_rng_mt19937) with the site's seed: the same bits on every run and machine.
// `replicates` independent hypercubes of n / replicates samples each, one after the other, so that the
// spread of the replicates' estimates measures the Monte Carlo error (a single hypercube's variance has no
// simple formula).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace suffosion::hazard {

class LatinHypercube {
 public:
  // n: a multiple of `replicates`; dims >= 1.
  LatinHypercube(std::size_t n, std::size_t dims, std::uint64_t seed, std::size_t replicates = 8);
  double u(std::size_t sample, std::size_t dim) const { return u_[sample * dims_ + dim]; }
  std::size_t size() const { return n_; }
  std::size_t replicates() const { return replicates_; }
  std::size_t replicate_size() const { return n_ / replicates_; }

 private:
  std::size_t n_, dims_, replicates_;
  std::vector<double> u_;
};

// The mean of `values` (one per sample, in the hypercube's order) and its Monte Carlo standard error from
// the spread of the replicates' means: sd(replicate means) / sqrt(replicates).
struct MonteCarloEstimate {
  double mean = 0.0, standard_error = 0.0;
};
MonteCarloEstimate estimate(const std::vector<double>& values, std::size_t replicates);

}  // namespace suffosion::hazard
