#include "app/commands.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "calibration/lab_test_scene.hpp"
#include "data/analysis/ensemble.hpp"
#include "data/analysis/regime_map.hpp"
#include "data/analysis/sinkhole_analysis.hpp"
#include "data/store/results_store.hpp"
#include "app/mpi_farm.hpp"
#include "data/study/atlas_study.hpp"
#include "data/study/calibration_fit.hpp"
#include "data/study/sinkhole_study.hpp"
#include "data/study/stored_reports.hpp"
#include "reports/case_table.hpp"
#include "reports/ensemble_report.hpp"
#include "reports/sample_report.hpp"
#include "reports/sinkhole_report.hpp"
#include "reports/study_reports.hpp"
#include "solver/core/error.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/scene/fluid_scene.hpp"
#include "solver/scene/packing.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "solver/scene/toml_reader.hpp"
#include "solver/sim/fluid_run.hpp"
#include "solver/sim/sinkhole_model.hpp"
#include "solver/sim/resources.hpp"
#include "solver/sim/sinkhole_run.hpp"
#include "solver/verify/coupling_cases.hpp"
#include "solver/verify/dem_cases.hpp"
#include "solver/verify/lbm_cases.hpp"
#include "suffosion_version.hpp"  // build/generated: SUFFOSION_VERSION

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

int run_sinkhole(const std::string& scene_path, const std::string& text, const std::string& out_dir,
                 const std::string& store_path, data::RunRequest request, const scene::Settings& settings) {
  scene::SinkholeScene s = scene::read_sinkhole_scene(text, scene_path, settings);
  const std::string dir = out_dir.empty() ? "out/" + s.name : out_dir;
  std::filesystem::create_directories(dir);
  data::ResultsStore store(store_path.empty() ? default_store(dir) : store_path);
  data::resolve_bond_strength(s, store);
  const data::Study study{store, SUFFOSION_VERSION, std::cout, reports::study_reports()};
  const data::SinkholeRun run = data::run_sinkhole(study, s, dir, request);
  const sim::SinkholeRunResult& r = run.result;
  if (r.status == "failed") {
    std::cerr << "error: " << r.message << "\n";
    return 4;
  }
  std::printf("%s: %.4g s simulated in %.3g s wall (%lld steps)\n", r.status.c_str(), r.simulated, r.wall_s,
              (long long)r.steps);
  if (r.status == "interrupted") {  // a partial series is not the run's result: nothing is analysed or stored
    std::printf("stored as interrupted at %.4g s of %.4g s, with no regime; its checkpoint is in %s: `suffosion run %s "
                "--out %s --resume` goes on\n",
                r.simulated, s.duration, dir.c_str(), scene_path.c_str(), dir.c_str());
    return 5;
  }
  data::analyse_and_store(study, run.id, dir);
  std::printf("eroded %.4g kg/m (%zu of %zu grains), %zu of %zu bonds broken\n", r.eroded_mass,
              r.grains_initial - r.grains_final, r.grains_initial, r.bonds_broken, r.bonds_initial);
  std::printf("surface over the orifice %.4g -> %.4g m, highest broken bond %.4g m above the floor\n",
              r.surface_initial, r.surface_final, r.front_height);
  std::printf("summary: %s/summary.md, series: %s/timeseries.csv, store: %s (run %lld)\n", dir.c_str(), dir.c_str(),
              store.path().c_str(), (long long)run.id);
  return r.status == "finished" ? 0 : 5;
}

