#pragma once
// A simulated lab test as a scene file, run by `suffosion run` like any other scene:
//   [scene]    name, kind = "traction" | "shear"
//   [sample]   length, height, mean_radius, radius_spread, seed, bond_strength (C, N/m), friction,
//              normal_stiffness (N/m), grain_density (kg/m^3)
//   [traction] grip_width (m), wave_passes
//   [shear]    normal_stresses (Pa, a list: one test each; a Mohr-Coulomb line from two or more),
//              inertial_number, max_travel (fraction of the length)
// SI units; unknown keys and out-of-range values are errors naming the key. The defaults are those of
// TractionSpec and ShearSpec.
#include <string>
#include <vector>

#include "solver/scene/settings.hpp"
#include "calibration/shear_test.hpp"
#include "calibration/traction_test.hpp"

namespace suffosion::calibration {

struct LabTestScene {
  std::string name, source, kind;  // kind: "traction" or "shear"
  TractionSpec traction;
  ShearSpec shear;
  std::vector<double> normal_stresses;  // shear
  const SampleSpec& sample() const { return kind == "traction" ? traction.sample : shear.sample; }
  std::string resolved_toml() const;   // every key, defaults filled in
};

// Throws SceneError naming the file and key for unknown keys, wrong types and values out of range.
LabTestScene read_lab_test_scene(const std::string& toml_text, const std::string& source_name,
                                 const scene::Settings& settings = {});

}  // namespace suffosion::calibration
