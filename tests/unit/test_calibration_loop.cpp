// The calibration loop with stand-ins for the DEM tests whose answer is known: it finds C (and the
// friction) that match, and an evaluation that fails is marked infeasible without stopping the loop.
#include <catch2/catch.hpp>

#include "calibration/calibrate.hpp"
#include "solver/core/error.hpp"

using namespace suffosion;

namespace {
// Traction: sigma_t = kappa C / d with kappa = 0.5 + 0.02 seed, d = 3 mm.
// Shear: tau_p = 0.8 C / d + sigma_n (0.2 + 0.8 mu), the same for every seed.
// Curve: linear rise to the peak at u_p = peak / (0.1 k_n), then 30 % of the peak, sampled at u_p / 10.
calibration::TestOutcome stand_in(const calibration::LabTest& t) {
  const calibration::SampleSpec& s = t.sample();
  calibration::TestOutcome o;
  o.peak = t.kind == calibration::LabTest::Kind::traction
               ? (0.5 + 0.02 * double(s.seed)) * s.bond_strength / (2.0 * s.mean_radius)
               : 0.8 * s.bond_strength / (2.0 * s.mean_radius) + t.shear.normal_stress * (0.2 + 0.8 * s.friction);
  const double u_peak = o.peak / (0.1 * s.normal_stiffness);
  for (int k = 0; k <= 20; ++k) {
    o.displacement.push_back(0.1 * k * u_peak);
    o.stress.push_back(k <= 10 ? o.peak * 0.1 * k : 0.3 * o.peak);
  }
  return o;
}
data::LabResult row_of(const std::string& test, double sigma_n, double c, double mu) {
  data::LabResult row;
  row.test = test;
  row.sample_id = "stand-in";
  row.normal_stress = sigma_n;
  calibration::LabTest t;
  t.kind = test == "shear" ? calibration::LabTest::Kind::shear : calibration::LabTest::Kind::traction;
  t.shear.normal_stress = sigma_n;
  t.sample().seed = 2;  // the middle of seeds 1, 2, 3
  t.sample().bond_strength = c;
  t.sample().friction = mu;
  row.peak_stress = stand_in(t).peak;
  return row;
}
calibration::TestRunner runner = [](const calibration::LabTest& t, const dem::Grains&) { return stand_in(t); };
}  // namespace

TEST_CASE("the loop finds C back on a stand-in test with a known answer", "[unit][calibration]") {
  calibration::CalibrationSpec spec;
  spec.runner = runner;
  const auto r = calibration::calibrate({row_of("traction", 0, 23.0, 0.5)}, spec);
  // J(C) = mean over seeds of ((kappa_s / kappa_2) C / 23 - 1)^2 is least where C = 23 sum(k)/sum(k^2 / k_2)
  double a = 0, b = 0;
  for (int s = 1; s <= 3; ++s) a += (0.5 + 0.02 * s) / 0.54, b += std::pow((0.5 + 0.02 * s) / 0.54, 2);
  CHECK(r.c == Approx(23.0 * a / b).epsilon(1e-3));
  CHECK(r.kappa == Approx(0.54).epsilon(1e-6));
  CHECK(r.sensitivity == Approx(1.0).epsilon(1e-6));  // the stand-in is linear in C
  // Each seed alone would give C = 23 kappa_2 / kappa_s: 23.87, 23, 22.19 (sd 0.84).
  CHECK(r.c_seed_sd == Approx(0.84).epsilon(0.02));
  CHECK(r.evaluations.size() <= std::size_t(spec.global_evaluations + spec.local_evaluations + 2));
}

TEST_CASE("the loop fits C and the friction together on traction and shear rows", "[unit][calibration]") {
  calibration::CalibrationSpec spec;
  spec.runner = runner;
  spec.seeds = {2};
  spec.tests = {"traction", "shear"};
  spec.fit_friction = true;
  std::vector<data::LabResult> lab = {row_of("traction", 0, 23.0, 0.35)};
  for (double sigma : {1000.0, 2000.0, 4000.0}) lab.push_back(row_of("shear", sigma, 23.0, 0.35));
  const auto r = calibration::calibrate(lab, spec);
  INFO("C = " << r.c << ", mu = " << r.friction << ", J = " << r.objective << " after " << r.evaluations.size());
  CHECK(r.c == Approx(23.0).epsilon(1e-3));
  CHECK(r.friction == Approx(0.35).epsilon(1e-3));
  CHECK(r.rms_misfit < 1e-3);
  REQUIRE(r.rows.size() == 4);
  CHECK(r.simulated[3] == Approx(lab[3].peak_stress).epsilon(1e-3));
  // Shear rows only, without traction: the tests asked for choose the rows.
  spec.tests = {"shear"};
  CHECK(calibration::calibrate(lab, spec).rows.size() == 3);
}

