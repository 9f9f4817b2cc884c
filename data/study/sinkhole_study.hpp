#pragma once
// Sinkhole runs as a study sees them: a run in its folder with its row in the store (begun, resumed,
// continued or kept by data::decide_run), its analysis stored beside it, and the ensembles over packings and
// the regime maps over scene keys built from such runs. Notes go to `log` (flushed after each: a study
// runs for hours, often into a log file); the reports are written by data/analysis.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "data/analysis/ensemble.hpp"
#include "data/analysis/regime_map.hpp"
#include "data/analysis/sinkhole_analysis.hpp"
#include "data/store/results_store.hpp"
#include "data/study/folder_lock.hpp"
#include "data/study/run_lifecycle.hpp"
#include "solver/scene/settings.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "solver/sim/sinkhole_run.hpp"

namespace suffosion::data {

// The files a study writes beside its runs come from the reports layer above it (reports/study_reports.hpp):
// the analysis of a run (into its folder), an ensemble's report (into its folder) and a map's (into its root,
// after every point). Each may be empty: nothing is written.
struct StudyReports {
  std::function<void(const SinkholeAnalysis&, std::ostream& log)> analysis;
  std::function<void(const std::string& dir, const std::string& scene_name, double cover_height,
                     const std::vector<EnsembleMember>&, const EnsembleSummary&, const std::vector<std::string>& failed)>
      ensemble;
  std::function<void(const std::string& dir, const std::string& scene_name, const std::vector<std::string>& keys,
                     const std::vector<MapPoint>&)>
      map;
};

struct Study {
  ResultsStore& store;
  std::string code_version;  // stored with every run
  std::ostream& log;
  StudyReports reports;
};

// A member's call (regime, confidence, the rule's line, t0, lambda, the rule variants) from its run's analysis.
void set_call(EnsembleMember& m, const SinkholeAnalysis& a);
// The same from what the store holds of run `id`, its analysis and results: for a run imported from an
// export (`suffosion import`), whose folder's files are another machine's.
void set_stored_call(EnsembleMember& m, const ResultsStore& store, std::int64_t id);

// The note of a member counted from a shorter run: run `run` to `duration` s counts because its continuation
// to `asked` s (run `continuation`) failed at `failed_at` s for `reason` (its first line); `partial` is what
// the continuation's partial series read (partial_call_text).
std::string shorter_run_note(double duration, std::int64_t run, double asked, std::int64_t continuation,
                             double failed_at, const std::string& reason, const std::string& partial);

// The note on a failed run's partial series for an ensemble's report: "its partial series (not a result,
// not stored): dropout (0.9, progressive climb), t0 2.141 s, lambda 0.192 m (<a.folder>/analysis.md)", or
// why they could not be read.
std::string partial_call_text(const SinkholeAnalysis& a);
std::string partial_call_text(const std::string& why_not_read);

// The files of run folder `dir` that its report is made from, by name, for ResultsStore::put_files: the
// resolved scene, the series and the profiles; for a failed run FAILED.txt, the scene and those of
// failed_partial/. Those the folder lacks are left out.
std::map<std::string, std::string> report_inputs(const std::string& dir, bool failed);

// The erosion analysis of a run folder, reported and stored with the run (with the files it was made from:
// report_inputs); a failed run's partial series is read and reported, not stored.
SinkholeAnalysis analyse_and_store(const Study& study, std::int64_t id, const std::string& dir);

// The store's last run in folder `dir` whose files the folder holds; nullptr when there is none. A failed
// continuation of a finished run is passed over: it gave the folder back as that run left it (the run
// layer's before_continuation/).
const RunRow* last_run_in(const ResultsStore& store, const std::vector<RunRow>& rows, const std::string& dir);

// Run `row` failed continuing `holder`, which its folder holds again, and no run went there after it: its
// partial series are still that folder's failed_partial/.
bool is_failed_continuation_of(const ResultsStore& store, const std::vector<RunRow>& rows, const RunRow& row,
                               const RunRow& holder);

// What the folder `dir` and the store say about the last run there, for scene `s` (data::FolderRun).
FolderRun folder_run(const ResultsStore& store, const scene::SinkholeScene& s, const std::string& dir);

// One sinkhole run in `dir` as `request` asks (`run` or `resume`): SceneError when decide_run refuses.
struct SinkholeRun {
  sim::SinkholeRunResult result;
  std::int64_t id = -1, continued = -1;  // continued: the finished run this one continues, or -1
  bool resumed = false;
};
SinkholeRun run_sinkhole(const Study& study, const scene::SinkholeScene& s, const std::string& dir, RunRequest request);

// One seed of a sweep in three steps, so that its simulation may run in another process (an MPI rank of
// `suffosion atlas`) while one process writes the store: begin_seed decides (data::decide_run) and records
// the run, simulate_seed runs it without the store, end_seed stores its result and its analysis.
struct SeedTask {
  scene::SinkholeScene scene;
  std::string dir;
  std::int64_t id = -1;     // the run recorded for the seed
  bool keep = false;        // finished before: nothing to simulate
  bool imported = false;    // kept: a run imported from an export (`suffosion import`), its analysis the store's
  bool resume = false;      // from the folder's checkpoint: a resumed or a continued run
  bool continues = false;   // continues the finished run the folder holds (last)
  FolderRun last;           // what the folder held
  std::unique_ptr<FolderLock> lock;  // the folder's, held from begin_seed to end_seed
};
// The outcome of a seed: its member, "finished", "failed" or "interrupted", and the run that counts.
struct Seeded {
  EnsembleMember member;
  std::string status, message;
  std::int64_t run_id = -1;
};
SeedTask begin_seed(const Study& study, const scene::SinkholeScene& s, const std::string& dir);
// SIGINT and SIGTERM from now on stop the running simulation at its next step (with a checkpoint), and
// stop_was_requested says so to a process that dispatches runs.
void stop_on_signals();
bool stop_was_requested();
// The run itself (SIGINT and SIGTERM stop it at its next step, with a checkpoint); writes only its folder.
sim::SinkholeRunResult simulate_seed(const scene::SinkholeScene& s, const std::string& dir, bool resume, std::ostream& log);
// `r`: the simulation's result; null for a kept run.
Seeded end_seed(const Study& study, SeedTask& task, const sim::SinkholeRunResult* r);
// An ensemble's line on a failed seed: its reason and what its partial series read.
std::string seed_failure_note(const Study& study, const Seeded& r, std::uint64_t seed, const std::string& dir);

// The runs of one ensemble: `seeds` packings of `base` from `first_seed`, into root/seed_N, each recorded as
// the sweep's run at `point`, each analysed and stored. A seed goes on where the study stopped (RunRequest::sweep).
struct EnsembleRuns {
  std::vector<EnsembleMember> members;
  // "seed N: why", and what its partial series read, one per failed run (left out of the members)
  std::vector<std::string> failed;
  bool interrupted = false;  // a run was interrupted (SIGINT, SIGTERM): the seeds after it were not run
};
EnsembleRuns run_ensemble_seeds(const Study& study, const scene::SinkholeScene& base, int seeds,
                                std::uint64_t first_seed, const std::string& root, std::int64_t sweep,
                                const std::string& point);

// A varied key of a map with its values, as written (they name the points' folders) and as numbers, from
// "table.key=v1,v2,...". SceneError for a malformed one, sample.seed, a key varied twice or also --set.
struct VariedKey {
  std::string key;
  std::vector<std::string> texts;
  std::vector<double> values;
};
std::vector<VariedKey> parse_varied_keys(const std::vector<std::string>& vary, const scene::Settings& settings);

// The points of a map: the grid of one or two varied keys, each point's scene read (and checked) from
// `text` before the first run, so that a bad key or value fails now and not hours in.
struct MapGridPoint {
  std::vector<std::string> texts;
  std::vector<double> values;
  scene::SinkholeScene scene;
  std::string folder;  // under the map's folder (map_point_folder)
  std::string label;   // "key=value, key=value", the sweep's point
};
std::vector<MapGridPoint> map_grid(const std::string& text, const std::string& scene_path,
                                   const std::vector<VariedKey>& keys, const scene::Settings& settings);

// A point's ensemble summarised, with its report written into its folder `dir`.
MapPoint reported_point(const Study& study, const MapGridPoint& p, const EnsembleRuns& runs, const std::string& dir);

// Runs the map's points in turn into root/<point folder>, each an ensemble (its ensemble.md there), and
// writes map.md, map.csv and map.png in `root` after every point, so that a stopped map keeps the finished
// ones. `interrupted`: a run was stopped; the points after it were not run.
struct MapRuns {
  std::vector<MapPoint> done;
  std::size_t failed = 0;
  bool interrupted = false;
};
MapRuns run_map_points(const Study& study, const std::vector<MapGridPoint>& points, const std::vector<std::string>& keys,
                       int seeds, std::uint64_t first_seed, const std::string& root, std::int64_t sweep);

}  // namespace suffosion::data
