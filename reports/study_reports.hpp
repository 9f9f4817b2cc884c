#pragma once
// The reports a study writes beside its runs (data::StudyReports): a run's analysis, an ensemble's and a map's.
#include "data/study/sinkhole_study.hpp"

namespace suffosion::reports {

data::StudyReports study_reports();

}  // namespace suffosion::reports