std::string read_scene_text(const std::string& path,
                            const std::string& fix = "check the path and that it is readable") {
  return scene::read_text_file(path, "scene", fix);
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
  scene::SinkholeScene base = scene::read_sinkhole_scene(text, o.scene_path, o.settings);
  const std::string root = o.out_dir.empty() ? "out/" + base.name + "_ensemble" : o.out_dir;
  std::filesystem::create_directories(root);
  data::ResultsStore store(o.store_path.empty() ? default_store(root) : o.store_path);
  data::resolve_bond_strength(base, store);
  std::printf("ensemble of %s (%s) over seeds %llu to %llu -> %s, store %s\n", base.name.c_str(), o.scene_path.c_str(),
              (unsigned long long)o.first_seed, (unsigned long long)(o.first_seed + std::uint64_t(o.seeds) - 1),
              root.c_str(), store.path().c_str());
  const std::int64_t sweep = store.sweep("ensemble", base.name, "", root);
  const data::Study study{store, SUFFOSION_VERSION, std::cout, reports::study_reports()};
  const data::EnsembleRuns runs = data::run_ensemble_seeds(study, base, o.seeds, o.first_seed, root, sweep, "");
  if (runs.interrupted) {
    std::printf("interrupted: `suffosion ensemble` with the same arguments goes on from there\n");
    return 5;
  }
  const std::vector<data::EnsembleMember>& members = runs.members;
  const data::EnsembleSummary sum = data::summarise_ensemble(members);
  reports::write_ensemble_report(root, base.name, base.height, members, sum, runs.failed);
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
  const std::vector<data::VariedKey> varied = data::parse_varied_keys(o.vary, o.settings);
  std::vector<std::string> keys;
  for (const data::VariedKey& v : varied) keys.push_back(v.key);
  std::vector<data::MapGridPoint> points = data::map_grid(text, o.scene_path, varied, o.settings);
  const std::string name = points.front().scene.name;
  const std::string root = o.out_dir.empty() ? "out/" + name + "_map" : o.out_dir;
  std::filesystem::create_directories(root);
  data::ResultsStore store(o.store_path.empty() ? default_store(root) : o.store_path);
  for (data::MapGridPoint& p : points) data::resolve_bond_strength(p.scene, store);
  std::printf("regime map of %s (%s): %zu points x %d seeds from %llu -> %s, store %s\n", name.c_str(),
              o.scene_path.c_str(), points.size(), o.seeds, (unsigned long long)o.first_seed, root.c_str(),
              store.path().c_str());
  std::string vary;
  for (const std::string& v : o.vary) vary += (vary.empty() ? "" : "; ") + v;
  const std::int64_t sweep = store.sweep("map", name, vary, root);
  const data::Study study{store, SUFFOSION_VERSION, std::cout, reports::study_reports()};
  const data::MapRuns runs = data::run_map_points(study, points, keys, o.seeds, o.first_seed, root, sweep);
  if (runs.interrupted) {
    std::printf(
        "interrupted: `suffosion map` with the same arguments goes on from there; %s/map.md holds the "
        "%zu points finished\n",
        root.c_str(), runs.done.size());
    return 5;
  }
  std::printf("\n%s", keys[0].c_str());
  if (keys.size() > 1) std::printf("  %s", keys[1].c_str());
  std::printf("  runs: cavity / dropout / subsidence / undecided, majority\n");
  for (const data::MapPoint& m : runs.done) {
    for (double v : m.values) std::printf("%-12.6g ", v);
    std::printf(" %zu: %zu / %zu / %zu / %zu, %s%s\n", m.summary.runs, m.summary.count[0], m.summary.count[1],
                m.summary.count[2], m.summary.count[3], data::majority_label(m.summary),
                m.failed ? " (runs failed: see the point's ensemble.md)" : "");
  }
  std::printf("report: %s/map.md, %s/map.csv, %s/map.png\n", root.c_str(), root.c_str(), root.c_str());
  return runs.failed ? 4 : 0;
}

