#pragma once
// Subcommands of the suffosion program; each returns the process exit code.
#include <cstdint>
#include <string>
#include <vector>

#include "calibration/lab_test_scene.hpp"
#include "data/store/results_store.hpp"
#include "reports/case_table.hpp"
#include "solver/scene/settings.hpp"

namespace suffosion::app {

// The store of every subcommand: --store FILE, else $SUFFOSION_STORE, else suffosion.sqlite beside the output
// folder (out/suffosion.sqlite for the default folders out/<name>).
int run_demo(const std::string& out_dir, const std::string& store_path = {});
// settings: `--set table.key=value` over the scene file (scene/settings.hpp). A sinkhole run into a folder
// that holds a finished run is refused unless `force` (data::decide_run).
int run_scene(const std::string& scene_path, const std::string& out_dir, const std::string& store_path, bool resume,
              bool force = false, const scene::Settings& settings = {});
// The store a reading subcommand opens: `store_path`, else $SUFFOSION_STORE, else out/suffosion.sqlite; a
// SceneError that lists the stores under the current folder when there is none there.
std::string store_to_read(const std::string& store_path);
int list_runs(const std::string& store_path);
// Every run of the store with its parameters and results, as CSV (data::export_runs_csv), to `out_file`
// ("" or "-": standard output).
// kappa > 0 or kappa_run >= 0: with the dimensionless groups (data::ExportGroups).
int export_runs(const std::string& store_path, const std::string& out_file, double kappa = 0.0,
                std::int64_t kappa_run = -1);
// Adds the runs of an export (data::import_export_csv) to the store `store_path` (default as for `run`).
int import_runs(const std::string& csv_path, const std::string& store_path);
// RUN: a run id of the store, or a run folder.
int analyse_run(const std::string& run, const std::string& store_path);
// Reads and checks a scene (units, limits, DEM step) and prints what a run would allocate, without running.
// A scene's units and sizes; a sinkhole scene's sample.calibration_run is read from store_path (default as
// for `runs`).
int validate_scene(const std::string& scene_path, const scene::Settings& settings = {}, const std::string& store_path = "");
int print_units(const std::string& scene_path, bool raise_speed);
int verify_lbm(bool long_form, reports::TableStyle style);
int verify_dem(bool long_form, reports::TableStyle style);
int verify_coupling(bool long_form, reports::TableStyle style);
// The calibration's error against run time: sample size, seeds and loading rate against the error of the
// fitted C (and mu) on virtual labs of traction and shear tests, and the wall time.
int verify_calibration(bool long_form, reports::TableStyle style);
// The resolution ladder (5, 7, 10 nodes per diameter, double; 10 in float) of a sinkhole scene: regime,
// t0, lambda and wall time. Default scene: data/scenes/small_sinkhole.toml, or paper_dropout.toml (--long).
int verify_sinkhole(const std::string& scene_path, bool long_form, reports::TableStyle style);

// An ensemble (data/analysis/ensemble.hpp): a sinkhole scene run on the packings of `seeds` seeds from
// `first_seed`, into <out_dir>/seed_N, each run stored and analysed; ensemble.md and ensemble.csv in out_dir
// give the regime per seed, the runs per regime and t0 and lambda over the seeds.
struct EnsembleOptions {
  std::string scene_path, out_dir, store_path;  // out_dir default: out/<scene name>_ensemble
  int seeds = 4;
  std::uint64_t first_seed = 1;
  scene::Settings settings;
};
int run_ensemble(const EnsembleOptions& options);

// A regime map (data/analysis/regime_map.hpp): an ensemble at every point of a grid of one or two varied
// scene keys (`vary`: "table.key=v1,v2,..."), into <out_dir>/<key>=<value>[__<key>=<value>]; map.md, map.csv
// and map.png in out_dir, written again after every point.
struct MapOptions {
  std::string scene_path, out_dir, store_path;  // out_dir default: out/<scene name>_map
  std::vector<std::string> vary;
  int seeds = 3;
  std::uint64_t first_seed = 1;
  scene::Settings settings;
};
int run_map(const MapOptions& options);

struct SampleOptions {
  double length = 0.40, height = 0.135, radius = 1.5e-3, strength = 10.0;
  std::uint64_t seed = 1;
  std::string out_dir = "out/sample";
};
int make_sample(const SampleOptions& options);

struct CalibrateOptions {
  std::string lab_file, out_dir = "out/calibration", store_path;
  std::vector<std::string> tests = {"traction"}, fit;  // fit: friction, stiffness (C always)
  std::string objective = "peaks";                     // or "curves": rows with a lab curve add its misfit
  int seeds = 3;
  double c_min = 0.5, c_max = 200.0;
  int global_evaluations = 12;  // per fitted parameter (calibration::CalibrationSpec)
  std::string bond_law_scene;   // a sinkhole scene whose bond law ([dem] moment_arm, damage) the tests take
};
// Fits C (and mu, k_n on request) to the lab file's results; writes the calibration report
// (reports/calibration_report.hpp) and stores every evaluation as it ends.
int calibrate(const CalibrateOptions& options);

// A lab scene's sample.calibration_run: its C from the store's calibration (refused for grains of another
// radius). Nothing for a scene without one.
void take_calibrated_bond_strength(calibration::LabTestScene& s, const data::ResultsStore& store);
// A simulated lab test scene (kind traction or shear): its curves, peaks, Mohr-Coulomb line, in the store.
int run_lab_test(const std::string& scene_path, const std::string& text, const std::string& out_dir,
                 const std::string& store_path, const scene::Settings& settings = {});

// A site assessment (hazard/assessment.hpp) into a risk report (reports/risk_report.hpp): risk.md,
// risk.csv and figures in out_dir (default out/<site id>), stored as a run of kind "assessment".
// With a district (hazard/district.hpp): the site once per row, into out_dir/<id> (out_dir default
// out/<site id>_district), and district.md and district.csv beside them.
struct AssessOptions {
  std::string site_path, out_dir, store_path, district;
};
int assess_site(const AssessOptions& options);
// `suffosion report`: the report of stored run `id` (an assessment, a sinkhole run) or of sweep `sweep`
// (an ensemble, a map) made again into out_dir from the store alone (-1: not given; one of the two is).
int report_stored(std::int64_t id, std::int64_t sweep, const std::string& out_dir, const std::string& store_path);
// A calibration's report made again (report_stored's for a run of kind "calibration") from its stored
// options, lab files, evaluations, results and curves at the fit: no test is run again.
int report_calibration(const data::ResultsStore& store, const data::RunRow& row, const std::string& out_dir);
// An assessment's risk report made again (report_stored's for a run of kind "assessment"): the same files,
// byte for byte, from the stored site, the same atlas and survey (checked by their hashes) and the stored
// wall times.
int report_assessment(const data::ResultsStore& store, const data::RunRow& row, const std::string& out_dir);
// The regime atlas's report (reports/atlas_report.hpp) into out_dir, of an export (default: the shipped
// atlas) or of a store's runs as `suffosion export --kappa-run` exports them (the same text and hash).
struct AtlasReportOptions {
  std::string spec_path, atlas_path, store_path, out_dir;
  std::int64_t kappa_run = -1;
};
int atlas_report(const AtlasReportOptions& options);
// A regime atlas from a spec (data/study/atlas_study.hpp) into out_dir (default out/<spec name>), its runs
// in the store (default beside out_dir); the map report of its points there. Resumable: the same command
// keeps the finished runs.
int run_atlas_spec(const AtlasReportOptions& options);
// The hazard module's error against run time (the samples doubled), its held-out score and the field check
// of a site with a survey (default data/sites/checy_2016.toml).
int verify_hazard(const std::string& site_path, reports::TableStyle style);

// The results store of a writing subcommand: $SUFFOSION_STORE when set, else <parent of out_dir>/suffosion.sqlite.
std::string default_store(const std::string& out_dir);

}  // namespace suffosion::app
