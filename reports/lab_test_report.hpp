#pragma once
// The report of a lab scene run (calibration::run_lab_scene), into its folder: the curves as CSV
// (traction_curve.csv, or shear_curve_<sigma_n>pa.csv per normal stress), summary.md and curves.png.
#include <string>

#include "calibration/lab_test_scene.hpp"

namespace suffosion::reports {

void write_lab_test_report(const calibration::LabTestScene& scene, const calibration::LabSceneResult& result,
                           const std::string& dir);

}  // namespace suffosion::reports