int run_atlas_spec(const AtlasReportOptions& o) {
  if (!o.atlas_path.empty() || o.kappa_run >= 0)
    throw SceneError("--atlas", "a spec runs an atlas; --atlas and --kappa-run are for its report",
                     "run the spec with --out and --store only, then `suffosion export` and `suffosion atlas --store`");
  // Under mpirun every rank reads the spec; rank 0 runs the atlas and the others simulate its seeds.
  std::unique_ptr<MpiJob> job;
  if (launched_by_mpirun()) job = std::make_unique<MpiJob>();
  const data::AtlasSpec spec = data::read_atlas_spec(scene::read_text_file(o.spec_path, "atlas spec"), o.spec_path);
  const std::filesystem::path scene_file = std::filesystem::path(spec.scene).is_absolute()
                                               ? std::filesystem::path(spec.scene)
                                               : std::filesystem::path(o.spec_path).parent_path() / spec.scene;
  const std::string text =
      read_scene_text(scene_file.string(), "the spec's atlas.scene is relative to the spec's folder: check it");
  require_sinkhole(text, scene_file.string(), spec.settings, "an atlas");
  const std::string root = o.out_dir.empty() ? "out/" + spec.name : o.out_dir;
  if (job && job->rank() > 0) return serve_as_worker(*job, root);
  std::filesystem::create_directories(root);
  data::ResultsStore store(o.store_path.empty() ? default_store(root) : o.store_path);
  std::printf("atlas %s (%s on %s): budget %lld runs, %d seeds per point, up to %d rounds -> %s, store %s%s\n",
              spec.name.c_str(), o.spec_path.c_str(), scene_file.string().c_str(), (long long)spec.budget, spec.seeds,
              spec.rounds, root.c_str(), store.path().c_str(),
              job ? (", " + std::to_string(job->size() - 1) + " MPI ranks simulating").c_str() : "");
  const data::Study study{store, SUFFOSION_VERSION, std::cout, reports::study_reports()};
  data::AtlasSpec located = spec;
  located.scene = scene_file.string();
  data::AtlasRuns runs;
  if (job) {
    data::stop_on_signals();  // rank 0 stops sending seeds; the running ones stop at their next step
    const std::unique_ptr<data::SimulationFarm> farm = rank_farm(*job);
    try {
      runs = data::run_atlas(study, located, text, root, farm.get());
    } catch (...) {
      job->release_workers();  // or they would wait for seeds that never come
      throw;
    }
    job->release_workers();
  } else {
    runs = data::run_atlas(study, located, text, root);
  }
  if (runs.interrupted) {
    std::printf("interrupted: `suffosion atlas %s` with the same options goes on from there\n", o.spec_path.c_str());
    return 5;
  }
  std::printf("\n%s", spec.axes[0].key.c_str());
  if (spec.axes.size() > 1) std::printf("  %s", spec.axes[1].key.c_str());
  std::printf("  round  runs: cavity / dropout / subsidence / undecided, majority\n");
  for (std::size_t k = 0; k < runs.done.size(); ++k) {
    const data::MapPoint& m = runs.done[k];
    for (double v : m.values) std::printf("%-12.6g ", v);
    std::printf(" %5d  %zu: %zu / %zu / %zu / %zu, %s%s\n", runs.point_round[k], m.summary.runs, m.summary.count[0],
                m.summary.count[1], m.summary.count[2], m.summary.count[3], data::majority_label(m.summary),
                m.failed ? " (runs failed: see the point's ensemble.md)" : "");
  }
  std::printf("%zu points in %d refinement rounds, %lld of %lld runs of the budget; %zu midpoints left out%s\n",
              runs.done.size(), runs.rounds, (long long)runs.runs, (long long)spec.budget, runs.left_out,
              runs.left_out ? " (raise budget or rounds to run them)" : "");
  std::printf("report: %s/map.md, %s/map.csv, %s/map.png\n", root.c_str(), root.c_str(), root.c_str());
  return runs.failed ? 4 : 0;
}

int run_scene(const std::string& scene_path, const std::string& out_dir, const std::string& store_path, bool resume,
              bool force, const scene::Settings& settings) {
  const std::string text = read_scene_text(scene_path);
  const std::string kind = scene::scene_kind(text, scene_path, settings);
  if (kind == "sinkhole")
    return run_sinkhole(scene_path, text, out_dir, store_path,
                        resume ? data::RunRequest::resume : force ? data::RunRequest::replace : data::RunRequest::run,
                        settings);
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
    row = data::last_run_in(store, rows, run);
  }
  if (row) {
    if (row->kind != "sinkhole")
      throw SceneError(
          "RUN", "run " + std::to_string(row->id) + " is a " + row->kind + " run; only sinkhole runs are analysed",
          "give the id of a sinkhole run (suffosion runs lists them)");
    if (!row->imported_from.empty())
      throw SceneError("RUN", "run " + std::to_string(row->id) + " was imported from " + row->imported_from +
                                  ": its folder " + row->out_dir + " was another store's",
                       "its stored analysis is the export's; analyse it in the store it was run in");
    // The folder's files are its last run's: a run continued by another keeps its own stored analysis.
    const data::RunRow* holder = data::last_run_in(store, rows, row->out_dir);
    if (holder && holder->id != row->id && data::is_failed_continuation_of(store, rows, *row, *holder)) {
      // It gave the folder back to the run it continued; its own series are in failed_partial/ until the
      // folder's next run: read as a failed run's are, nothing stored.
      std::cout << "run " << row->id << " (" << row->name << ", the failed continuation of run " << holder->id
                << ") in " << row->out_dir << "\n";
      const data::SinkholeAnalysis a = data::analyse_sinkhole_run(row->out_dir, true);
      reports::write_sinkhole_report(a, std::cout);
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
    data::analyse_and_store(data::Study{store, SUFFOSION_VERSION, std::cout, reports::study_reports()}, row->id, row->out_dir);
    return 0;
  }
  if (is_id)
    throw SceneError("RUN", "no run " + run + " in " + store.path(), "suffosion runs --store " + store.path() + " lists them");
  // a folder the store does not know: analysed, not stored
  const data::SinkholeAnalysis a = data::analyse_sinkhole_run(run);
  reports::write_sinkhole_report(a, std::cout);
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
  const data::ResultsStore store(store_to_read(store_path), data::ResultsStore::ReadOnly{});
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
  const std::vector<data::SweepRow> sweeps = store.sweeps();
  if (sweeps.empty()) return 0;
  std::printf("\nsweeps (suffosion report --sweep ID rebuilds their reports):\n%5s  %-8s %-20s %5s  %-40s %s\n", "id",
              "kind", "name", "runs", "varied", "folder");
  for (const data::SweepRow& s : sweeps)
    std::printf("%5lld  %-8s %-20s %5zu  %-40s %s\n", (long long)s.id, s.kind.c_str(), s.name.c_str(),
                store.sweep_runs(s.id).size(), s.vary.empty() ? "-" : s.vary.c_str(), s.out_dir.c_str());
  return 0;
}

