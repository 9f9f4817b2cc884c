#include "data/study/sinkhole_study.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "data/study/folder_lock.hpp"
#include "solver/core/csv_number.hpp"
#include "solver/core/error.hpp"
#include "solver/sim/sinkhole_model.hpp"

namespace suffosion::data {

namespace fs = std::filesystem;

namespace {

// Set by SIGINT / SIGTERM while a run is going: the run stops after its step and is stored as interrupted.
std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested.store(true); }

// A new run in `dir` (its lock held): a run there that a kill left 'running' is marked interrupted.
std::int64_t begin_sinkhole_run(const Study& study, const scene::SinkholeScene& s, const std::string& dir) {
  const std::int64_t id = study.store.begin_run(s.name, "sinkhole", s.resolved_toml(), std::int64_t(s.seed),
                                                study.code_version, dir, scene::sinkhole_key_units());
  if (const std::size_t killed = study.store.retire_killed_runs(dir, id))
    study.log << killed << " run(s) killed while running in " << dir << " marked interrupted\n";
  return id;
}

// The first line where two texts differ, quoted from both, for a message; empty when they are equal.
std::string first_difference(const std::string& ours, const std::string& theirs) {
  std::istringstream a(ours), b(theirs);
  std::string la, lb;
  while (true) {
    const bool more_a = bool(std::getline(a, la)), more_b = bool(std::getline(b, lb));
    if (!more_a && !more_b) return "";
    if (!more_a || !more_b || la != lb) return "`" + la + "` here, `" + lb + "` in the run's scene";
  }
}

// The scene run `row` was begun with, as the store holds it.
scene::SinkholeScene stored_scene(const ResultsStore& store, const RunRow& row) {
  return scene::read_sinkhole_scene(store.scene(row.id), "run " + std::to_string(row.id) + "'s scene in " + store.path());
}

// The first line where scene `s` differs from a run's scene `before`, both as the run sees them (checked: a
// raised lattice speed filled in, so that a run's own scene.resolved.toml compares equal); `any_duration`:
// run.duration taken as the run's. Empty when they agree. A scene the checks refuse is compared as written:
// the run that follows fails on it and is recorded as failed, as a first attempt would be.
std::string scene_difference(scene::SinkholeScene before, scene::SinkholeScene s, bool any_duration) {
  if (any_duration) s.duration = before.duration;
  std::ostringstream quiet;
  try {
    sim::check_sinkhole_scene(before, quiet);
    sim::check_sinkhole_scene(s, quiet);
  } catch (const Error&) {
  }
  return first_difference(s.resolved_toml(), before.resolved_toml());
}

// Runs (or, with `resume`, continues) sinkhole scene `s` in `dir` as run `id`, and stores how it ended: its
// status, scalar results and time series. A run that throws is stored as failed before the error goes on.
// The run's result into its row: its series and scalars, or a failed run's partial files and reason.
void record_run(const Study& study, std::int64_t id, const std::string& dir, const sim::SinkholeRunResult& r) {
  if (r.status == "failed") {
    study.store.put_files(id, report_inputs(dir, true));
    study.store.end_run(id, "failed", r.message, r.wall_s, {{"simulated_s", r.simulated}});
    return;
  }
  std::vector<std::string> quantities;
  std::vector<std::vector<double>> rows;
  read_series_csv(dir + "/timeseries.csv", quantities, rows);
  study.store.add_series(id, quantities, rows);
  study.store.end_run(id, r.status, r.message, r.wall_s,
                      {{"eroded_mass_kg_m", r.eroded_mass},
                       {"bonds_broken", double(r.bonds_broken)},
                       {"bonds_initial", double(r.bonds_initial)},
                       {"grains_initial", double(r.grains_initial)},
                       {"grains_final", double(r.grains_final)},
                       {"surface_initial_m", r.surface_initial},
                       {"surface_final_m", r.surface_final},
                       {"damage_front_m", r.front_height},
                       {"bond_strength_n_m", r.bond_strength},
                       {"simulated_s", r.simulated}});
}

// The simulation of run `id`; an exception (a check before its first step) ends the run as failed and goes on.
sim::SinkholeRunResult simulate_run(const Study& study, const scene::SinkholeScene& s, const std::string& dir,
                                    std::int64_t id, bool resume) {
  try {
    return simulate_seed(s, dir, resume, study.log);
  } catch (const std::exception& e) {
    study.store.end_run(id, "failed", e.what(), 0.0, {});
    throw;
  }
}

sim::SinkholeRunResult run_into_store(const Study& study, const scene::SinkholeScene& s, const std::string& dir,
                                      std::int64_t id, bool resume) {
  const sim::SinkholeRunResult r = simulate_run(study, s, dir, id, resume);
  record_run(study, id, dir, r);
  return r;
}

// What the partial series of a failed run in `dir` (its failed_partial/) read, for the ensemble's note on
// that seed (partial_call_text). `continuation`: the run continued the finished run the folder holds again.
// Runs of these scenes mostly fail on the jet through an orifice the collapse drained, so the collapse
// before the failure shows there (docs/model/analysis.md).
std::string partial_call(const Study& study, const std::string& dir, bool continuation) {
  std::ostringstream discarded;  // the analysis's own log: the note is what the ensemble reports
  try {
    const SinkholeAnalysis a = analyse_sinkhole_run(dir, continuation);
    if (study.reports.analysis) study.reports.analysis(a, discarded);
    return partial_call_text(a);
  } catch (const std::exception& e) {
    return partial_call_text(e.what());
  }
}

}  // namespace

