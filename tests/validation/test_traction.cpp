// The simulated traction test of the calibration (issue 6): its peak scales linearly with the bond
// strength, and it is quasi-static (the peak barely moves when the loading rate halves).
#include <catch2/catch.hpp>

#include "lab/lab_results.hpp"
#include "traction_test.hpp"

using namespace suffosion;

TEST_CASE("the traction peak of a bonded packing scales linearly with C", "[validation][calibration]") {
  calibration::TractionSpec t;  // 4 cm x 2 cm, about 90 grains
  t.bond_strength = 10.0;
  const auto a = calibration::run_traction_test(t);
  t.bond_strength = 20.0;
  const auto b = calibration::run_traction_test(t);
  INFO("sigma_t " << a.peak_stress << " Pa at C = 10, " << b.peak_stress << " Pa at C = 20; kappa " << a.kappa);
  REQUIRE(a.peak_stress > 0.0);
  CHECK(a.bonds > a.grains);  // a bonded packing: about two bonds per grain
  CHECK(b.peak_stress / a.peak_stress == Approx(2.0).epsilon(0.03));
  CHECK(a.kappa == Approx(b.kappa).epsilon(0.03));
  // A random packing is weaker than the ideal hexagonal lattice along a row (kappa = 2 / sqrt 3 = 1.155).
  CHECK(a.kappa < 1.155);
  CHECK(a.kappa > 0.1);
}

TEST_CASE("the traction test is quasi-static: halving the rate moves the peak by under 5 %",
          "[validation][calibration]") {
  calibration::TractionSpec t;
  const auto fast = calibration::run_traction_test(t);
  t.wave_passes *= 2.0;
  const auto slow = calibration::run_traction_test(t);
  INFO("peak " << fast.peak_stress << " Pa at " << t.wave_passes / 2 << " passes, " << slow.peak_stress << " at "
               << t.wave_passes);
  CHECK(std::abs(slow.peak_stress - fast.peak_stress) / slow.peak_stress < 0.05);
  CHECK(slow.steps > fast.steps);
}

TEST_CASE("the virtual lab file holds what the simulator gives at C = 10 N/m", "[validation][calibration]") {
  const auto rows = data::read_lab_results(std::string(SUFFOSION_SOURCE_DIR) + "/data/lab/virtual_lab_traction.csv");
  REQUIRE(rows.size() == 3);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    calibration::TractionSpec t;
    t.seed = k + 1;
    t.bond_strength = 10.0;
    t.length = rows[k].sample_length;
    t.height = rows[k].sample_height;
    t.mean_radius = 0.5 * rows[k].grain_diameter;
    const auto r = calibration::run_traction_test(t);
    CHECK(rows[k].peak_stress == Approx(r.peak_stress).epsilon(1e-5));  // the file keeps 6 digits
  }
}