int report_stored(std::int64_t id, std::int64_t sweep, const std::string& out_dir, const std::string& store_path) {
  if (id < 0 && sweep < 0)
    throw SceneError("report", "no run or sweep given", "give a run id (suffosion report 12) or a sweep (--sweep 3)");
  const data::ResultsStore store(store_to_read(store_path), data::ResultsStore::ReadOnly{});
  if (sweep >= 0) {
    const std::string dir = out_dir.empty() ? "out/report_sweep_" + std::to_string(sweep) : out_dir;
    const std::vector<std::string> left_out = data::report_stored_sweep(store, sweep, dir, reports::study_reports());
    for (const std::string& line : left_out) std::cout << line << "\n";
    std::cout << "report of sweep " << sweep << " rebuilt from " << store.path() << ": " << dir << "\n";
    return 0;
  }
  const std::string where = store.path() + ": run " + std::to_string(id);
  data::RunRow row;
  for (const data::RunRow& r : store.runs())
    if (r.id == id) row = r;
  if (row.id != id) throw SceneError(where, "no such run", "`suffosion runs --store " + store.path() + "` lists them");
  const std::string dir = out_dir.empty() ? "out/report_" + std::to_string(id) : out_dir;
  if (row.kind == "assessment") return report_assessment(store, row, dir);
  if (row.kind == "calibration") return report_calibration(store, row, dir);
  if (row.kind != "sinkhole")
    throw SceneError(where, "a " + row.kind + " run: report rebuilds assessments, calibrations, sinkhole runs, ensembles and maps",
                     "give the id of one of those (suffosion runs lists them, the sweeps after the runs)");
  if (row.status != "finished" && row.status != "failed")
    throw SceneError(where, "the run is " + row.status + ": it has no report yet", "finish it (suffosion run --resume)");
  const data::SinkholeAnalysis a = data::analyse_stored_run(store, row, dir);
  std::filesystem::create_directories(a.folder);  // dir, or dir/failed_partial for a failed run's partial series
  reports::write_sinkhole_report(a, std::cout);
  std::cout << "report of run " << id << " rebuilt from " << store.path() << ": " << a.folder << "/analysis.md\n";
  return 0;
}

int export_runs(const std::string& store_path, const std::string& out_file, double kappa, std::int64_t kappa_run) {
  const data::ResultsStore store(store_to_read(store_path), data::ResultsStore::ReadOnly{});
  data::ExportGroups groups{kappa, -1};
  if (kappa_run >= 0) groups = data::kappa_of_run(store, kappa_run);
  const bool with_groups = groups.kappa > 0.0;
  const std::string csv = data::export_runs_csv(store, with_groups ? &groups : nullptr);
  if (out_file.empty() || out_file == "-") {
    std::cout << csv;
    return 0;
  }
  io::write_file_atomic(out_file, csv);
  std::fprintf(stderr, "%zu runs of %s -> %s\n", store.runs().size(), store.path().c_str(), out_file.c_str());
  return 0;
}

