#pragma once
// The calibration report: calibration.md (the fit, its uncertainty, simulated against measured
// peaks, the Mohr-Coulomb lines of the shear rows), calibration.csv (every evaluation), and the plots
// objective.png (objective against evaluation), peaks.png (simulated against measured), curves.png (the
// simulated curves at the fit, with the lab's where it gave them) and, with shear rows at two or more
// normal stresses, mohr_coulomb.png.
#include <string>
#include <vector>

#include "calibration/calibrate.hpp"
#include "data/lab/lab_results.hpp"

namespace suffosion::reports {

struct CalibrationReport {
  std::string lab_file;
  std::vector<std::string> tests;
  std::string objective = "peaks";  // or "curves"
  int seeds = 0;
  const calibration::CalibrationResult* result = nullptr;
  double cohesion_number = 0.0;                          // Coh of the fitted C for the sinkhole scene's grains
  std::vector<calibration::TestOutcome> simulated_curves;  // per result->rows (may be empty: no curves.png);
                                                         // the lab's are in the rows
};

// Writes the files into `dir` (atomically each); returns their names.
std::vector<std::string> write_calibration_report(const std::string& dir, const CalibrationReport& report);

}  // namespace suffosion::reports
