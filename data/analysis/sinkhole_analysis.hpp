#pragma once
// The erosion analysis of one sinkhole run folder: reads what the run wrote (scene.resolved.toml,
// timeseries.csv, profiles_column.csv, profiles_across.csv) and applies the rules of solver/analysis. It writes
// nothing: the report of it (reports/sinkhole_report.hpp) writes beside the series
//   space_time_column.png   the spatio-temporal diagram: solid fraction of the central column against
//                           height and time, with the surface level, the cavity top, the highest broken bond and t0
//   space_time_bonds.png    the same for the intact-bond density (bonded covers)
//   space_time_breaks.png   the same for the bonds broken so far, where they broke (bonded covers, runs
//                           that recorded where bonds broke)
//   profile_at_t0.png       the horizontal profiles at t0 against the undisturbed ones, lambda marked
//   surface.png             the cover's surface at the start, at t0 and at the end, the trough marked
//   analysis.md, analysis.csv   the regime, its evidence and confidence, t0, lambda and its sensitivity, and the
//                           call with each of the rule's numbers moved
// The collapse width lambda of a bonded cover is read from the intact-bond density: the paper measured it on
// force-network images at t0, where a cracked zone that has not yet moved already draws no force lines, and
// at t0 the column over the orifice has only started to move, so the solid fraction shows a void narrower
// than the damage (the paper's dropout case here: no zone at 10 % in the solid fraction). The solid
// fraction's widths are reported beside it, and are lambda for a cohesionless cover.
// It runs at the end of `suffosion run` and on any stored run (`suffosion analyse RUN`).
// A failed run's folder holds no result (FAILED.txt): its series and frames up to the failure are in
// failed_partial/. The analysis then reads those, writes its files there, headed as the partial series of
// a failed run, and says so (SinkholeAnalysis::partial): such a reading is evidence, not the run's result,
// and is not stored with it. (A failed continuation gives the folder back to the run it continued, series
// and all: that folder is analysed as that run.)
#include <map>
#include <string>
#include <vector>

#include "solver/analysis/erosion.hpp"

namespace suffosion::data {

// A profile series: solid_fraction[k * positions.size() + b] at times[k], positions[b]; bond_density the
// same (empty for files of runs made before it was recorded).
struct ProfileSeries {
  std::vector<double> times, positions, solid_fraction, bond_density, break_density, surface_height;
  const double* solid_at(std::size_t k) const { return solid_fraction.data() + k * positions.size(); }
  const double* bonds_at(std::size_t k) const { return bond_density.data() + k * positions.size(); }
  const double* breaks_at(std::size_t k) const { return break_density.data() + k * positions.size(); }
  const double* surface_at(std::size_t k) const { return surface_height.data() + k * positions.size(); }
};

// Reads profiles_column.csv or profiles_across.csv (time_s, <position>_m, solid_fraction, and
// bond_density_per_m2, broken_bond_density_per_m2 and surface_height_m when present: the second in the
// column's file only, the third in the horizontal one's only) with fast-cpp-csv-parser; IoError with file, line and column on a
// malformed file or a ragged frame.
ProfileSeries read_profile_csv(const std::string& path, const std::string& position_column);

// The first frame at or after time t (s).
std::size_t frame_at(const ProfileSeries& p, double t);

// The widths of the disturbed zone in one quantity's horizontal profile, against its first frame.
struct ZoneWidths {
  bool available = false;           // the quantity was recorded and is not zero everywhere at the start
  analysis::Width at_t0;            // default threshold (10 %)
  std::vector<std::pair<double, analysis::Width>> sensitivity;  // (threshold, width) at t0: 5, 10, 20 %
  analysis::Width at_end;           // default threshold, last frame
};

// The surface trough (analysis::surface_trough) against the first frame's surface, over the orifice: at the
// end and at t0 with a drop of one grain diameter, and at the end with half and twice that.
struct TroughWidths {
  bool available = false;  // the run recorded the surface profile (runs of earlier versions did not)
  analysis::Trough at_end, at_t0;
  std::vector<analysis::Trough> sensitivity;  // at the end: 0.5 d, 1 d, 2 d
};

struct SinkholeAnalysis {
  analysis::RegimeCall regime;
  // The call with each of the rule's numbers moved in turn (analysis::regime_sensitivity), and how many of
  // those calls give the same regime.
  std::vector<analysis::RuleVariant> rule_sensitivity;
  std::size_t variants_agreeing() const;
  double cover_height = 0.0, grain_diameter = 0.0;  // m
  // Read from a failed run's partial series (failed_partial/, see above); `failure` is FAILED.txt's reason.
  bool partial = false;
  std::string failure;
  double partial_until = 0.0;                       // s, the last row of the partial series
  std::string folder;                               // where the analysis files went: the run's, or failed_partial/
  ZoneWidths solid, bonds;                          // from the solid fraction and the intact-bond density
  TroughWidths trough;
  double porosity = NAN;  // of the cover at the start: 1 - the mean solid fraction of the layer 0 <= z < H
  bool lambda_from_bonds() const { return bonds.available; }
  const ZoneWidths& lambda_source() const { return lambda_from_bonds() ? bonds : solid; }
  const analysis::Width& lambda() const { return lambda_source().at_t0; }
  // lambda in m when it was measured: NaN without a collapse (no t0), without a zone, or for a zone that
  // reaches the sample's side walls (a lower bound: Width::at_edge).
  double lambda_width() const;
  // There is a collapse and its zone reaches a side wall: lambda().width is only a lower bound.
  bool lambda_at_wall() const { return regime.onset.found && lambda().found && lambda().at_edge; }
  std::map<std::string, double> numbers() const;    // for the results store: t0_s, lambda_m, ...
  // What was read, for the report's figures: the scene's name and duration (s), the profiles, the history.
  std::string scene_name;
  double duration = 0.0;
  ProfileSeries column, across;
  analysis::ErosionHistory history;
};

// Throws IoError (file, fix) when a file the analysis needs is missing or malformed. failed_continuation:
// read the partial series that a failed continuation left in failed_partial/ (the folder itself holds the
// finished run it continued, given back; its FAILED.txt says why the continuation stopped).
SinkholeAnalysis analyse_sinkhole_run(const std::string& run_dir, bool failed_continuation = false);

}  // namespace suffosion::data