int import_runs(const std::string& csv_path, const std::string& store_path) {
  const std::string text = scene::read_text_file(csv_path, "export", "give the CSV `suffosion export` wrote");
  data::ResultsStore store(store_path.empty() ? default_store("out/import") : store_path);
  const data::ResultsStore::ImportCount n = data::import_export_csv(store, text, csv_path);
  std::printf("%zu runs of %s imported into %s; %zu it already held\n", n.imported, csv_path.c_str(),
              store.path().c_str(), n.already_held);
  return 0;
}

int validate_scene(const std::string& scene_path, const scene::Settings& settings, const std::string& store_path) {
  const std::string text = read_scene_text(scene_path);
  const std::string kind = scene::scene_kind(text, scene_path, settings);
  if (kind == "traction" || kind == "shear") {  // a lab test: DEM only, no lattice
    calibration::LabTestScene s = calibration::read_lab_test_scene(text, scene_path, settings);
    if (s.calibration_run >= 0)
      take_calibrated_bond_strength(s, data::ResultsStore(store_to_read(store_path), data::ResultsStore::ReadOnly{}));
    const calibration::SampleSpec& p = s.sample();
    const double grains = sim::expected_grains(p.length, p.height, p.mean_radius, p.radius_spread);
    std::printf("%s test %s: a %.4g m x %.4g m sample, about %.0f grains of r = %.4g m, C = %.4g N/m%s; scene ok\n",
                s.kind.c_str(), s.name.c_str(), p.length, p.height, grains, p.mean_radius, p.bond_strength,
                s.kind == "shear" ? (", " + std::to_string(s.normal_stresses.size()) + " normal stresses").c_str() : "");
    return 0;
  }
  if (kind != "sinkhole") {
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
  if (s.calibration_run >= 0)
    data::resolve_bond_strength(s, data::ResultsStore(store_to_read(store_path), data::ResultsStore::ReadOnly{}));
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
  const sim::RunResources r = sim::estimate_resources(s, u.get(), omp_get_max_threads());
  std::printf("resources: about %s of memory (this machine has %s), %s of disk (%.0f frames of %s, and the final "
              "state), %.0f-%.0f s of wall time on %d thread%s\n",
              sim::bytes_text(r.memory_bytes).c_str(), sim::bytes_text(sim::machine_memory_bytes()).c_str(),
              sim::bytes_text(r.disk_bytes).c_str(), r.frames, sim::bytes_text(r.frame_bytes).c_str(), r.wall_low_s,
              r.wall_high_s, r.threads, r.threads > 1 ? "s" : "");
  std::printf("bond strength C = %.4g N/m (Coh = %.4g); scene ok\n", s.bond_strength(), s.cohesion());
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

int verify_lbm(bool long_form, reports::TableStyle style) {
  using reports::cell;
  using verify::Precision;
  for (Precision p : {Precision::dual, Precision::single}) {
    const char* storage = p == Precision::dual ? "double" : "float";
    reports::CaseTable t(stdout, style,
                         std::string("Taylor-Green vortex (periodic, diffusive scaling, tau = 0.8, Lambda = 3/16), to half "
                                     "amplitude, ") + storage,
                         {{"n", 8}, {"storage", 8}, {"L2 error", 12}, {"steps", 10}, {"wall s", 10}, {"MFLUPS", 10}});
    std::vector<double> ns, errs;
    std::vector<int> sizes = {16, 32, 64, 128};
    if (long_form) sizes.push_back(256);
    for (int n : sizes) {
      const auto r = verify::taylor_green(n, p);
      t.row({cell("%d", n), storage, cell("%.4e", r.l2_error), cell("%lld", r.cost.steps), cell("%.3f", r.cost.wall_s),
             cell("%.1f", r.cost.mflups)});
      ns.push_back(n);
      errs.push_back(r.l2_error);
    }
    t.note(cell("   observed order: %.3f", verify::observed_order(ns, errs)));
  }
  {
    reports::CaseTable t(stdout, style, "Plane Poiseuille flow between half-way bounce-back walls (Lambda = 3/16)",
                         {{"driving", 10}, {"h", 6}, {"storage", 8}, {"max error", 12}, {"L2 error", 12}, {"wall s", 10}});
    for (int h : {8, 16, 32}) {
      for (Precision p : {Precision::dual, Precision::single}) {
        const auto f = verify::poiseuille_force(h, p);
        t.row({"force", cell("%d", h), p == Precision::dual ? "double" : "float", cell("%.3e", f.max_error),
               cell("%.3e", f.l2_error), cell("%.3f", f.cost.wall_s)});
      }
      const auto pr = verify::poiseuille_pressure(h, Precision::dual);
      t.row({"pressure", cell("%d", h), "double", cell("%.3e", pr.max_error), cell("%.3e", pr.l2_error),
             cell("%.3f", pr.cost.wall_s)});
    }
  }
  reports::CaseTable t(stdout, style,
                       "Square array of cylinders, permeability against Sangani & Acrivos (1982): exact drag table and "
                       "low-concentration formula (the formula is itself 1.5 % high at c = 0.2, 14 % at c = 0.3)",
                       {{"c", 6}, {"d nodes", 8}, {"K/a^2", 10}, {"exact", 10}, {"err %", 9}, {"formula", 10},
                        {"err %", 9}, {"wall s", 10}, {"MFLUPS", 10}});
  std::vector<double> diameters = {10, 20, 40};
  if (long_form) diameters.push_back(80);
  for (double c : {0.1, 0.2, 0.3})
    for (double d : diameters) {
      const auto r = verify::cylinder_array(d, c, Precision::dual);
      t.row({cell("%.3f", r.solid_fraction), cell("%.2f", r.diameter_nodes), cell("%.5f", r.k_over_a2),
             cell("%.5f", r.exact), cell("%.3f", 100 * r.error_exact), cell("%.5f", r.formula),
             cell("%.3f", 100 * r.error_formula), cell("%.3f", r.cost.wall_s), cell("%.1f", r.cost.mflups)});
    }
  return 0;
}

int verify_dem(bool long_form, reports::TableStyle style) {
  using reports::cell;
  std::vector<double> fractions = {0.2, 0.1, 0.05, 0.02, 0.01};
  if (long_form) fractions.push_back(0.005);
  {
    reports::CaseTable t(stdout, style,
                         "Two-disk impact (k_n = 4e6 N/m, e = 0.5): errors against e and t_c, dt as a fraction of t_c",
                         {{"dt / t_c", 10}, {"restitution err", 16}, {"duration err", 16}, {"wall s", 10}});
    for (double f : fractions) {
      const auto r = verify::impact(0.5, f);
      t.row({cell("%.3f", f), cell("%.3e", r.restitution_error), cell("%.3e", r.duration_error), cell("%.4f", r.cost.wall_s)});
    }
  }
  {
    reports::CaseTable t(stdout, style, "Undamped disk between two walls, 100 impacts: relative kinetic-energy change",
                         {{"dt / t_c", 10}, {"energy change", 14}});
    for (double f : {0.1, 0.05, 0.02}) t.row({cell("%.3f", f), cell("%.3e", verify::bouncing_energy_error(100, f))});
  }
  {
    reports::CaseTable t(stdout, style, "Bonded 8 x 8 hexagonal patch, free vibration to 1 ms, against a 16x finer step",
                         {{"dt / dt_crit", 14}, {"position err", 16}, {"steps", 12}, {"wall s", 10}});
    std::vector<double> dts, errors;
    for (double f : {0.4, 0.2, 0.1, 0.05, 0.025, 0.0125}) {
      try {
        const auto r = verify::lattice_vibration(f);
        t.row({cell("%.3f", f), cell("%.3e", r.position_error), cell("%lld", r.cost.steps), cell("%.4f", r.cost.wall_s)});
        if (f <= 0.1) dts.push_back(f), errors.push_back(r.position_error);
      } catch (const InstabilityError& e) {
        t.row({cell("%.3f", f), "unstable", "-", "-"});
        t.note(cell("   unstable at dt / dt_crit = %.3f: %s", f, e.problem().c_str()));
      }
    }
    t.note(cell("   observed order (dt / dt_crit <= 0.1): %.3f", -verify::observed_order(dts, errors)));
  }
  reports::CaseTable t(stdout, style, "Ideal bonded hexagonal lattice, C = 10 N/m, r = 1.5 mm: peak tensile stress",
                       {{"direction", 14}, {"sigma_t Pa", 14}, {"formula Pa", 14}, {"error %", 10}, {"wall s", 10}});
  for (bool along : {true, false}) {
    const auto r = verify::hexagonal_strength(along);
    t.row({along ? "along a row" : "across rows", cell("%.2f", r.peak_stress), cell("%.2f", r.reference),
           cell("%.3f", 100 * r.relative_error), cell("%.3f", r.cost.wall_s)});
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
  reports::write_sample_report(o.out_dir, spec, o.strength, r, s);
  std::printf("%zu grains, %zu bonds, solid fraction %.4f, settled in %.3g s simulated (%.3g s wall)\n", r.grains,
              r.bonds, r.solid_fraction, r.settle_time, r.wall_s);
  std::printf("written: %s/sample.md, grains.vtp, force_network.png, stress_determinant.png\n", o.out_dir.c_str());
  return 0;
}

int verify_sinkhole(const std::string& scene_path, bool long_form, reports::TableStyle style) {
  using reports::cell;
  // The resolution ladder: one scene at 5, 7 and 10 nodes per grain diameter in double, and at
  // 10 in float; regime, t0 and lambda from the program's own analysis, with the wall time of each run.
  const std::string path =
      !scene_path.empty() ? scene_path : long_form ? "data/scenes/paper_dropout.toml" : "data/scenes/small_sinkhole.toml";
  const std::string text = read_scene_text(path, "run from the project's folder, or give a sinkhole scene (--scene)");
  const scene::SinkholeScene base = scene::read_sinkhole_scene(text, path);
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "suffosion_verify_sinkhole";
  // a rung of the long form takes minutes: each row shows when it is done
  reports::CaseTable t(stdout, style,
                       cell("Resolution ladder of %s (H = %.3g m, %.4g s simulated per run)", base.name.c_str(),
                            base.height, base.duration),
                       {{"nodes/d", 10}, {"storage", 9}, {"regime", 15}, {"confidence", 10}, {"t0 s", 10},
                        {"lambda m", 10}, {"lambda/H", 8}, {"steps", 10}, {"wall s", 10}});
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
      t.row({cell("%.0f", rung.nodes), rung.precision, r.status, "(" + r.message.substr(0, 80) + ")"});
      continue;
    }
    const data::SinkholeAnalysis a = data::analyse_sinkhole_run(dir);
    reports::write_sinkhole_report(a, log);
    // lambda, or ">=" its bound when the zone reaches a side wall of the sample (not a measure)
    const bool bounded = a.lambda_at_wall();
    const double width = bounded ? a.lambda().width : a.lambda_width();
    t.row({cell("%.0f", rung.nodes), rung.precision, analysis::regime_name(a.regime.regime),
           cell("%.2f", a.regime.confidence), cell("%.4g", a.regime.onset.found ? a.regime.onset.t0 : NAN),
           cell("%s%.4g", bounded ? ">=" : "", width), cell("%s%.3f", bounded ? ">=" : "", width / base.height),
           cell("%lld", (long long)r.steps), cell("%.1f", r.wall_s)});
  }
  t.note("runs in " + root.string());
  return 0;
}

int verify_coupling(bool long_form, reports::TableStyle style) {
  using reports::cell;
  reports::CaseTable t(stdout, style,
                       "Grain (r = 1.5 mm, rho_s = 2500) settling in a 3 x 6 cm box, nu = 4e-5 m^2/s, c = 10 m/s",
                       {{"bounce-back", 14}, {"nodes/diam", 12}, {"velocity m/s", 14}, {"Re", 10}, {"C_D", 8},
                        {"DEM sub", 10}, {"steps", 10}, {"wall s", 10}});
  std::vector<double> sizes = {8, 10, 16, 20};
  if (long_form) sizes.push_back(32);
  for (bool interpolated : {false, true})
    for (double n : sizes) {
      const auto r = verify::settling_grain(n, interpolated);
      t.row({interpolated ? "interpolated" : "half-way", cell("%.0f", n), cell("%.5f", r.velocity),
             cell("%.2f", r.reynolds), cell("%.3f", r.drag_coefficient), cell("%d", r.dem_substeps),
             cell("%lld", r.cost.steps), cell("%.2f", r.cost.wall_s)});
    }
  return 0;
}

}  // namespace suffosion::app
