#pragma once
// Subcommands of the suffosion program; each returns the process exit code.
#include <cstdint>
#include <string>

namespace suffosion::app {

int run_demo(const std::string& out_dir);
int run_scene(const std::string& scene_path, const std::string& out_dir, const std::string& store_path, bool resume);
int list_runs(const std::string& store_path);
// RUN: a run id of the store, or a run folder.
int analyse_run(const std::string& run, const std::string& store_path);
// Reads and checks a scene (units, limits, DEM step) and prints what a run would allocate, without running.
int validate_scene(const std::string& scene_path);
int print_units(const std::string& scene_path, bool raise_speed);
int verify_lbm(bool long_form);
int verify_dem(bool long_form);
int verify_coupling(bool long_form);
// The calibration's error against run time: sample size, seeds and loading rate against the error of the
// fitted C on a virtual lab, and the wall time.
int verify_calibration(bool long_form);
// The resolution ladder (5, 7, 10 nodes per diameter, double; 10 in float) of a sinkhole scene: regime,
// t0, lambda and wall time. Default scene: data/scenes/small_sinkhole.toml, or paper_dropout.toml (--long).
int verify_sinkhole(const std::string& scene_path, bool long_form);

struct SampleOptions {
  double length = 0.40, height = 0.135, radius = 1.5e-3, strength = 10.0;
  std::uint64_t seed = 1;
  std::string out_dir = "out/sample";
};
int make_sample(const SampleOptions& options);

struct CalibrateOptions {
  std::string lab_file, tests = "traction", out_dir = "out/calibration", store_path;
  int seeds = 3;
  double c_min = 0.5, c_max = 200.0;
};
// Fits C to the lab file's results (issue 6); writes calibration.md, calibration.csv, objective.png.
int calibrate(const CalibrateOptions& options);

}  // namespace suffosion::app
