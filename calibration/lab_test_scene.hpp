#pragma once
// A simulated lab test as a scene file, run by `suffosion run` like any other scene:
//   [scene]    name, kind = "traction" | "shear"
//   [sample]   length, height, mean_radius, radius_spread, seed, bond_strength (C, N/m), friction,
//              normal_stiffness (N/m), grain_density (kg/m^3)
//   [traction] grip_width (m), wave_passes
//   [dem]      moment_arm (m), damage_rate (1/s), damage_threshold, damage_exponent: the bond law, as a
//              sinkhole scene's (default: bending at the mean radius, no damage)
//   [shear]    normal_stresses (Pa, a list: one test each; a Mohr-Coulomb line from two or more),
//              inertial_number, max_travel (fraction of the length)
// SI units; unknown keys and out-of-range values are errors naming the key. The defaults are those of
// TractionSpec and ShearSpec.
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "calibration/shear_test.hpp"
#include "calibration/traction_test.hpp"
#include "solver/scene/settings.hpp"

namespace suffosion::calibration {

struct LabTestScene {
  std::string name, source, kind;  // kind: "traction" or "shear"
  TractionSpec traction;
  ShearSpec shear;
  std::vector<double> normal_stresses;  // shear
  // The bonds' strength, given as a sinkhole scene gives it (at most one way; none: the kind's default C):
  // sample.bond_strength (C), sample.cohesion_number (Coh, with water as the fluid of the grains' buoyant
  // weight, as in the sinkhole scenes) or sample.calibration_run (a calibration of the store, read by
  // `suffosion run`: app/calibration_commands.cpp). Read, C is in the samples and given_bond_strength, and
  // the resolved scene gives C, with bond_strength_source in its head.
  double given_bond_strength = NAN, cohesion_number = NAN;
  std::int64_t calibration_run = -1;
  std::string bond_strength_source;
  // The samples' C from a calibration's fit (app/calibration_commands.cpp), its source for the resolved scene.
  void take_bond_strength(double c, const std::string& where_from);
  const SampleSpec& sample() const { return kind == "traction" ? traction.sample : shear.sample; }
  std::string resolved_toml() const;   // every key, defaults filled in
};

// Throws one SceneError naming the file and key of every unknown key, wrong type and value out of range.
LabTestScene read_lab_test_scene(const std::string& toml_text, const std::string& source_name,
                                 const scene::Settings& settings = {});

// A lab scene run: its sample's grains, the traction test's result, or one shear test per normal stress with
// the Mohr-Coulomb line through their peaks (two distinct normal stresses or more).
struct LabSceneResult {
  std::size_t grains = 0;
  TractionResult traction;                                // kind "traction"
  std::vector<std::pair<double, ShearResult>> shear;      // kind "shear": (sigma_n, result)
  bool has_mohr_coulomb = false;
  MohrCoulomb mohr_coulomb;
  double wall_s = 0.0;
  std::map<std::string, double> numbers(const std::string& kind) const;  // for the results store
};
LabSceneResult run_lab_scene(const LabTestScene& scene);

// The keys of a lab test scene of `kind` ("traction" or "shear") as a Markdown table, from the one list the
// reader and the resolved scene use: the reference in docs/user/scenes.md.
std::string lab_key_reference(const std::string& kind);
// The unit of every numeric key of a lab scene of `kind`, for the store's run_params.
std::map<std::string, std::string> lab_key_units(const std::string& kind);

}  // namespace suffosion::calibration
