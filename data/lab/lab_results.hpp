#pragma once
// Lab results for the calibration, one CSV file read with fast-cpp-csv-parser. Lines starting
// with '#' are comments: a file says there which values are measured, on what, and from where. Columns
// (SI units in their names; the order is free, unknown columns are errors):
//   test              "traction" or "shear"
//   sample_id         text
//   normal_stress_pa  the normal stress of a shear test (Pa); empty for traction
//   peak_stress_pa    the peak tensile (traction) or shear stress (Pa), > 0
//   sample_length_m, sample_height_m, grain_diameter_m   optional (empty: the calibration's defaults)
//   curve_file        optional: a second CSV (columns displacement_m, stress_pa; '#' comments) beside this
//                     one, read by read_lab_curve: the grips' separation (traction) or the upper box's
//                     travel (shear), and the stress
#include <string>
#include <vector>

namespace suffosion::data {

// A measured curve: displacement (m, increasing) and stress (Pa).
struct LabCurve {
  std::vector<double> displacement, stress;
};
// Throws IoError naming the file, line and column for a missing column, text in a number, a displacement
// that goes back, or a file without points.
LabCurve read_lab_curve(const std::string& path);

struct LabResult {
  std::string test, sample_id, curve_file;
  LabCurve curve;                                          // read from curve_file (empty when none)
  double normal_stress = 0.0, peak_stress = 0.0;          // Pa
  double sample_length = 0.0, sample_height = 0.0, grain_diameter = 0.0;  // m, 0: not given
  int line = 0;                                            // in the file, for messages
};

// Throws IoError naming the file, the line and the column, and what to change, for a missing or unknown
// column, a wrong unit, text in a number, an impossible value or a file without results. Curve files are
// read too (their path relative to the lab file's folder), with their own errors.
std::vector<LabResult> read_lab_results(const std::string& path);


}  // namespace suffosion::data
