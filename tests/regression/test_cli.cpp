// The program as a user meets it: subcommands, help, exit codes and the error text.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {
struct Outcome {
  int code;
  std::string output;
};

Outcome run(const std::string& args) {
  const std::string cmd = std::string(SUFFOSION_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string scene_path() { return std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/demo_fluid.toml"; }
}  // namespace

TEST_CASE("suffosion --help lists the subcommands, each with its own help", "[regression][cli]") {
  const Outcome help = run("--help");
  CHECK(help.code == 0);
  for (const char* sub : {"demo", "run", "units", "verify"}) CHECK_THAT(help.output, Catch::Contains(sub));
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
  std::ifstream in(scene_path());
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find("lattice_speed = 10.0"), 20, "latice_speed = 10.0");
  const fs::path bad = fs::temp_directory_path() / "suffosion_test_typo.toml";
  std::ofstream(bad) << s;
  const Outcome u = run("units " + bad.string());
  CHECK(u.code == 2);
  CHECK_THAT(u.output, Catch::Contains("suffosion_test_typo.toml:") && Catch::Contains("lattice.latice_speed") &&
                           Catch::Contains("did you mean lattice.lattice_speed?"));
}

TEST_CASE("a refused scene shows its numbers, then exits 2 with the speed that passes", "[regression][cli]") {
  std::ifstream in(scene_path());
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find("pressure = 200.0"), 16, "pressure = 34000.0");
  const fs::path bad = fs::temp_directory_path() / "suffosion_test_34kpa.toml";
  std::ofstream(bad) << s;
  const Outcome refused = run("units " + bad.string());
  CHECK(refused.code == 2);
  CHECK_THAT(refused.output, Catch::Contains("102 %") && Catch::Contains("at least 45.17 m/s"));
  const Outcome raised = run("units --raise-speed " + bad.string());
  CHECK(raised.code == 0);
  CHECK_THAT(raised.output, Catch::Contains("raised from 10 to 45.17"));
}
