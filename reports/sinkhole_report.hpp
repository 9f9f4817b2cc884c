#pragma once
// The report of a sinkhole run's erosion analysis (data/analysis/sinkhole_analysis.hpp), written into the
// folder it read (SinkholeAnalysis::folder): analysis.md and analysis.csv (the regime with its evidence and
// confidence, t0, lambda and its sensitivity, the trough, the porosity, the call with each of the rule's
// numbers moved), space_time_column.png (and _bonds, _breaks for bonded covers), profile_at_t0.png, surface.png
// (the surface at the start, t0 and the end, the trough marked); and the
// same lines on `log`. A failed run's partial series is headed as such.
#include <iosfwd>

#include "data/analysis/sinkhole_analysis.hpp"

namespace suffosion::reports {

void write_sinkhole_report(const data::SinkholeAnalysis& a, std::ostream& log);

}  // namespace suffosion::reports
