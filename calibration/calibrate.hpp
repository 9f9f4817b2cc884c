#pragma once
// The calibration loop: the bond strength C (and, on request, the contact friction mu and the
// stiffness k_n) that makes simulated traction and direct shear tests reproduce lab peaks.
//
// Objective J = mean over the lab rows used and the seeds of ((peak_sim - peak_lab) / peak_lab)^2 (plus a
// curve term with fit_curves), with the
// same packing seeds at every evaluation (common random numbers: J is then a smooth function of the
// parameters, not noise); each sample is deposited once (with the starting stiffness) and bonded at each
// evaluation. NLopt, derivative-free and bounded, over x = (log C [, mu] [, log k_n]): GN_DIRECT_L (Jones'
// DIRECT, locally biased: global, deterministic, needs only bounds) for `global_evaluations` per parameter,
// then a local polish from its best point for `local_evaluations` per parameter: LN_SBPLX (Subplex) for C
// alone, LN_BOBYQA (Powell's quadratic model, bounded) for two or three parameters (BOBYQA needs two).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "calibration/shear_test.hpp"
#include "calibration/traction_test.hpp"
#include "data/lab/lab_results.hpp"

namespace suffosion::calibration {

// One simulated lab test: a traction or a shear test (then `shear` holds its normal stress).
struct LabTest {
  enum class Kind { traction, shear } kind = Kind::traction;
  TractionSpec traction;
  ShearSpec shear;
  SampleSpec& sample() { return kind == Kind::traction ? traction.sample : shear.sample; }
  const SampleSpec& sample() const { return kind == Kind::traction ? traction.sample : shear.sample; }
};

// What the loop needs of a test: its peak stress (Pa) and its curve (displacement m, stress Pa).
struct TestOutcome {
  double peak = 0.0;
  std::vector<double> displacement, stress;
};
// A test on its sample. Default: the DEM tests of traction_test and shear_test; a test of the loop itself
// may give a cheaper stand-in.
using TestRunner = std::function<TestOutcome(const LabTest&, const dem::Grains& sample)>;
TestOutcome run_test(const LabTest& test, const dem::Grains& sample);

// DIRECT evaluations per parameter when C is fitted with the friction on shear peaks: C and mu trade off
// along a rugged valley (a lower C with a higher mu), where 12 left the polish (C 6.9 N/m, mu 0.43 for
// 10 N/m, 0.2); 30 found both (tests/validation/test_shear.cpp).
constexpr int global_evaluations_with_friction = 30;

struct CalibrationSpec {
  std::vector<std::uint64_t> seeds = {1, 2, 3};
  std::vector<std::string> tests = {"traction"};  // the lab rows used: "traction", "shear" or both
  TestRunner runner;                  // empty: run_peak
  double c_min = 0.5, c_max = 200.0;  // N/m, the bounds of C
  bool fit_friction = false;
  double friction_min = 0.1, friction_max = 1.0;
  bool fit_stiffness = false;
  double stiffness_min = 1e6, stiffness_max = 1.6e7;  // N/m
  // Per fitted parameter; to fit the friction, use global_evaluations_with_friction.
  int global_evaluations = 12, local_evaluations = 12;
  // Whole curves: a row with a lab curve adds to its squared peak misfit the mean, over the lab's points,
  // of ((sigma_sim(u) - sigma_lab(u)) / peak_lab)^2, sigma_sim interpolated linearly at the lab's
  // displacements u (held at its last value past its end). The curve's rise carries the stiffness, which
  // peaks alone leave free.
  bool fit_curves = false;
  TractionSpec traction;              // the tests' defaults (sample, friction, stiffness); a lab row's sizes
  ShearSpec shear;                    // replace them
};

struct Evaluation {
  double c = 0.0, friction = 0.0, stiffness = 0.0;  // N/m, -, N/m
  double objective = 0.0, wall_s = 0.0;
  bool feasible = true;               // false: a simulated test failed (its objective is then 1e6)
  std::vector<double> peaks;          // Pa, per lab row and seed (row-major)
  std::string note;
};

struct CalibrationResult {
  double c = 0.0, friction = 0.0, stiffness = 0.0;  // the fit (friction and stiffness: fitted or given)
  double c_seed_sd = 0.0;             // N/m, spread of the C each seed alone would give
  // Standard errors from the objective's curvature (the other parameters held), N/m, -, N/m; NaN where
  // the objective is not convex at +-2 % of the fit (then only the seed spread tells the uncertainty).
  double c_curvature_sd = 0.0;
  double friction_curvature_sd = 0.0, stiffness_curvature_sd = 0.0;  // when fitted, else 0
  double objective = 0.0;
  double rms_misfit = 0.0;            // sqrt(J): the relative misfit of the peaks
  double kappa = 0.0;                 // mean sigma_t d / C over the traction rows at the fit (0: none)
  double sensitivity = 0.0;           // mean d ln(peak) / d ln C at the fit (1 for a linear test)
  std::vector<data::LabResult> rows;  // the lab rows used, in order
  std::vector<double> simulated;      // Pa, per row: mean over seeds at the fit
  std::vector<Evaluation> evaluations;
  double wall_s = 0.0;
};

// The simulated test of a lab row, for a seed and parameters.
LabTest test_for(const CalibrationSpec& spec, const data::LabResult& row, std::uint64_t seed, double c,
                 double friction, double stiffness);

// Throws SceneError for impossible bounds, an empty seed list, an unknown test name or a lab file without
// rows of the tests asked for. `on_evaluation` sees every evaluation as it ends (for the results store).
CalibrationResult calibrate(const std::vector<data::LabResult>& lab, const CalibrationSpec& spec,
                            const std::function<void(const Evaluation&)>& on_evaluation = {});

// The squared relative misfit of a simulated curve against a lab curve (the curve term of fit_curves).
double curve_misfit(const TestOutcome& simulated, const data::LabCurve& lab, double lab_peak);

// The force-displacement curves of the lab rows' tests at the fit, on the first seed's samples (for the
// report), per row of result.rows. Runs the tests again (spec.runner, if given).
std::vector<TestOutcome> curves_at_fit(const CalibrationSpec& spec, const CalibrationResult& result);

}  // namespace suffosion::calibration
