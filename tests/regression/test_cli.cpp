// The program as a user meets it: subcommands, help, exit codes and the error text.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <set>
#include <string>
#include <vector>
#include <sys/wait.h>

#include "data/store/results_store.hpp"
#include "tests/support/png.hpp"
#include "tests/support/shell.hpp"

namespace fs = std::filesystem;

using suffosion::testing::Outcome;
using suffosion::testing::run_shell;

namespace {

Outcome run(const std::string& args) { return run_shell(std::string(SUFFOSION_BINARY) + " " + args); }

// The lines of a text, and of a text file (none when it cannot be read).
std::vector<std::string> lines_of_stream(std::istream& in) {
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}
std::vector<std::string> lines_of_text(const std::string& text) {
  std::istringstream in(text);
  return lines_of_stream(in);
}
std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  return lines_of_stream(in);
}

// Every file under `rebuilt` equals the file of the same name under `original`, byte for byte; returns
// how many were compared.
std::size_t same_files(const fs::path& rebuilt, const fs::path& original) {
  std::size_t compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(rebuilt)) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), rebuilt);
    INFO(relative.string());
    std::ifstream a(entry.path(), std::ios::binary), b(original / relative, std::ios::binary);
    REQUIRE(b.good());
    const std::string x((std::istreambuf_iterator<char>(a)), {}), y((std::istreambuf_iterator<char>(b)), {});
    CHECK(x == y);
    ++compared;
  }
  return compared;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string scene_path() { return std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_fluid.toml"; }

// The demo scene file with one piece of text replaced, written to a temporary file; returns its path.
std::string edited_scene(const std::string& from, const std::string& to, const std::string& name) {
  std::ifstream in(scene_path());
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  s.replace(at, from.size(), to);
  const fs::path out = fs::temp_directory_path() / name;
  std::ofstream(out) << s;
  return out.string();
}
}  // namespace

TEST_CASE("suffosion --help lists the subcommands, each with its own help", "[regression][cli]") {
  const Outcome help = run("--help");
  CHECK(help.code == 0);
  for (const char* sub : {"demo", "run", "units", "verify", "sample"}) CHECK_THAT(help.output, Catch::Contains(sub));
  const Outcome run_help = run("run --help");
  CHECK(run_help.code == 0);
  CHECK_THAT(run_help.output, Catch::Contains("--out"));
}

TEST_CASE("suffosion units prints the lattice numbers of a scene", "[regression][cli]") {
  const Outcome u = run("units " + scene_path());
  CHECK(u.code == 0);
  CHECK_THAT(u.output, Catch::Contains("tau                    0.54"));
  CHECK_THAT(u.output, Catch::Contains("units: ok"));
}

TEST_CASE("a scene with a typo exits 2 with the file, line, key and fix", "[regression][cli]") {
  const Outcome u = run("units " + edited_scene("lattice_speed = 10.0", "latice_speed = 10.0", "suffosion_test_typo.toml"));
  CHECK(u.code == 2);
  CHECK_THAT(u.output, Catch::Contains("suffosion_test_typo.toml:") && Catch::Contains("lattice.latice_speed") &&
                           Catch::Contains("did you mean lattice.lattice_speed?"));
}

TEST_CASE("the README's exit codes are the program's: its table lists 0, 2, 3, 4 and 5, and 0 and 2 come out so",
          "[regression][cli]") {
  // 4 and 5 are held by the tests of a failed ensemble and an interrupted run; 3 is what no test can provoke.
  std::set<std::string> listed;
  for (const std::string& line : lines_of(fs::path(SUFFOSION_SOURCE_DIR) / "README.md"))
    if (line.size() > 4 && line.rfind("| ", 0) == 0 && std::isdigit(static_cast<unsigned char>(line[2])) &&
        line.find(" | ", 2) == 3)
      listed.insert(line.substr(2, 1));
  CHECK(listed == std::set<std::string>{"0", "2", "3", "4", "5"});
  CHECK(run("validate " + scene_path()).code == 0);
  CHECK(run("validate " + scene_path() + " --set lattice.nodes_per_diameter=-3").code == 2);
  CHECK(run("run --no-such-option").code == 2);  // a command-line error is bad input too (CLI11's own code was 106)
  CHECK(run("--help").code == 0);
  // An output folder that cannot be made: its path, the reason and the fix, not the library's raw text.
  const fs::path file = fs::temp_directory_path() / "suffosion_test_a_file";
  std::ofstream(file) << "a file, not a folder\n";
  const Outcome unwritable = run("assess " + std::string(SUFFOSION_SOURCE_DIR) + "/data/sites/checy_2016.toml --out " +
                                 (file / "report").string());
  CHECK(unwritable.code == 2);
  CHECK_THAT(unwritable.output, Catch::Contains((file / "report").string() + ": cannot create directories") &&
                                    Catch::Contains("fix: give an output folder") &&
                                    !Catch::Contains("filesystem error"));
  const Outcome device = run("validate /dev/zero");  // read until memory ran out, before
  CHECK(device.code == 2);
  CHECK_THAT(device.output, Catch::Contains("not a regular file"));
}

TEST_CASE("a fluid scene with one periodic side of a pair is refused by validate, with the side and the fix",
          "[regression][cli]") {
  const std::string scene = edited_scene("[boundary.west]\ntype = \"wall\"", "[boundary.west]\ntype = \"periodic\"",
                                         "suffosion_test_one_periodic.toml");
  const Outcome r = run("validate " + scene);
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Catch::Contains("boundary.west.type") && Catch::Contains("boundary.east") &&
                           Catch::Contains("or neither"));
}

TEST_CASE("a scene name that would leave out/ or is no folder name exits 2 before anything is written", "[regression][cli]") {
  const std::string scene = std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_sinkhole.toml";
  for (const std::string name : {"../../escape", "a/b", ".hidden", ""}) {
    INFO(name);
    const Outcome r = run("validate " + scene + " --set 'scene.name=\"" + name + "\"'");
    CHECK(r.code == 2);
    CHECK_THAT(r.output, Catch::Contains("scene.name") && Catch::Contains("cannot name a folder"));
  }
  const Outcome fluid = run("validate " + edited_scene("name = \"demo_fluid\"", "name = \"../up\"", "suffosion_test_name.toml"));
  CHECK(fluid.code == 2);
  CHECK_THAT(fluid.output, Catch::Contains("cannot name a folder"));
}

TEST_CASE("a scene key given on the command line with --set is checked like the keys of the file", "[regression][cli]") {
  const std::string paper = std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/paper_dropout.toml";
  const Outcome plain = run("validate " + paper);
  REQUIRE(plain.code == 0);
  CHECK_THAT(plain.output, Catch::Contains("(Coh = 95)"));
  CHECK_THAT(plain.output, Catch::Contains("(double,"));
  // A key of the file replaced, and one the file does not have (lattice.precision) added.
  const Outcome set = run("validate " + paper + " --set sample.cohesion_number=45 --set 'lattice.precision=\"float\"'");
  CHECK(set.code == 0);
  CHECK_THAT(set.output, Catch::Contains("(Coh = 45)") && Catch::Contains("(float,"));
  const Outcome typo = run("validate " + paper + " --set sample.cohesion_numbr=45");
  CHECK(typo.code == 2);
  CHECK_THAT(typo.output, Catch::Contains("--set sample.cohesion_numbr") && Catch::Contains("did you mean sample.cohesion_number?"));
  const Outcome range = run("validate " + paper + " --set sample.cohesion_number=-4");
  CHECK(range.code == 2);
  CHECK_THAT(range.output, Catch::Contains("--set sample.cohesion_number") && Catch::Contains("out of range"));
  const Outcome garbled = run("validate " + paper + " --set sample.cohesion_number=4x");
  CHECK(garbled.code == 2);
  CHECK_THAT(garbled.output, Catch::Contains("is not a TOML value"));
  const Outcome shapeless = run("validate " + paper + " --set cohesion");
  CHECK(shapeless.code == 2);
  CHECK_THAT(shapeless.output, Catch::Contains("table.key=value"));
}

