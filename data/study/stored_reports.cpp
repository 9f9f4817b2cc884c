#include "data/study/stored_reports.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "solver/core/error.hpp"
#include "solver/scene/sinkhole_scene.hpp"

namespace suffosion::data {

namespace fs = std::filesystem;

namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); !from.empty() && at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

double result_or_nan(const std::map<std::string, double>& results, const char* key) {
  const auto it = results.find(key);
  return it == results.end() ? NAN : it->second;
}

scene::SinkholeScene stored_scene_of(const ResultsStore& store, const RunRow& row) {
  return scene::read_sinkhole_scene(store.scene(row.id), "run " + std::to_string(row.id) + "'s scene in " + store.path());
}

// The note on a failed run's stored partial series, as partial_call made it when the run failed.
std::string stored_partial_call(const ResultsStore& store, const RunRow& failed) {
  try {
    SinkholeAnalysis a = analyse_stored_run(store, failed, failed.out_dir);
    return partial_call_text(a);
  } catch (const std::exception& e) {
    return partial_call_text(e.what());
  }
}

struct SeedRun {
  EnsembleMember member;
  bool counts = false;         // finished: a member
  std::string failed, left_out;  // the report's line for a failed run; why a run is left out
};

// One seed's latest run of a sweep, as run_seed reported it.
SeedRun seed_run(const ResultsStore& store, const std::vector<RunRow>& rows, const RunRow& row) {
  SeedRun out;
  const std::map<std::string, double> results = store.results(row.id);
  EnsembleMember& m = out.member;
  m.seed = std::uint64_t(row.seed);
  const double grains = result_or_nan(results, "grains_initial");
  m.grains = std::size_t(std::isnan(grains) ? 0.0 : grains);
  m.eroded_mass = result_or_nan(results, "eroded_mass_kg_m");
  m.wall_s = row.wall_s;
  if (row.status == "failed") {
    out.failed = "seed " + std::to_string(row.seed) + ": " + row.reason + "\n  " + stored_partial_call(store, row);
    return out;
  }
  if (row.status != "finished") {
    out.left_out = "seed " + std::to_string(row.seed) + ": run " + std::to_string(row.id) + " is " + row.status +
                   " (" + row.out_dir + "): left out";
    return out;
  }
  if (!row.imported_from.empty()) {  // its files are another machine's: the call its export carried
    set_stored_call(m, store, row.id);
    out.counts = true;
    return out;
  }
  set_call(m, analyse_stored_run(store, row, row.out_dir));
  // A continuation of this run that failed and gave the folder back to it (the folder's latest run).
  const RunRow* continuation = nullptr;
  for (const RunRow& r : rows)
    if (r.id > row.id && r.out_dir == row.out_dir)
      continuation = r.status == "failed" && std::llround(result_or_nan(store.results(r.id), "continues_run")) == row.id
                         ? &r
                         : nullptr;
  if (continuation)
    m.shorter_run = shorter_run_note(stored_scene_of(store, row).duration, row.id,
                                     stored_scene_of(store, *continuation).duration, continuation->id,
                                     result_or_nan(store.results(continuation->id), "simulated_s"),
                                     continuation->reason, stored_partial_call(store, *continuation));
  out.counts = true;
  return out;
}

struct PointRuns {
  std::vector<EnsembleMember> members;
  std::vector<std::string> failed;
  scene::SinkholeScene scene;
};

// The latest run of each seed folder among `runs`, in seed order.
PointRuns point_runs(const ResultsStore& store, const std::vector<RunRow>& rows, const std::vector<const RunRow*>& runs,
                     std::vector<std::string>& left_out) {
  std::map<std::string, const RunRow*> latest;
  for (const RunRow* r : runs)
    if (!latest.count(r->out_dir) || latest[r->out_dir]->id < r->id) latest[r->out_dir] = r;
  std::vector<const RunRow*> order;
  for (const auto& [dir, r] : latest) order.push_back(r);
  std::stable_sort(order.begin(), order.end(), [](const RunRow* a, const RunRow* b) { return a->seed < b->seed; });
  PointRuns out;
  // The point's scene from a run of this store: an imported run keeps its values, not its scene's text.
  const auto own = std::find_if(order.begin(), order.end(), [](const RunRow* r) { return r->imported_from.empty(); });
  if (own == order.end())
    throw SceneError(store.path() + ": run " + std::to_string(order.front()->id),
                     "every run of the point was imported (" + order.front()->imported_from + "): the store holds their calls, not their scene",
                     "make the report in the store they were run in, or run one seed of the point here");
  out.scene = stored_scene_of(store, **own);
  for (const RunRow* r : order) {
    SeedRun s = seed_run(store, rows, *r);
    if (s.counts) out.members.push_back(std::move(s.member));
    if (!s.failed.empty()) out.failed.push_back(std::move(s.failed));
    if (!s.left_out.empty()) left_out.push_back(std::move(s.left_out));
  }
  return out;
}

}  // namespace

StoredFolder::StoredFolder(const std::map<std::string, std::string>& files, const std::string& where) {
  std::string pattern = (fs::temp_directory_path() / "suffosion_report_XXXXXX").string();
  if (!mkdtemp(pattern.data()))
    throw IoError(pattern, "cannot make a temporary folder for the stored files", "free space in the temporary folder (TMPDIR)");
  path_ = pattern;
  try {
    for (const auto& [name, text] : files) {
      const fs::path relative(name);
      if (relative.is_absolute() || name.find("..") != std::string::npos)
        throw IoError(where, "a stored file is named " + name + ", outside the run's folder", "restore the store from a copy");
      const fs::path p = fs::path(path_) / relative;
      fs::create_directories(p.parent_path());
      std::ofstream out(p, std::ios::binary);
      out << text;
      if (!out) throw IoError(p.string(), "cannot write a stored file to read it", "free space in the temporary folder (TMPDIR)");
    }
  } catch (...) {  // a constructor that throws runs no destructor
    std::error_code ec;
    fs::remove_all(path_, ec);
    throw;
  }
}

