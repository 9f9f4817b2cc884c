// The coupled sinkhole run end to end, on the small demo scene: outputs written and consistent; a weak
// cover under a strong load breaks and erodes, a strong one holds.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "data/analysis/sinkhole_analysis.hpp"
#include "reports/sinkhole_report.hpp"
#include "solver/core/checkpoint.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "solver/sim/sinkhole_model.hpp"
#include "solver/sim/sinkhole_run.hpp"
#include "tests/support/png.hpp"

using namespace suffosion;
namespace fs = std::filesystem;

namespace {
scene::SinkholeScene demo() {
  std::ifstream in(std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_sinkhole.toml");
  std::stringstream s;
  s << in.rdbuf();
  return scene::read_sinkhole_scene(s.str(), "demo_sinkhole.toml");
}
// The demo cut to 400 steps, its series every 1 ms and its frames every `frame_interval`, no pictures.
scene::SinkholeScene short_demo(double frame_interval) {
  scene::SinkholeScene s = demo();
  s.duration = 0.012;
  s.output_interval = frame_interval;
  s.series_interval = 0.001;
  s.checkpoint_interval = 0.0;
  s.write_png = false;
  return s;
}
std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
// A time series without its ninth column, the wall time: what two runs of one scene must write alike.
std::string without_wall(const fs::path& p) {
  std::ifstream in(p);
  std::string line, all;
  while (std::getline(in, line)) {
    std::size_t start = 0;
    for (int c = 0; c < 8; ++c) start = line.find(',', start) + 1;
    const std::size_t end = line.find(',', start);
    all += line.substr(0, start) + (end == std::string::npos ? "" : line.substr(end + 1)) + "\n";
  }
  return all;
}
// The outputs of two runs of short_demo(0.006) agree to the last digit: every series column but the wall
// time, the profiles, the grain frames' index and the last frame (every grain).
void check_same_outputs(const fs::path& out, const fs::path& ref) {
  REQUIRE(fs::exists(ref / "grains_000002.vtp"));  // two missing files would read alike
  CHECK(without_wall(out / "timeseries.csv") == without_wall(ref / "timeseries.csv"));
  CHECK(text(out / "profiles_column.csv") == text(ref / "profiles_column.csv"));
  CHECK(text(out / "profiles_across.csv") == text(ref / "profiles_across.csv"));
  CHECK(text(out / "grains.pvd") == text(ref / "grains.pvd"));
  CHECK(text(out / "grains_000002.vtp") == text(ref / "grains_000002.vtp"));
}
sim::SinkholeRunResult run(scene::SinkholeScene s, const std::string& name) {
  const fs::path out = fs::temp_directory_path() / name;
  fs::remove_all(out);
  sim::SinkholeRunOptions opt;
  opt.out_dir = out.string();
  std::ostringstream log;
  return sim::run_sinkhole_scene(s, opt, log);
}
}  // namespace

TEST_CASE("the demo sinkhole runs, holds at 1 kPa and writes its series and pictures", "[regression][sinkhole]") {
  scene::SinkholeScene s = demo();
  s.duration = 0.05;
  s.output_interval = 0.01;
  s.series_interval = 0.0;  // the series at the picture interval
  const auto r = run(s, "suffosion_test_sinkhole");
  REQUIRE(r.status == "finished");
  CHECK(r.steps == 1667);
  CHECK(r.grains_initial > 150);
  CHECK(r.eroded_mass == 0.0);
  CHECK(r.bonds_broken == 0);
  CHECK(std::abs(r.surface_final - r.surface_initial) < 1e-4);  // the surface holds (0.1 mm)
  const fs::path out = fs::temp_directory_path() / "suffosion_test_sinkhole";
  for (const char* f : {"timeseries.csv", "profiles_column.csv", "profiles_across.csv", "summary.md", "grains.pvd",
                        "fluid.pvd", "run.pvd", "fluid_000005.vti", "force_network_000005.png",
                        "stress_determinant_000005.png", "speed_000005.png", "scene.resolved.toml", "units.txt"})
    CHECK(fs::exists(out / f));
  for (const auto& [png, width] : testing::png_widths(out)) {  // every picture readable on its own
    INFO(png);
    CHECK(width >= 800);
  }
  std::ifstream series(out / "timeseries.csv");
  std::string line;
  int rows = -1;
  while (std::getline(series, line)) ++rows;
  CHECK(rows == 7);  // t = 0, every 333 steps (0.00999 s) up to 1665, and the last step 1667
  // The time spent writing is measured and part of the run's wall time; the one checkpoint in 0.05 s is
  // the final state, kept to continue the run (output.keep_final_state).
  const sim::OutputTiming& w = r.output_timing;
  CHECK(w.series > 0.0);
  CHECK(w.frames > 0.0);
  CHECK(w.checkpoints > 0.0);
  CHECK(fs::exists(out / "checkpoint.bin"));
  CHECK(w.series + w.frames + w.checkpoints < r.wall_s);
}

TEST_CASE("a weak cover under a strong flood breaks and erodes", "[regression][sinkhole]") {
  scene::SinkholeScene s = demo();
  s.cohesion_number = 5.0;
  s.inlet_pressure = 3000.0;
  s.raise_speed = true;  // 3 kPa at c = 10 m/s is a 9 % compressibility error
  s.duration = 0.12;
  s.output_interval = 0.0;
  s.write_png = s.write_vtk = false;
  const auto r = run(s, "suffosion_test_sinkhole_weak");
  INFO(r.message);
  REQUIRE(r.status == "finished");
  CHECK(r.bonds_broken > 0);
  CHECK(r.front_height > 0.0);
  CHECK(r.eroded_mass > 0.0);
  // The series counts every bond broken so far, the eroded grains' too (formerly it counted the
  // broken bonds left in the sample, and fell as grains left): it never falls, and ends at the run's count.
  std::ifstream series(fs::temp_directory_path() / "suffosion_test_sinkhole_weak" / "timeseries.csv");
  std::string line;
  std::getline(series, line);
  double last = 0.0;
  int rows = 0;
  while (std::getline(series, line)) {
    std::istringstream fields(line);
    std::string time, eroded, broken_field;
    std::getline(fields, time, ','), std::getline(fields, eroded, ','), std::getline(fields, broken_field, ',');
    const double broken = std::stod(broken_field);
    CHECK(broken >= last);
    last = broken, ++rows;
  }
  CHECK(rows > 10);
  CHECK(last == double(r.bonds_broken));
}

TEST_CASE("a dry scene allocates no lattice, and a cohesionless one creates no bonds", "[regression][sinkhole]") {
  scene::SinkholeScene s = demo();
  s.fluid = false;
  s.cohesion_number = 0.0;
  s.duration = 0.2;
  s.output_interval = 0.0;
  s.write_png = s.write_vtk = false;
  const auto r = run(s, "suffosion_test_sinkhole_dry");
  REQUIRE(r.status == "finished");
  CHECK(r.lattice_nodes == 0);
  CHECK(r.bonds_initial == 0);
  CHECK(r.timing.fluid == 0.0);
  // Without bonds and fluid the grains above the 1 cm orifice (3.3 grain diameters) run out under gravity:
  // they fall the 1.8 cm to the conduit's bottom in about 0.06 s, and the surface over the orifice sinks.
  CHECK(r.grains_final < r.grains_initial);
  CHECK(r.surface_final < r.surface_initial - 3e-3);
  const fs::path out = fs::temp_directory_path() / "suffosion_test_sinkhole_dry";
  CHECK_FALSE(fs::exists(out / "units.txt"));  // no fluid, no lattice units
  CHECK(fs::exists(out / "timeseries.csv"));

  s.fluid = true;  // wet and cohesionless: a lattice, still no bonds
  s.duration = 0.003;
  const auto w = run(s, "suffosion_test_sinkhole_loose");
  REQUIRE(w.status == "finished");
  CHECK(w.lattice_nodes == 200u * 200u);
  CHECK(w.bonds_initial == 0);
}

TEST_CASE("the sample is the same packing at every lattice speed and resolution", "[regression][sinkhole]") {
  // The deposition has its own DEM step (sample.deposition_step): before, it took the run's, so a raised
  // lattice speed or another rung of the resolution ladder compared runs on different packings.
  const auto grains_of = [](const scene::SinkholeScene& s) {
    std::ostringstream log;
    return sim::SinkholeModel<double>(s, log).dem().grains();
  };
  const scene::SinkholeScene base = demo();
  const dem::Grains reference = grains_of(base);
  scene::SinkholeScene faster = base, finer = base, other_step = base;
  faster.units.lattice_speed_si = 2.0 * base.units.lattice_speed_si;  // half the run's DEM step
  finer.units.nodes_per_diameter = 13.0;                               // 10/13 of it
  other_step.deposition_step = 0.5 * base.deposition_step;
  for (const scene::SinkholeScene* s : {&faster, &finer}) {
    const dem::Grains g = grains_of(*s);
    REQUIRE(g.size() == reference.size());
    CHECK(g.x == reference.x);
    CHECK(g.y == reference.y);
    CHECK(g.r == reference.r);
  }
  // The control: the deposition's step does change the packing, which is why it is the scene's own.
  const dem::Grains g = grains_of(other_step);
  CHECK((g.size() != reference.size() || g.x != reference.x));
  // A deposition step above the lightest grain's stable step (1.6e-5 s here) is refused with its key.
  scene::SinkholeScene unstable = base;
  unstable.deposition_step = 1e-4;
  std::ostringstream log;
  CHECK_THROWS_WITH(sim::check_sinkhole_scene(unstable, log), Catch::Contains("sample.deposition_step") &&
                                                                  Catch::Contains("lower sample.deposition_step"));
}

TEST_CASE("a run interrupted and resumed from its checkpoint matches an uninterrupted one bit for bit and so does its checkpoint's model",
          "[regression][sinkhole][checkpoint]") {
  scene::SinkholeScene s = short_demo(0.006);
  const auto whole = run(s, "suffosion_test_whole");
  REQUIRE(whole.status == "finished");

  const fs::path out = fs::temp_directory_path() / "suffosion_test_pieces";
  fs::remove_all(out);
  sim::SinkholeRunOptions opt;
  opt.out_dir = out.string();
  opt.stop_at_step = 157;  // between two series rows and two frames
  std::ostringstream log;
  const auto first = sim::run_sinkhole_scene(s, opt, log);
  REQUIRE(first.status == "interrupted");
  REQUIRE(fs::exists(out / "checkpoint.bin"));

  // The checkpoint's model alone, as bench_coupled --checkpoint reads it: at step 157, and stepped to the
  // end it is the whole run's; another scene's checkpoint is refused.
  {
    const std::string checkpoint = (out / "checkpoint.bin").string();
    const auto model = sim::model_from_checkpoint<double>(s, checkpoint, log);
    CHECK(model->steps() == 157);
    while (model->steps() < whole.steps) model->step();
    CHECK(model->surface_level() == whole.surface_final);
    CHECK(model->eroded_mass() == whole.eroded_mass);
    CHECK(model->dem().grains().size() == whole.grains_final);
    scene::SinkholeScene changed = s;
    changed.inlet_pressure = 900.0;
    CHECK_THROWS_WITH(sim::model_from_checkpoint<double>(changed, checkpoint, log), Catch::Contains("differs"));
  }
  opt.stop_at_step = -1;
  opt.resume = true;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(threads == 1 ? 2 : 1);  // resumed at another thread count: no result depends on it
  const auto second = sim::run_sinkhole_scene(s, opt, log);
  omp_set_num_threads(threads);
  REQUIRE(second.status == "finished");
  CHECK(fs::exists(out / "checkpoint.bin"));  // its final state, kept to continue it (output.keep_final_state)
  CHECK(second.steps == whole.steps);
  CHECK(second.surface_initial == whole.surface_initial);
  CHECK(second.surface_final == whole.surface_final);  // exact: the same operations in the same order

  // The series and profiles, every column but the wall time, are the same to the last digit written.
  check_same_outputs(out, fs::temp_directory_path() / "suffosion_test_whole");

  // A changed scene is refused, and a corrupt checkpoint is reported, not read.
  opt.out_dir = (fs::temp_directory_path() / "suffosion_test_bad_resume").string();
  fs::remove_all(opt.out_dir);
  opt.stop_at_step = 100;
  opt.resume = false;
  REQUIRE(sim::run_sinkhole_scene(s, opt, log).status == "interrupted");
  scene::SinkholeScene other = s;
  other.inlet_pressure = 900.0;
  opt.resume = true;
  CHECK_THROWS_WITH(sim::run_sinkhole_scene(other, opt, log), Catch::Contains("differs"));
  {
    std::fstream f(fs::path(opt.out_dir) / "checkpoint.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(5000);
    f.put('\x5a');
  }
  CHECK_THROWS_WITH(sim::run_sinkhole_scene(s, opt, log), Catch::Contains("corrupt"));
}

TEST_CASE("a finished run continued from its final state to a longer duration is the longer run bit for bit",
          "[regression][sinkhole][checkpoint]") {
  scene::SinkholeScene s = short_demo(0.006);
  const auto whole = run(s, "suffosion_test_longer_whole");
  REQUIRE(whole.status == "finished");

  // 0.005 s: 167 steps, between two series rows (every 33 steps) and two frames (every 200); the end's
  // own row and frame are cut again by the continuation, as a stop's are.
  const fs::path out = fs::temp_directory_path() / "suffosion_test_longer_pieces";
  scene::SinkholeScene shorter = s;
  shorter.duration = 0.005;
  REQUIRE(run(shorter, "suffosion_test_longer_pieces").status == "finished");
  REQUIRE(fs::exists(out / "checkpoint.bin"));
  sim::SinkholeRunOptions opt;
  opt.out_dir = out.string();
  opt.resume = true;
  std::ostringstream log;
  const auto longer = sim::run_sinkhole_scene(s, opt, log);
  REQUIRE(longer.status == "finished");
  CHECK(longer.steps == whole.steps);
  CHECK(longer.surface_initial == whole.surface_initial);
  CHECK(longer.surface_final == whole.surface_final);
  check_same_outputs(out, fs::temp_directory_path() / "suffosion_test_longer_whole");

  // At its own end already: nothing to continue, and nothing written.
  const std::string series = text(out / "timeseries.csv");
  CHECK_THROWS_WITH(sim::run_sinkhole_scene(s, opt, log),
                    Catch::Contains("run.duration") && Catch::Contains("nothing to continue"));
  CHECK(text(out / "timeseries.csv") == series);
  // Another key than run.duration changed: refused, as for an interrupted run.
  scene::SinkholeScene other = s;
  other.duration = 0.02;
  other.inlet_pressure = 900.0;
  CHECK_THROWS_WITH(sim::run_sinkhole_scene(other, opt, log), Catch::Contains("differs"));
  // A scene that does not keep its final state leaves no checkpoint behind.
  shorter.keep_final_state = false;
  REQUIRE(run(shorter, "suffosion_test_longer_pieces").status == "finished");
  CHECK_FALSE(fs::exists(out / "checkpoint.bin"));
}

// The demo flooded: 30 kPa ramped in over 0.02 s at c = 10 m/s (allowed up to a compressibility error of 1).
// The cover holds for the first 0.004 s; then the flood reaches |u| > 0.4 in the lattice near step 730
// (0.022 s), and the run fails there.
scene::SinkholeScene flooded_demo(double duration) {
  scene::SinkholeScene s = short_demo(0.002);
  s.inlet_pressure = 30000.0;
  s.ramp_time = 0.02;
  s.limits.max_compressibility = 1.0;
  s.duration = duration;
  return s;
}

TEST_CASE("a continuation that goes unstable gives the folder back as the finished run left it",
          "[regression][sinkhole][checkpoint]") {
  const scene::SinkholeScene s = flooded_demo(0.004);
  const fs::path out = fs::temp_directory_path() / "suffosion_test_failed_continuation";
  REQUIRE(run(s, out.filename().string()).status == "finished");
  std::map<std::string, std::string> before;  // every file of the finished run
  for (const auto& e : fs::directory_iterator(out)) before[e.path().filename().string()] = text(e.path());
  REQUIRE(before.count("grains_000002.vtp"));  // the end's frame (0.004 s is on the frame interval)

  sim::SinkholeRunOptions opt;
  opt.out_dir = out.string();
  opt.resume = true;
  std::ostringstream log;
  scene::SinkholeScene longer = s;
  longer.duration = 0.05;
  const auto failed = sim::run_sinkhole_scene(longer, opt, log);
  REQUIRE(failed.status == "failed");
  CHECK(failed.steps > 200);  // it failed in the continuation, not at its first step
  // The finished run's files are all there as they were, the continuation's in failed_partial/.
  std::map<std::string, std::string> after;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_regular_file() && e.path().filename() != "FAILED.txt")
      after[e.path().filename().string()] = text(e.path());
  CHECK(after.size() == before.size());
  for (const auto& [name, content] : before) {
    INFO(name);
    CHECK(after[name] == content);
  }
  CHECK_FALSE(fs::exists(out / "before_continuation"));
  CHECK_THAT(text(out / "FAILED.txt"), Catch::Contains("holds that run again") && Catch::Contains("|u|"));
  CHECK(fs::exists(out / "failed_partial" / "grains_000003.vtp"));
  CHECK(fs::file_size(out / "failed_partial" / "timeseries.csv") > fs::file_size(out / "timeseries.csv"));

  // The run can still be continued, to a duration short of the failure; that finishes, drops the copies and
  // the report of the failed attempt.
  longer.duration = 0.008;
  REQUIRE(sim::run_sinkhole_scene(longer, opt, log).status == "finished");
  CHECK_FALSE(fs::exists(out / "before_continuation"));
  CHECK_FALSE(fs::exists(out / "FAILED.txt"));
  CHECK_FALSE(fs::exists(out / "failed_partial"));
  CHECK(fs::exists(out / "grains_000004.vtp"));
}

TEST_CASE("a failed run's partial series is read as such and not taken for its result",
          "[regression][sinkhole][analysis]") {
  // The flood from the start: the run fails near 0.022 s, its series in failed_partial/.
  const scene::SinkholeScene s = flooded_demo(0.05);
  const fs::path out = fs::temp_directory_path() / "suffosion_test_failed_partial";
  REQUIRE(run(s, out.filename().string()).status == "failed");
  REQUIRE_FALSE(fs::exists(out / "timeseries.csv"));
  REQUIRE(fs::exists(out / "failed_partial" / "timeseries.csv"));
  std::ostringstream log;
  const data::SinkholeAnalysis a = data::analyse_sinkhole_run(out.string());
  reports::write_sinkhole_report(a, log);
  CHECK(a.partial);
  CHECK(fs::equivalent(a.folder, out / "failed_partial"));
  CHECK_THAT(a.failure, Catch::Contains("step") && Catch::Contains("|u|"));
  CHECK(a.partial_until > 0.01);  // it read the series up to the failure, not its first rows only
  CHECK(a.partial_until < s.duration);
  CHECK_THAT(log.str(), Catch::Contains("not a result"));
  // Its files go beside the partial series, headed as what they are; none lands where a result would.
  CHECK_THAT(text(out / "failed_partial" / "analysis.md"),
             Catch::Contains("partial series of a failed run, not a result"));
  CHECK_THAT(text(out / "failed_partial" / "analysis.csv"), Catch::Contains("partial_series_of_failed_run_until_s"));
  CHECK(fs::exists(out / "failed_partial" / "space_time_column.png"));
  CHECK_FALSE(fs::exists(out / "analysis.md"));
  CHECK_FALSE(fs::exists(out / "analysis.csv"));
  // A failed run with no series at all: a clear refusal.
  fs::remove(out / "failed_partial" / "timeseries.csv");
  CHECK_THROWS_WITH(data::analyse_sinkhole_run(out.string()),
                    Catch::Contains("nothing to analyse") && Catch::Contains("run it again"));
}

TEST_CASE("a coupled run gives the same result to the bit at one to three threads", "[regression][sinkhole]") {
  // The fluid's loads on the grains are summed in an order the lattice fixes (lbm/body_loads.hpp), so the
  // rows each thread sweeps, which follow the measured sweep times, change no result. (Summed per thread,
  // the loads of grains cut by a thread boundary differed in their last bits: the grain frame of this run
  // came out different at 1 and 2 threads.)
  const scene::SinkholeScene s = short_demo(0.012);
  const int threads = omp_get_max_threads();
  std::vector<std::string> grains, fluid;
  for (int t : {1, 2, 3}) {
    omp_set_num_threads(t);
    const std::string name = "suffosion_test_threads_" + std::to_string(t);
    const auto result = run(s, name);
    REQUIRE(result.status == "finished");
    const fs::path out = fs::temp_directory_path() / name;
    grains.push_back(text(out / "grains_000001.vtp"));  // every grain's position, velocity and stress
    fluid.push_back(text(out / "fluid_000001.vti"));
  }
  omp_set_num_threads(threads);
  REQUIRE_FALSE(grains[0].empty());
  CHECK(grains[1] == grains[0]);
  CHECK(grains[2] == grains[0]);
  CHECK(fluid[1] == fluid[0]);
  CHECK(fluid[2] == fluid[0]);
}

TEST_CASE("a resumed run's time spent on outputs includes the time before its checkpoint", "[regression][sinkhole][checkpoint]") {
  scene::SinkholeScene s = demo();
  s.duration = 0.006;  // 200 steps, a series row every 33
  s.output_interval = 0.003;
  s.series_interval = 0.001;
  s.checkpoint_interval = 0.0;
  s.write_png = false;
  const fs::path out = fs::temp_directory_path() / "suffosion_test_output_time";
  fs::remove_all(out);
  sim::SinkholeRunOptions opt;
  opt.out_dir = out.string();
  opt.stop_at_step = 199;  // the second leg writes one step's outputs
  std::ostringstream log;
  const auto first = sim::run_sinkhole_scene(s, opt, log);
  REQUIRE(first.status == "interrupted");
  CHECK(first.output_timing.checkpoints > 0.0);  // the checkpoint written on the stop
  // The time the checkpoint carries: at its head, after the scene's text and the wall time.
  sim::OutputTiming carried;
  {
    CheckpointReader in((out / "checkpoint.bin").string());
    std::string scene_text;
    double wall = 0.0;
    in.get(scene_text), in.get(wall), in.get(carried);
  }
  CHECK(carried.series > 0.0);
  CHECK(carried.frames > 0.0);
  opt.stop_at_step = -1;
  opt.resume = true;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(threads == 1 ? 2 : 1);  // resumed at another thread count: no result depends on it
  const auto second = sim::run_sinkhole_scene(s, opt, log);
  omp_set_num_threads(threads);
  REQUIRE(second.status == "finished");
  // The first leg wrote 7 series rows and 2 frames before its checkpoint, the second 1 and 1: the second's
  // figures are the carried ones plus its own. (Formerly this compared them with the first leg's,
  // which include the row and frame written after the checkpoint on the stop: on a loaded machine that one
  // row once took four times the seven before it, and the test failed with the code right.)
  CHECK(second.output_timing.series >= carried.series);
  CHECK(second.output_timing.frames >= carried.frames);
  CHECK(second.output_timing.checkpoints >= carried.checkpoints);
}

TEST_CASE("without relaxation the packed cover is stable when the bounce-back sees the grains' mean velocity",
          "[regression][sinkhole][stability]") {
  // The explicit coupling pumped the neutral period-2 mode of the momentum across 1-node gaps (between a
  // grain and a wall or another grain): with the velocity of now in the bounce-back the demo cover stopped
  // at step 293 (|u| > 0.4); the mean over the last step has a zero at that frequency.
  scene::SinkholeScene s = demo();
  s.force_relaxation = 1.0;
  s.fill_dead_ends = false;
  s.duration = 0.05;  // 1667 steps
  s.output_interval = 0.0;
  s.write_png = s.write_vtk = false;
  s.average_wall_velocity = false;
  const auto now = run(s, "suffosion_test_velocity_now");
  CHECK(now.status == "failed");
  CHECK(now.steps < 1667);
  s.average_wall_velocity = true;
  const auto mean = run(s, "suffosion_test_velocity_mean");
  INFO(mean.message);
  CHECK(mean.status == "finished");
  CHECK(mean.steps == 1667);
  CHECK(mean.bonds_broken == 0);
}

TEST_CASE("the small scene's regimes: a cover of Coh 30 leaves a stable cavity at 1 kPa and drains as a "
          "subsidence at 4 kPa", "[regression][sinkhole][regime]") {
  std::ifstream in(std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/small_sinkhole.toml");
  std::stringstream text;
  text << in.rdbuf();
  scene::SinkholeScene s = scene::read_sinkhole_scene(text.str(), "small_sinkhole.toml");
  s.write_png = s.write_vtk = false;
  s.cohesion_number = 30.0;
  s.smagorinsky = 0.1;          // the jet through the orifice once the cover has failed (docs/model/fluid.md)
  s.series_interval = 0.001;    // t_1, t_f and t0 of a fast failure are a few ms apart
  std::ostringstream log;

  // 1 kPa: the cover holds to 0.5 s (a few bonds over the orifice break, no grain leaves, the bonds there
  // age slowly): a stable cavity of no size. (seeds 1-3 agree. At 1.5 kPa one of them leaves a
  // cavity whose bonds still age, one subsides and one breaks through; at 2 kPa two subside. The window
  // where a cavity opens and then stops is narrower than this small cover can show robustly.)
  s.inlet_pressure = 1000.0;
  s.units.velocity_scale_si = 1.5;
  s.duration = 0.5;
  const fs::path low = fs::temp_directory_path() / "suffosion_test_regime_low";
  const auto r = run(s, low.filename().string());
  REQUIRE(r.status == "finished");
  CHECK(r.grains_final == r.grains_initial);
  CHECK(std::abs(r.surface_final - r.surface_initial) < 1e-4);
  const auto a = data::analyse_sinkhole_run(low.string());
  reports::write_sinkhole_report(a, log);
  INFO(a.regime.evidence);
  CHECK(a.regime.regime == analysis::Regime::stable_cavity);
  CHECK_FALSE(a.regime.onset.found);
  // No trough at the ground; the porosity of a 2D packing of disks (hexagonal: 0.093; random: 0.15-0.2).
  CHECK(a.trough.available);
  CHECK_FALSE(a.trough.at_end.found);
  CHECK(a.porosity > 0.1);
  CHECK(a.porosity < 0.3);

  // 4 kPa: the bonds break up to the surface within about 20 ms, then the cover drains through the orifice
  // and the surface sinks from about 40 ms (subsidence on seeds 1-3).
  s.inlet_pressure = 4000.0;
  s.units.velocity_scale_si = 3.0;  // c is raised to 30 m/s
  s.duration = 0.3;
  const fs::path high = fs::temp_directory_path() / "suffosion_test_regime_high";
  REQUIRE(run(s, high.filename().string()).status == "finished");
  const auto b = data::analyse_sinkhole_run(high.string());
  reports::write_sinkhole_report(b, log);
  INFO(b.regime.evidence);
  CHECK(b.regime.regime == analysis::Regime::subsidence);
  CHECK(b.regime.onset.found);
  CHECK(b.regime.max_front > 0.8 * s.height);  // the bonds broke through: the climb's speed decided
  CHECK(b.lambda_from_bonds());
  CHECK(b.lambda().found);
  // The drained cover leaves a trough at least as wide as the orifice and deeper than a grain, and no
  // shallower at a larger depth threshold.
  INFO("trough " << b.trough.at_end.width << " m wide, " << b.trough.at_end.max_depth << " m deep");
  REQUIRE(b.trough.at_end.found);
  CHECK(b.trough.at_end.width >= s.orifice);
  CHECK(b.trough.at_end.max_depth > 2.0 * b.grain_diameter);
  CHECK(b.trough.at_end.area > 0.0);
  REQUIRE(b.trough.sensitivity.size() == 3);
  CHECK(b.trough.sensitivity[0].width >= b.trough.sensitivity[1].width);
  CHECK(b.trough.sensitivity[1].width >= b.trough.sensitivity[2].width);
}
