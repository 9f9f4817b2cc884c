#pragma once
// The reports of stored sinkhole runs, ensembles and maps made again from the results store alone
// (`suffosion report`): a run's analysis from the files it was made from (ResultsStore::files, stored when
// the run was analysed or failed), an ensemble's and a map's from the runs they keep, each seed's latest.
// The rebuilt files equal those written when the runs ended, byte for byte, when the code is the same.
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "data/analysis/sinkhole_analysis.hpp"
#include "data/store/results_store.hpp"
#include "data/study/sinkhole_study.hpp"

namespace suffosion::data {

// Stored files (ResultsStore::files) laid out under their names in a new temporary folder, removed with the
// object; IoError naming `where` (the run) when a name would leave the folder or a file cannot be written.
class StoredFolder {
 public:
  StoredFolder(const std::map<std::string, std::string>& files, const std::string& where);
  ~StoredFolder();
  StoredFolder(const StoredFolder&) = delete;
  StoredFolder& operator=(const StoredFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The analysis of stored sinkhole run `id` read from its stored files laid out as its folder was (in a
// temporary folder, removed after); a.folder is `folder`, or `folder`/failed_partial for a failed run's
// partial series, so that a report goes there. IoError when the run was stored without its files (by a
// version before the store kept them: `suffosion analyse ID` stores them from its folder).
SinkholeAnalysis analyse_stored_run(const ResultsStore& store, const RunRow& row, const std::string& folder);

// Sweep `id`'s reports made again into out_dir with `reports` (an ensemble's ensemble.md and .csv; a map's
// map.md, .csv and .png, and each point's ensemble report in its folder under out_dir), from each seed's
// latest run in the sweep. Runs still running or interrupted are left out, and returned, one line each.
std::vector<std::string> report_stored_sweep(const ResultsStore& store, std::int64_t id, const std::string& out_dir,
                                             const StudyReports& reports);

}  // namespace suffosion::data