TEST_CASE("a refused scene shows its numbers, then exits 2 with the speed that passes", "[regression][cli]") {
  const std::string bad = edited_scene("pressure = 200.0", "pressure = 34000.0", "suffosion_test_34kpa.toml");
  const Outcome refused = run("units " + bad);
  CHECK(refused.code == 2);
  CHECK_THAT(refused.output, Catch::Contains("102 %") && Catch::Contains("at least 45.17 m/s"));
  const Outcome raised = run("units --raise-speed " + bad);
  CHECK(raised.code == 0);
  CHECK_THAT(raised.output, Catch::Contains("raised from 10 to 45.17"));
}

TEST_CASE("suffosion sample deposits, bonds and writes its pictures and report", "[regression][cli]") {
  const fs::path out = fs::temp_directory_path() / "suffosion_test_sample";
  fs::remove_all(out);
  const Outcome r = run("sample --length 0.05 --height 0.03 --out " + out.string());
  CHECK(r.code == 0);
  CHECK_THAT(r.output, Catch::Contains("grains") && Catch::Contains("bonds"));
  for (const char* f : {"sample.md", "grains.vtp", "force_network.png", "stress_determinant.png"})
    CHECK(fs::exists(out / f));
  for (const auto& [png, width] : suffosion::testing::png_widths(out)) {
    INFO(png);
    CHECK(width >= 800);
  }
  const Outcome bad = run("sample --length -1");
  CHECK(bad.code != 0);
}

TEST_CASE("suffosion run records a sinkhole run in the store, and suffosion runs lists it", "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_store_cli";
  fs::remove_all(dir);
  std::ifstream in(std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_sinkhole.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find("duration = 0.1 "), 15, "duration = 0.01 ");
  const fs::path short_scene = fs::temp_directory_path() / "suffosion_test_short_sinkhole.toml";
  std::ofstream(short_scene) << s;
  const Outcome r = run("run " + short_scene.string() + " --out " + (dir / "demo").string());
  CHECK(r.code == 0);
  CHECK(r.output.find('\r') == std::string::npos);  // no progress bar when the output is not a terminal
  CHECK_THAT(r.output, Catch::Contains("regime: stable cavity"));  // the analysis ran at the end
  CHECK(fs::exists(dir / "demo" / "analysis.md"));
  CHECK(fs::exists(dir / "demo" / "space_time_column.png"));
  CHECK(fs::exists(dir / "demo" / "space_time_breaks.png"));
  const Outcome again = run("analyse 1 --store " + (dir / "suffosion.sqlite").string());
  CHECK(again.code == 0);
  CHECK_THAT(again.output, Catch::Contains("run 1 (demo_sinkhole, finished)"));
  // A run folder without --store: the store beside it, where `run` put it (a trailing slash changes nothing).
  const Outcome by_folder = run("analyse " + (dir / "demo").string() + "/");
  CHECK(by_folder.code == 0);
  CHECK_THAT(by_folder.output, Catch::Contains("run 1 (demo_sinkhole, finished)"));
  const Outcome checked = run("validate " + short_scene.string());
  CHECK(checked.code == 0);
  CHECK_THAT(checked.output, Catch::Contains("200 x 200 nodes") && Catch::Contains("scene ok"));
  const Outcome list = run("runs --store " + (dir / "suffosion.sqlite").string());
  CHECK(list.code == 0);
  CHECK_THAT(list.output, Catch::Contains("demo_sinkhole") && Catch::Contains("finished") && Catch::Contains("1 runs"));
  // A scene refused at set-up is stored as failed, with its reason.
  std::string bad = s;
  bad.replace(bad.find("substeps = 2"), 12, "substeps = 1");
  std::ofstream(short_scene) << bad;
  const Outcome refused = run("run " + short_scene.string() + " --out " + (dir / "demo2").string());
  CHECK(refused.code == 2);
  CHECK_THAT(refused.output, Catch::Contains("dem.substeps"));
  const Outcome list2 = run("runs --store " + (dir / "suffosion.sqlite").string());
  CHECK_THAT(list2.output, Catch::Contains("failed") && Catch::Contains("2 runs"));
}

TEST_CASE("a run killed by SIGKILL stays visible, and is marked interrupted when its folder is run again",
          "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_killed_cli";
  fs::remove_all(dir);
  const std::string scene = std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_sinkhole.toml";
  const std::string store = " --store " + (dir / "suffosion.sqlite").string();
  const std::string into = " --out " + (dir / "demo").string() + store;
  // Killed 3 s into a 1-s demo (about 30 s of work), before its first checkpoint: nothing could mark it.
  const Outcome killed =
      run("run " + scene + " --set run.duration=1.0" + into + " & pid=$!; sleep 3; kill -KILL $pid; wait $pid");
  REQUIRE(killed.code != 0);
  CHECK_THAT(run("runs" + store).output, Catch::Contains("running"));
  const Outcome again = run("run " + scene + " --set run.duration=0.01" + into);
  INFO(again.output);
  REQUIRE(again.code == 0);
  CHECK_THAT(again.output, Catch::Contains("1 run(s) killed while running"));
  const Outcome listed = run("runs" + store);
  INFO(listed.output);
  CHECK_THAT(listed.output, Catch::Contains("sinkhole  interrupted") && Catch::Contains("begun aga") &&
                              Catch::Contains("sinkhole  finished") && !Catch::Contains("sinkhole  running"));
}

