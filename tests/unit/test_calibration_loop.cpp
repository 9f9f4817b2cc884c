// The calibration loop with a stand-in for the DEM test (peak = kappa_s C / d, known per seed): it finds
// the C that matches, and an evaluation that fails is marked infeasible without stopping the loop.
#include <catch2/catch.hpp>

#include "calibrate.hpp"
#include "core/error.hpp"

using namespace suffosion;

namespace {
// sigma_t = kappa C / d with kappa = 0.5 + 0.02 seed, d = 3 mm
double linear_peak(const calibration::TractionSpec& t) {
  return (0.5 + 0.02 * double(t.seed)) * t.bond_strength / (2.0 * t.mean_radius);
}
std::vector<data::LabResult> lab_at(double c) {
  data::LabResult row;
  row.test = "traction";
  row.sample_id = "stand-in";
  calibration::TractionSpec t;
  t.seed = 2;  // the middle of seeds 1, 2, 3
  t.bond_strength = c;
  row.peak_stress = linear_peak(t);
  return {row};
}
}  // namespace

TEST_CASE("the loop finds C back on a stand-in test with a known answer", "[unit][calibration]") {
  calibration::CalibrationSpec spec;
  spec.runner = [](const calibration::TractionSpec& t, const dem::Grains&) { return linear_peak(t); };
  const auto r = calibration::calibrate_traction(lab_at(23.0), spec);
  // J(C) = mean over seeds of ((kappa_s / kappa_2) C / 23 - 1)^2 is least where C = 23 sum(k)/sum(k^2 / k_2)
  double a = 0, b = 0;
  for (int s = 1; s <= 3; ++s) a += (0.5 + 0.02 * s) / 0.54, b += std::pow((0.5 + 0.02 * s) / 0.54, 2);
  CHECK(r.c == Approx(23.0 * a / b).epsilon(1e-3));
  CHECK(r.kappa == Approx(0.54).epsilon(1e-6));
  CHECK(r.c_seed_sd > 0.0);
  CHECK(r.evaluations.size() <= std::size_t(spec.global_evaluations + spec.local_evaluations + 2));
}

TEST_CASE("an evaluation whose test fails is infeasible and the loop goes on", "[unit][calibration]") {
  calibration::CalibrationSpec spec;
  spec.runner = [](const calibration::TractionSpec& t, const dem::Grains&) {
    if (t.bond_strength > 50.0) throw InstabilityError(7, "grain 3", "a grain moved more than r/4 in one step", "lower the step");
    return linear_peak(t);
  };
  int infeasible = 0;
  const auto r = calibration::calibrate_traction(lab_at(10.0), spec, [&](const calibration::Evaluation& e) {
    infeasible += !e.feasible;
    if (!e.feasible) CHECK(e.note.find("grain 3") != std::string::npos);
  });
  CHECK(infeasible > 0);  // DIRECT samples the upper part of [0.5, 200] too
  CHECK(r.c == Approx(10.0).epsilon(0.02));
}
