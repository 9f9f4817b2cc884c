// suffosion: hydro-mechanical simulation of cover-collapse sinkholes (coupled LBM-DEM).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "calibration/calibrate.hpp"
#include "calibration/lab_test_scene.hpp"
#include "solver/core/error.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "suffosion_version.hpp"  // build/generated: SUFFOSION_VERSION

int main(int argc, char** argv) {
  CLI::App app{"suffosion: simulate and assess cover-collapse sinkholes (lattice Boltzmann + discrete elements)"};
  app.set_version_flag("--version", SUFFOSION_VERSION);
  app.require_subcommand(1);

  std::string out_dir = "out/demo";
  auto* demo = app.add_subcommand("demo", "Run the embedded demo fluid scene (the README's main job)");
  demo->add_option("--out", out_dir, "Output folder")->capture_default_str();
  std::string store_path;
  demo->add_option("--store", store_path, "Results store (default: $SUFFOSION_STORE, else suffosion.sqlite beside the output folder)");

  std::string scene_path, run_out;
  auto* run = app.add_subcommand("run", "Run a scene file");
  run->add_option("scene", scene_path, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out", run_out, "Output folder (default: out/<scene name>)");
  run->add_option("--store", store_path, "Results store (default: $SUFFOSION_STORE, else suffosion.sqlite beside the output folder)");
  bool resume = false;
  run->add_flag("--resume", resume,
                "Continue the sinkhole run in the output folder: an interrupted one from its checkpoint, a finished "
                "one to a longer run.duration from its final state (a new run in the store)");
  bool force = false;
  run->add_flag("--force", force,
                "Replace the finished sinkhole run the output folder holds (its row stays in the store; its files "
                "are overwritten)")
      ->excludes("--resume");
  std::vector<std::string> settings;
  run->add_option("--set", settings,
                  "table.key=value over the scene file, e.g. --set sample.cohesion_number=45 (repeatable; checked like "
                  "the file's keys; the resolved scene records it)");
  const char* read_store_help = "Results store (default: $SUFFOSION_STORE, else out/suffosion.sqlite)";
  std::string runs_store;
  auto* runs = app.add_subcommand("runs", "List the runs of a results store: status, seed, map point, regime, folder");
  runs->add_option("--store", runs_store, read_store_help);
  std::string export_store, export_file;
  auto* export_cmd =
      app.add_subcommand("export", "Every run of a results store with its scene parameters and results, as CSV");
  export_cmd->add_option("--store", export_store, read_store_help);
  export_cmd->add_option("--out", export_file, "CSV file (default: standard output)");
  double export_kappa = 0.0;
  std::int64_t export_kappa_run = -1;
  auto* kappa_opt = export_cmd->add_option(
      "--kappa", export_kappa, "add the dimensionless groups (group.*) with this kappa = c d / C")->check(CLI::PositiveNumber);
  export_cmd->add_option("--kappa-run", export_kappa_run,
                         "add the groups with the kappa a traction test or calibration run of the store measured")
      ->excludes(kappa_opt);

  std::string import_file, import_store;
  auto* import_cmd = app.add_subcommand(
      "import", "Add the runs of an export (`suffosion export`) to a results store: a store made again on another machine");
  import_cmd->add_option("csv", import_file, "The export's CSV file")->required()->check(CLI::ExistingFile);
  import_cmd->add_option("--store", import_store, "Results store (default: $SUFFOSION_STORE, else out/suffosion.sqlite)");

  std::string analyse_target, analyse_store;
  auto* analyse = app.add_subcommand("analyse", "Erosion analysis of a sinkhole run: regime, t0, collapse width");
  analyse->add_option("run", analyse_target, "Run id in the store, or a run folder")->required();
  analyse->add_option("--store", analyse_store,
                      "Results store (default: for a run folder, suffosion.sqlite beside it, as `run` writes it; for "
                      "an id, $SUFFOSION_STORE, else out/suffosion.sqlite)");

  auto* keys = app.add_subcommand("keys", "The keys of a scene kind as a Markdown table: unit, default, range, meaning");
  std::string keys_kind = "sinkhole";
  keys->add_option("kind", keys_kind, "sinkhole, traction or shear")
      ->capture_default_str()
      ->check(CLI::IsMember({"sinkhole", "traction", "shear"}));
  auto* validate = app.add_subcommand("validate", "Check a scene and print its units and sizes, without running it");
  validate->add_option("scene", scene_path, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  validate->add_option("--set", settings, "table.key=value over the scene file (as for run)");
  std::string validate_store;
  validate->add_option("--store", validate_store,
                       "Results store a sample.calibration_run is read from (default: $SUFFOSION_STORE, else "
                       "out/suffosion.sqlite)");

  bool raise = false;
  auto* units = app.add_subcommand("units", "Print the lattice units of a scene and check their limits");
  units->add_option("scene", scene_path, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  units->add_flag("--raise-speed", raise, "Raise the lattice speed to the smallest value that passes");

  auto* verify = app.add_subcommand("verify", "Error against run time of the solver's validation cases");
  verify->require_subcommand(1);
  verify->fallthrough();  // `verify lbm --markdown`: the subcommand passes the flag on
  bool long_form = false, markdown = false;
  verify->add_flag("--markdown", markdown,
                   "Print the tables as Markdown, as docs/validation.md holds them (docs/tables.sh pastes them in)");
  auto* verify_lbm = verify->add_subcommand("lbm", "Taylor-Green convergence, Poiseuille, cylinder-array permeability");
  verify_lbm->add_flag("--long", long_form, "Add the finer resolutions (minutes)");
  auto* verify_dem = verify->add_subcommand("dem", "Impact, energy, integrator order and hexagonal-lattice strength");
  verify_dem->add_flag("--long", long_form, "Add the smaller time steps");
  auto* verify_coupling = verify->add_subcommand("coupling", "Settling grain: terminal velocity against resolution");
  verify_coupling->add_flag("--long", long_form, "Add 32 nodes per diameter (minutes)");

  auto* verify_calibration = verify->add_subcommand("calibration", "Fitted C (and mu) against virtual labs: test, size, seeds, rate, wall time");
  verify_calibration->add_flag("--long", long_form, "Add larger samples and more seeds");
  std::string ladder_scene;
  std::string hazard_site = "data/sites/checy_2016.toml";
  auto* verify_hazard = verify->add_subcommand(
      "hazard", "The Chécy check per route and rule, the Monte Carlo error against run time, the held-out score");
  verify_hazard->add_option("--site", hazard_site, "Another site with an observed.field survey")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  auto* verify_sinkhole = verify->add_subcommand("sinkhole", "Resolution ladder of a sinkhole scene: regime, t0, lambda, wall time");
  verify_sinkhole->add_flag("--long", long_form, "The paper's dropout scene (hours) instead of the small scene");
  verify_sinkhole->add_option("--scene", ladder_scene, "Another sinkhole scene")->check(CLI::ExistingFile);

  suffosion::app::EnsembleOptions ens;
  auto* ensemble = app.add_subcommand("ensemble", "Run a sinkhole scene on several packings (seeds): regime per seed and over them");
  ensemble->add_option("scene", ens.scene_path, "Sinkhole scene file (TOML)")->required()->check(CLI::ExistingFile);
  ensemble->add_option("--seeds", ens.seeds, "Number of packings")->capture_default_str()->check(CLI::Range(1, 1000));
  ensemble->add_option("--first-seed", ens.first_seed, "sample.seed of the first packing")->capture_default_str();
  ensemble->add_option("--out", ens.out_dir, "Output folder (default: out/<scene name>_ensemble), a seed_N folder per run");
  ensemble->add_option("--store", ens.store_path, "Results store (default: $SUFFOSION_STORE, else suffosion.sqlite beside the output folder)");
  ensemble->add_option("--set", ens.settings, "table.key=value over the scene file (as for run)");

  suffosion::app::MapOptions map_opt;
  auto* map = app.add_subcommand(
      "map", "Regime map: an ensemble at every point of one or two varied scene keys (the paper's phase diagrams)");
  map->add_option("scene", map_opt.scene_path, "Sinkhole scene file (TOML)")->required()->check(CLI::ExistingFile);
  map->add_option("--vary", map_opt.vary,
                  "table.key=v1,v2,... (once or twice), e.g. fluid.inlet_pressure=500,1000,2000")
      ->required();
  map->add_option("--seeds", map_opt.seeds, "Packings per point")->capture_default_str()->check(CLI::Range(1, 1000));
  map->add_option("--first-seed", map_opt.first_seed, "sample.seed of the first packing")->capture_default_str();
  map->add_option("--out", map_opt.out_dir, "Output folder (default: out/<scene name>_map), a folder per point");
  map->add_option("--store", map_opt.store_path, "Results store (default: $SUFFOSION_STORE, else suffosion.sqlite beside the output folder)");
  map->add_option("--set", map_opt.settings, "table.key=value over the scene file at every point (as for run)");

  suffosion::app::SampleOptions sample_opt;
  auto* sample = app.add_subcommand("sample", "Deposit, trim and bond a cover-soil sample (DEM only: no fluid)");
  sample->add_option("--length", sample_opt.length, "Sample length L (m)")->capture_default_str()->check(CLI::PositiveNumber);
  sample->add_option("--height", sample_opt.height, "Sample height H (m)")->capture_default_str()->check(CLI::PositiveNumber);
  sample->add_option("--radius", sample_opt.radius, "Mean grain radius (m)")->capture_default_str()->check(CLI::PositiveNumber);
  sample->add_option("--strength", sample_opt.strength, "Bond strength C (N/m)")->capture_default_str()->check(CLI::NonNegativeNumber);
  sample->add_option("--seed", sample_opt.seed, "Random seed")->capture_default_str();
  sample->add_option("--out", sample_opt.out_dir, "Output folder")->capture_default_str();

  suffosion::app::CalibrateOptions cal;
  auto* calibrate = app.add_subcommand("calibrate", "Fit the bond strength C (and friction, stiffness) to lab traction and shear results (simulated tests, NLopt)");
  calibrate->add_option("lab", cal.lab_file, "Lab results (CSV, docs/model/calibration.md)")->required()->check(CLI::ExistingFile);
  calibrate->add_option("--tests", cal.tests, "Lab tests to fit: traction, shear or traction,shear")->delimiter(',')->capture_default_str();
  calibrate->add_option("--fit", cal.fit, "Parameters fitted besides C: friction, stiffness")->delimiter(',');
  calibrate->add_option("--objective", cal.objective, "peaks, or curves (adds the misfit of the rows' lab curves)")
      ->capture_default_str()->check(CLI::IsMember({"peaks", "curves"}));
  calibrate->add_option("--seeds", cal.seeds, "Packing seeds per evaluation")->capture_default_str()->check(CLI::Range(1, 100));
  calibrate->add_option("--c-min", cal.c_min, "Lower bound of C (N/m)")->capture_default_str();
  calibrate->add_option("--c-max", cal.c_max, "Upper bound of C (N/m)")->capture_default_str();
  calibrate->add_option("--global-evaluations", cal.global_evaluations,
                        "DIRECT evaluations per fitted parameter before the local polish (" +
                            std::to_string(suffosion::calibration::global_evaluations_with_friction) +
                            " to fit the friction)")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000));
  calibrate->add_option("--bond-law-of", cal.bond_law_scene,
                        "A sinkhole scene whose bond law (dem.moment_arm, the damage) the simulated tests take, so "
                        "that its runs use C under the law it was fitted with (default: bending at the mean radius, "
                        "no damage)")
      ->check(CLI::ExistingFile);
  calibrate->add_option("--out", cal.out_dir, "Output folder")->capture_default_str();
  calibrate->add_option("--store", cal.store_path, "Results store (default: $SUFFOSION_STORE, else suffosion.sqlite beside the output folder)");

  suffosion::app::AssessOptions assess_opt;
  auto* assess = app.add_subcommand(
      "assess", "Assess a site (data/sites/*.toml): regime probabilities and sinkhole diameter with their uncertainty, "
                "on the regime atlas, beside the engineering rules; writes risk.md, risk.csv and figures");
  assess->add_option("site", assess_opt.site_path, "Site file (TOML, docs/user/sites.md)")->required()->check(CLI::ExistingFile);
  assess->add_option("--out", assess_opt.out_dir, "Output folder (default: out/<site id>, out/<site id>_district)");
  assess->add_option("--district", assess_opt.district,
                     "A CSV of sites, one row each, that share the site file's priors (docs/user/sites.md)")
      ->check(CLI::ExistingFile);
  assess->add_option("--store", assess_opt.store_path,
                     "Results store: where the assessment is stored, and a calibration_run is read (default: "
                     "$SUFFOSION_STORE, else suffosion.sqlite beside the output folder)");

  std::int64_t report_id = -1, report_sweep = -1;
  std::string report_out, report_store;
  auto* report = app.add_subcommand(
      "report", "Make a report again from the store alone, byte for byte: an assessment's, a sinkhole run's, an ensemble's or a map's");
  auto* report_run_id = report->add_option("run", report_id, "The run's id (`suffosion runs`): an assessment or a sinkhole run");
  report->add_option("--sweep", report_sweep, "An ensemble's or a map's id instead (`suffosion runs` lists them after the runs)")
      ->excludes(report_run_id);
  report->add_option("--out", report_out, "Output folder (default: out/report_<id>)");
  report->add_option("--store", report_store, read_store_help);

  suffosion::app::AtlasReportOptions atlas_opt;
  auto* atlas = app.add_subcommand(
      "atlas", "Run a regime atlas from a spec (coarse grid, then refinement where regimes disagree), or without "
               "one the atlas's report: its points and regimes, phase diagrams, size-law fits");
  atlas->add_option("spec", atlas_opt.spec_path, "An atlas spec to run (TOML, docs/user/atlas.md)")->check(CLI::ExistingFile);
  atlas->add_option("--atlas", atlas_opt.atlas_path, "An atlas export (`suffosion export --kappa-run ID`; default: the shipped one)")
      ->check(CLI::ExistingFile);
  atlas->add_option("--store", atlas_opt.store_path, "The atlas of a store's runs instead, exported as `suffosion export` does");
  atlas->add_option("--kappa-run", atlas_opt.kappa_run, "With --store: the traction run whose kappa the groups use");
  atlas->add_option("--out", atlas_opt.out_dir,
                    "Output folder (default: for a spec out/<its name>, for the report out/atlas)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {  // --help prints and exits 0; a command-line error exits 2, as bad input
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*demo) return suffosion::app::run_demo(out_dir, store_path);
    if (*run) return suffosion::app::run_scene(scene_path, run_out, store_path, resume, force, settings);
    if (*runs) return suffosion::app::list_runs(runs_store);
    if (*export_cmd) return suffosion::app::export_runs(export_store, export_file, export_kappa, export_kappa_run);
    if (*import_cmd) return suffosion::app::import_runs(import_file, import_store);
    if (*analyse) return suffosion::app::analyse_run(analyse_target, analyse_store);
    if (*validate) return suffosion::app::validate_scene(scene_path, settings, validate_store);
    if (*keys) {
      std::cout << (keys_kind == "sinkhole" ? suffosion::scene::sinkhole_key_reference()
                                            : suffosion::calibration::lab_key_reference(keys_kind));
      return 0;
    }
    if (*units) return suffosion::app::print_units(scene_path, raise);
    const auto table_style = markdown ? suffosion::reports::TableStyle::markdown : suffosion::reports::TableStyle::text;
    if (*verify_lbm) return suffosion::app::verify_lbm(long_form, table_style);
    if (*verify_dem) return suffosion::app::verify_dem(long_form, table_style);
    if (*verify_coupling) return suffosion::app::verify_coupling(long_form, table_style);
    if (*verify_calibration) return suffosion::app::verify_calibration(long_form, table_style);
    if (*verify_hazard) return suffosion::app::verify_hazard(hazard_site, table_style);
    if (*verify_sinkhole) return suffosion::app::verify_sinkhole(ladder_scene, long_form, table_style);
    if (*sample) return suffosion::app::make_sample(sample_opt);
    if (*ensemble) return suffosion::app::run_ensemble(ens);
    if (*map) return suffosion::app::run_map(map_opt);
    if (*calibrate) return suffosion::app::calibrate(cal);
    if (*assess) return suffosion::app::assess_site(assess_opt);
    if (*atlas) return atlas_opt.spec_path.empty() ? suffosion::app::atlas_report(atlas_opt)
                                                   : suffosion::app::run_atlas_spec(atlas_opt);
    if (*report) return suffosion::app::report_stored(report_id, report_sweep, report_out, report_store);
  } catch (const suffosion::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {  // an output folder that cannot be made or written
    std::string what = e.what();  // "filesystem error: cannot create directories: Not a directory [path]"
    if (what.rfind("filesystem error: ", 0) == 0) what.erase(0, 18);
    if (const auto bracket = what.find(" ["); bracket != std::string::npos) what.erase(bracket);
    std::cerr << "error: " << e.path1().string() << ": " << what
              << "\n  fix: give an output folder (--out) that can be made and written, on a disk with room\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