void stop_on_signals() {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

bool stop_was_requested() { return stop_requested.load(); }

sim::SinkholeRunResult simulate_seed(const scene::SinkholeScene& s, const std::string& dir, bool resume, std::ostream& log) {
  sim::SinkholeRunOptions opt;
  opt.out_dir = dir;
  opt.resume = resume;
  opt.progress = true;
  opt.stop = &stop_requested;
  stop_on_signals();
  return sim::run_sinkhole_scene(s, opt, log);
}

namespace {

// A finished run imported from an export (`suffosion import`) that was this seed in this folder, on
// another machine: the same folder, seed and scene, to the byte; none when there is none.
std::optional<RunRow> imported_run_of(const ResultsStore& store, const scene::SinkholeScene& s, const std::string& dir) {
  const std::string hash = ResultsStore::hash(s.resolved_toml());
  std::error_code ec;
  std::optional<RunRow> found;
  for (const RunRow& r : store.runs())
    if (!r.imported_from.empty() && r.kind == "sinkhole" && r.status == "finished" && r.seed == std::int64_t(s.seed) &&
        r.scene_hash == hash && (r.out_dir == dir || fs::equivalent(r.out_dir, dir, ec)))
      found = r;
  return found;
}

}  // namespace

SeedTask begin_seed(const Study& study, const scene::SinkholeScene& s, const std::string& dir) {
  ResultsStore& store = study.store;
  fs::create_directories(dir);
  SeedTask t;
  t.scene = s;
  t.dir = dir;
  t.lock = std::make_unique<FolderLock>(dir);  // before the decision: two studies in one folder would both begin
  t.last = folder_run(store, s, dir);
  if (!t.last.exists)
    if (const std::optional<RunRow> imported = imported_run_of(store, s, dir)) {
      t.keep = t.imported = true;
      t.id = imported->id;
      t.last.wall_s = imported->wall_s;
      study.log << "seed " << s.seed << ": run " << t.id << " (" << imported->imported_from << ") finished before in "
                << dir << "; kept" << std::endl;
      return t;
    }
  const RunDecision decision = decide_run(t.last, RunRequest::sweep, s.duration, dir);
  if (decision.action == RunAction::refuse) throw SceneError(dir, decision.problem, decision.fix);
  if (decision.action == RunAction::keep) {
    t.keep = true;
    t.id = t.last.id;
    study.log << "seed " << s.seed << ": run " << t.id << " in " << dir << " finished before; kept" << std::endl;
    return t;
  }
  t.continues = decision.action == RunAction::continue_finished;
  t.resume = t.continues || decision.action == RunAction::resume;
  if (decision.action == RunAction::resume) {
    t.id = t.last.id;
    store.reopen_run(t.id);
  } else {
    t.id = begin_sinkhole_run(study, s, dir);
    if (t.continues) store.note_continuation(t.id, t.last.id);
  }
  study.log << "seed " << s.seed << ": run " << t.id << " -> " << dir
            << (t.continues                                       ? " (continues run " + std::to_string(t.last.id) + ")"
                : decision.action == RunAction::resume ? " (resumed)"
                                                                  : "")
            << std::endl;
  return t;
}

Seeded end_seed(const Study& study, SeedTask& t, const sim::SinkholeRunResult* r) {
  ResultsStore& store = study.store;
  const scene::SinkholeScene& s = t.scene;
  Seeded out;
  std::int64_t id = t.id;
  if (t.keep) {
    out.status = "finished";
    out.member.wall_s = t.last.wall_s;
  } else {
    record_run(study, t.id, t.dir, *r);
    out.status = r->status, out.message = r->message;
    out.member.wall_s = r->wall_s;
    if (t.continues && r->status == "failed") {
      // The folder is the finished run's again (the run layer gave it back): that result counts, said so.
      out.member.shorter_run = shorter_run_note(t.last.duration, t.last.id, s.duration, t.id, r->simulated, r->message,
                                                partial_call(study, t.dir, true));
      study.log << "seed " << s.seed << ": the continuation failed; run " << t.last.id << " to "
                << report_number(t.last.duration) << " s counts" << std::endl;
      id = t.last.id;
      out.status = "finished";
      out.member.wall_s = t.last.wall_s;
    }
  }
  out.run_id = id;
  const std::map<std::string, double> results = store.results(id);
  auto result = [&](const char* key) {
    const auto it = results.find(key);
    return it == results.end() ? NAN : it->second;
  };
  EnsembleMember& m = out.member;
  m.seed = s.seed;
  m.grains = std::size_t(std::isnan(result("grains_initial")) ? 0.0 : result("grains_initial"));
  m.eroded_mass = result("eroded_mass_kg_m");
  if (t.imported) {  // its folder was another machine's: the call its export carried
    set_stored_call(m, store, id);
  } else if (out.status == "finished") {
    set_call(m, analyse_and_store(study, id, t.dir));
  }
  study.log.flush();
  t.lock.reset();  // the folder is free again
  return out;
}

std::string seed_failure_note(const Study& study, const Seeded& r, std::uint64_t seed, const std::string& dir) {
  return "seed " + std::to_string(seed) + ": " + r.message + "\n  " + partial_call(study, dir, false);
}

void set_call(EnsembleMember& m, const SinkholeAnalysis& a) {
  m.regime = a.regime.regime;
  m.confidence = a.regime.confidence;
  m.decided_by = a.regime.decided_by;
  m.t0 = a.regime.onset.found ? a.regime.onset.t0 : NAN;
  m.lambda = a.lambda_width();
  m.variants_agreeing = a.variants_agreeing();
  m.variants = a.rule_sensitivity.size();
}

void set_stored_call(EnsembleMember& m, const ResultsStore& store, std::int64_t id) {
  const std::map<std::string, double> results = store.results(id);
  const auto result = [&](const char* key) {
    const auto it = results.find(key);
    return it == results.end() ? NAN : it->second;
  };
  const AnalysisRow a = store.analysis(id);
  const double code = result("regime_code");
  m.regime = std::isnan(code) ? analysis::Regime::undecided : analysis::Regime(int(std::lround(code)));
  m.confidence = a.confidence;
  m.decided_by = a.decided_by;
  m.t0 = result("t0_s");
  m.lambda = std::isnan(m.t0) ? NAN : result("lambda_m");
  m.variants = std::isnan(result("rule_variants")) ? 0 : std::size_t(result("rule_variants"));
  m.variants_agreeing = std::isnan(result("rule_variants_agreeing")) ? 0 : std::size_t(result("rule_variants_agreeing"));
}

std::string shorter_run_note(double duration, std::int64_t run, double asked, std::int64_t continuation,
                             double failed_at, const std::string& reason, const std::string& partial) {
  std::string note = "to ";  // appended piece by piece (GCC 12's -Wrestrict on + chains)
  note += report_number(duration);
  note += " s (run " + std::to_string(run) + "); its continuation to ";
  note += report_number(asked);
  note += " s (run " + std::to_string(continuation) + ") failed at ";
  note += report_number(failed_at);
  note += " s: ";
  note += reason.substr(0, reason.find('\n'));
  note += "; " + partial;
  return note;
}

std::string partial_call_text(const SinkholeAnalysis& a) {
  std::string call = "its partial series (not a result, not stored): ";
  call += analysis::regime_name(a.regime.regime);
  call += " (" + report_number(a.regime.confidence, 2) + ", " + a.regime.decided_by + ")";
  if (a.regime.onset.found) {
    call += ", t0 ";
    call += report_number(a.regime.onset.t0);
    call += " s";
  }
  if (std::isfinite(a.lambda_width())) {
    call += ", lambda ";
    call += report_number(a.lambda_width());
    call += " m";
  }
  call += " (" + a.folder + "/analysis.md)";
  return call;
}

std::string partial_call_text(const std::string& why_not_read) {
  std::string call = "its partial series (not a result, not stored): not read (";
  call += why_not_read;
  call += ")";
  return call;
}

std::map<std::string, std::string> report_inputs(const std::string& dir, bool failed) {
  static const char* const series[] = {"scene.resolved.toml", "timeseries.csv", "profiles_column.csv", "profiles_across.csv"};
  std::vector<std::string> names;
  if (failed) {
    names = {"FAILED.txt", "scene.resolved.toml"};
    for (const char* f : series) names.push_back(std::string("failed_partial/") + f);
  } else {
    names.assign(std::begin(series), std::end(series));
  }
  std::map<std::string, std::string> out;
  for (const std::string& name : names) {
    const fs::path p = fs::path(dir) / name;
    if (!fs::is_regular_file(p)) continue;
    std::ifstream in(p, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw IoError(p.string(), "cannot read the run's file to store it", "check the folder is readable");
    out[name] = text.str();
  }
  return out;
}

const RunRow* last_run_in(const ResultsStore& store, const std::vector<RunRow>& rows, const std::string& dir) {
  std::error_code ec;  // a stored folder that is gone is simply not this one
  const RunRow* last = nullptr;
  for (const auto& row : rows)  // an imported run's folder was on another machine
    if (row.imported_from.empty() && fs::equivalent(row.out_dir, dir, ec) &&
        !(row.status == "failed" && store.results(row.id).count("continues_run")))
      last = &row;
  return last;
}

bool is_failed_continuation_of(const ResultsStore& store, const std::vector<RunRow>& rows, const RunRow& row,
                               const RunRow& holder) {
  const std::map<std::string, double> results = store.results(row.id);
  const auto from = results.find("continues_run");
  if (row.status != "failed" || from == results.end() || std::llround(from->second) != holder.id) return false;
  std::error_code ec;
  for (const auto& later : rows)
    if (later.id > row.id && fs::equivalent(later.out_dir, row.out_dir, ec)) return false;
  return fs::exists(fs::path(row.out_dir) / "failed_partial" / "timeseries.csv");
}

SinkholeAnalysis analyse_and_store(const Study& study, std::int64_t id, const std::string& dir) {
  SinkholeAnalysis a = analyse_sinkhole_run(dir);
  if (study.reports.analysis) study.reports.analysis(a, study.log);
  if (a.partial) {
    study.log << "analysis of the partial series: " << a.folder << "/analysis.md (not stored: run " << id
              << " failed)\n";
    return a;
  }
  study.store.put_files(id, report_inputs(dir, false));
  study.store.set_analysis(id, analysis::regime_name(a.regime.regime), a.regime.confidence, a.regime.evidence,
                           a.regime.decided_by, a.numbers());
  study.log << "analysis: " << dir << "/analysis.md, " << dir << "/space_time_column.png\n";
  return a;
}

FolderRun folder_run(const ResultsStore& store, const scene::SinkholeScene& s, const std::string& dir) {
  FolderRun f;
  const std::vector<RunRow> rows = store.runs();
  const RunRow* last = last_run_in(store, rows, dir);
  if (!last) return f;
  f.exists = true;
  f.id = last->id;
  f.status = last->status;
  const scene::SinkholeScene before = stored_scene(store, *last);
  f.duration = before.duration;
  f.difference = scene_difference(before, s, false);
  f.same_scene = last->scene_hash == ResultsStore::hash(s.resolved_toml()) || f.difference.empty();
  f.only_duration_differs = !f.same_scene && scene_difference(before, s, true).empty();
  f.has_checkpoint = fs::exists(fs::path(dir) / "checkpoint.bin");
  f.wall_s = last->wall_s;
  return f;
}

SinkholeRun run_sinkhole(const Study& study, const scene::SinkholeScene& s, const std::string& dir, RunRequest request) {
  fs::create_directories(dir);
  const FolderLock lock(dir);  // before the decision: two runs in one folder would both begin
  const FolderRun last = folder_run(study.store, s, dir);
  const RunDecision decision = decide_run(last, request, s.duration, dir);
  if (decision.action == RunAction::refuse)
    throw SceneError(request == RunRequest::resume ? "--resume" : dir, decision.problem, decision.fix);
  SinkholeRun out;
  if (decision.action == RunAction::resume) {
    out.id = last.id;
    out.resumed = true;
    study.store.reopen_run(out.id);
  } else {
    if (request == RunRequest::replace && last.exists) {
      const std::size_t removed = sim::remove_run_outputs(dir);
      study.log << "replacing run " << last.id << " (" << last.status << ") in " << dir << ": " << removed
                << " of its files removed; its row stays in the store\n";
    }
    out.id = begin_sinkhole_run(study, s, dir);
    if (decision.action == RunAction::continue_finished) {
      out.continued = last.id;
      study.store.note_continuation(out.id, last.id);
    }
  }
  study.log << "sinkhole scene " << s.name << " (" << s.source << ") -> " << dir << ", run " << out.id << " in "
            << study.store.path()
            << (out.continued >= 0 ? " (continues run " + std::to_string(out.continued) + ")"
                : out.resumed      ? " (resumed)"
                                   : "")
            << "\n";
  out.result = run_into_store(study, s, dir, out.id, out.resumed || out.continued >= 0);
  return out;
}

EnsembleRuns run_ensemble_seeds(const Study& study, const scene::SinkholeScene& base, int seeds,
                                std::uint64_t first_seed, const std::string& root, std::int64_t sweep,
                                const std::string& point) {
  EnsembleRuns out;
  for (int k = 0; k < seeds; ++k) {
    scene::SinkholeScene s = base;
    s.seed = first_seed + std::uint64_t(k);
    const std::string dir = (fs::path(root) / ("seed_" + std::to_string(s.seed))).string();
    SeedTask task = begin_seed(study, s, dir);
    Seeded r;
    if (task.keep) {
      r = end_seed(study, task, nullptr);
    } else {
      const sim::SinkholeRunResult run = simulate_run(study, task.scene, task.dir, task.id, task.resume);
      r = end_seed(study, task, &run);
    }
    if (r.run_id >= 0) study.store.add_sweep_run(sweep, r.run_id, point);
    if (r.status == "interrupted") {
      out.interrupted = true;
      return out;
    }
    if (r.status == "failed") {
      out.failed.push_back(seed_failure_note(study, r, s.seed, dir));
      continue;
    }
    out.members.push_back(r.member);
  }
  return out;
}

std::vector<VariedKey> parse_varied_keys(const std::vector<std::string>& vary, const scene::Settings& settings) {
  if (vary.empty() || vary.size() > 2)
    throw SceneError("--vary", "a map varies one or two scene keys, got " + std::to_string(vary.size()),
                     "give --vary table.key=v1,v2,... once or twice (e.g. --vary fluid.inlet_pressure=500,1000,2000)");
  std::vector<VariedKey> keys;
  for (const std::string& spec : vary) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw SceneError("--vary " + spec, "expected table.key=v1,v2,...", "write e.g. --vary fluid.inlet_pressure=500,1000");
    VariedKey v;
    v.key = spec.substr(0, eq);
    if (v.key == "sample.seed")
      throw SceneError("--vary sample.seed", "the seeds are every point's packings, not an axis of the map",
                       "give the packings with --seeds and --first-seed");
    if (std::any_of(keys.begin(), keys.end(), [&](const VariedKey& k) { return k.key == v.key; }))
      throw SceneError("--vary " + v.key, "the key is varied twice", "give each key one --vary with all its values");
    for (const std::string& set : settings)
      if (set.rfind(v.key + "=", 0) == 0)
        throw SceneError("--vary " + v.key, "the key is also given by --set " + set, "drop one of the two");
    std::stringstream list(spec.substr(eq + 1));
    for (std::string text; std::getline(list, text, ',');) {
      const std::string fix = "give numbers: " + v.key + "=500,1000";
      const double x = csv_number(text, "--vary " + v.key, fix);
      if (!std::isfinite(x))
        throw SceneError("--vary " + v.key, "the value \"" + text + "\" is not a number", fix);
      v.texts.push_back(text);
      v.values.push_back(x);
    }
    keys.push_back(std::move(v));
  }
  return keys;
}

std::vector<MapGridPoint> map_grid(const std::string& text, const std::string& scene_path,
                                   const std::vector<VariedKey>& keys, const scene::Settings& settings) {
  std::vector<MapGridPoint> points;
  std::vector<std::string> names;
  for (const VariedKey& k : keys) names.push_back(k.key);
  const std::size_t n0 = keys[0].values.size(), n1 = keys.size() > 1 ? keys[1].values.size() : 1;
  for (std::size_t i = 0; i < n0; ++i)
    for (std::size_t j = 0; j < n1; ++j) {
      MapGridPoint p;
      scene::Settings point_settings = settings;
      for (std::size_t k = 0; k < keys.size(); ++k) {
        const std::size_t at = k == 0 ? i : j;
        p.texts.push_back(keys[k].texts[at]);
        p.values.push_back(keys[k].values[at]);
        point_settings.push_back(keys[k].key + "=" + keys[k].texts[at]);
        p.label += (k ? ", " : "") + keys[k].key + "=" + keys[k].texts[at];
      }
      p.scene = scene::read_sinkhole_scene(text, scene_path, point_settings);
      p.folder = map_point_folder(names, p.texts);
      points.push_back(std::move(p));
    }
  return points;
}

MapPoint reported_point(const Study& study, const MapGridPoint& p, const EnsembleRuns& runs, const std::string& dir) {
  MapPoint m;
  m.values = p.values;
  m.cover_height = p.scene.height;
  m.members = runs.members;
  m.summary = summarise_ensemble(runs.members);
  m.failed = runs.failed.size();
  if (study.reports.ensemble) study.reports.ensemble(dir, p.scene.name, p.scene.height, m.members, m.summary, runs.failed);
  return m;
}

MapRuns run_map_points(const Study& study, const std::vector<MapGridPoint>& points, const std::vector<std::string>& keys,
                       int seeds, std::uint64_t first_seed, const std::string& root, std::int64_t sweep) {
  MapRuns out;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const MapGridPoint& p = points[k];
    const std::string dir = (fs::path(root) / p.folder).string();
    study.log << "point " << k + 1 << " of " << points.size() << ": " << p.folder << std::endl;
    const EnsembleRuns runs = run_ensemble_seeds(study, p.scene, seeds, first_seed, dir, sweep, p.label);
    if (runs.interrupted) {
      out.interrupted = true;
      return out;
    }
    MapPoint m = reported_point(study, p, runs, dir);
    out.failed += m.failed;
    out.done.push_back(std::move(m));
    // after every point: a stopped map keeps the finished ones
    if (study.reports.map) study.reports.map(root, p.scene.name, keys, out.done);
  }
  return out;
}

}  // namespace suffosion::data
