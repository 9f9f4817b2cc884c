// The simulated traction test of the calibration: its peak scales linearly with the bond
// strength, and it is quasi-static (the peak barely moves when the loading rate halves).
#include <catch2/catch.hpp>

#include <cmath>

#include "calibration/calibrate.hpp"
#include "calibration/traction_test.hpp"
#include "data/lab/lab_results.hpp"

using namespace suffosion;

TEST_CASE("the traction peak of a bonded packing scales linearly with C", "[validation][calibration]") {
  calibration::TractionSpec t;  // 4 cm x 2 cm, about 90 grains
  t.sample.bond_strength = 10.0;
  const auto a = calibration::run_traction_test(t);
  t.sample.bond_strength = 20.0;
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
    t.sample.seed = k + 1;
    t.sample.bond_strength = 10.0;
    t.sample.length = rows[k].sample_length;
    t.sample.height = rows[k].sample_height;
    t.sample.mean_radius = 0.5 * rows[k].grain_diameter;
    const auto r = calibration::run_traction_test(t);
    CHECK(rows[k].peak_stress == Approx(r.peak_stress).epsilon(1e-5));  // the file keeps 6 digits
  }
}

TEST_CASE("round trip: the virtual lab made at C = 10 N/m is fitted back", "[validation][calibration]") {
  const auto lab = data::read_lab_results(std::string(SUFFOSION_SOURCE_DIR) + "/data/lab/virtual_lab_traction.csv");
  calibration::CalibrationSpec spec;  // seeds 1, 2, 3: the lab's own samples
  int infeasible = 0;
  const auto same = calibration::calibrate(lab, spec, [&](const calibration::Evaluation& e) { infeasible += !e.feasible; });
  INFO("C = " << same.c << " +- " << same.c_seed_sd << " (seeds), " << same.c_curvature_sd << " (curvature), "
              << same.evaluations.size() << " evaluations, " << same.wall_s << " s");
  // The lab rows are three samples, and every simulated seed is compared with every row (the program
  // cannot know which sample a lab row was): the fit is the C whose mean peak matches the rows' mean, 2.5 %
  // off here, and the rows' own spread (1201 to 1483 Pa) stays in the misfit.
  CHECK(same.c == Approx(10.0).epsilon(0.05));
  CHECK(same.rms_misfit < 0.15);
  CHECK(same.c_seed_sd > 0.0);
  CHECK(infeasible == 0);
  CHECK(same.kappa > 0.3);  // a random packing: below the ideal hexagonal lattice's 1.155 along a row
  CHECK(same.kappa < 1.155);
  // Other samples (seeds 4, 5, 6): the fit moves within the packings' spread (about 10 % per sample).
  spec.seeds = {4, 5, 6};
  const auto other = calibration::calibrate(lab, spec);
  INFO("other seeds: C = " << other.c << " +- " << other.c_seed_sd);
  CHECK(other.c == Approx(10.0).epsilon(0.15));
  CHECK(std::abs(other.c - 10.0) < 3.0 * std::max(other.c_seed_sd, 0.1));
}

TEST_CASE("impossible calibration bounds and seedless specs are refused", "[validation][calibration]") {
  const auto lab = data::read_lab_results(std::string(SUFFOSION_SOURCE_DIR) + "/data/lab/virtual_lab_traction.csv");
  calibration::CalibrationSpec spec;
  spec.c_min = 10.0, spec.c_max = 5.0;
  CHECK_THROWS_WITH(calibration::calibrate(lab, spec), Catch::Contains("c_min < c_max"));
  spec.c_min = 1.0, spec.c_max = INFINITY;  // the global search needs a finite box: refused before NLopt sees it
  CHECK_THROWS_WITH(calibration::calibrate(lab, spec), Catch::Contains("finite"));
  spec = {};
  spec.seeds.clear();
  CHECK_THROWS_WITH(calibration::calibrate(lab, spec), Catch::Contains("seed"));
}