TEST_CASE("suffosion run --resume takes a finished run on to a longer duration as a new run and so does an ensemble",
          "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_continue_cli";
  fs::remove_all(dir);
  const std::string scene = std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_sinkhole.toml";
  const std::string store = " --store " + (dir / "suffosion.sqlite").string();
  const std::string into = " --out " + (dir / "demo").string() + store;
  REQUIRE(run("run " + scene + " --set run.duration=0.01" + into).code == 0);
  const std::vector<std::string> first_series = lines_of(dir / "demo" / "timeseries.csv");

  // Refused, with nothing written: the same duration, and another key changed with it.
  const Outcome same = run("run " + scene + " --set run.duration=0.01 --resume" + into);
  CHECK(same.code == 2);
  CHECK_THAT(same.output, Catch::Contains("nothing to continue") && Catch::Contains("longer run.duration"));
  const Outcome other = run("run " + scene + " --set run.duration=0.02 --set fluid.inlet_pressure=900 --resume" + into);
  CHECK(other.code == 2);
  CHECK_THAT(other.output, Catch::Contains("another scene") && Catch::Contains("inlet_pressure = 900"));
  CHECK(lines_of(dir / "demo" / "timeseries.csv") == first_series);
  // A plain run over the finished one is refused (it would overwrite it), and so is one while another
  // process holds the folder (its lock names a live process: this test's shell).
  const Outcome over = run("run " + scene + " --set run.duration=0.01" + into);
  CHECK(over.code == 2);
  CHECK_THAT(over.output, Catch::Contains("holds run 1, finished") && Catch::Contains("--force"));
  std::ofstream(dir / "demo" / ".suffosion.lock") << ::getppid() << "\n";
  const Outcome busy = run("run " + scene + " --set run.duration=0.02 --resume" + into);
  CHECK(busy.code == 2);
  CHECK_THAT(busy.output, Catch::Contains("is writing this folder"));
  fs::remove(dir / "demo" / ".suffosion.lock");
  CHECK(lines_of(dir / "demo" / "timeseries.csv") == first_series);

  const Outcome longer = run("run " + scene + " --set run.duration=0.02 --resume" + into);
  CHECK(longer.code == 0);
  CHECK_THAT(longer.output, Catch::Contains("run 2") && Catch::Contains("(continues run 1)"));
  const std::vector<std::string> series = lines_of(dir / "demo" / "timeseries.csv");
  REQUIRE(series.size() > first_series.size());
  CHECK(series.back().rfind("0.020", 0) == 0);  // the last step at or after 0.02 s
  // The folder is run 2's now; run 1 keeps its stored analysis and is not analysed again on run 2's files.
  const Outcome old_run = run("analyse 1" + store);
  CHECK(old_run.code == 2);
  CHECK_THAT(old_run.output, Catch::Contains("now holds run 2"));
  CHECK(run("analyse 2" + store).code == 0);
  const Outcome listed = run("runs" + store);
  CHECK_THAT(listed.output,
             Catch::Contains("sim. s") && Catch::Contains("continues run 1") && Catch::Contains("stable cavity"));

  // An interrupted run (SIGINT 3 s into a 1-s demo, about 30 s of work) is resumed only with its own
  // scene: a longer run.duration comes after it has finished.
  const std::string stopped = " --out " + (dir / "stopped").string() + store;
  const Outcome interrupted =
      run("run " + scene + " --set run.duration=1.0" + stopped + " & pid=$!; sleep 3; kill -INT $pid; wait $pid");
  REQUIRE(interrupted.code == 5);
  // It is stored as interrupted, with no regime: its partial series is not its result.
  CHECK_THAT(interrupted.output, Catch::Contains("with no regime"));
  std::string row;
  for (const std::string& line : lines_of_text(run("export" + store).output))
    if (line.rfind("3,", 0) == 0) row = line;
  CHECK_THAT(row, Catch::Contains(",interrupted,"));
  for (const char* regime : {"stable cavity", "dropout", "subsidence", "undecided"})
    CHECK_THAT(row, !Catch::Contains(regime));
  const Outcome other_duration = run("run " + scene + " --set run.duration=2.0 --resume" + stopped);
  CHECK(other_duration.code == 2);
  CHECK_THAT(other_duration.output, Catch::Contains("begun with another scene") && Catch::Contains("duration = 2"));

  // An ensemble asked for a longer duration continues its finished seeds.
  const std::string ensemble = "ensemble " + scene + " --seeds 1 --out " + (dir / "e").string() + store;
  REQUIRE(run(ensemble + " --set run.duration=0.01").code == 0);
  const Outcome extended = run(ensemble + " --set run.duration=0.02");
  CHECK(extended.code == 0);
  CHECK_THAT(extended.output, Catch::Contains("seed 1: run 5 -> ") && Catch::Contains("(continues run 4)"));
  CHECK(lines_of(dir / "e" / "seed_1" / "timeseries.csv").size() == series.size());
}

TEST_CASE("after a continuation that failed the folder is the finished run's again and can be continued",
          "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_failed_continuation_cli";
  fs::remove_all(dir);
  // 30 kPa ramped in over 0.02 s at c = 10 m/s: the cover holds to 0.004 s; the flood then goes unstable.
  const std::string scene = std::string(SUFFOSION_SOURCE_DIR) +
                            "/data/scenes/demo_sinkhole.toml --set fluid.inlet_pressure=30000 "
                            "--set lattice.max_compressibility=1 --set fluid.ramp_time=0.02";
  const std::string store = " --store " + (dir / "suffosion.sqlite").string();
  const std::string into = " --out " + (dir / "demo").string() + store;
  REQUIRE(run("run " + scene + " --set run.duration=0.004" + into).code == 0);
  const std::vector<std::string> first_series = lines_of(dir / "demo" / "timeseries.csv");

  const Outcome failed = run("run " + scene + " --set run.duration=0.05 --resume" + into);
  CHECK(failed.code == 4);
  CHECK_THAT(failed.output, Catch::Contains("run 2") && Catch::Contains("exceeded the hard limit"));
  CHECK(lines_of(dir / "demo" / "timeseries.csv") == first_series);
  CHECK_THAT(run("runs" + store).output, Catch::Contains("failed") && Catch::Contains("continues run 1"));
  // The failed continuation's own partial series, in failed_partial/, are read as a failed run's are.
  const Outcome partial = run("analyse 2" + store);
  CHECK(partial.code == 0);
  CHECK_THAT(partial.output, Catch::Contains("the failed continuation of run 1") && Catch::Contains("not stored"));
  CHECK(fs::exists(dir / "demo" / "failed_partial" / "analysis.md"));
  CHECK(lines_of(dir / "demo" / "timeseries.csv") == first_series);
  // The folder holds run 1 again: it is analysed, and continued (as run 3) to a duration short of the failure.
  CHECK(run("analyse 1" + store).code == 0);
  const Outcome shorter = run("run " + scene + " --set run.duration=0.008 --resume" + into);
  CHECK(shorter.code == 0);
  CHECK_THAT(shorter.output, Catch::Contains("run 3") && Catch::Contains("(continues run 1)"));
  CHECK(lines_of(dir / "demo" / "timeseries.csv").size() > first_series.size());
}

