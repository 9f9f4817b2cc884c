#pragma once
// The reports of ensembles and maps (data/analysis/ensemble.hpp, regime_map.hpp), written into their folders.
#include <string>
#include <vector>

#include "data/analysis/ensemble.hpp"
#include "data/analysis/regime_map.hpp"

namespace suffosion::reports {

using data::EnsembleMember;
using data::EnsembleSummary;
using data::MapPoint;

// ensemble.md (the table per seed and the summary, with the scene and its cover height, and the runs left
// out: `failed`, one line each) and ensemble.csv (one row per seed) in `dir`; written atomically.
void write_ensemble_report(const std::string& dir, const std::string& scene_name, double cover_height,
                           const std::vector<EnsembleMember>& members, const EnsembleSummary& summary,
                           const std::vector<std::string>& failed);

// map.csv (one row per point: the varied values, the runs per regime, the majority and its share, mean t0,
// lambda / H and eroded mass), map.md (the same as a table, with the scene) and map.png (every run a marker
// coloured by its regime: x the first key, y the second, or the seed when one key is varied; the seeds of
// a point side by side), in `dir`, written atomically.
void write_regime_map(const std::string& dir, const std::string& scene_name, const std::vector<std::string>& keys,
                      const std::vector<MapPoint>& points);

}  // namespace suffosion::reports
