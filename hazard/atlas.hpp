#pragma once
// The regime atlas as the hazard module reads it: the finished sinkhole runs of a store's export
// (`suffosion export --kappa-run ID`, data/atlas/atlas_runs.csv), each with its regime, its groups
// (group.*: analysis::groups() of the run's scene and packing) and its sizes: the collapse width lambda of
// a dropout and the surface trough's width of a subsidence, with whether each is only a lower bound (the
// zone reached the sample's side walls).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/analysis/erosion.hpp"

namespace suffosion::hazard {

struct AtlasRun {
  std::int64_t id = 0;
  analysis::Regime regime = analysis::Regime::undecided;
  double cover_thickness = 0.0;  // m, H (scene.sample.height)
  double sample_length = 0.0;    // m, L
  double duration = 0.0;         // s, run.duration
  double cohesion_number = 0.0, inlet_pressure = 0.0;  // the scene's Coh and P_inlet (Pa)
  double pi_p = 0.0, pi_delta = 0.0, pi_c = 0.0, coh = 0.0, p_h_over_c = 0.0;  // group.*
  double collapse_width = 0.0;   // m, lambda (NaN when not measured)
  bool collapse_width_lower_bound = false;
  double trough_width = 0.0;     // m (NaN when none)
  bool trough_width_lower_bound = false;
  double wall_s = 0.0;           // the run's wall time, s (this leg's, for a continued run)
  double t0 = NAN;               // s, the collapse's onset (result.t0_s; NaN when none)
  double nodes_per_diameter = 0.0;  // the lattice's resolution (scene.lattice.nodes_per_diameter; 0: not exported)
  bool float_storage = false;       // populations stored in float (scene.lattice.precision = "float")
  double orifice_grains = NAN;   // Delta / d, the orifice in grain diameters: group.pi_delta x group.h_over_d
};

// The coarsest lattice whose runs the regime model and the size laws read: 7 nodes per grain diameter, the
// coarsest rung of the resolution ladder that gives the paper's dropout (docs/validation.md; at 5 the pore
// throats are under a node, and the paper's scene failed there or read as a subsidence).
inline constexpr double min_nodes_per_diameter = 7.0;
inline bool coarse_lattice(const AtlasRun& r) {
  return r.nodes_per_diameter > 0.0 && r.nodes_per_diameter < min_nodes_per_diameter;
}

struct Atlas {
  std::string source;  // the file, or "the shipped atlas (data/atlas/atlas_runs.csv, built in)"
  std::string hash;    // FNV-1a 64 of the CSV text
  double kappa = 0.0;  // the kappa every run's groups used (group.kappa)
  // Finished runs with a regime call (undecided ones included), at min_nodes_per_diameter or finer (or of
  // an export without the resolution): what the hazard module fits.
  std::vector<AtlasRun> runs;
  // Finished runs on a coarser lattice: for the atlas report's resolution check only.
  std::vector<AtlasRun> coarse_runs;
  std::size_t skipped = 0;     // rows left out: not finished sinkhole runs, with no groups, or continued
};

// Reads an atlas export; throws SceneError naming the file, line and column on a malformed or
// incomplete CSV (an export made without --kappa / --kappa-run has no groups: the fix says so).
Atlas read_atlas(const std::string& csv_text, const std::string& source);
Atlas read_atlas_file(const std::string& path);
// The atlas shipped with the program (data/atlas/atlas_runs.csv as it was when the program was built).
Atlas shipped_atlas();

}  // namespace suffosion::hazard