TEST_CASE("an ensemble whose continuation of a finished seed fails counts that seed's finished run and says so",
          "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_ensemble_failed_continuation";
  fs::remove_all(dir);
  // The flood of the test above: the cover holds to 0.004 s, then the run goes unstable before 0.05 s.
  const std::string args = "ensemble " + std::string(SUFFOSION_SOURCE_DIR) +
                           "/data/scenes/demo_sinkhole.toml --set fluid.inlet_pressure=30000 "
                           "--set lattice.max_compressibility=1 --set fluid.ramp_time=0.02 --seeds 1 --out " +
                           (dir / "e").string();
  REQUIRE(run(args + " --set run.duration=0.004").code == 0);
  auto text = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::vector<std::string> finished = lines_of(dir / "e" / "ensemble.csv");
  REQUIRE(finished.size() == 2);

  const Outcome longer = run(args + " --set run.duration=0.05");
  CHECK(longer.code == 0);  // nothing left out: the seed has a finished result
  CHECK_THAT(longer.output, Catch::Contains("the continuation failed; run 1 to 0.004 s counts") &&
                                !Catch::Contains("failed, left out"));
  const std::vector<std::string> counted = lines_of(dir / "e" / "ensemble.csv");
  REQUIRE(counted.size() == 2);
  CHECK(counted[1].substr(0, counted[1].rfind(',')) == finished[1].substr(0, finished[1].rfind(',')));
  CHECK_THAT(text(dir / "e" / "ensemble.md"),
             Catch::Contains("Counted from a shorter run") && Catch::Contains("to 0.004 s (run 1)") &&
                 Catch::Contains("exceeded the hard limit") && !Catch::Contains("Left out") &&
                 Catch::Contains("its partial series (not a result, not stored): ") &&
                 Catch::Contains("failed_partial/analysis.md") &&
                 !Catch::Contains("failed at 0 s"));  // the time it failed at, after the 0.004 s it went on from
  // Made again from the store: the same note, the same bytes.
  const Outcome rebuilt = run("report --sweep 1 --store " + (dir / "suffosion.sqlite").string() + " --out " +
                              (dir / "rebuilt").string());
  REQUIRE(rebuilt.code == 0);
  CHECK(same_files(dir / "rebuilt", dir / "e") == 2);
}

TEST_CASE("an ensemble's failed run is left out and its report quotes what the partial series read",
          "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_ensemble_failed_run";
  fs::remove_all(dir);
  // The flood of the tests above, asked for 0.05 s at once: the run goes unstable at about 0.02 s.
  const Outcome failed = run("ensemble " + std::string(SUFFOSION_SOURCE_DIR) +
                             "/data/scenes/demo_sinkhole.toml --set fluid.inlet_pressure=30000 "
                             "--set lattice.max_compressibility=1 --set fluid.ramp_time=0.02 --seeds 1 "
                             "--set run.duration=0.05 --out " +
                             (dir / "e").string());
  CHECK(failed.code == 4);
  CHECK_THAT(failed.output, Catch::Contains("failed, left out: seed 1") && Catch::Contains("exceeded the hard limit"));
  std::ifstream in(dir / "e" / "ensemble.md");
  std::stringstream md;
  md << in.rdbuf();
  CHECK_THAT(md.str(), Catch::Contains("Left out, the run failed") &&
                           Catch::Contains("its partial series (not a result, not stored): ") &&
                           Catch::Contains("seed_1/failed_partial/analysis.md"));
  CHECK(fs::exists(dir / "e" / "seed_1" / "failed_partial" / "analysis.md"));
  // Made again from the store: the ensemble's report, and the failed run's partial analysis.
  const std::string store = (dir / "suffosion.sqlite").string();
  REQUIRE(run("report --sweep 1 --store " + store + " --out " + (dir / "rebuilt").string()).code == 0);
  CHECK(same_files(dir / "rebuilt", dir / "e") == 2);
  REQUIRE(run("report 1 --store " + store + " --out " + (dir / "run1").string()).code == 0);
  CHECK(same_files(dir / "run1", dir / "e" / "seed_1") >= 4);
  CHECK(fs::exists(dir / "run1" / "failed_partial" / "analysis.md"));
}

TEST_CASE("suffosion verify sinkhole prints the resolution ladder, double and float agreeing at 10 nodes",
          "[regression][cli][sinkhole]") {
  const std::string out = (std::filesystem::temp_directory_path() / "suffosion_ladder.txt").string();
  const std::string cmd = std::string("cd ") + SUFFOSION_SOURCE_DIR + " && " + SUFFOSION_BINARY + " verify sinkhole > " + out + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(out);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(in, line))
    if (line.find("double") != std::string::npos || line.find("float") != std::string::npos) rows.push_back(line);
  REQUIRE(rows.size() == 4);
  // Every rung reports a regime, or says it failed and why (5 nodes per diameter leave gaps under one
  // node: that rung went unstable at 2 threads and not at 1); the 10-node rungs must run.
  for (std::size_t k = 0; k < rows.size(); ++k) {
    INFO(rows[k]);
    const bool regime_found = rows[k].find("dropout") != std::string::npos ||
                              rows[k].find("cavity") != std::string::npos ||
                              rows[k].find("subsidence") != std::string::npos ||
                              rows[k].find("undecided") != std::string::npos;
    const bool failed_with_reason = rows[k].find("failed") != std::string::npos && rows[k].find("(") != std::string::npos;
    CHECK((regime_found || (k < 2 && failed_with_reason)));
  }
  auto regime = [](const std::string& r) {
    std::istringstream s(r);
    std::string nodes, storage, word;
    s >> nodes >> storage >> word;
    return word;
  };
  CHECK(regime(rows[2]) == regime(rows[3]));  // 10 nodes: double and float
}

TEST_CASE("suffosion verify calibration prints its short table: traction and shear rows with their errors",
          "[regression][cli][calibration]") {
  const std::string out = (std::filesystem::temp_directory_path() / "suffosion_verify_calibration.txt").string();
  const std::string cmd = std::string(SUFFOSION_BINARY) + " verify calibration > " + out + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(out);
  std::string line;
  struct Row {
    std::string test;
    double c = 0, error = 0;
    int evaluations = 0;
  };
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    Row r;
    std::string size, cm, rate_a, rate_b, stresses, fit, grains, seeds, seed_sd, lab_mu, mu, mu_error;
    s >> r.test;
    if (r.test != "traction" && r.test != "shear") continue;
    // test, sample ("4x2 cm": two words), grains, seeds, rate (two words for traction: "40 pass"), normal
    // stresses ("-" for traction)
    s >> size >> cm >> grains >> seeds >> rate_a;
    if (r.test == "traction") s >> rate_b;
    s >> stresses >> fit >> r.c >> r.error >> seed_sd >> lab_mu >> mu >> mu_error >> r.evaluations;
    INFO(line);
    REQUIRE(!s.fail());
    rows.push_back(r);
  }
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].test == "traction");
  CHECK(rows[2].test == "shear");
  for (const Row& r : rows) {
    // The table is consistent: the error is that of C (printed to 5 digits; the error to 2 decimals).
    CHECK(r.error == Approx(100.0 * (r.c - 10.0) / 10.0).margin(0.011));
    CHECK(r.evaluations > 10);
  }
  // Traction on 90-grain samples: within the packings' spread (about 6 % per sample). Shear on 4 x 2 cm
  // samples (13 grains long, chaotic peaks) is the table's cheap, poor rung (-24 % here): it must still
  // land within a factor 1.5 of the answer, far inside the bounds [0.5, 200] N/m.
  CHECK(std::abs(rows[0].error) < 15.0);
  CHECK(std::abs(rows[1].error) < 15.0);
  CHECK(rows[2].c > 10.0 / 1.5);
  CHECK(rows[2].c < 10.0 * 1.5);
}

