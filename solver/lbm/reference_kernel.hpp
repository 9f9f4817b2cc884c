#pragma once
// A plain D2Q9 TRT solver for testing the optimised Lattice against (architecture.md rule 11): unshifted
// populations in double, two copies (collide, then push-stream), a flag test at every link, and the same
// boundary models (half-way bounce-back with moving walls, Zou-He density sides, periodic sides, Guo force)
// and the Smagorinsky subgrid viscosity, written from the full sums over the nine populations.
#include <vector>

#include "solver/lbm/lattice.hpp"

namespace suffosion::lbm {

class ReferenceLattice {
 public:
  explicit ReferenceLattice(const LatticeConfig& config);
  void set_solid(int x, int y, bool solid) { solid_[index(x, y)] = solid; }
  void initialise(double rho, double ux, double uy);
  void step();
  double population(int x, int y, int i) const { return f_[std::size_t(i) * n_ + index(x, y)]; }
  void set_population(int x, int y, int i, double v) { f_[std::size_t(i) * n_ + index(x, y)] = v; }

 private:
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(config_.nx) + std::size_t(x); }
  LatticeConfig config_;
  std::size_t n_;
  std::vector<double> f_, post_;
  std::vector<char> solid_;
};

}  // namespace suffosion::lbm