TEST_CASE("with whole curves the loop fits the stiffness too, which peaks alone leave free", "[unit][calibration]") {
  calibration::CalibrationSpec spec;
  spec.runner = runner;
  spec.seeds = {2};
  spec.fit_stiffness = true;
  spec.fit_curves = true;
  data::LabResult row = row_of("traction", 0, 23.0, 0.5);
  calibration::LabTest t;
  t.sample().seed = 2, t.sample().bond_strength = 23.0, t.sample().normal_stiffness = 8e6;
  const calibration::TestOutcome lab = stand_in(t);
  row.curve.displacement = lab.displacement, row.curve.stress = lab.stress;
  const auto r = calibration::calibrate({row}, spec);
  INFO("C = " << r.c << ", k_n = " << r.stiffness << ", J = " << r.objective << " after " << r.evaluations.size());
  CHECK(r.c == Approx(23.0).epsilon(1e-3));
  CHECK(r.stiffness == Approx(8e6).epsilon(1e-2));
  // The curve term itself: zero on the lab's own curve, and (0.1 k)^2-like off it.
  CHECK(calibration::curve_misfit(lab, row.curve, lab.peak) == Approx(0.0).margin(1e-12));
  t.sample().normal_stiffness = 4e6;  // twice as soft: the rise is twice as long
  CHECK(calibration::curve_misfit(stand_in(t), row.curve, lab.peak) > 0.05);
}

TEST_CASE("an evaluation whose test fails is infeasible and the loop goes on", "[unit][calibration]") {
  calibration::CalibrationSpec spec;
  spec.runner = [](const calibration::LabTest& t, const dem::Grains&) {
    if (t.sample().bond_strength > 50.0)
      throw InstabilityError(7, "grain 3", "a grain moved more than r/4 in one step", "lower the step");
    return stand_in(t);
  };
  int infeasible = 0;
  const auto r = calibration::calibrate({row_of("traction", 0, 10.0, 0.5)}, spec, [&](const calibration::Evaluation& e) {
    infeasible += !e.feasible;
    if (!e.feasible) CHECK(e.note.find("grain 3") != std::string::npos);
  });
  CHECK(infeasible > 0);  // DIRECT samples the upper part of [0.5, 200] too
  CHECK(r.c == Approx(10.0).epsilon(0.02));
}

TEST_CASE("a calibration whose every evaluation is infeasible is refused with the last reason", "[unit][calibration]") {
  // A sample the simulated test cannot make (smaller than a grain, or too big for memory) fails every time.
  calibration::CalibrationSpec spec;
  spec.runner = [](const calibration::LabTest&, const dem::Grains&) -> calibration::TestOutcome {
    throw SceneError("sample.length", "the sample is smaller than a grain", "give a larger sample");
  };
  CHECK_THROWS_WITH(calibration::calibrate({row_of("traction", 0, 10.0, 0.5)}, spec),
                    Catch::Contains("simulated evaluations was infeasible") &&
                        Catch::Contains("the sample is smaller than a grain"));
}

TEST_CASE("unknown tests, unknown rows and impossible friction bounds are refused", "[unit][calibration]") {
  calibration::CalibrationSpec spec;
  spec.runner = runner;
  const std::vector<data::LabResult> lab = {row_of("traction", 0, 10.0, 0.5)};
  spec.tests = {"tension"};
  CHECK_THROWS_WITH(calibration::calibrate(lab, spec), Catch::Contains("unknown test 'tension'"));
  spec.tests = {"shear"};
  CHECK_THROWS_WITH(calibration::calibrate(lab, spec), Catch::Contains("no result of the tests asked for"));
  spec.tests = {"traction"};
  spec.fit_friction = true;
  spec.friction_min = 0.8, spec.friction_max = 0.2;
  CHECK_THROWS_WITH(calibration::calibrate(lab, spec), Catch::Contains("friction"));
}

TEST_CASE("the Mohr-Coulomb fit gives the line and its standard errors", "[unit][calibration]") {
  // tau = 500 + 0.5 sigma with residuals (+10, -10, -10, +10), orthogonal to 1 and sigma: the fit is the
  // line itself; s^2 = 400 / 2, S_xx = 5e6, se(tan phi) = sqrt(200 / 5e6), se(c) = s sqrt(1/4 + 2500^2 / S_xx).
  const auto m = calibration::fit_mohr_coulomb({1000, 2000, 3000, 4000}, {1010, 1490, 1990, 2510});
  CHECK(m.cohesion == Approx(500.0).epsilon(1e-9));
  CHECK(m.friction_angle == Approx(std::atan(0.5) * 180.0 / M_PI).epsilon(1e-9));
  CHECK(m.cohesion_se == Approx(std::sqrt(200.0 * 1.5)).epsilon(1e-9));
  CHECK(m.friction_angle_se == Approx(std::sqrt(200.0 / 5e6) / 1.25 * 180.0 / M_PI).epsilon(1e-9));
  const auto two = calibration::fit_mohr_coulomb({1000, 3000}, {1000, 2000});
  CHECK(two.cohesion == Approx(500.0));
  CHECK(two.cohesion_se == 0.0);  // two points: no residuals to estimate it from
  CHECK_THROWS_WITH(calibration::fit_mohr_coulomb({2000, 2000}, {1, 2}), Catch::Contains("two or more normal stresses"));
}