StoredFolder::~StoredFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

SinkholeAnalysis analyse_stored_run(const ResultsStore& store, const RunRow& row, const std::string& folder) {
  const std::string where = store.path() + ": run " + std::to_string(row.id);
  if (!row.imported_from.empty())
    throw IoError(where, "the run was imported from " + row.imported_from + ": the store holds its results and analysis, not its files",
                  "analyse it in the store it was run in, or run its scene again");
  const std::map<std::string, std::string> files = store.files(row.id);
  if (files.empty())
    throw IoError(where, "the run was stored without the files its report is made from (by a version before the store kept them)",
                  "`suffosion analyse " + std::to_string(row.id) + " --store " + store.path() +
                      "` stores them from its folder " + row.out_dir);
  const StoredFolder tmp(files, where);
  const bool continuation =
      row.status == "failed" && store.results(row.id).count("continues_run") && files.count("failed_partial/timeseries.csv");
  SinkholeAnalysis a;
  try {
    a = analyse_sinkhole_run(tmp.path(), continuation);
  } catch (const IoError& e) {  // said of the run's folder, not of the temporary one
    throw IoError(replaced(e.where(), tmp.path(), row.out_dir), replaced(e.problem(), tmp.path(), row.out_dir),
                  replaced(e.fix(), tmp.path(), row.out_dir));
  } catch (const SceneError& e) {
    throw SceneError(replaced(e.where(), tmp.path(), row.out_dir), replaced(e.problem(), tmp.path(), row.out_dir),
                     replaced(e.fix(), tmp.path(), row.out_dir));
  }
  a.folder = a.partial ? (fs::path(folder) / "failed_partial").string() : folder;
  return a;
}

std::vector<std::string> report_stored_sweep(const ResultsStore& store, std::int64_t id, const std::string& out_dir,
                                             const StudyReports& reports) {
  SweepRow sweep;
  for (const SweepRow& s : store.sweeps())
    if (s.id == id) sweep = s;
  if (sweep.id != id)
    throw SceneError(store.path() + ": sweep " + std::to_string(id), "no such ensemble or map",
                     "`suffosion runs --store " + store.path() + "` lists the sweeps after the runs");
  const std::vector<RunRow> rows = store.runs();
  std::map<std::int64_t, const RunRow*> by_id;
  for (const RunRow& r : rows) by_id[r.id] = &r;
  std::vector<const RunRow*> runs;
  for (std::int64_t run : store.sweep_runs(id))
    if (by_id.count(run)) runs.push_back(by_id[run]);
  if (runs.empty())
    throw SceneError(store.path() + ": sweep " + std::to_string(id), "the " + sweep.kind + " has no runs yet",
                     "run it (suffosion " + sweep.kind + ")");
  std::vector<std::string> left_out;
  fs::create_directories(out_dir);
  if (sweep.kind == "ensemble") {
    const PointRuns p = point_runs(store, rows, runs, left_out);
    if (reports.ensemble) reports.ensemble(out_dir, p.scene.name, p.scene.height, p.members, summarise_ensemble(p.members), p.failed);
    return left_out;
  }
  // A map: its points in the grid's order, each from the runs stored at its label.
  std::vector<std::string> vary;
  for (std::size_t from = 0; from <= sweep.vary.size();) {
    const std::size_t to = std::min(sweep.vary.find("; ", from), sweep.vary.size());
    vary.push_back(sweep.vary.substr(from, to - from));
    from = to + 2;
  }
  const std::vector<VariedKey> keys = parse_varied_keys(vary, {});
  std::vector<std::string> names;
  for (const VariedKey& k : keys) names.push_back(k.key);
  std::vector<MapPoint> done;
  std::string scene_name;
  const std::size_t n0 = keys[0].values.size(), n1 = keys.size() > 1 ? keys[1].values.size() : 1;
  for (std::size_t i = 0; i < n0; ++i)
    for (std::size_t j = 0; j < n1; ++j) {
      std::vector<std::string> texts;
      MapPoint m;
      std::string label;
      for (std::size_t k = 0; k < keys.size(); ++k) {
        const std::size_t at = k == 0 ? i : j;
        texts.push_back(keys[k].texts[at]);
        m.values.push_back(keys[k].values[at]);
        label += (k ? ", " : "") + keys[k].key + "=" + keys[k].texts[at];
      }
      std::vector<const RunRow*> at_point;
      for (const RunRow* r : runs)
        if (r->point == label) at_point.push_back(r);
      if (at_point.empty()) continue;
      const PointRuns p = point_runs(store, rows, at_point, left_out);
      scene_name = p.scene.name;
      m.cover_height = p.scene.height;
      m.members = p.members;
      m.summary = summarise_ensemble(p.members);
      m.failed = p.failed.size();
      const fs::path point_dir = fs::path(out_dir) / map_point_folder(names, texts);
      fs::create_directories(point_dir);
      if (reports.ensemble) reports.ensemble(point_dir.string(), p.scene.name, p.scene.height, m.members, m.summary, p.failed);
      done.push_back(std::move(m));
    }
  if (reports.map && !done.empty()) reports.map(out_dir, scene_name, names, done);
  return left_out;
}

}  // namespace suffosion::data
