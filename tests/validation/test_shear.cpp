// The simulated direct shear test of the calibration: the servo holds the normal stress, bonds
// add cohesion and leave the friction angle, the test is quasi-static, and the calibration finds the bond
// strength of a virtual lab back from shear peaks alone.
#include <catch2/catch.hpp>

#include "calibration/calibrate.hpp"
#include "calibration/shear_test.hpp"
#include "data/lab/lab_results.hpp"

using namespace suffosion;

namespace {
const std::string shear_lab = std::string(SUFFOSION_SOURCE_DIR) + "/data/lab/virtual_lab_shear.csv";
const std::string friction_lab = std::string(SUFFOSION_SOURCE_DIR) + "/data/lab/virtual_lab_shear_friction.csv";

struct Line {
  calibration::MohrCoulomb fit;
  std::vector<calibration::ShearResult> tests;
};
// Seed 1's 8 cm x 4 cm sample at 1, 2 and 4 kPa.
Line mohr_coulomb_at(double c) {
  calibration::ShearSpec t;
  t.sample.bond_strength = c;
  const dem::Grains sample = calibration::make_test_sample(t.sample);
  Line l;
  std::vector<double> sigma, peak;
  for (double sn : {1000.0, 2000.0, 4000.0}) {
    t.normal_stress = sn;
    l.tests.push_back(calibration::run_shear_test(t, &sample));
    sigma.push_back(sn), peak.push_back(l.tests.back().peak_shear_stress);
  }
  l.fit = calibration::fit_mohr_coulomb(sigma, peak);
  return l;
}
}  // namespace

TEST_CASE("shear: the servo holds sigma_n, bonds add cohesion and keep the friction angle", "[validation][calibration]") {
  const Line bonded = mohr_coulomb_at(10.0), loose = mohr_coulomb_at(0.0);
  INFO("C = 10: c = " << bonded.fit.cohesion << " +- " << bonded.fit.cohesion_se << " Pa, phi = " << bonded.fit.friction_angle
                      << " +- " << bonded.fit.friction_angle_se << "; C = 0: c = " << loose.fit.cohesion << " +- "
                      << loose.fit.cohesion_se << ", phi = " << loose.fit.friction_angle << " +- " << loose.fit.friction_angle_se);
  for (const Line* l : {&bonded, &loose})
    for (std::size_t k = 0; k < 3; ++k) {
      const double target = 1000.0 * double(1 << k);
      INFO("sigma_n " << target << " held at " << l->tests[k].normal_stress_held);
      CHECK(std::abs(l->tests[k].normal_stress_held - target) < 0.03 * target);
    }
  // The virtual lab file keeps seed 1's bonded peaks (6 digits).
  const auto rows = data::read_lab_results(shear_lab);
  REQUIRE(rows.size() == 9);
  for (std::size_t k = 0; k < 3; ++k) CHECK(rows[k].peak_stress == Approx(bonded.tests[k].peak_shear_stress).epsilon(1e-5));
  // Cohesion from the bonds (of the order of the tensile strength sigma_t ~ 0.5 C / d = 1.7 kPa); none
  // worth the name without them; the friction angle of 2D disks with mu = 0.5 (20 to 35 deg in the
  // literature on biaxial and shear tests) with or without bonds.
  CHECK(bonded.fit.cohesion > 1000.0);
  CHECK(loose.fit.cohesion < 0.25 * bonded.fit.cohesion);
  CHECK(bonded.fit.friction_angle > 15.0);
  CHECK(bonded.fit.friction_angle < 45.0);
  CHECK(std::abs(bonded.fit.friction_angle - loose.fit.friction_angle) < 10.0);
}

TEST_CASE("shear: halving the inertial number (to 2.5e-4) moves the bonded peak by under 5 %", "[validation][calibration]") {
  calibration::ShearSpec t;
  t.normal_stress = 2000.0;
  const dem::Grains sample = calibration::make_test_sample(t.sample);
  const auto fast = calibration::run_shear_test(t, &sample);
  t.inertial_number *= 0.5;
  const auto slow = calibration::run_shear_test(t, &sample);
  INFO("tau_p " << fast.peak_shear_stress << " Pa at I = 5e-4, " << slow.peak_shear_stress << " Pa at 2.5e-4");
  CHECK(std::abs(slow.peak_shear_stress - fast.peak_shear_stress) / slow.peak_shear_stress < 0.05);
}

