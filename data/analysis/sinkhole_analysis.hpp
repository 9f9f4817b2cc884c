#pragma once
// The erosion analysis of one sinkhole run folder (issue 5): reads what the run wrote (scene.resolved.toml,
// timeseries.csv, profiles_column.csv, profiles_across.csv), applies the rules of solver/analysis, and writes
// beside them:
//   space_time_column.png   the spatio-temporal diagram: solid fraction of the central column against
//                           height and time, with the surface level, the damage front and t0 drawn over it
//   profile_at_t0.png       the horizontal profile at t0 against the undisturbed one, lambda marked
//   analysis.md, analysis.csv   the regime, its evidence and confidence, t0, lambda and its sensitivity
// It runs at the end of `suffosion run` and on any stored run (`suffosion analyse RUN`).
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "analysis/erosion.hpp"

namespace suffosion::data {

// A profile series: values[k * positions.size() + b] at times[k], positions[b].
struct ProfileSeries {
  std::vector<double> times, positions, values;
  const double* at(std::size_t k) const { return values.data() + k * positions.size(); }
};

// Reads profiles_column.csv or profiles_across.csv (time_s, <position>_m, solid_fraction) with
// fast-cpp-csv-parser; IoError with file, line and column on a malformed file or a ragged frame.
ProfileSeries read_profile_csv(const std::string& path, const std::string& position_column);

struct SinkholeAnalysis {
  analysis::RegimeCall regime;
  double cover_height = 0.0, grain_diameter = 0.0;  // m
  analysis::Width lambda;                           // at t0, default threshold
  std::vector<std::pair<double, analysis::Width>> lambda_sensitivity;  // (threshold, width) at t0
  analysis::Width width_at_end;                     // of the zone disturbed at the end of the run
  std::map<std::string, double> numbers() const;    // for the results store: t0_s, lambda_m, ...
};

// Throws IoError (file, fix) when a file the analysis needs is missing or malformed.
SinkholeAnalysis analyse_sinkhole_run(const std::string& run_dir, std::ostream& log);

}  // namespace suffosion::data