TEST_CASE("suffosion calibrate fits the virtual lab, reports and stores it, and a bad lab file exits 2",
          "[regression][cli][calibration]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_calibrate";
  fs::remove_all(dir);
  const std::string lab = std::string(SUFFOSION_SOURCE_DIR) + "/data/lab/virtual_lab_traction.csv";
  const Outcome r = run("calibrate " + lab + " --seeds 2 --out " + (dir / "cal").string());
  CHECK(r.code == 0);
  CHECK_THAT(r.output, Catch::Contains("C = ") && Catch::Contains("Coh = "));
  for (const char* f : {"calibration.md", "calibration.csv", "objective.png"}) CHECK(fs::exists(dir / "cal" / f));
  const Outcome list = run("runs --store " + (dir / "suffosion.sqlite").string());
  CHECK_THAT(list.output, Catch::Contains("calibration") && Catch::Contains("finished"));
  // Made again from the store alone, no test run again: the same five files, byte for byte.
  const Outcome rebuilt = run("report 1 --store " + (dir / "suffosion.sqlite").string() + " --out " + (dir / "rebuilt").string());
  REQUIRE(rebuilt.code == 0);
  CHECK(same_files(dir / "rebuilt", dir / "cal") == 5);
  // Its C carried into the paper's dropout scene, whose bonds bend and age otherwise: validate says both.
  const Outcome scene = run("validate " + std::string(SUFFOSION_SOURCE_DIR) +
                            "/data/scenes/paper_dropout.toml --set sample.calibration_run=1 --store " +
                            (dir / "suffosion.sqlite").string());
  INFO(scene.output);
  CHECK(scene.code == 0);
  CHECK_THAT(scene.output, Catch::Contains("bond strength C = "));
  const fs::path resolved = dir / "paper_calibrated";
  const Outcome begun = run("run " + std::string(SUFFOSION_SOURCE_DIR) +
                            "/data/scenes/paper_dropout.toml --set sample.calibration_run=1 --set run.duration=1e-6 "
                            "--set sample.height=0.02 --set sample.length=0.06 --set geometry.orifice=0.01 "
                            "--set output.png=false --set output.vtk=false --out " + resolved.string() +
                            " --store " + (dir / "suffosion.sqlite").string());
  INFO(begun.output);
  CHECK(begun.code == 0);
  const std::string text = text_of(resolved / "scene.resolved.toml");
  CHECK_THAT(text, Catch::Contains("calibration run 1: C = ") && Catch::Contains("fitted with a bending arm of 0.0015 m") &&
                       Catch::Contains("bond_strength = ") && !Catch::Contains("cohesion_number ="));
  // Calibrated again with the paper scene's bond law (bending at 0.4 mm, damage): the scene's runs use C
  // under the law it was fitted with, and nothing differs to say.
  const std::string paper = std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/paper_dropout.toml";
  const Outcome lawful = run("calibrate " + lab + " --seeds 2 --bond-law-of " + paper + " --out " + (dir / "cal_paper_law").string());
  INFO(lawful.output);
  REQUIRE(lawful.code == 0);
  const Outcome same_law = run("run " + paper + " --set sample.calibration_run=3 --set run.duration=1e-6 --set sample.height=0.02 "
                               "--set sample.length=0.06 --set geometry.orifice=0.01 --set output.png=false "
                               "--set output.vtk=false --out " + (dir / "paper_same_law").string() + " --store " +
                               (dir / "suffosion.sqlite").string());
  INFO(same_law.output);
  CHECK(same_law.code == 0);
  const std::string same_text = text_of(dir / "paper_same_law" / "scene.resolved.toml");
  CHECK_THAT(same_text, Catch::Contains("calibration run 3: C = ") && !Catch::Contains("fitted with"));
  // A lab test at the fitted C: the traction scene takes it from the store, as a sinkhole scene does.
  const Outcome lab_at_fit = run("run " + std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/traction_test.toml " +
                                 "--set sample.calibration_run=1 --out " + (dir / "traction_at_fit").string() +
                                 " --store " + (dir / "suffosion.sqlite").string());
  INFO(lab_at_fit.output);
  CHECK(lab_at_fit.code == 0);
  CHECK_THAT(text_of(dir / "traction_at_fit" / "scene.resolved.toml"), Catch::Contains("(calibration run 1)"));
  const fs::path bad = dir / "bad_lab.csv";
  std::ofstream(bad) << "test,sample_id,peak_stress_pa\ntraction,T1,twelve hundred\n";
  const Outcome refused = run("calibrate " + bad.string() + " --out " + (dir / "cal2").string());
  CHECK(refused.code == 2);
  CHECK_THAT(refused.output, Catch::Contains("bad_lab.csv:2") && Catch::Contains("peak_stress_pa"));
}

TEST_CASE("a calibration stopped by SIGINT exits 5 and is stored as interrupted with its evaluations",
          "[regression][cli][calibration]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_calibrate_interrupted";
  fs::remove_all(dir);
  const std::string store = (dir / "suffosion.sqlite").string();
  const Outcome r = run_shell("timeout --preserve-status -s INT 3 " + std::string(SUFFOSION_BINARY) + " calibrate " +
                              std::string(SUFFOSION_SOURCE_DIR) + "/data/lab/virtual_lab_shear.csv --tests shear --seeds 1 --out " +
                              (dir / "cal").string() + " --store " + store);
  INFO(r.output);
  CHECK(r.code == 5);
  CHECK_THAT(r.output, Catch::Contains("stopping after the evaluation that is running") &&
                           Catch::Contains("stored as interrupted"));
  const Outcome list = run("runs --store " + store);
  CHECK_THAT(list.output, Catch::Contains("interrupted") && Catch::Contains("stopped by a signal after") &&
                              !Catch::Contains("running"));
  CHECK_FALSE(fs::exists(dir / "cal" / "calibration.md"));  // no report of a fit that was not made
}

