#include "commands.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "analysis/ensemble.hpp"
#include "analysis/regime_map.hpp"
#include "analysis/sinkhole_analysis.hpp"
#include "core/error.hpp"
#include "dem/stress.hpp"
#include "io/grain_output.hpp"
#include "io/plot.hpp"
#include "io/vtk_writer.hpp"
#include "scene/fluid_scene.hpp"
#include "scene/packing.hpp"
#include "scene/sinkhole_scene.hpp"
#include "sim/fluid_run.hpp"
#include "sim/sinkhole_model.hpp"
#include "sim/sinkhole_run.hpp"
#include "store/results_store.hpp"
#include "verify/coupling_cases.hpp"
#include "verify/dem_cases.hpp"
#include "verify/lbm_cases.hpp"

namespace suffosion::app {

namespace {

// Runs fluid scene `scene` into `out_dir` as a run of the store (`store_path`, or beside the folder).
int run_and_report(scene::FluidScene scene, const std::string& out_dir, const std::string& store_path) {
  std::filesystem::create_directories(out_dir);
  data::ResultsStore store(store_path.empty() ? default_store(out_dir) : store_path);
  // Seed 0: a fluid scene has no packing of its own (a disk layer's seed is among the run's parameters).
  const std::int64_t id =
      store.begin_run(scene.name, "fluid", scene.resolved_toml(), 0, SUFFOSION_VERSION, out_dir);
  std::cout << "scene " << scene.name << " (" << scene.source << ") -> " << out_dir << ", run " << id << " in "
            << store.path() << "\n";
  sim::FluidRunOptions opt;
  opt.out_dir = out_dir;
  opt.progress = true;
  sim::FluidRunResult r;
  try {
    r = sim::run_fluid_scene(std::move(scene), opt, std::cout);
  } catch (const std::exception& e) {
    store.end_run(id, "failed", e.what(), 0.0, {});
    throw;
  }
  if (r.status != "finished") {
    store.end_run(id, "failed", r.message, r.wall_s, {});
    std::cerr << "error: " << r.message << "\n";
    return 4;
  }
  std::map<std::string, double> results = {{"steps", double(r.steps)},
                                           {"simulated_s", r.simulated_si},
                                           {"mflups", r.mflups},
                                           {"max_speed_m_s", r.max_speed_si},
                                           {"grain_reynolds", r.reynolds},
                                           {"mass_drift", r.mass_drift}};
  for (const auto& f : r.fluxes) results["flux_" + f.side + "_m2_s"] = f.flux_si;
  store.end_run(id, "finished", "", r.wall_s, results);
  std::printf("finished: %lld steps (%.4g s simulated) in %.3g s wall, %.1f MFLUPS\n", (long long)r.steps,
              r.simulated_si, r.wall_s, r.mflups);
  std::printf("max speed %.4g m/s, grain Reynolds number %.3g, fluid mass drift %.2e\n", r.max_speed_si, r.reynolds,
              r.mass_drift);
  for (const auto& f : r.fluxes) std::printf("flux in through %s: %.5g m^2/s per m\n", f.side.c_str(), f.flux_si);
  std::printf("summary: %s/summary.md, fields: %s/fluid.pvd, store: %s (run %lld)\n", out_dir.c_str(),
              out_dir.c_str(), store.path().c_str(), (long long)id);
  return 0;
}

}  // namespace

int run_demo(const std::string& out_dir, const std::string& store_path) {
  return run_and_report(scene::read_fluid_scene(scene::demo_fluid_scene_text(), "embedded:demo_fluid"), out_dir,
                        store_path);
}

std::string default_store(const std::string& out_dir) {
  if (const char* env = std::getenv("SUFFOSION_STORE"); env && *env) return env;
  std::filesystem::path dir = std::filesystem::path(out_dir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // "runs/a/" is the folder a, as "runs/a"
  const std::filesystem::path parent = dir.parent_path();
  return ((parent.empty() ? std::filesystem::path(".") : parent) / "suffosion.sqlite").string();
}

namespace {

// The erosion analysis of a run folder, stored with the run; a failed run's partial series is read, not stored.
data::SinkholeAnalysis analyse_and_store(data::ResultsStore& store, std::int64_t id, const std::string& dir) {
  data::SinkholeAnalysis a = data::analyse_sinkhole_run(dir, std::cout);
  if (a.partial) {
    std::printf("analysis of the partial series: %s/analysis.md (not stored: run %lld failed)\n", a.folder.c_str(),
                (long long)id);
    return a;
  }
  store.set_analysis(id, analysis::regime_name(a.regime.regime), a.regime.confidence, a.regime.evidence,
                     a.regime.decided_by, a.numbers());
  std::printf("analysis: %s/analysis.md, %s/space_time_column.png\n", dir.c_str(), dir.c_str());
  return a;
}

// Set by SIGINT / SIGTERM while a run is going: the run stops after its step and is stored as interrupted.
std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested.store(true); }

// A new run of sinkhole scene `s` in `dir`, in status running; returns its id.
std::int64_t begin_sinkhole_run(data::ResultsStore& store, const scene::SinkholeScene& s, const std::string& dir) {
  return store.begin_run(s.name, "sinkhole", s.resolved_toml(), std::int64_t(s.seed), SUFFOSION_VERSION, dir);
}

// The store's last run in folder `dir` whose files the folder holds; nullptr when there is none. A failed
// continuation of a finished run is passed over: it gave the folder back as that run left it (the run
// layer's before_continuation/).
const data::RunRow* last_run_in(const data::ResultsStore& store, const std::vector<data::RunRow>& rows,
                                const std::string& dir) {
  std::error_code ec;  // a stored folder that is gone is simply not this one
  const data::RunRow* last = nullptr;
  for (const auto& row : rows)
    if (std::filesystem::equivalent(row.out_dir, dir, ec) &&
        !(row.status == "failed" && store.results(row.id).count("continues_run")))
      last = &row;
  return last;
}

// Run `row` failed continuing `holder`, which its folder holds again, and no run went there after it: its
// partial series are still that folder's failed_partial/.
bool is_failed_continuation_of(const data::ResultsStore& store, const std::vector<data::RunRow>& rows,
                               const data::RunRow& row, const data::RunRow& holder) {
  const std::map<std::string, double> results = store.results(row.id);
  const auto from = results.find("continues_run");
  if (row.status != "failed" || from == results.end() || std::llround(from->second) != holder.id) return false;
  std::error_code ec;
  for (const auto& later : rows)
    if (later.id > row.id && std::filesystem::equivalent(later.out_dir, row.out_dir, ec)) return false;
  return std::filesystem::exists(std::filesystem::path(row.out_dir) / "failed_partial" / "timeseries.csv");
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
scene::SinkholeScene stored_scene(const data::ResultsStore& store, const data::RunRow& row) {
  return scene::read_sinkhole_scene(store.scene(row.id),
                                    "run " + std::to_string(row.id) + "'s scene in " + store.path());
}

// The first line where scene `s` differs from a run's scene `before`, both as the run sees them (checked: a
// raised lattice speed filled in, so that a run's own scene.resolved.toml compares equal); `any_duration`:
// run.duration taken as the run's. Empty when they agree.
std::string scene_difference(scene::SinkholeScene before, scene::SinkholeScene s, bool any_duration) {
  if (any_duration) s.duration = before.duration;
  std::ostringstream quiet;
  sim::check_sinkhole_scene(before, quiet);
  sim::check_sinkhole_scene(s, quiet);
  return first_difference(s.resolved_toml(), before.resolved_toml());
}

// Throws SceneError unless the finished run `row` in `dir` can be continued as scene `s` from its final
// state: the same scene but for a longer run.duration, and checkpoint.bin kept (output.keep_final_state).
// The error says which of the three fails.
void require_continuable(const data::ResultsStore& store, const data::RunRow& row, const scene::SinkholeScene& s,
                         const std::string& dir) {
  const std::string run = "run " + std::to_string(row.id);
  const scene::SinkholeScene before = stored_scene(store, row);
  const std::string difference = scene_difference(before, s, true);
  if (!difference.empty())
    throw SceneError(dir, "holds " + run + " of another scene: " + difference,
                     "only run.duration may differ to continue a finished run (see " + dir +
                         "/scene.resolved.toml); for another scene give another --out, or move that folder away");
  const double reached = before.duration;
  if (s.duration <= reached)
    throw SceneError(s.source + ": run.duration",
                     run + " in " + dir + " finished at run.duration = " + data::report_number(reached) +
                         " s: nothing to continue to " + data::report_number(s.duration) + " s",
                     "ask for a longer run.duration (--set run.duration=...), or give another --out");
  if (!std::filesystem::exists(std::filesystem::path(dir) / "checkpoint.bin"))
    throw SceneError(dir, run + " kept no final state (output.keep_final_state = false, or checkpoint.bin removed)",
                     "run the scene with the longer run.duration into another --out");
}

// Runs (or, with `resume`, continues) sinkhole scene `s` in `dir` as run `id` of `store`, and stores how it
// ended: its status, scalar results and time series. A run that throws is stored as failed before the
// error goes on. Notes, and the progress bar on a terminal, go to standard output.
sim::SinkholeRunResult run_into_store(data::ResultsStore& store, const scene::SinkholeScene& s, const std::string& dir,
                                      std::int64_t id, bool resume) {
  sim::SinkholeRunResult r;
  sim::SinkholeRunOptions opt;
  opt.out_dir = dir;
  opt.resume = resume;
  opt.progress = true;
  opt.stop = &stop_requested;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    r = sim::run_sinkhole_scene(s, opt, std::cout);
  } catch (const std::exception& e) {
    store.end_run(id, "failed", e.what(), 0.0, {});
    throw;
  }
  if (r.status == "failed") {
    store.end_run(id, "failed", r.message, r.wall_s, {});
    return r;
  }
  std::vector<std::string> quantities;
  std::vector<std::vector<double>> rows;
  data::read_series_csv(dir + "/timeseries.csv", quantities, rows);
  store.add_series(id, quantities, rows);
  store.end_run(id, r.status, r.message, r.wall_s,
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
  return r;
}

int run_sinkhole(const std::string& scene_path, const std::string& text, const std::string& out_dir,
                 const std::string& store_path, bool resume, const scene::Settings& settings) {
  scene::SinkholeScene s = scene::read_sinkhole_scene(text, scene_path, settings);
  const std::string dir = out_dir.empty() ? "out/" + s.name : out_dir;
  std::filesystem::create_directories(dir);
  data::ResultsStore store(store_path.empty() ? default_store(dir) : store_path);
  std::int64_t id = -1, continued = -1;
  if (resume) {  // the store's last run in this folder goes on
    const std::vector<data::RunRow> rows = store.runs();
    const data::RunRow* last = last_run_in(store, rows, dir);
    if (!last)
      throw SceneError("--resume", "the store " + store.path() + " has no run in " + dir,
                       "give the --out and --store of the interrupted run");
    if (last->status == "finished") {  // taken on to a longer run.duration, as a new run
      require_continuable(store, *last, s, dir);
      continued = last->id;
    } else {
      if (!std::filesystem::exists(std::filesystem::path(dir) / "checkpoint.bin"))
        throw SceneError("--resume",
                         "run " + std::to_string(last->id) + " (" + last->status + ") left no checkpoint in " + dir,
                         "run the scene again without --resume");
      // Its row keeps the scene it was begun with: a longer run.duration comes after, as a continuation.
      const std::string difference = scene_difference(stored_scene(store, *last), s, false);
      if (!difference.empty())
        throw SceneError(
            "--resume",
            "run " + std::to_string(last->id) + " in " + dir + " was begun with another scene: " + difference,
            "resume it with its own scene (" + dir +
                "/scene.resolved.toml); continue it to a longer "
                "run.duration once it has finished");
      id = last->id;
      store.reopen_run(id);
    }
  }
  if (id < 0) {
    id = begin_sinkhole_run(store, s, dir);
    if (continued >= 0) store.note_continuation(id, continued);
  }
  std::cout << "sinkhole scene " << s.name << " (" << scene_path << ") -> " << dir << ", run " << id << " in "
            << store.path()
            << (continued >= 0 ? " (continues run " + std::to_string(continued) + ")"
                : resume       ? " (resumed)"
                               : "")
            << "\n";
  const sim::SinkholeRunResult r = run_into_store(store, s, dir, id, resume);
  if (r.status == "failed") {
    std::cerr << "error: " << r.message << "\n";
    return 4;
  }
  std::printf("%s: %.4g s simulated in %.3g s wall (%lld steps)\n", r.status.c_str(), r.simulated, r.wall_s,
              (long long)r.steps);
  analyse_and_store(store, id, dir);
  std::printf("eroded %.4g kg/m (%zu of %zu grains), %zu of %zu bonds broken\n", r.eroded_mass,
              r.grains_initial - r.grains_final, r.grains_initial, r.bonds_broken, r.bonds_initial);
  std::printf("surface over the orifice %.4g -> %.4g m, highest broken bond %.4g m above the floor\n",
              r.surface_initial, r.surface_final, r.front_height);
  std::printf("summary: %s/summary.md, series: %s/timeseries.csv, store: %s (run %lld)\n", dir.c_str(), dir.c_str(),
              store.path().c_str(), (long long)id);
  return r.status == "finished" ? 0 : 5;
}

// What the partial series of a failed run in `dir` (its failed_partial/) read, for the ensemble's note on
// that seed: "its partial series (not a result, not stored): dropout (0.9, progressive climb), t0 2.141 s,
// lambda 0.192 m (<dir>/failed_partial/analysis.md)", or why they could not be read. `continuation`: the run
// continued the finished run the folder holds again. Runs of these scenes mostly fail on the jet through an
// orifice the collapse drained, so the collapse before the failure shows there (docs/model/analysis.md).
std::string partial_call(const std::string& dir, bool continuation) {
  std::ostringstream discarded;  // the analysis's own log: the note is what the ensemble reports
  std::string call = "its partial series (not a result, not stored): ";
  try {
    const data::SinkholeAnalysis a = data::analyse_sinkhole_run(dir, discarded, continuation);
    call += analysis::regime_name(a.regime.regime);
    call += " (" + data::report_number(a.regime.confidence, 2) + ", " + a.regime.decided_by + ")";
    if (a.regime.onset.found) {
      call += ", t0 ";
      call += data::report_number(a.regime.onset.t0);
      call += " s";
    }
    if (std::isfinite(a.lambda_width())) {
      call += ", lambda ";
      call += data::report_number(a.lambda_width());
      call += " m";
    }
    call += " (" + a.folder + "/analysis.md)";
  } catch (const std::exception& e) {
    call += "not read (";
    call += e.what();
    call += ")";
  }
  return call;
}

// One seed of an ensemble in `dir`: a finished run of the same scene there is kept (an ensemble run again
// goes on where it stopped), one of a shorter run.duration is continued from its final state, an
// interrupted or killed one with its checkpoint is resumed, any other run of this scene there (failed, or
// without a checkpoint) is run again; a folder holding another scene's finished run is refused. Returns the
// member with its status: "finished", "failed" or "interrupted".
struct Seeded {
  data::EnsembleMember member;
  std::string status, message;
  std::int64_t run_id = -1;  // the run that counts for the seed
};
Seeded run_seed(data::ResultsStore& store, const scene::SinkholeScene& s, const std::string& dir) {
  const std::string hash = data::ResultsStore::hash(s.resolved_toml());
  const std::vector<data::RunRow> rows = store.runs();
  const data::RunRow* last = last_run_in(store, rows, dir);
  const bool same_scene = last && last->scene_hash == hash;
  Seeded out;
  std::int64_t id = -1;
  if (same_scene && last->status == "finished") {
    id = last->id;
    out.status = "finished";
    out.member.wall_s = last->wall_s;
    std::cout << "seed " << s.seed << ": run " << id << " in " << dir << " finished before; kept" << std::endl;
  } else {
    const bool continues = last && !same_scene && last->status == "finished";
    if (continues) require_continuable(store, *last, s, dir);
    // Interrupted, or killed while running (its status never left "running"): on from its last checkpoint.
    const bool resumes = same_scene && (last->status == "interrupted" || last->status == "running") &&
                         std::filesystem::exists(std::filesystem::path(dir) / "checkpoint.bin");
    if (resumes) {
      id = last->id;
      store.reopen_run(id);
    } else {
      id = begin_sinkhole_run(store, s, dir);
      if (continues) store.note_continuation(id, last->id);
    }
    // Flushed: an ensemble runs for hours, often into a log file, which should show where it is.
    std::cout << "seed " << s.seed << ": run " << id << " -> " << dir
              << (continues ? " (continues run " + std::to_string(last->id) + ")"
                  : resumes ? " (resumed)"
                            : "")
              << std::endl;
    const sim::SinkholeRunResult r = run_into_store(store, s, dir, id, continues || resumes);
    out.status = r.status, out.message = r.message;
    out.member.wall_s = r.wall_s;
    if (continues && r.status == "failed") {
      // The folder is the finished run's again (the run layer gave it back): that result counts, said so.
      const double before = stored_scene(store, *last).duration;
      std::string& note = out.member.shorter_run;  // appended piece by piece (GCC 12's -Wrestrict on + chains)
      note = "to ";
      note += data::report_number(before);
      note += " s (run " + std::to_string(last->id) + "); its continuation to ";
      note += data::report_number(s.duration);
      note += " s (run " + std::to_string(id) + ") failed at ";
      note += data::report_number(r.simulated);
      note += " s: ";
      note += r.message.substr(0, r.message.find('\n'));
      note += "; " + partial_call(dir, true);
      std::cout << "seed " << s.seed << ": the continuation failed; run " << last->id << " to "
                << data::report_number(before) << " s counts" << std::endl;
      id = last->id;
      out.status = "finished";
      out.member.wall_s = last->wall_s;
    }
  }
  out.run_id = id;
  const std::map<std::string, double> results = store.results(id);
  auto result = [&](const char* key) {
    const auto it = results.find(key);
    return it == results.end() ? NAN : it->second;
  };
  data::EnsembleMember& m = out.member;
  m.seed = s.seed;
  m.grains = std::size_t(std::isnan(result("grains_initial")) ? 0.0 : result("grains_initial"));
  m.eroded_mass = result("eroded_mass_kg_m");
  if (out.status != "finished") return out;
  const data::SinkholeAnalysis a = analyse_and_store(store, id, dir);
  m.regime = a.regime.regime;
  m.confidence = a.regime.confidence;
  m.decided_by = a.regime.decided_by;
  m.t0 = a.regime.onset.found ? a.regime.onset.t0 : NAN;
  m.lambda = a.lambda_width();
  m.variants_agreeing = a.variants_agreeing();
  m.variants = a.rule_sensitivity.size();
  std::fflush(stdout);
  return out;
}

}  // namespace

namespace {

// The runs of one ensemble: `seeds` packings of `base` from `first_seed`, into root/seed_N, in `store`.
struct EnsembleRuns {
  std::vector<data::EnsembleMember> members;
  // "seed N: why", and what its partial series read, one per failed run (left out of the members)
  std::vector<std::string> failed;
  bool interrupted = false;         // a run was interrupted (SIGINT, SIGTERM): the seeds after it were not run
};
// Each run is recorded as the sweep's at `point`.
EnsembleRuns run_ensemble_seeds(data::ResultsStore& store, const scene::SinkholeScene& base, int seeds,
                                std::uint64_t first_seed, const std::string& root, std::int64_t sweep,
                                const std::string& point) {
  EnsembleRuns out;
  for (int k = 0; k < seeds; ++k) {
    scene::SinkholeScene s = base;
    s.seed = first_seed + std::uint64_t(k);
    const std::string dir = (std::filesystem::path(root) / ("seed_" + std::to_string(s.seed))).string();
    const Seeded r = run_seed(store, s, dir);
    if (r.run_id >= 0) store.add_sweep_run(sweep, r.run_id, point);
    if (r.status == "interrupted") {
      out.interrupted = true;
      return out;
    }
    if (r.status == "failed") {
      out.failed.push_back("seed " + std::to_string(s.seed) + ": " + r.message + "\n  " + partial_call(dir, false));
      continue;
    }
    out.members.push_back(r.member);
  }
  return out;
}

std::string read_scene_text(const std::string& path,
                            const std::string& fix = "check the path and that it is readable") {
  std::ifstream in(path);
  if (!in) throw SceneError(path, "cannot read the scene", fix);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void require_sinkhole(const std::string& text, const std::string& path, const scene::Settings& settings,
                      const char* what) {
  if (scene::scene_kind(text, path, settings) != "sinkhole")
    throw SceneError(path, std::string(what) + " runs a sinkhole scene on several packings",
                     "give a scene with [scene] kind = \"sinkhole\"");
}

}  // namespace

int run_ensemble(const EnsembleOptions& o) {
  const std::string text = read_scene_text(o.scene_path);
  require_sinkhole(text, o.scene_path, o.settings, "an ensemble");
  const scene::SinkholeScene base = scene::read_sinkhole_scene(text, o.scene_path, o.settings);
  const std::string root = o.out_dir.empty() ? "out/" + base.name + "_ensemble" : o.out_dir;
  std::filesystem::create_directories(root);
  data::ResultsStore store(o.store_path.empty() ? default_store(root) : o.store_path);
  std::printf("ensemble of %s (%s) over seeds %llu to %llu -> %s, store %s\n", base.name.c_str(), o.scene_path.c_str(),
              (unsigned long long)o.first_seed, (unsigned long long)(o.first_seed + std::uint64_t(o.seeds) - 1),
              root.c_str(), store.path().c_str());
  const std::int64_t sweep = store.sweep("ensemble", base.name, "", root);
  const EnsembleRuns runs = run_ensemble_seeds(store, base, o.seeds, o.first_seed, root, sweep, "");
  if (runs.interrupted) {
    std::printf("interrupted: `suffosion ensemble` with the same arguments goes on from there\n");
    return 5;
  }
  const std::vector<data::EnsembleMember>& members = runs.members;
  const data::EnsembleSummary sum = data::summarise_ensemble(members);
  data::write_ensemble_report(root, base.name, base.height, members, sum, runs.failed);
  std::printf("\n%6s %7s %15s %10s %10s %10s %9s %12s %9s\n", "seed", "grains", "regime", "confidence", "t0 s",
              "lambda m", "lambda/H", "eroded kg/m", "wall s");
  for (const data::EnsembleMember& m : members)
    std::printf("%6llu %7zu %15s %10.2f %10.4g %10.4g %9.3f %12.4g %9.1f\n", (unsigned long long)m.seed, m.grains,
                analysis::regime_name(m.regime), m.confidence, m.t0, m.lambda, m.lambda / base.height, m.eroded_mass,
                m.wall_s);
  for (const std::string& f : runs.failed) std::printf("failed, left out: %s\n", f.c_str());
  std::printf("runs per regime:");
  for (int r = 0; r < 4; ++r) std::printf("%s %s %zu", r ? "," : "", analysis::regime_name(analysis::Regime(r)), sum.count[r]);
  if (sum.majority == analysis::Regime::undecided)
    std::printf("; no regime has more than half of the %zu runs\n", sum.runs);
  else
    std::printf("; majority: %s (%.0f %%)\n", analysis::regime_name(sum.majority), 100.0 * sum.majority_share);
  std::printf("runs per line of the rule: %s\n", data::lines_text(sum).c_str());
  std::printf("report: %s/ensemble.md, %s/ensemble.csv\n", root.c_str(), root.c_str());
  return runs.failed.empty() ? 0 : 4;
}

int run_map(const MapOptions& o) {
  const std::string text = read_scene_text(o.scene_path);
  require_sinkhole(text, o.scene_path, o.settings, "a regime map");
  if (o.vary.empty() || o.vary.size() > 2)
    throw SceneError("--vary", "a map varies one or two scene keys, got " + std::to_string(o.vary.size()),
                     "give --vary table.key=v1,v2,... once or twice (e.g. --vary fluid.inlet_pressure=500,1000,2000)");
  // Each --vary: the key, and its values as written (they name the points' folders) and as numbers.
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> texts;
  std::vector<std::vector<double>> numbers;
  for (const std::string& spec : o.vary) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw SceneError("--vary " + spec, "expected table.key=v1,v2,...",
                       "write e.g. --vary fluid.inlet_pressure=500,1000");
    const std::string key = spec.substr(0, eq);
    if (key == "sample.seed")
      throw SceneError("--vary sample.seed", "the seeds are every point's packings, not an axis of the map",
                       "give the packings with --seeds and --first-seed");
    if (std::find(keys.begin(), keys.end(), key) != keys.end())
      throw SceneError("--vary " + key, "the key is varied twice", "give each key one --vary with all its values");
    for (const std::string& set : o.settings)
      if (set.rfind(key + "=", 0) == 0)
        throw SceneError("--vary " + key, "the key is also given by --set " + set, "drop one of the two");
    keys.push_back(key);
    texts.emplace_back();
    numbers.emplace_back();
    std::stringstream list(spec.substr(eq + 1));
    for (std::string v; std::getline(list, v, ',');) {
      std::size_t used = 0;
      double x = NAN;
      try {
        x = std::stod(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (v.empty() || used != v.size() || !std::isfinite(x))
        throw SceneError("--vary " + key, "the value \"" + v + "\" is not a number",
                         "give numbers: " + key + "=500,1000");
      texts.back().push_back(v);
      numbers.back().push_back(x);
    }
  }
  // Every point's scene is read (and checked) before the first run: a bad key or value fails now, not hours in.
  struct Point {
    std::vector<std::string> texts;
    std::vector<double> values;
    scene::SinkholeScene scene;
  };
  std::vector<Point> points;
  const std::size_t n0 = numbers[0].size(), n1 = keys.size() > 1 ? numbers[1].size() : 1;
  for (std::size_t i = 0; i < n0; ++i)
    for (std::size_t j = 0; j < n1; ++j) {
      Point p;
      scene::Settings settings = o.settings;
      for (std::size_t k = 0; k < keys.size(); ++k) {
        const std::size_t at = k == 0 ? i : j;
        p.texts.push_back(texts[k][at]);
        p.values.push_back(numbers[k][at]);
        settings.push_back(keys[k] + "=" + texts[k][at]);
      }
      p.scene = scene::read_sinkhole_scene(text, o.scene_path, settings);
      points.push_back(std::move(p));
    }
  const std::string name = points.front().scene.name;
  const std::string root = o.out_dir.empty() ? "out/" + name + "_map" : o.out_dir;
  std::filesystem::create_directories(root);
  data::ResultsStore store(o.store_path.empty() ? default_store(root) : o.store_path);
  std::printf("regime map of %s (%s): %zu points x %d seeds from %llu -> %s, store %s\n", name.c_str(),
              o.scene_path.c_str(), points.size(), o.seeds, (unsigned long long)o.first_seed, root.c_str(),
              store.path().c_str());
  std::string vary;
  for (const std::string& v : o.vary) vary += (vary.empty() ? "" : "; ") + v;
  const std::int64_t sweep = store.sweep("map", name, vary, root);
  std::vector<data::MapPoint> done;
  std::size_t failed = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Point& p = points[k];
    const std::string folder = data::map_point_folder(keys, p.texts);
    const std::string dir = (std::filesystem::path(root) / folder).string();
    std::printf("point %zu of %zu: %s\n", k + 1, points.size(), folder.c_str());
    std::fflush(stdout);
    std::string point;
    for (std::size_t v = 0; v < keys.size(); ++v) point += (v ? ", " : "") + keys[v] + "=" + p.texts[v];
    const EnsembleRuns runs = run_ensemble_seeds(store, p.scene, o.seeds, o.first_seed, dir, sweep, point);
    if (runs.interrupted) {
      std::printf(
          "interrupted: `suffosion map` with the same arguments goes on from there; %s/map.md holds the "
          "%zu points finished\n",
          root.c_str(), done.size());
      return 5;
    }
    data::MapPoint m;
    m.values = p.values;
    m.cover_height = p.scene.height;
    m.members = runs.members;
    m.summary = data::summarise_ensemble(runs.members);
    m.failed = runs.failed.size();
    failed += m.failed;
    data::write_ensemble_report(dir, p.scene.name, p.scene.height, m.members, m.summary, runs.failed);
    done.push_back(std::move(m));
    data::write_regime_map(root, name, keys, done);  // after every point: a stopped map keeps the finished ones
  }
  std::printf("\n%s", keys[0].c_str());
  if (keys.size() > 1) std::printf("  %s", keys[1].c_str());
  std::printf("  runs: cavity / dropout / subsidence / undecided, majority\n");
  for (const data::MapPoint& m : done) {
    for (double v : m.values) std::printf("%-12.6g ", v);
    std::printf(" %zu: %zu / %zu / %zu / %zu, %s%s\n", m.summary.runs, m.summary.count[0], m.summary.count[1],
                m.summary.count[2], m.summary.count[3], data::majority_label(m.summary),
                m.failed ? " (runs failed: see the point's ensemble.md)" : "");
  }
  std::printf("report: %s/map.md, %s/map.csv, %s/map.png\n", root.c_str(), root.c_str(), root.c_str());
  return failed ? 4 : 0;
}

int run_scene(const std::string& scene_path, const std::string& out_dir, const std::string& store_path, bool resume,
              const scene::Settings& settings) {
  const std::string text = read_scene_text(scene_path);
  const std::string kind = scene::scene_kind(text, scene_path, settings);
  if (kind == "sinkhole") return run_sinkhole(scene_path, text, out_dir, store_path, resume, settings);
  if (resume)
    throw SceneError("--resume", kind + " scenes run in one piece and keep no checkpoints", "run the scene without --resume");
  if (kind == "traction" || kind == "shear") return run_lab_test(scene_path, text, out_dir, store_path, settings);
  scene::FluidScene s = scene::read_fluid_scene(text, scene_path, settings);
  return run_and_report(s, out_dir.empty() ? "out/" + s.name : out_dir, store_path);
}

int analyse_run(const std::string& run, const std::string& store_path) {
  const bool is_id = !run.empty() && run.find_first_not_of("0123456789") == std::string::npos;
  data::ResultsStore store(is_id ? store_to_read(store_path) : !store_path.empty() ? store_path : default_store(run));
  const std::vector<data::RunRow> rows = store.runs();
  const data::RunRow* row = nullptr;
  if (is_id) {
    for (const auto& r : rows)
      if (std::to_string(r.id) == run) row = &r;
  } else {
    row = last_run_in(store, rows, run);
  }
  if (row) {
    if (row->kind != "sinkhole")
      throw SceneError(
          "RUN", "run " + std::to_string(row->id) + " is a " + row->kind + " run; only sinkhole runs are analysed",
          "give the id of a sinkhole run (suffosion runs lists them)");
    // The folder's files are its last run's: a run continued by another keeps its own stored analysis.
    const data::RunRow* holder = last_run_in(store, rows, row->out_dir);
    if (holder && holder->id != row->id && is_failed_continuation_of(store, rows, *row, *holder)) {
      // It gave the folder back to the run it continued; its own series are in failed_partial/ until the
      // folder's next run: read as a failed run's are, nothing stored.
      std::cout << "run " << row->id << " (" << row->name << ", the failed continuation of run " << holder->id
                << ") in " << row->out_dir << "\n";
      const data::SinkholeAnalysis a = data::analyse_sinkhole_run(row->out_dir, std::cout, true);
      std::printf("analysis of the partial series: %s/analysis.md (not stored: run %lld failed)\n", a.folder.c_str(),
                  (long long)row->id);
      return 0;
    }
    if (holder && holder->id != row->id)
      throw SceneError("RUN",
                       "the folder " + row->out_dir + " of run " + std::to_string(row->id) + " now holds run " +
                           std::to_string(holder->id) + " (its continuation, or a later run there)",
                       "analyse run " + std::to_string(holder->id) + "; run " + std::to_string(row->id) +
                           "'s own analysis and series stay in the store");
    std::cout << "run " << row->id << " (" << row->name << ", " << row->status << ") in " << row->out_dir << "\n";
    analyse_and_store(store, row->id, row->out_dir);
    return 0;
  }
  if (is_id)
    throw SceneError("RUN", "no run " + run + " in " + store.path(), "suffosion runs --store " + store.path() + " lists them");
  // a folder the store does not know: analysed, not stored
  const data::SinkholeAnalysis a = data::analyse_sinkhole_run(run, std::cout);
  std::printf("analysis: %s/analysis.md (the folder is not in %s: nothing stored)\n", a.folder.c_str(),
              store.path().c_str());
  return 0;
}

std::string store_to_read(const std::string& store_path) {
  const char* env = std::getenv("SUFFOSION_STORE");
  const std::string path = !store_path.empty() ? store_path : env && *env ? std::string(env) : "out/suffosion.sqlite";
  if (std::filesystem::exists(path)) return path;
  // Say where stores are: a run's store is beside its output folder, so --out elsewhere puts it elsewhere.
  std::string found;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(".", ec);
       !ec && it != std::filesystem::recursive_directory_iterator() && found.size() < 400; it.increment(ec)) {
    if (it.depth() > 3) it.disable_recursion_pending();
    if (it->path().filename() == "suffosion.sqlite") found += (found.empty() ? "" : ", ") + it->path().string();
  }
  throw SceneError("--store", "no results store at " + path,
                   found.empty() ? "a run's store is suffosion.sqlite beside its output folder: give it with --store"
                                 : "stores under this folder: " + found + "; give one with --store");
}

int list_runs(const std::string& store_path) {
  data::ResultsStore store(store_to_read(store_path));
  const auto runs = store.runs();
  std::printf("%5s  %-20s %-9s %-12s %6s  %-24s %10s %8s  %-14s %-28s %s\n", "id", "name", "kind", "status", "seed",
              "point", "wall s", "sim. s", "regime", "folder", "notes");
  for (const auto& r : runs) {
    const std::map<std::string, double> results = store.results(r.id);
    const auto simulated = results.find("simulated_s");
    const auto continues = results.find("continues_run");
    const data::AnalysisRow a = store.analysis(r.id);
    std::string notes =
        continues == results.end() ? "" : "continues run " + std::to_string(std::llround(continues->second));
    if (!a.decided_by.empty()) {
      if (!notes.empty()) notes += "; ";
      notes += "the rule's line: " + a.decided_by;
    }
    if (!r.reason.empty()) {
      if (!notes.empty()) notes += "; ";
      notes += r.reason.substr(0, 60);
    }
    std::printf("%5lld  %-20s %-9s %-12s %6lld  %-24s %10.2f %8s  %-14s %-28s %s\n", (long long)r.id, r.name.c_str(),
                r.kind.c_str(), r.status.c_str(), (long long)r.seed, r.point.empty() ? "-" : r.point.c_str(), r.wall_s,
                simulated == results.end() ? "-" : data::report_number(simulated->second).c_str(),
                a.regime.empty() ? "-" : a.regime.c_str(), r.out_dir.c_str(), notes.c_str());
  }
  std::printf("%zu runs in %s\n", runs.size(), store.path().c_str());
  return 0;
}

int export_runs(const std::string& store_path, const std::string& out_file) {
  const data::ResultsStore store(store_to_read(store_path));
  const std::string csv = data::export_runs_csv(store);
  if (out_file.empty() || out_file == "-") {
    std::cout << csv;
    return 0;
  }
  io::write_file_atomic(out_file, csv);
  std::fprintf(stderr, "%zu runs of %s -> %s\n", store.runs().size(), store.path().c_str(), out_file.c_str());
  return 0;
}

int validate_scene(const std::string& scene_path, const scene::Settings& settings) {
  const std::string text = read_scene_text(scene_path);
  if (scene::scene_kind(text, scene_path, settings) != "sinkhole") {
    scene::FluidScene s = scene::read_fluid_scene(text, scene_path, settings);
    std::string note;
    std::cout << units::UnitSystem(s.units).report(s.limits);
    const units::UnitSystem u = scene::resolve_units(s, note);
    if (!note.empty()) std::cout << "note: " << note << "\n" << u.report(s.limits);
    std::printf("fluid scene %s: %ld x %ld nodes (%s), %.0f steps for %.4g s; scene ok\n", s.name.c_str(),
                std::lround(s.length_si / u.dx_si()), std::lround(s.height_si / u.dx_si()), s.precision.c_str(),
                std::ceil(s.duration_si / u.dt_si()), s.duration_si);
    return 0;
  }
  scene::SinkholeScene s = scene::read_sinkhole_scene(text, scene_path, settings);
  const auto u = sim::check_sinkhole_scene(s, std::cout);
  std::printf("sinkhole scene %s: %s, %s, %s\n", s.name.c_str(), s.fluid ? "wet" : "dry (no lattice)",
              s.bonded() ? "bonded" : "cohesionless (no bonds)",
              s.damage_rate > 0 ? "bond damage on" : "no bond damage");
  if (u) {
    std::cout << u->report(s.limits);
    const long nx = std::lround(s.length / u->dx_si()), ny = std::lround(s.total_height() / u->dx_si());
    const double bytes = double(nx) * double(ny) * 9.0 * (s.precision == "float" ? 4.0 : 8.0);
    std::printf("lattice %ld x %ld nodes (%s, %.0f MB of populations), %.0f steps for %.4g s\n", nx, ny,
                s.precision.c_str(), bytes / 1e6, std::ceil(s.duration / u->dt_si()), s.duration);
  } else {
    std::printf("%.0f steps of %d DEM steps (%.3g s each) for %.4g s\n",
                std::ceil(s.duration / (s.dem_time_step * s.dem_substeps)), s.dem_substeps, s.dem_time_step, s.duration);
  }
  std::printf("bond strength C = %.4g N/m (Coh = %.4g); scene ok\n", s.bond_strength(), s.cohesion_number);
  return 0;
}

int print_units(const std::string& scene_path, bool raise_speed) {
  scene::FluidScene s = scene::read_fluid_scene_file(scene_path);
  s.raise_speed = s.raise_speed || raise_speed;
  std::string note;
  // Print the report before checking, so that a refused scene still shows its numbers.
  std::cout << units::UnitSystem(s.units).report(s.limits);
  const units::UnitSystem u = scene::resolve_units(s, note);
  if (!note.empty()) std::cout << "note: " << note << "\n" << u.report(s.limits);
  std::cout << "units: ok\n";
  return 0;
}

int verify_lbm(bool long_form) {
  using verify::Precision;
  std::printf("Taylor-Green vortex (periodic, diffusive scaling, tau = 0.8, Lambda = 3/16), to half amplitude\n");
  std::printf("%8s %8s %12s %10s %10s %10s\n", "n", "storage", "L2 error", "steps", "wall s", "MFLUPS");
  for (Precision p : {Precision::dual, Precision::single}) {
    std::vector<double> ns, errs;
    std::vector<int> sizes = {16, 32, 64, 128};
    if (long_form) sizes.push_back(256);
    for (int n : sizes) {
      const auto r = verify::taylor_green(n, p);
      std::printf("%8d %8s %12.4e %10lld %10.3f %10.1f\n", n, p == Precision::dual ? "double" : "float", r.l2_error,
                  r.cost.steps, r.cost.wall_s, r.cost.mflups);
      ns.push_back(n);
      errs.push_back(r.l2_error);
    }
    std::printf("   observed order: %.3f\n", verify::observed_order(ns, errs));
  }
  std::printf("\nPlane Poiseuille flow between half-way bounce-back walls (Lambda = 3/16)\n");
  std::printf("%10s %6s %8s %12s %12s %10s\n", "driving", "h", "storage", "max error", "L2 error", "wall s");
  for (int h : {8, 16, 32}) {
    for (Precision p : {Precision::dual, Precision::single}) {
      const auto f = verify::poiseuille_force(h, p);
      std::printf("%10s %6d %8s %12.3e %12.3e %10.3f\n", "force", h, p == Precision::dual ? "double" : "float",
                  f.max_error, f.l2_error, f.cost.wall_s);
    }
    const auto pr = verify::poiseuille_pressure(h, Precision::dual);
    std::printf("%10s %6d %8s %12.3e %12.3e %10.3f\n", "pressure", h, "double", pr.max_error, pr.l2_error,
                pr.cost.wall_s);
  }
  std::printf("\nSquare array of cylinders, permeability against Sangani & Acrivos (1982): exact drag table\n"
              "and low-concentration formula (the formula is itself 1.5 %% high at c = 0.2, 14 %% at c = 0.3)\n");
  std::printf("%6s %8s %10s %10s %9s %10s %9s %10s %10s\n", "c", "d nodes", "K/a^2", "exact", "err %", "formula",
              "err %", "wall s", "MFLUPS");
  std::vector<double> diameters = {10, 20, 40};
  if (long_form) diameters.push_back(80);
  for (double c : {0.1, 0.2, 0.3})
    for (double d : diameters) {
      const auto r = verify::cylinder_array(d, c, Precision::dual);
      std::printf("%6.3f %8.2f %10.5f %10.5f %9.3f %10.5f %9.3f %10.3f %10.1f\n", r.solid_fraction, r.diameter_nodes,
                  r.k_over_a2, r.exact, 100 * r.error_exact, r.formula, 100 * r.error_formula, r.cost.wall_s,
                  r.cost.mflups);
    }
  return 0;
}

int verify_dem(bool long_form) {
  std::vector<double> fractions = {0.2, 0.1, 0.05, 0.02, 0.01};
  if (long_form) fractions.push_back(0.005);
  std::printf("Two-disk impact (k_n = 4e6 N/m, e = 0.5): errors against e and t_c, dt as a fraction of t_c\n");
  std::printf("%10s %16s %16s %10s\n", "dt / t_c", "restitution err", "duration err", "wall s");
  for (double f : fractions) {
    const auto r = verify::impact(0.5, f);
    std::printf("%10.3f %16.3e %16.3e %10.4f\n", f, r.restitution_error, r.duration_error, r.cost.wall_s);
  }
  std::printf("\nUndamped disk between two walls, 100 impacts: relative kinetic-energy change\n");
  for (double f : {0.1, 0.05, 0.02}) std::printf("  dt / t_c = %5.3f: %10.3e\n", f, verify::bouncing_energy_error(100, f));
  std::printf("\nBonded 8 x 8 hexagonal patch, free vibration to 1 ms, against a 16x finer step\n");
  std::printf("%14s %16s %12s %10s\n", "dt / dt_crit", "position err", "steps", "wall s");
  std::vector<double> dts, errors;
  for (double f : {0.4, 0.2, 0.1, 0.05, 0.025, 0.0125}) {
    try {
      const auto r = verify::lattice_vibration(f);
      std::printf("%14.3f %16.3e %12lld %10.4f\n", f, r.position_error, r.cost.steps, r.cost.wall_s);
      if (f <= 0.1) dts.push_back(f), errors.push_back(r.position_error);
    } catch (const InstabilityError& e) {
      std::printf("%14.3f %16s   (%s)\n", f, "unstable", e.problem().c_str());
    }
  }
  std::printf("   observed order (dt / dt_crit <= 0.1): %.3f\n", -verify::observed_order(dts, errors));
  std::printf("\nIdeal bonded hexagonal lattice, C = 10 N/m, r = 1.5 mm: peak tensile stress\n");
  std::printf("%14s %14s %14s %10s %10s\n", "direction", "sigma_t Pa", "formula Pa", "error %", "wall s");
  for (bool along : {true, false}) {
    const auto r = verify::hexagonal_strength(along);
    std::printf("%14s %14.2f %14.2f %10.3f %10.3f\n", along ? "along a row" : "across rows", r.peak_stress, r.reference,
                100 * r.relative_error, r.cost.wall_s);
  }
  return 0;
}

int make_sample(const SampleOptions& o) {
  scene::PackingSpec spec;
  spec.length = o.length;
  spec.height = o.height;
  spec.mean_radius = o.radius;
  spec.seed = o.seed;
  spec.dem = scene::cover_soil_laws(1.5e-5, o.strength, o.radius);
  std::printf("depositing a %.3g m x %.3g m sample of grains r = %.3g m (seed %llu)\n", o.length, o.height, o.radius,
              (unsigned long long)o.seed);
  scene::PackingReport r;
  const dem::DemSystem s = scene::make_packing(spec, &r);
  std::filesystem::create_directories(o.out_dir);
  const dem::GrainStress stress = dem::grain_stress(s);
  const std::string dir = o.out_dir + "/";
  io::write_vtp(dir + "grains.vtp", s, stress);
  const io::View view = io::view_of(s, std::min(4000.0, 1600.0 / o.length));
  io::write_force_network_png(dir + "force_network.png", s, view);
  io::write_stress_png(dir + "stress_determinant.png", s, stress, view);
  const double weight = 1500.0 * 9.81 * M_PI * o.radius * o.radius;  // (rho_s - rho_f) g S, immersed
  std::ostringstream md;
  md.precision(5);
  md << "# Sample\n\n| quantity | value |\n|---|---|\n"
     << "| size | " << o.length << " m x " << o.height << " m |\n"
     << "| grains | " << r.grains << " |\n| bonds | " << r.bonds << " (" << 2.0 * double(r.bonds) / double(r.grains)
     << " per grain) |\n| solid fraction | " << r.solid_fraction << " |\n"
     << "| bond strength C | " << o.strength << " N/m (cohesion number Coh = C / ((rho_s - rho_f) g pi r^2) = "
     << o.strength / weight << ") |\n"
     << "| deposition | " << r.settle_time << " s simulated, " << r.steps << " steps, " << r.wall_s << " s wall |\n"
     << "\nFiles: `grains.vtp` (ParaView: Glyph filter, scale by radius_m), `force_network.png` (compression "
        "blue, tension red), `stress_determinant.png`.\n";
  io::write_file_atomic(dir + "sample.md", md.str());
  std::printf("%zu grains, %zu bonds, solid fraction %.4f, settled in %.3g s simulated (%.3g s wall)\n", r.grains,
              r.bonds, r.solid_fraction, r.settle_time, r.wall_s);
  std::printf("written: %ssample.md, grains.vtp, force_network.png, stress_determinant.png\n", dir.c_str());
  return 0;
}

int verify_sinkhole(const std::string& scene_path, bool long_form) {
  // The resolution ladder: one scene at 5, 7 and 10 nodes per grain diameter in double, and at
  // 10 in float; regime, t0 and lambda from the program's own analysis, with the wall time of each run.
  const std::string path =
      !scene_path.empty() ? scene_path : long_form ? "data/scenes/paper_dropout.toml" : "data/scenes/small_sinkhole.toml";
  const std::string text = read_scene_text(path, "run from the project's folder, or give a sinkhole scene (--scene)");
  const scene::SinkholeScene base = scene::read_sinkhole_scene(text, path);
  std::printf("Resolution ladder of %s (H = %.3g m, %.4g s simulated per run)\n", base.name.c_str(), base.height,
              base.duration);
  std::printf("%10s %9s %15s %10s %10s %10s %8s %10s %10s\n", "nodes/d", "storage", "regime", "confidence", "t0 s",
              "lambda m", "lambda/H", "steps", "wall s");
  std::fflush(stdout);  // a rung of the long form takes minutes: each line shows when it is done
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "suffosion_verify_sinkhole";
  struct Rung {
    double nodes;
    const char* precision;
  };
  for (const Rung& rung : {Rung{5, "double"}, Rung{7, "double"}, Rung{10, "double"}, Rung{10, "float"}}) {
    scene::SinkholeScene s = base;
    s.units.nodes_per_diameter = rung.nodes;
    s.precision = rung.precision;
    s.write_png = s.write_vtk = false;
    s.checkpoint_interval = 0.0;
    // dx grows as the resolution falls: the lattice speed stays, so dt = dx / c grows and the DEM needs
    // more sub-steps for the same DEM step.
    s.dem_substeps = std::max(1, int(std::ceil(base.dem_substeps * base.units.nodes_per_diameter / rung.nodes - 1e-9)));
    const std::string dir = (root / (std::to_string(int(rung.nodes)) + "_" + rung.precision)).string();
    std::filesystem::remove_all(dir);
    sim::SinkholeRunOptions opt;
    opt.out_dir = dir;
    std::ostringstream log;
    const sim::SinkholeRunResult r = sim::run_sinkhole_scene(s, opt, log);
    if (r.status != "finished") {
      std::printf("%10.0f %9s %15s   (%s)\n", rung.nodes, rung.precision, r.status.c_str(), r.message.substr(0, 80).c_str());
      std::fflush(stdout);
      continue;
    }
    const data::SinkholeAnalysis a = data::analyse_sinkhole_run(dir, log);
    // lambda, or ">=" its bound when the zone reaches a side wall of the sample (not a measure)
    char lambda[32], lambda_h[32];
    const bool bounded = a.lambda_at_wall();
    const double width = bounded ? a.lambda().width : a.lambda_width();
    std::snprintf(lambda, sizeof lambda, "%s%.4g", bounded ? ">=" : "", width);
    std::snprintf(lambda_h, sizeof lambda_h, "%s%.3f", bounded ? ">=" : "", width / base.height);
    std::printf("%10.0f %9s %15s %10.2f %10.4g %10s %8s %10lld %10.1f\n", rung.nodes, rung.precision,
                analysis::regime_name(a.regime.regime), a.regime.confidence,
                a.regime.onset.found ? a.regime.onset.t0 : NAN, lambda, lambda_h, (long long)r.steps, r.wall_s);
    std::fflush(stdout);
  }
  std::printf("runs in %s\n", root.string().c_str());
  return 0;
}

int verify_coupling(bool long_form) {
  std::printf("Grain (r = 1.5 mm, rho_s = 2500) settling in a 3 x 6 cm box, nu = 4e-5 m^2/s, c = 10 m/s\n");
  std::printf("%14s %12s %14s %10s %8s %10s %10s %10s\n", "bounce-back", "nodes/diam", "velocity m/s", "Re", "C_D",
              "DEM sub", "steps", "wall s");
  std::vector<double> sizes = {8, 10, 16, 20};
  if (long_form) sizes.push_back(32);
  for (bool interpolated : {false, true})
    for (double n : sizes) {
      const auto r = verify::settling_grain(n, interpolated);
      std::printf("%14s %12.0f %14.5f %10.2f %8.3f %10d %10lld %10.2f\n", interpolated ? "interpolated" : "half-way", n,
                  r.velocity, r.reynolds, r.drag_coefficient, r.dem_substeps, r.cost.steps, r.cost.wall_s);
      std::fflush(stdout);
    }
  return 0;
}

}  // namespace suffosion::app
