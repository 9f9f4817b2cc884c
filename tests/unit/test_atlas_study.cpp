// The atlas's spec and its refinement: midpoints between neighbours whose regimes differ, within the budget.
#include <catch2/catch.hpp>

#include "data/study/atlas_study.hpp"
#include "solver/core/error.hpp"

using namespace suffosion;
using data::AtlasAxis;

namespace {
constexpr int stable = 0, dropout = 1, subsidence = 2, undecided = 3, no_runs = -1;

std::string spec_with(const std::string& atlas, const std::string& axes) {
  return "schema = \"suffosion.atlas/1\"\n[atlas]\nscene = \"s.toml\"\n" + atlas + "\n" + axes;
}
const std::string one_axis = "[[axis]]\nkey = \"fluid.inlet_pressure\"\nvalues = [250, 1000, 4000]\n";
}  // namespace

TEST_CASE("an atlas refines between neighbours whose regimes differ, geometric or arithmetic, to 3 digits",
          "[unit][study]") {
  const AtlasAxis pressure{"fluid.inlet_pressure", {250, 1000, 4000}, true};
  // along one log axis: between 1000 and 4000 only, at their geometric mean
  CHECK(data::atlas_midpoints({pressure}, {{250}, {1000}, {4000}}, {stable, stable, subsidence}, 0.1) ==
        std::vector<std::vector<double>>{{2000}});
  // rounded to 3 significant digits: sqrt(10 x 30) = 17.32...
  const AtlasAxis coh{"sample.cohesion_number", {10, 30}, true};
  CHECK(data::atlas_midpoints({coh}, {{10}, {30}}, {subsidence, stable}, 0.1) == std::vector<std::vector<double>>{{17.3}});
  // arithmetic, and an undecided point is an outcome of its own; a point without runs is not split around
  const AtlasAxis linear{"sample.cohesion_number", {0, 40, 80}, false};
  CHECK(data::atlas_midpoints({linear}, {{0}, {40}, {80}}, {subsidence, undecided, no_runs}, 0.1) ==
        std::vector<std::vector<double>>{{20}});
  // an interval already as fine as min_step is left
  CHECK(data::atlas_midpoints({pressure}, {{1000}, {1050}}, {stable, dropout}, 0.1).empty());
  // two axes: each line along each axis, the other coordinate kept; the points present are not added again
  const std::vector<std::vector<double>> grid = {{10, 250}, {10, 4000}, {30, 250}, {30, 4000}};
  const auto mids = data::atlas_midpoints({coh, pressure}, grid, {subsidence, subsidence, stable, subsidence}, 0.1);
  CHECK(mids == std::vector<std::vector<double>>{{17.3, 250}, {30, 1000}});
  CHECK(data::atlas_midpoints({coh, pressure}, grid, {stable, stable, stable, stable}, 0.1).empty());
}

TEST_CASE("an atlas spec is read with every problem named, and a budget below the coarse grid is refused",
          "[unit][study]") {
  const data::AtlasSpec s = data::read_atlas_spec(spec_with("budget = 12\nseeds = 2\nset = [\"run.duration=1\"]", one_axis), "a.toml");
  CHECK(s.budget == 12);
  CHECK(s.seeds == 2);
  CHECK(s.axes.size() == 1);
  CHECK(s.axes[0].log);
  CHECK(s.settings == scene::Settings{"run.duration=1"});
  CHECK_THROWS_WITH(data::read_atlas_spec(spec_with("budget = 5\nseeds = 2", one_axis), "a.toml"),
                    Catch::Contains("atlas.budget") && Catch::Contains("coarse grid's 6") && Catch::Contains("raise budget to 6"));
  CHECK_THROWS_WITH(data::read_atlas_spec(spec_with("seeds = 2", one_axis), "a.toml"), Catch::Contains("no run budget"));
  CHECK_THROWS_WITH(data::read_atlas_spec(spec_with("budget = 10", ""), "a.toml"), Catch::Contains("one or two axes"));
  CHECK_THROWS_WITH(
      data::read_atlas_spec(spec_with("budget = 10", "[[axis]]\nkey = \"fluid.inlet_pressure\"\nvalues = [1000, 250]\n"), "a.toml"),
      Catch::Contains("do not increase"));
  CHECK_THROWS_WITH(
      data::read_atlas_spec(spec_with("budget = 10", "[[axis]]\nkey = \"sample.cohesion_number\"\nvalues = [0, 40]\n"), "a.toml"),
      Catch::Contains("log axis needs positive values"));
  CHECK_THROWS_WITH(data::read_atlas_spec(spec_with("budget = 10\nbudjet = 3", one_axis), "a.toml"),
                    Catch::Contains("budjet"));
  CHECK_THROWS_WITH(data::read_atlas_spec(spec_with("budget = 10\nset = [\"fluid.inlet_pressure=3\"]", one_axis), "a.toml"),
                    Catch::Contains("both an axis and set"));
  CHECK_THROWS_WITH(data::read_atlas_spec(spec_with("budget = 0", one_axis), "a.toml"), Catch::Contains("atlas.budget"));
}