TEST_CASE("suffosion run runs a traction test scene, and a typo in a lab test scene exits 2 with the key",
          "[regression][cli][calibration]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_lab_scene";
  fs::remove_all(dir);
  const Outcome r = run("run " + std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/traction_test.toml --out " +
                        (dir / "traction").string());
  CHECK(r.code == 0);
  CHECK_THAT(r.output, Catch::Contains("sigma_t = ") && Catch::Contains("kappa = "));
  for (const char* f : {"summary.md", "curves.png", "traction_curve.csv", "scene.resolved.toml"})
    CHECK(fs::exists(dir / "traction" / f));
  const Outcome list = run("runs --store " + (dir / "suffosion.sqlite").string());
  CHECK_THAT(list.output, Catch::Contains("traction_test") && Catch::Contains("finished"));
  // validate reads a lab scene as a lab scene (it used to read it as a fluid scene and refuse it).
  for (const std::string kind : {"traction", "shear"}) {
    const Outcome checked = run("validate " + std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/" + kind + "_test.toml");
    CHECK(checked.code == 0);
    CHECK_THAT(checked.output, Catch::Contains(kind + " test " + kind + "_test") && Catch::Contains("scene ok"));
  }
  const fs::path bad = dir / "bad_shear.toml";
  std::ofstream(bad) << "[scene]\nkind = \"shear\"\n[shear]\nnormal_stress = [1000]\n";
  const Outcome refused = run("run " + bad.string() + " --out " + (dir / "bad").string());
  CHECK(refused.code == 2);
  CHECK_THAT(refused.output, Catch::Contains("shear.normal_stress"));
}

TEST_CASE("suffosion ensemble runs a scene on several packings, keeps finished seeds and refuses another scene's folder",
          "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_ensemble";
  fs::remove_all(dir);
  const std::string scene = std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_sinkhole.toml";
  const std::string args = "ensemble " + scene + " --set run.duration=0.01 --out " + (dir / "e").string();
  const Outcome first = run(args + " --seeds 2");
  REQUIRE(first.code == 0);
  CHECK_THAT(first.output,
             Catch::Contains("runs per regime:") && Catch::Contains("runs per line of the rule: no collapse 2"));
  auto rows = [&] { return lines_of(dir / "e" / "ensemble.csv"); };
  const std::vector<std::string> two = rows();
  REQUIRE(two.size() == 3);  // the header and seeds 1 and 2
  CHECK(two[1].rfind("1,", 0) == 0);
  CHECK(two[2].rfind("2,", 0) == 0);
  auto text = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string grains1 = text(dir / "e" / "seed_1" / "grains_000000.vtp");
  CHECK(!grains1.empty());
  CHECK(grains1 != text(dir / "e" / "seed_2" / "grains_000000.vtp"));  // two packings, not one twice
  CHECK(fs::exists(dir / "e" / "ensemble.md"));
  CHECK(fs::exists(dir / "e" / "seed_2" / "analysis.md"));
  CHECK_THAT(text(dir / "e" / "ensemble.md"), Catch::Contains("the same with the rule's numbers moved") &&
                                                  Catch::Contains(" of 12 |") &&
                                                  Catch::Contains("| runs per line of the rule | "));

  // Again with a third seed: the two finished runs are kept, not run again, and their rows are the same.
  const Outcome again = run(args + " --seeds 3");
  REQUIRE(again.code == 0);
  CHECK_THAT(again.output, Catch::Contains("seed 1: run 1") && Catch::Contains("finished before; kept") &&
                               Catch::Contains("seed 3: run 3 ->"));
  const std::vector<std::string> three = rows();
  REQUIRE(three.size() == 4);
  CHECK(three[1].substr(0, three[1].rfind(',')) == two[1].substr(0, two[1].rfind(',')));  // all but the wall time
  const Outcome list = run("runs --store " + (dir / "suffosion.sqlite").string());
  CHECK_THAT(list.output, Catch::Contains("3 runs") && Catch::Contains("the rule's line: "));

  // Another scene into the same folders is refused, and nothing there is overwritten.
  const Outcome other = run(args + " --seeds 1 --set sample.cohesion_number=20");
  CHECK(other.code == 2);
  CHECK_THAT(other.output, Catch::Contains("another scene") && Catch::Contains("--out"));
  CHECK(rows() == three);
}

TEST_CASE("a store made again from its export on a new machine keeps an ensemble's finished seeds", "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_import_ensemble";
  fs::remove_all(dir);
  const std::string scene = std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_sinkhole.toml";
  const std::string args = "ensemble " + scene + " --set run.duration=0.01 --seeds 2 --out " + (dir / "e").string();
  REQUIRE(run(args).code == 0);
  const std::vector<std::string> before = lines_of(dir / "e" / "ensemble.csv");
  const fs::path csv = fs::temp_directory_path() / "suffosion_test_import_ensemble.csv";
  REQUIRE(run("export --store " + (dir / "suffosion.sqlite").string() + " --out " + csv.string()).code == 0);
  fs::remove_all(dir);  // the machine and its folders are gone; the export lasted
  const std::string store = " --store " + (dir / "new.sqlite").string();
  fs::create_directories(dir);
  const Outcome imported = run("import " + csv.string() + store);
  REQUIRE(imported.code == 0);
  CHECK_THAT(imported.output, Catch::Contains("2 runs of " + csv.string() + " imported"));
  const Outcome again = run(args + store);
  REQUIRE(again.code == 0);
  CHECK_THAT(again.output, Catch::Contains("seed 1: run 1 (" + csv.string() + ", run 1) finished before") &&
                               Catch::Contains("seed 2: run 2 (" + csv.string() + ", run 2) finished before") &&
                               !Catch::Contains("run 3"));  // nothing run again
  CHECK(lines_of(dir / "e" / "ensemble.csv") == before);  // the same seeds, calls and wall times
  // Made again from the store: refused while every seed is imported, then with a third seed run here.
  const std::string report = "report --sweep 1 --out " + (dir / "r").string() + store;
  const Outcome refused = run(report);
  CHECK(refused.code == 2);
  CHECK_THAT(refused.output, Catch::Contains("every run of the point was imported"));
  REQUIRE(run("ensemble " + scene + " --set run.duration=0.01 --seeds 3 --out " + (dir / "e").string() + store).code == 0);
  REQUIRE(run(report).code == 0);
  const std::vector<std::string> rebuilt = lines_of(dir / "r" / "ensemble.csv");
  REQUIRE(rebuilt.size() == 4);
  CHECK(rebuilt[1] == before[1]);  // an imported seed's row, from the call its export carried
  const Outcome analysed = run("analyse 1" + store);
  CHECK(analysed.code == 2);
  CHECK_THAT(analysed.output, Catch::Contains("was imported from") && Catch::Contains("another store's"));
  CHECK(run("import " + csv.string() + store).output.find("0 runs of") != std::string::npos);  // twice: nothing added
}

TEST_CASE("suffosion map runs an ensemble per point and checks every point before the first run", "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_map";
  fs::remove_all(dir);
  const std::string scene = std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_sinkhole.toml";
  const std::string common = "map " + scene + " --seeds 1 --set run.duration=0.01 --out " + (dir / "m").string();

  // A value that is not a number, a misspelt key, the seed as an axis: refused before anything runs.
  const Outcome bad_value = run(common + " --vary fluid.inlet_pressure=300,3e2x");
  CHECK(bad_value.code == 2);
  CHECK_THAT(bad_value.output, Catch::Contains("\"3e2x\" is not a number"));
  const Outcome bad_key = run(common + " --vary fluid.inlet_presure=300");
  CHECK(bad_key.code == 2);
  CHECK_THAT(bad_key.output, Catch::Contains("inlet_presure"));
  const Outcome seed_axis = run(common + " --vary sample.seed=1,2");
  CHECK(seed_axis.code == 2);
  CHECK_THAT(seed_axis.output, Catch::Contains("--seeds"));
  const Outcome both = run(common + " --vary run.duration=0.01,0.02");  // also in --set
  CHECK(both.code == 2);
  CHECK_THAT(both.output, Catch::Contains("also given by --set run.duration=0.01"));
  CHECK_FALSE(fs::exists(dir / "m"));

  const std::string args = common + " --vary fluid.inlet_pressure=300,600";
  const Outcome first = run(args);
  REQUIRE(first.code == 0);
  CHECK_THAT(first.output, Catch::Contains("point 2 of 2: fluid.inlet_pressure=600"));
  auto rows = [&] { return lines_of(dir / "m" / "map.csv"); };
  const std::vector<std::string> written = rows();
  REQUIRE(written.size() == 3);                 // the header and the two points
  CHECK(written[1].rfind("300,1,0,", 0) == 0);  // one run, none failed
  CHECK(written[2].rfind("600,1,0,", 0) == 0);
  CHECK(fs::exists(dir / "m" / "fluid.inlet_pressure=600" / "seed_1" / "analysis.md"));
  CHECK(fs::exists(dir / "m" / "fluid.inlet_pressure=600" / "ensemble.md"));
  CHECK(fs::exists(dir / "m" / "map.png"));

  // Again: the finished runs are kept, and the map is the same.
  const Outcome again = run(args);
  REQUIRE(again.code == 0);
  std::size_t kept = 0;
  for (auto at = again.output.find("finished before; kept"); at != std::string::npos;
       at = again.output.find("finished before; kept", at + 1))
    ++kept;
  CHECK(kept == 2);  // both points' runs, none started again
  CHECK_THAT(again.output, !Catch::Contains("seed 1: run 3"));
  CHECK(rows() == written);
  // The store records the map as a sweep and every run with its point; `runs` shows it, seed and folder.
  const std::string store = (dir / "suffosion.sqlite").string();
  const Outcome list = run("runs --store " + store);
  CHECK_THAT(list.output, Catch::Contains("fluid.inlet_pressure=600") &&
                              Catch::Contains((dir / "m" / "fluid.inlet_pressure=300" / "seed_1").string()));
  const Outcome exported = run("export --store " + store);
  REQUIRE(exported.code == 0);
  CHECK_THAT(exported.output, Catch::Contains("scene.fluid.inlet_pressure") &&
                                  Catch::Contains(",fluid.inlet_pressure=300,"));

  // The map's reports and a run's analysis made again from the store alone, the run folders gone: the same
  // bytes (map.md, .csv, .png, each point's ensemble.md and .csv; analysis.md, .csv and its pictures).
  CHECK_THAT(list.output, Catch::Contains("suffosion report --sweep ID") && Catch::Contains("map      demo_sinkhole"));
  fs::rename(dir / "m", dir / "m_ran");
  const Outcome sweep = run("report --sweep 1 --store " + store + " --out " + (dir / "m").string());
  REQUIRE(sweep.code == 0);
  CHECK(same_files(dir / "m", dir / "m_ran") == 7);
  const Outcome one = run("report 2 --store " + store + " --out " + (dir / "run2").string());
  REQUIRE(one.code == 0);
  CHECK(same_files(dir / "run2", dir / "m_ran" / "fluid.inlet_pressure=600" / "seed_1") >= 4);
  const Outcome no_sweep = run("report --sweep 7 --store " + store);
  CHECK(no_sweep.code == 2);
  CHECK_THAT(no_sweep.output, Catch::Contains("no such ensemble or map"));
  // The atlas of the store's runs: the report of its export, made in memory with the same text and hash; the
  // figures equal, the Markdown but for the lines that name the source and the command.
  REQUIRE(run("run " + std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/traction_test.toml --out " +
              (dir / "traction").string() + " --store " + store).code == 0);  // run 3: kappa
  REQUIRE(run("export --store " + store + " --kappa-run 3 > " + (dir / "atlas.csv").string()).code == 0);
  const Outcome from_export = run("atlas --atlas " + (dir / "atlas.csv").string() + " --out " + (dir / "a1").string());
  const Outcome from_store = run("atlas --store " + store + " --kappa-run 3 --out " + (dir / "a2").string());
  REQUIRE(from_export.code == 0);
  REQUIRE(from_store.code == 0);
  CHECK(from_export.output.substr(from_export.output.find("atlas hash")) ==
        from_store.output.substr(from_store.output.find("atlas hash")));
  const std::vector<std::string> md1 = lines_of(dir / "a1" / "atlas.md"), md2 = lines_of(dir / "a2" / "atlas.md");
  REQUIRE(md1.size() == md2.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < md1.size(); ++k) differing += md1[k] != md2[k];
  CHECK(differing == 2);
  std::size_t figures = 0;
  for (const auto& entry : fs::directory_iterator(dir / "a1")) {
    if (entry.path().extension() != ".png") continue;
    std::ifstream a(entry.path(), std::ios::binary), b(dir / "a2" / entry.path().filename(), std::ios::binary);
    CHECK(std::string((std::istreambuf_iterator<char>(a)), {}) == std::string((std::istreambuf_iterator<char>(b)), {}));
    ++figures;
  }
  CHECK(figures == 6);  // the phase diagrams in the groups (two) and in P H, the onsets, lambda / H, the widths: one orifice
  // A run stored without its files (as versions before the store kept them did) says how to store them.
  REQUIRE(run_shell("sqlite3 " + store + " 'DELETE FROM run_files WHERE run_id = 1;'").code == 0);
  const Outcome bare = run("report 1 --store " + store);
  CHECK(bare.code != 0);
  CHECK_THAT(bare.output, Catch::Contains("stored without the files") && Catch::Contains("suffosion analyse 1"));
}

TEST_CASE("the demo is stored beside its folder, where runs and export look by default, and no store says where they are",
          "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_default_store";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string in_dir = "cd " + dir.string() + " && env -u SUFFOSION_STORE ";
  const Outcome none = run_shell(in_dir + SUFFOSION_BINARY + " runs");
  CHECK(none.code == 2);
  CHECK_THAT(none.output, Catch::Contains("no results store at out/suffosion.sqlite") && Catch::Contains("--store"));
  const Outcome demo = run_shell(in_dir + SUFFOSION_BINARY + " demo");
  REQUIRE(demo.code == 0);
  CHECK_THAT(demo.output, Catch::Contains("run 1 in out/suffosion.sqlite"));
  const auto pictures = suffosion::testing::png_widths(dir / "out/demo");
  CHECK(pictures.size() >= 6);
  for (const auto& [png, width] : pictures) {  // the speed frames, labelled and scaled up from 220 nodes
    INFO(png);
    CHECK(width >= 800);
  }
  const Outcome list = run_shell(in_dir + SUFFOSION_BINARY + " runs");
  CHECK(list.code == 0);
  CHECK_THAT(list.output, Catch::Contains("demo") && Catch::Contains("fluid") && Catch::Contains("finished") &&
                              Catch::Contains("1 runs in out/suffosion.sqlite"));
  const Outcome exported = run_shell(in_dir + SUFFOSION_BINARY + " export --out runs.csv");
  CHECK(exported.code == 0);
  const std::vector<std::string> csv = lines_of(dir / "runs.csv");
  REQUIRE(csv.size() == 2);
  CHECK_THAT(csv[0], Catch::Contains("scene.fluid.viscosity") && Catch::Contains("result.mflups"));
  // Elsewhere, with no store there: the message lists the stores it finds below.
  const Outcome elsewhere = run_shell("cd " + dir.string() + "/out && env -u SUFFOSION_STORE " + SUFFOSION_BINARY + " runs");
  CHECK(elsewhere.code == 2);
  CHECK_THAT(elsewhere.output, Catch::Contains("./suffosion.sqlite"));
}

TEST_CASE("suffosion run --force replaces a finished run, and no frame of the old one is left", "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_force";
  fs::remove_all(dir);
  const std::string scene = std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_sinkhole.toml --set run.duration=0.004";
  const std::string into = " --out " + (dir / "demo").string() + " --store " + (dir / "suffosion.sqlite").string();
  // Frames every 1 ms, then every 2 ms: the first run leaves frames 0-4, the replacing one writes 0-2.
  REQUIRE(run("run " + scene + " --set output.interval=0.001" + into).code == 0);
  REQUIRE(fs::exists(dir / "demo" / "grains_000004.vtp"));
  const Outcome refused = run("run " + scene + " --set output.interval=0.002" + into);
  CHECK(refused.code == 2);
  const Outcome replaced = run("run " + scene + " --set output.interval=0.002 --force" + into);
  CHECK(replaced.code == 0);
  CHECK_THAT(replaced.output, Catch::Contains("replacing run 1 (finished)") && Catch::Contains("run 2 in"));
  CHECK(fs::exists(dir / "demo" / "grains_000002.vtp"));
  CHECK_FALSE(fs::exists(dir / "demo" / "grains_000004.vtp"));
  CHECK_FALSE(fs::exists(dir / "demo" / "speed_000004.png"));
  CHECK_THAT(run("runs --store " + (dir / "suffosion.sqlite").string()).output, Catch::Contains("2 runs"));
}

TEST_CASE("suffosion atlas runs a spec's coarse grid, refines where the regime changes, and resumes with nothing run twice",
          "[regression][cli]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_atlas";
  fs::remove_all(dir);
  const std::string spec = std::string(SUFFOSION_SOURCE_DIR) + "/data/atlas/dry_demo.toml";
  const std::string store = (dir / "atlas.sqlite").string();
  const std::string args = "atlas " + spec + " --out " + (dir / "dry").string() + " --store " + store;
  const Outcome first = run(args);
  INFO(first.output);
  REQUIRE(first.code == 0);
  // Coh 0 runs out, Coh 40 holds: the midpoint 20 holds too, and the budget of 3 runs stops it with the
  // next midpoint (10) left out. (Coh 10 itself is no test: a cover that weak over an orifice of 3.3 grain
  // diameters drains or jams with the last bits of the arithmetic, as the sanitizer build showed.)
  CHECK_THAT(first.output, Catch::Contains("3 points in 1 refinement rounds, 3 of 3 runs of the budget; 1 midpoints left out"));
  const std::vector<std::string> rows = lines_of(dir / "dry" / "map.csv");
  REQUIRE(rows.size() == 4);
  CHECK(rows[1].rfind("0,1,0,", 0) == 0);
  CHECK(rows[2].rfind("40,1,0,", 0) == 0);
  CHECK(rows[3].rfind("20,1,0,", 0) == 0);
  const Outcome listed = run("runs --store " + store);
  CHECK_THAT(listed.output, Catch::Contains("atlas"));
  const auto atlas_sweeps = [&] {
    std::size_t n = 0;
    for (const auto& sw : suffosion::data::ResultsStore(store, suffosion::data::ResultsStore::ReadOnly{}).sweeps()) n += sw.kind == "atlas";
    return n;
  };
  const auto stored_runs = [&] { return suffosion::data::ResultsStore(store, suffosion::data::ResultsStore::ReadOnly{}).runs().size(); };
  CHECK(atlas_sweeps() == 2);  // one per round
  CHECK(stored_runs() == 3);
  // Run again: the same points, every run kept.
  const Outcome again = run(args);
  REQUIRE(again.code == 0);
  CHECK(stored_runs() == 3);
  CHECK(atlas_sweeps() == 2);
  CHECK(lines_of(dir / "dry" / "map.csv") == rows);
  // A spec whose budget cannot hold its coarse grid runs nothing.
  const fs::path tight = dir / "tight.toml";
  std::string text = text_of(spec);
  text.replace(text.find("budget = 3"), 10, "budget = 1");
  text.replace(text.find("../scenes/demo_sinkhole.toml"), 28, std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_sinkhole.toml");
  std::ofstream(tight) << text;
  const Outcome refused = run("atlas " + tight.string() + " --out " + (dir / "tight").string() + " --store " + store);
  CHECK(refused.code == 2);
  CHECK_THAT(refused.output, Catch::Contains("atlas.budget") && Catch::Contains("raise budget to 2"));
  CHECK_FALSE(fs::exists(dir / "tight"));
}

TEST_CASE("mpirun -np 3 suffosion atlas farms the seeds over two ranks: the points, regimes and trajectories of one process",
          "[regression][cli][mpi]") {
#ifndef SUFFOSION_WITH_MPI
  FAIL("this build has no MPI: install libopenmpi-dev and openmpi-bin (./setup.sh test does) and build again");
#else
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_atlas_mpi";
  fs::remove_all(dir);
  const std::string spec = std::string(SUFFOSION_SOURCE_DIR) + "/data/atlas/dry_demo.toml";
  const auto atlas = [&](const std::string& launcher, const std::string& name) {
    return run_shell(launcher + std::string(SUFFOSION_BINARY) + " atlas " + spec + " --out " + (dir / name).string() +
                     " --store " + (dir / (name + ".sqlite")).string());
  };
  const Outcome serial = atlas("", "serial");
  REQUIRE(serial.code == 0);
  const Outcome farmed = atlas("mpirun --allow-run-as-root --oversubscribe -np 3 ", "mpi");
  INFO(farmed.output);
  REQUIRE(farmed.code == 0);
  CHECK_THAT(farmed.output, Catch::Contains("2 MPI ranks simulating"));
  CHECK(lines_of(dir / "mpi" / "map.csv") == lines_of(dir / "serial" / "map.csv"));
  // Every run's series to the bit but for its wall-clock column.
  const auto without_wall = [](const fs::path& file) {
    std::vector<std::string> rows = lines_of(file);
    const std::string header = rows.empty() ? "" : rows[0];
    std::size_t column = 0;
    for (std::size_t at = 0, k = 0; at != std::string::npos; at = header.find(',', at + 1), ++k)
      if (header.compare(at == 0 ? 0 : at + 1, 7, "wall_s,") == 0) column = k;
    REQUIRE(column > 0);  // the series has its wall-clock column, and only it is left out
    for (std::string& row : rows) {
      std::stringstream cells(row);
      std::string cell, kept;
      for (std::size_t k = 0; std::getline(cells, cell, ','); ++k)
        if (k != column) kept += cell + ",";
      row = kept;
    }
    return rows;
  };
  std::size_t compared = 0;
  for (const char* point : {"sample.cohesion_number=0", "sample.cohesion_number=40", "sample.cohesion_number=20"}) {
    INFO(point);
    const fs::path series = fs::path(point) / "seed_1" / "timeseries.csv";
    REQUIRE(fs::exists(dir / "mpi" / series));
    CHECK(without_wall(dir / "mpi" / series) == without_wall(dir / "serial" / series));
    ++compared;
  }
  CHECK(compared == 3);
  // Rank 0 alone wrote the store: the three runs, finished; the workers' notes beside.
  const suffosion::data::ResultsStore store((dir / "mpi.sqlite").string(), suffosion::data::ResultsStore::ReadOnly{});
  CHECK(store.runs().size() == 3);
  for (const auto& r : store.runs()) CHECK(r.status == "finished");
  CHECK(fs::exists(dir / "mpi" / "rank_1.log"));
  CHECK(fs::exists(dir / "mpi" / "rank_2.log"));
  // Run again under mpirun: everything kept, nothing simulated.
  const Outcome again = atlas("mpirun --allow-run-as-root --oversubscribe -np 3 ", "mpi");
  REQUIRE(again.code == 0);
  CHECK(suffosion::data::ResultsStore((dir / "mpi.sqlite").string(), suffosion::data::ResultsStore::ReadOnly{}).runs().size() == 3);
#endif
}
