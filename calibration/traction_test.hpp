#pragma once
// The simulated direct-tension (traction) test of issue 6: a bonded rectangular sample made by the same
// deposition and bonding as the sinkhole sample, gripped at both ends (the grains within grip_width of
// each end move with their platen), pulled apart at a constant slow rate. DEM only: no fluid, no gravity
// (a grain's weight is 1/100 of the bond strengths of interest). Output: the force-displacement curve and
// the peak tensile stress sigma_t = F / H (per unit thickness, Pa), and kappa = sigma_t d / C.
#include <cstdint>
#include <vector>

#include "dem/grains.hpp"

namespace suffosion::calibration {

struct TractionSpec {
  double length = 0.04, height = 0.02;      // m
  double mean_radius = 1.5e-3, radius_spread = 0.2;
  std::uint64_t seed = 1;
  double bond_strength = 10.0;              // C, N/m
  double friction = 0.5;
  double normal_stiffness = 4e6;            // N/m, contacts and bonds
  double grip_width = 3e-3;                 // m at each end
  // Loading rate, as the number of sound-wave passes along the sample until the nominal failure strain
  // C / (k_n 2 r): the larger, the slower and closer to quasi-static (and the longer the test).
  double wave_passes = 40.0;
};

struct TractionResult {
  double peak_stress = 0.0;        // Pa
  double peak_displacement = 0.0;  // m, grip separation at the peak
  double kappa = 0.0;              // sigma_t d / C, d = 2 r_mean
  std::vector<double> displacement, stress;  // the curve
  std::size_t grains = 0, bonds = 0;
  std::int64_t steps = 0;
  double wall_s = 0.0;
};

// The sample of a test, deposited, trimmed and relaxed out of its box, not yet bonded: it depends on the
// sizes, the seed, the stiffness and the friction, not on C, so a calibration makes it once per seed.
dem::Grains make_traction_sample(const TractionSpec& spec);

// Throws SceneError for impossible inputs (a sample shorter than its two grips, non-positive sizes).
// `sample`: one made by make_traction_sample for the same spec (else it is made here).
TractionResult run_traction_test(const TractionSpec& spec, const dem::Grains* sample = nullptr);

}  // namespace suffosion::calibration
