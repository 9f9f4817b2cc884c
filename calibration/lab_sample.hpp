#pragma once
// The sample of a simulated lab test, shared by the traction and the shear test: a rectangle of
// disks made by the same deposition as the sinkhole sample, relaxed without gravity in its mould, then
// bonded. DEM only (no lattice) and no gravity during the tests: a grain's weight is about 1/100 of the bond
// strengths of interest.
#include <cstdint>

#include "solver/dem/grains.hpp"
#include "solver/dem/system.hpp"

namespace suffosion::calibration {

struct SampleSpec {
  double length = 0.04, height = 0.02;      // m
  double mean_radius = 1.5e-3, radius_spread = 0.2;
  std::uint64_t seed = 1;
  double bond_strength = 10.0;              // C, N/m
  double friction = 0.5;                    // contact friction coefficient mu during the test
  double normal_stiffness = 4e6;            // k_n, N/m per m, contacts and bonds (k_t = k_n / 4)
  double grain_density = 2500.0;            // kg/m^3
  // The bonds' law beyond C, as a sinkhole scene's [dem] gives it (dem::BondLaw): the bending threshold's
  // arm C_m = arm C (0: the mean radius) and the subcritical damage (rate 0: none). The defaults are a
  // sinkhole scene's defaults; the paper scenes bend at 0.4 mm and age (calibrate --bond-law-of).
  double moment_arm = 0.0;                  // m
  double damage_rate = 0.0, damage_threshold = 0.5, damage_exponent = 2.0;  // 1/s, -, -
};

// The laws of a test: the cover soil's (scene::cover_soil_laws) with the spec's stiffness, friction and bond
// law, a time step of 0.15 of the smallest grain's critical step 2 sqrt(m/k_n), and no gravity.
dem::DemConfig test_laws(const SampleSpec& spec);

// Speed of a compression wave along a chain of grains, d sqrt(k_n / m) (m/s): the time a load needs to
// cross the sample, and so the scale of a quasi-static loading rate.
double grain_wave_speed(const SampleSpec& spec);

// The sample, deposited, trimmed and relaxed in its mould, not yet bonded: it depends on the sizes, the
// seed and the stiffness, not on C nor on the friction (it is made with the default friction 0.5), so a
// calibration makes it once per seed and fits C and mu on the same grains at every evaluation.
// Throws SceneError for non-positive sizes.
dem::Grains make_test_sample(const SampleSpec& spec);

}  // namespace suffosion::calibration