TEST_CASE("round trip: the shear virtual lab made at C = 10 N/m is fitted back on shear peaks alone",
          "[validation][calibration]") {
  // Seed 1's three rows, fitted on seed 1's sample (the common random numbers of the loop): the answer
  // is C = 10 N/m. The spread across samples (seed 2's peak at 1 kPa is 40 % below seed 1's) is for
  // `suffosion verify calibration --long`, whose fits use other samples than the lab's.
  auto lab = data::read_lab_results(shear_lab);
  lab.resize(3);
  calibration::CalibrationSpec spec;
  spec.tests = {"shear"};
  spec.seeds = {1};
  spec.c_min = 2.0, spec.c_max = 50.0;
  spec.global_evaluations = 6, spec.local_evaluations = 6;
  int infeasible = 0;
  const auto r = calibration::calibrate(lab, spec, [&](const calibration::Evaluation& e) { infeasible += !e.feasible; });
  INFO("C = " << r.c << " +- " << r.c_curvature_sd << " (curvature), rms misfit " << r.rms_misfit << ", d ln tau / d ln C "
              << r.sensitivity << ", " << r.evaluations.size() << " evaluations, " << r.wall_s << " s");
  CHECK(r.c == Approx(10.0).epsilon(0.03));
  CHECK(infeasible == 0);
  // Not zero even at C = 10: the peak of a brittle bonded sample is chaotic in C (2635.76 Pa at 1 kPa for
  // C = 10, 2531.99 Pa for C = 10 (1 - 2e-16), the centre of DIRECT's first box): the objective is noisy
  // at the level of a few per cent, and a misfit below the samples' own spread is what a fit can promise.
  CHECK(r.rms_misfit < 0.10);
  CHECK(r.sensitivity > 0.2);  // the peak grows with C, less than in proportion (friction carries a part)
  CHECK(r.sensitivity < 1.2);
}

TEST_CASE("round trip: C and the friction of the virtual lab made at mu = 0.2 are fitted back from shear at 1-16 kPa",
          "[validation][calibration][long]") {
  // Seed 1's rows at 1, 4, 8 and 16 kPa (C = 10 N/m, mu = 0.2), fitted on seed 1. The bounds put neither
  // answer at a point DIRECT samples (the centre of [3, 60] in log C is 13.4 N/m). Tolerances: the width of
  // the objective's noise floor measured around the answer (J = 0.010 at mu = 0.15 and 0.25 with C = 10,
  // 0.010 at C = 12.5 with mu = 0.15, against 0.002-0.018 at the answer itself: the bonded peak is chaotic),
  // so a fit can promise C within 25 % and mu within 25 %, and no better.
  const auto lab = data::read_lab_results(friction_lab);
  REQUIRE(lab.size() == 4);
  {  // the file holds what the simulator gives (to its 5 digits)
    calibration::ShearSpec t;
    t.sample.friction = 0.2;
    const dem::Grains sample = calibration::make_test_sample(t.sample);
    for (const auto& row : lab) {
      t.normal_stress = row.normal_stress;
      CHECK(calibration::run_shear_test(t, &sample).peak_shear_stress == Approx(row.peak_stress).epsilon(1e-4));
    }
  }
  calibration::CalibrationSpec spec;
  spec.tests = {"shear"};
  spec.seeds = {1};
  spec.fit_friction = true;
  spec.c_min = 3.0, spec.c_max = 60.0;
  spec.friction_min = 0.05, spec.friction_max = 1.0;
  // With the default 12 DIRECT evaluations per parameter the polish started in the C-mu valley (J = 0.034
  // at C = 6.9, mu = 0.65) and stopped at C = 6.9, mu = 0.43 (rms misfit 0.15).
  spec.global_evaluations = calibration::global_evaluations_with_friction;
  const auto r = calibration::calibrate(lab, spec);
  INFO("C = " << r.c << ", mu = " << r.friction << ", rms misfit " << r.rms_misfit << ", " << r.evaluations.size()
              << " evaluations, " << r.wall_s << " s");
  CHECK(r.c == Approx(10.0).epsilon(0.25));
  CHECK(r.friction == Approx(0.2).epsilon(0.25));
  CHECK(r.rms_misfit < 0.10);
}
