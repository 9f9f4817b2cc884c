// Scene reading: every bad input gets the key, the line and the fix.
#include <catch2/catch.hpp>

#include "solver/core/error.hpp"
#include "solver/scene/fluid_scene.hpp"

using suffosion::SceneError;
using namespace suffosion::scene;

namespace {
std::string with(const std::string& from, const std::string& to) {
  std::string text = demo_fluid_scene_text();
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}
}  // namespace

TEST_CASE("the embedded demo scene reads and resolves to itself", "[unit][scene]") {
  FluidScene s = read_fluid_scene(demo_fluid_scene_text(), "demo");
  CHECK(s.name == "demo_fluid");
  CHECK(s.units.nodes_per_diameter == 10);
  CHECK(s.boxes.size() == 2);
  CHECK(s.layers.size() == 1);
  CHECK(s.pressure_scale_si() == 200.0);
  // The resolved scene is a scene file too, and reading it gives the same resolved scene.
  FluidScene again = read_fluid_scene(s.resolved_toml(), "resolved");
  CHECK(again.resolved_toml() == s.resolved_toml());
}

TEST_CASE("a typo in a key is an error that names the key and suggests the right one", "[unit][scene]") {
  try {
    read_fluid_scene(with("viscosity = 4.0e-5", "viscosty = 4.0e-5"), "typo.toml");
    FAIL("typo accepted");
  } catch (const SceneError& e) {
    CHECK_THAT(e.where(), Catch::Contains("typo.toml") && Catch::Contains("fluid.viscosty"));
    CHECK_THAT(e.fix(), Catch::Contains("fluid.viscosity"));
  }
}

TEST_CASE("out-of-range, mistyped and malformed values are errors with the line", "[unit][scene]") {
  CHECK_THROWS_WITH(read_fluid_scene(with("viscosity = 4.0e-5", "viscosity = -4.0e-5"), "s.toml"),
                    Catch::Contains("fluid.viscosity") && Catch::Contains("out of range"));
  CHECK_THROWS_WITH(read_fluid_scene(with("nodes_per_diameter = 10", "nodes_per_diameter = \"ten\""), "s.toml"),
                    Catch::Contains("lattice.nodes_per_diameter") && Catch::Contains("expected a number"));
  CHECK_THROWS_WITH(read_fluid_scene(with("precision = \"double\"", "precision = \"quad\""), "s.toml"),
                    Catch::Contains("\"quad\" is not one of"));
  CHECK_THROWS_WITH(read_fluid_scene(with("[fluid]", "[fluid"), "s.toml"),
                    Catch::Contains("s.toml:") && Catch::Contains("not valid TOML"));
  CHECK_THROWS_WITH(read_fluid_scene(with("duration = 0.15", ""), "s.toml"),
                    Catch::Contains("run.duration") && Catch::Contains("missing"));
  CHECK_THROWS_WITH(read_fluid_scene(with("min = [0.0, 0.015]", "min = [0.03, 0.015]"), "s.toml"),
                    Catch::Contains("obstacle[0]") && Catch::Contains("max must exceed min"));
  CHECK_THROWS_AS(read_fluid_scene(with("type = \"wall\"", "type = \"walll\""), "s.toml"), SceneError);
  CHECK_THROWS_WITH(read_fluid_scene(with("[[0.03, 0.0157]", "[[0.07, 0.0157]"), "s.toml"),
                    Catch::Contains("probes[0]"));
}

TEST_CASE("a periodic side needs a periodic opposite side", "[unit][scene]") {
  // The scene reader refuses it with the side and the fix (validate says so before a run) ...
  CHECK_THROWS_WITH(read_fluid_scene(with("[boundary.west]\ntype = \"wall\"", "[boundary.west]\ntype = \"periodic\""), "s"),
                    Catch::Contains("boundary.west.type") && Catch::Contains("or neither"));
  // ... and the lattice itself, given such a configuration by other code.
  FluidScene s = read_fluid_scene(demo_fluid_scene_text(), "demo");
  std::string note;
  const auto u = resolve_units(s, note);
  suffosion::lbm::LatticeConfig c = lattice_config(s, u, 10, 10);
  c.sides[0].type = suffosion::lbm::SideType::periodic;
  CHECK_THROWS_WITH(suffosion::lbm::Lattice<double>(c), Catch::Contains("opposite side periodic"));
}

TEST_CASE("the disk layer is reproducible from its seed and reaches its area fraction", "[unit][scene]") {
  FluidScene s = read_fluid_scene(demo_fluid_scene_text(), "demo");
  std::string note;
  const auto u = resolve_units(s, note);
  const SceneGrid a = rasterise(s, u), b = rasterise(s, u);
  CHECK(a.solid == b.solid);
  REQUIRE(a.placed_disks.size() == b.placed_disks.size());
  double area = 0;
  for (const auto& d : a.placed_disks) area += M_PI * std::pow(d.radius_si / 0.8, 2);
  const auto& l = s.layers[0];
  const double fraction = area / ((l.max[0] - l.min[0]) * (l.max[1] - l.min[1]));
  CHECK(fraction >= 0.5);
  CHECK(fraction < 0.52);
}

TEST_CASE("non-finite pairs and nesting deeper than a scene needs are refused before anything is built",
          "[unit][scene]") {
  // NaN and infinity pass a range check that compares; they are refused where pairs are read.
  CHECK_THROWS_WITH(read_fluid_scene(with("[[0.03, 0.0157]", "[[nan, nan]"), "s.toml"),
                    Catch::Contains("probes") && Catch::Contains("not a pair of finite numbers"));
  CHECK_THROWS_WITH(read_fluid_scene(with("min = [0.0, 0.015]", "min = [-inf, 0.015]"), "s.toml"),
                    Catch::Contains("min") && Catch::Contains("not a pair of finite numbers"));
  // A dotted header 50 000 levels deep (the parser would recurse once per level) and deep inline arrays.
  std::string deep = demo_fluid_scene_text() + "\n[a";
  for (int k = 0; k < 50000; ++k) deep += ".a";
  deep += "]\n";
  CHECK_THROWS_WITH(read_fluid_scene(deep, "deep.toml"), Catch::Contains("deep.toml:") && Catch::Contains("levels deep"));
  CHECK_THROWS_WITH(read_fluid_scene(demo_fluid_scene_text() + "\nx = " + std::string(100000, '[') + "\n", "d.toml"),
                    Catch::Contains("levels deep"));
  // Dots and brackets inside strings and comments, and in numbers, do not count.
  CHECK_NOTHROW(read_fluid_scene(with("[fluid]", "# " + std::string(200, '.') + std::string(200, '[') + "\n[fluid]"),
                                 "ok.toml"));
}
