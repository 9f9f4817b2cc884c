// Lab test scenes: the shipped ones read and resolve to themselves, to the bit; every key declared once.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "calibration/lab_sample.hpp"
#include "calibration/lab_test_scene.hpp"
#include "solver/core/error.hpp"

using namespace suffosion;

namespace {
std::string text_of(const std::string& path) {
  std::ifstream in(std::string(SUFFOSION_SOURCE_DIR) + "/" + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("the shipped lab scenes read, and resolve to scenes that read back to the bit", "[unit][calibration][scene]") {
  for (const char* name : {"traction_test", "shear_test"}) {
    const std::string path = std::string("data/scenes/") + name + ".toml";
    const calibration::LabTestScene s = calibration::read_lab_test_scene(text_of(path), path);
    CHECK(s.name == name);
    const calibration::LabTestScene again = calibration::read_lab_test_scene(s.resolved_toml(), "resolved");
    CHECK(again.resolved_toml() == s.resolved_toml());
  }
  // Every digit survives the resolved scene (it was written with 10 significant digits before).
  const calibration::LabTestScene fine = calibration::read_lab_test_scene(
      text_of("data/scenes/traction_test.toml"), "t", {"traction.wave_passes=40.123456789012345"});
  CHECK(calibration::read_lab_test_scene(fine.resolved_toml(), "r").traction.wave_passes == fine.traction.wave_passes);
  CHECK(fine.traction.wave_passes == 40.123456789012345);
}

TEST_CASE("a lab scene takes only its own kind's table, and names every bad key", "[unit][calibration][scene]") {
  const std::string traction = text_of("data/scenes/traction_test.toml");
  CHECK_THROWS_WITH(calibration::read_lab_test_scene(traction + "\n[shear]\ninertial_number = 1e-3\n", "t.toml"),
                    Catch::Contains("t.toml:23: shear: unknown key"));
  CHECK_THROWS_WITH(calibration::read_lab_test_scene(traction, "t.toml", {"sample.length=-1", "traction.grip_widht=1"}),
                    Catch::Contains("sample.length") && Catch::Contains("and 1 more") &&
                        Catch::Contains("traction.grip_widht"));
}

TEST_CASE("the lab scenes' key references in docs/user/scenes.md are the lists'", "[unit][calibration][scene]") {
  const std::string page = text_of("docs/user/scenes.md");
  CHECK_THAT(page, Catch::Contains(calibration::lab_key_reference("traction")));
  CHECK_THAT(page, Catch::Contains(calibration::lab_key_reference("shear")));
}

TEST_CASE("a lab test takes the sinkhole scenes' bond law from [dem]: bending arm and damage", "[unit][calibration]") {
  const std::string path = "data/scenes/traction_test.toml";
  const calibration::LabTestScene plain = calibration::read_lab_test_scene(text_of(path), path);
  const dem::DemConfig default_laws = calibration::test_laws(plain.sample());
  CHECK(default_laws.bond.moment_arm == plain.sample().mean_radius);  // bending at the mean radius
  CHECK(default_laws.bond.damage_rate == 0.0);
  const calibration::LabTestScene paper_law = calibration::read_lab_test_scene(
      text_of(path), path, {"dem.moment_arm=0.4e-3", "dem.damage_rate=10", "dem.damage_threshold=0", "dem.damage_exponent=20"});
  const dem::DemConfig laws = calibration::test_laws(paper_law.sample());
  CHECK(laws.bond.moment_arm == 0.4e-3);
  CHECK(laws.bond.damage_rate == 10.0);
  CHECK(laws.bond.damage_threshold == 0.0);
  CHECK(laws.bond.damage_exponent == 20.0);
  CHECK_THAT(paper_law.resolved_toml(), Catch::Contains("moment_arm = 0.0004"));
  CHECK_THROWS_WITH(calibration::read_lab_test_scene(text_of(path), path, {"dem.damage_rate=-1"}),
                    Catch::Contains("dem.damage_rate"));
}

TEST_CASE("a lab test takes its bond strength as C, as Coh (with water's density), or from a calibration",
          "[unit][calibration]") {
  const std::string path = "data/scenes/traction_test.toml";
  const calibration::LabTestScene plain = calibration::read_lab_test_scene(text_of(path), path);
  CHECK(plain.sample().bond_strength == 10.0);
  CHECK(plain.resolved_toml().find("# bond strength") == std::string::npos);  // as before: no head line
  // Coh: C = Coh (rho_s - rho_w) g pi r^2, and the resolved scene gives C, which reads back alone.
  const calibration::LabTestScene coh = calibration::read_lab_test_scene(text_of(path), path, {"sample.cohesion_number=95"});
  const double r = coh.sample().mean_radius;
  CHECK(coh.sample().bond_strength == Approx(95.0 * 1500.0 * 9.81 * M_PI * r * r).epsilon(1e-9));
  const std::string resolved = coh.resolved_toml();
  CHECK_THAT(resolved, Catch::Contains("from Coh = 95, with water") && !Catch::Contains("cohesion_number ="));
  CHECK(calibration::read_lab_test_scene(resolved, "resolved").sample().bond_strength == coh.sample().bond_strength);
  CHECK_THROWS_WITH(calibration::read_lab_test_scene(text_of(path), path, {"sample.cohesion_number=95", "sample.calibration_run=2"}),
                    Catch::Contains("given twice"));
  // A calibration named: nothing runs until its C is taken.
  calibration::LabTestScene cal = calibration::read_lab_test_scene(text_of(path), path, {"sample.calibration_run=2"});
  CHECK_THROWS_WITH(calibration::run_lab_scene(cal), Catch::Contains("calibration run 2"));
  cal.take_bond_strength(7.5, "calibration run 2");
  CHECK(cal.sample().bond_strength == 7.5);
  CHECK_THAT(cal.resolved_toml(), Catch::Contains("bond_strength = 7.5") && Catch::Contains("(calibration run 2)") &&
                                      !Catch::Contains("calibration_run ="));
}
