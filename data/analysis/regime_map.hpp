#pragma once
// A regime map: a sinkhole scene over a grid of one or two varied scene keys (fluid.inlet_pressure,
// geometry.orifice, sample.cohesion_number, ...), every point run on the same packings as an ensemble
// (data/analysis/ensemble.hpp). The paper's phase diagrams (its Figs. 11 and 12: inlet pressure against
// orifice size) draw one run a point; here the packing alone can move a cover across a frontier (docs/results/
// paper_cases.md), so each point shows how its runs split between the regimes.
#include <string>
#include <vector>

#include "data/analysis/ensemble.hpp"

namespace suffosion::data {

struct MapPoint {
  std::vector<double> values;  // of the varied keys, in their order
  double cover_height = 0.0;   // m: H of the point's scene (lambda / H)
  std::vector<EnsembleMember> members;
  EnsembleSummary summary;
  std::size_t failed = 0;  // runs that failed and are left out (the point's ensemble.md names them)
};

// The folder of a point under the map's folder: "key=value" per varied key, joined by "__".
std::string map_point_folder(const std::vector<std::string>& keys, const std::vector<std::string>& values);

}  // namespace suffosion::data
