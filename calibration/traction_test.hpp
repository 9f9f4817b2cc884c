#pragma once
// The simulated direct-tension (traction) test: a bonded rectangular sample (lab_sample.hpp)
// gripped at both ends (the grains within grip_width of each end move with their platen), pulled apart at
// a constant slow rate. Output: the force-displacement curve and the peak tensile stress sigma_t = F / H
// (per unit thickness, Pa), and kappa = sigma_t d / C.
#include <cstdint>
#include <vector>

#include "calibration/lab_sample.hpp"

namespace suffosion::calibration {

struct TractionSpec {
  SampleSpec sample;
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

// Throws SceneError for impossible inputs (a sample shorter than its two grips, no bond strength).
// `sample`: one made by make_test_sample for the same spec.sample (else it is made here).
TractionResult run_traction_test(const TractionSpec& spec, const dem::Grains* sample = nullptr);

}  // namespace suffosion::calibration
