#pragma once
// The calibration loop of issue 6: the bond strength C that makes simulated traction tests reproduce lab
// peaks. Objective J(C) = mean over lab results and seeds of ((sigma_sim - sigma_lab) / sigma_lab)^2, with
// the same packing seeds at every evaluation (common random numbers: J is then a smooth function of C, not
// noise); each sample is deposited once and bonded at each C. NLopt, derivative-free and bounded, over
// log C: GN_DIRECT_L (global, Jones' DIRECT, locally biased) for `global_evaluations`, then LN_SBPLX
// (Subplex) from its best point for `local_evaluations`. Subplex rather than BOBYQA: BOBYQA's quadratic
// model needs two or more parameters, and C alone is the default.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lab/lab_results.hpp"
#include "traction_test.hpp"

namespace suffosion::calibration {

// The simulated test the loop runs: the peak stress (Pa) of a spec on its sample. Default: the DEM traction
// test; a test of the loop itself may give a cheaper stand-in.
using TractionRunner = std::function<double(const TractionSpec&, const dem::Grains& sample)>;

struct CalibrationSpec {
  std::vector<std::uint64_t> seeds = {1, 2, 3};
  TractionRunner runner;              // empty: run_traction_test
  double c_min = 0.5, c_max = 200.0;  // N/m, the bounds of the search
  int global_evaluations = 12, local_evaluations = 12;
  TractionSpec traction;              // the test's defaults; a lab row's sizes replace them
};

struct Evaluation {
  double c = 0.0, objective = 0.0, wall_s = 0.0;
  bool feasible = true;               // false: a simulated test failed (its objective is then 1e6)
  std::vector<double> peaks;          // Pa, per lab row and seed
  std::string note;
};

struct CalibrationResult {
  double c = 0.0;                     // N/m, fitted
  double c_seed_sd = 0.0;             // N/m, spread of the C each seed alone would give
  double c_curvature_sd = 0.0;        // N/m, standard error from the objective's curvature
  double objective = 0.0;
  double kappa = 0.0;                 // mean sigma_t d / C at the fit
  double rms_misfit = 0.0;            // sqrt(J): the relative misfit of the peaks
  std::vector<double> simulated, measured;  // Pa, per lab row: mean over seeds at the fit, and the lab's
  std::vector<Evaluation> evaluations;
  double wall_s = 0.0;
};

// Throws SceneError for impossible bounds or an empty seed list, IoError-free (lab rows are given).
// `on_evaluation` sees every evaluation as it ends (for the results store); it may be empty.
CalibrationResult calibrate_traction(const std::vector<data::LabResult>& lab, const CalibrationSpec& spec,
                                     const std::function<void(const Evaluation&)>& on_evaluation = {});

}  // namespace suffosion::calibration
