// The sinkhole scene file: the paper's cases read, the bond strength from the cohesion number, bad values.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "solver/core/error.hpp"
#include "solver/scene/sinkhole_scene.hpp"

using namespace suffosion::scene;

namespace {
std::string file(const std::string& name) {
  std::ifstream in(std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("the paper's three scenes read, with C from the cohesion number", "[unit][scene]") {
  for (const char* name : {"paper_cavity.toml", "paper_dropout.toml", "paper_subsidence.toml", "demo_sinkhole.toml"}) {
    const std::string text = file(name);
    CHECK(scene_kind(text, name) == "sinkhole");
    const SinkholeScene s = read_sinkhole_scene(text, name);
    // Coh = C / ((rho_s - rho_f) g pi r^2): Coh 95 gives C = 9.88 N/m for r = 1.5 mm (physics.md: ~10 N)
    CHECK(s.bond_strength() == Approx(s.cohesion_number * 1500 * 9.81 * M_PI * 1.5e-3 * 1.5e-3));
    // The resolved scene is a scene file too.
    CHECK(read_sinkhole_scene(s.resolved_toml(), "resolved").resolved_toml() == s.resolved_toml());
  }
  const SinkholeScene d = read_sinkhole_scene(file("paper_dropout.toml"), "d");
  CHECK(d.inlet_pressure == 1000.0);
  CHECK(d.bond_strength() == Approx(9.88).epsilon(1e-3));
  CHECK(d.total_height() == Approx(0.25));
  CHECK(read_sinkhole_scene(file("paper_subsidence.toml"), "s").raise_speed);
  CHECK(scene_kind(file("demo_fluid.toml"), "f") == "fluid");
}

TEST_CASE("a bad sinkhole scene is refused with its key", "[unit][scene]") {
  std::string text = file("demo_sinkhole.toml");
  std::string typo = text;
  typo.replace(typo.find("orifice = 0.01"), 14, "orifise = 0.01");
  CHECK_THROWS_WITH(read_sinkhole_scene(typo, "t.toml"), Catch::Contains("geometry.orifise") &&
                                                              Catch::Contains("did you mean geometry.orifice"));
  std::string wide = text;
  wide.replace(wide.find("orifice = 0.01"), 14, "orifice = 0.07");
  CHECK_THROWS_WITH(read_sinkhole_scene(wide, "w.toml"), Catch::Contains("geometry.orifice"));
  std::string floating = text;
  floating.replace(floating.find("density = 1000.0"), 16, "density = 3000.0");
  CHECK_THROWS_WITH(read_sinkhole_scene(floating, "f.toml"), Catch::Contains("float"));
  // A key of another table, put in the wrong one (here by --set; the [dem] table is read after [sample]):
  // the error says where it belongs.
  CHECK_THROWS_WITH(read_sinkhole_scene(text, "m.toml", {"sample.moment_arm=0.35e-3"}),
                    Catch::Contains("--set sample.moment_arm") && Catch::Contains("unknown key") &&
                        Catch::Contains("it is a key of the [dem] table: write dem.moment_arm"));
  // A typo after an unknown key of an earlier table: the first one is reported.
  CHECK_THROWS_WITH(read_sinkhole_scene(typo, "t.toml", {"run.durration=1"}), Catch::Contains("geometry.orifise"));
}

TEST_CASE("every problem of a sinkhole scene is reported at once, the first one first", "[unit][scene]") {
  const std::string text = file("demo_sinkhole.toml");
  try {
    read_sinkhole_scene(text, "d.toml",
                        {"sample.height=-1", "fluid.viscosity=\"thick\"", "lattice.precision=\"half\"", "dem.sub_steps=3"});
    FAIL("accepted");
  } catch (const suffosion::SceneError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(e.where() == "--set sample.height");  // the first in the order of the keys
    CHECK_THAT(m, Catch::Contains("and 3 more:"));
    CHECK_THAT(m, Catch::Contains("fluid.viscosity: expected a number"));
    CHECK_THAT(m, Catch::Contains("\"half\" is not one of \"double\", \"float\""));
    CHECK_THAT(m, Catch::Contains("dem.sub_steps") && Catch::Contains("did you mean dem.substeps"));
  }
}

TEST_CASE("the key list's defaults are the scene type's own, and the reference in docs/user/scenes.md is the list's",
          "[unit][scene]") {
  // A scene giving only the one required key resolves to the default scene of the type.
  SinkholeScene defaults;
  defaults.duration = 0.1;
  const SinkholeScene read = read_sinkhole_scene("[run]\nduration = 0.1\n", "minimal.toml");
  CHECK(read.resolved_toml() == defaults.resolved_toml());
  // The reference is generated from the list (suffosion keys sinkhole) and pasted into the user's page.
  const std::string reference = sinkhole_key_reference();
  CHECK_THAT(reference, Catch::Contains("| `sample.cohesion_number` | – | 95 (without C) | [0, 1e+09] |"));
  CHECK_THAT(reference, Catch::Contains("| `run.duration` | s | required |"));
  std::ifstream in(std::string(SUFFOSION_SOURCE_DIR) + "/docs/user/scenes.md");
  std::stringstream page;
  page << in.rdbuf();
  CHECK_THAT(page.str(), Catch::Contains(reference));
}

TEST_CASE("a sinkhole scene takes its bond strength as Coh, as C, or from a calibration, one way at a time",
          "[unit][scene]") {
  const std::string paper = file("paper_dropout.toml");  // gives cohesion_number = 95
  const SinkholeScene coh = read_sinkhole_scene(paper, "paper_dropout.toml");
  // C given: Coh follows from it with the scene's densities and gravity, and the resolved scene keeps C.
  const SinkholeScene c = read_sinkhole_scene(paper, "paper_dropout.toml", {"sample.bond_strength = 0.5"});
  CHECK(c.bond_strength() == 0.5);
  CHECK(c.cohesion() == Approx(95.0 * 0.5 / coh.bond_strength()).epsilon(1e-12));
  CHECK(c.bonded());
  const std::string resolved = c.resolved_toml();
  CHECK_THAT(resolved, Catch::Contains("bond_strength = 0.5") && !Catch::Contains("cohesion_number"));
  CHECK(read_sinkhole_scene(resolved, "resolved").resolved_toml() == resolved);
  // A scene giving Coh resolves as before: no bond_strength key is written.
  CHECK_THAT(coh.resolved_toml(), Catch::Contains("cohesion_number = 95") && !Catch::Contains("bond_strength ="));
  // Two ways in the file, or two settings, are refused with the key.
  std::string twice = paper;
  twice.replace(twice.find("cohesion_number"), 0, "bond_strength = 0.5\n");
  CHECK_THROWS_WITH(read_sinkhole_scene(twice, "twice.toml"),
                    Catch::Contains("sample.bond_strength") && Catch::Contains("given twice"));
  CHECK_THROWS_WITH(read_sinkhole_scene(paper, "p.toml", {"sample.bond_strength=0.5", "sample.calibration_run=3"}),
                    Catch::Contains("given twice"));
  // A calibration named but not yet read from the store: no C, and the guard says what to do.
  const SinkholeScene cal = read_sinkhole_scene(paper, "p.toml", {"sample.calibration_run=3"});
  CHECK(cal.calibration_run == 3);
  CHECK_THROWS_WITH(cal.bond_strength(), Catch::Contains("calibration run 3") && Catch::Contains("suffosion run"));
  CHECK_THAT(cal.resolved_toml(), Catch::Contains("calibration_run = 3") && Catch::Contains("not yet read"));
  // Coh = 0 without bonds, as before; C = 0 the same.
  CHECK_FALSE(read_sinkhole_scene(paper, "p.toml", {"sample.bond_strength=0"}).bonded());
}
