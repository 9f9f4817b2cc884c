#pragma once
// Per-grain stress from the contact and bond forces (Love-Weber; e.g. Nicot et al. 2013):
//   sigma_k = (1 / A_k) sum_c sym(l_c (x) f_c),  l_c = r_k n_c the branch from the centre to the contact
//   point, f_c the force exerted on grain k there, A_k = pi r_k^2 (per unit thickness). Tension positive.
// Wall contacts are not counted (the grains on a wall read lower by their wall forces).
#include <array>
#include <vector>

#include "solver/dem/system.hpp"

namespace suffosion::dem {

struct GrainStress {
  std::vector<double> xx, yy, xy;  // Pa (N/m per m)
  double determinant(std::size_t k) const { return xx[k] * yy[k] - xy[k] * xy[k]; }
};

GrainStress grain_stress(const DemSystem& s);

}  // namespace suffosion::dem
