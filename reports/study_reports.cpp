#include "reports/study_reports.hpp"

#include "reports/ensemble_report.hpp"
#include "reports/sinkhole_report.hpp"

namespace suffosion::reports {

data::StudyReports study_reports() {
  data::StudyReports r;
  r.analysis = write_sinkhole_report;
  r.ensemble = write_ensemble_report;
  r.map = write_regime_map;
  return r;
}

}  // namespace suffosion::reports
