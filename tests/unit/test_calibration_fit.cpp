// A calibration's fitted C carried into a sinkhole scene (sample.calibration_run), read from the store.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "data/study/calibration_fit.hpp"
#include "solver/core/error.hpp"

namespace fs = std::filesystem;
using namespace suffosion;

TEST_CASE("a sinkhole scene's calibration_run takes the calibration's fitted C, and its resolved scene reads alone",
          "[unit][study]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_calibration_fit";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/paper_dropout.toml");
  std::stringstream paper;
  paper << in.rdbuf();
  data::ResultsStore store((dir / "store.sqlite").string());
  // A calibration's row as `suffosion calibrate` leaves it (its lab scene's grain radius, C and its spread),
  // one on larger grains, and a run of another kind.
  const std::int64_t calibration =
      store.begin_run("lab", "calibration", "[sample]\nmean_radius = 0.0015\n", 1, "test", (dir / "cal").string());
  store.end_run(calibration, "finished", "", 1.0, {{"c_n_m", 2.5}, {"c_seed_sd_n_m", 0.25}, {"kappa", 0.3}});
  const std::int64_t coarse =
      store.begin_run("lab", "calibration", "[sample]\nmean_radius = 0.003\n", 1, "test", (dir / "coarse").string());
  store.end_run(coarse, "finished", "", 1.0, {{"c_n_m", 5.0}});
  const std::int64_t fluid = store.begin_run("demo", "fluid", "[domain]\nlength = 1.0\n", 0, "test", (dir / "f").string());
  store.end_run(fluid, "finished", "", 1.0, {});
  const auto scene_naming = [&](std::int64_t run) {
    return scene::read_sinkhole_scene(paper.str(), "paper_dropout.toml",
                                      {"sample.calibration_run=" + std::to_string(run)});
  };

  scene::SinkholeScene s = scene_naming(calibration);
  data::resolve_bond_strength(s, store);
  CHECK(s.bond_strength() == 2.5);
  CHECK(s.calibration_run == -1);
  const std::string resolved = s.resolved_toml();
  CHECK_THAT(resolved, Catch::Contains("calibration run " + std::to_string(calibration) + ": C = 2.5 N/m +- 0.25") &&
                           Catch::Contains("bond_strength = 2.5") && !Catch::Contains("calibration_run ="));
  const scene::SinkholeScene again = scene::read_sinkhole_scene(resolved, "scene.resolved.toml");
  CHECK(again.bond_strength() == 2.5);  // a resumed run reads its resolved scene without the store

  scene::SinkholeScene other = scene_naming(coarse);
  CHECK_THROWS_WITH(data::resolve_bond_strength(other, store),
                    Catch::Contains("sample.calibration_run") && Catch::Contains("r = 0.003 m") &&
                        Catch::Contains("sample.mean_radius"));
  scene::SinkholeScene wrong_kind = scene_naming(fluid);
  CHECK_THROWS_WITH(data::resolve_bond_strength(wrong_kind, store), Catch::Contains("not a finished calibration"));
  scene::SinkholeScene missing = scene_naming(99);
  CHECK_THROWS_WITH(data::resolve_bond_strength(missing, store), Catch::Contains("no run 99"));
  // a scene that gives Coh is left as it is
  scene::SinkholeScene plain = scene::read_sinkhole_scene(paper.str(), "paper_dropout.toml");
  const std::string before = plain.resolved_toml();
  data::resolve_bond_strength(plain, store);
  CHECK(plain.resolved_toml() == before);
  fs::remove_all(dir);
}
