// The sinkhole scene file: the paper's cases read, the bond strength from the cohesion number, bad values.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "scene/sinkhole_scene.hpp"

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
