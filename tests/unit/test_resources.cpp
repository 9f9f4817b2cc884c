// What a run will take, estimated before it runs: memory, disk and time grow as they must with the
// resolution and the outputs, and a run too big for the machine is refused before anything is allocated.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "solver/core/error.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "solver/sim/resources.hpp"
#include "solver/sim/sinkhole_model.hpp"

using namespace suffosion;

namespace {
scene::SinkholeScene paper_dropout(const scene::Settings& settings = {}) {
  std::ifstream in(std::string(SUFFOSION_SOURCE_DIR) + "/data/scenes/paper_dropout.toml");
  std::stringstream text;
  text << in.rdbuf();
  return scene::read_sinkhole_scene(text.str(), "paper_dropout.toml", settings);
}
sim::RunResources estimate(scene::SinkholeScene s) {
  std::ostringstream quiet;
  const auto u = sim::check_sinkhole_scene(s, quiet);
  return sim::estimate_resources(s, u.get(), 2);
}
}  // namespace

TEST_CASE("Resources: the paper's dropout at 10 nodes, and how they scale", "[resources]") {
  const sim::RunResources ten = estimate(paper_dropout());
  CHECK(ten.nodes == 1333.0 * 833.0);
  CHECK(ten.grains == Approx(6245).epsilon(0.05));  // the packing the scene deposits
  // Measured on this machine kind: 315 MB resident, 18.9 MB a VTK frame of the fluid, 95 MB of final state.
  CHECK(ten.memory_bytes == Approx(315e6).epsilon(0.1));
  const sim::RunResources seven = estimate(paper_dropout({"lattice.nodes_per_diameter=7", "dem.substeps=3"}));
  CHECK(seven.nodes / ten.nodes == Approx(49.0 / 100.0).epsilon(0.01));  // nodes as the resolution squared
  const sim::RunResources quiet = estimate(paper_dropout({"output.vtk=false", "output.png=false"}));
  CHECK(quiet.frame_bytes == 0.0);
  CHECK(quiet.disk_bytes < 0.2 * ten.disk_bytes);
  CHECK(ten.wall_low_s < ten.wall_high_s);
}

TEST_CASE("Resources: a run that would not fit in memory is refused with the resolution that fits", "[resources]") {
  scene::SinkholeScene s = paper_dropout({"lattice.nodes_per_diameter=150", "dem.substeps=40"});
  std::ostringstream log;
  try {
    sim::check_sinkhole_scene(s, log);
    if (sim::machine_memory_bytes() < 1e12) FAIL("a 100 GB lattice passed");
  } catch (const SceneError& e) {
    CHECK(std::string(e.where()).find("lattice.nodes_per_diameter") != std::string::npos);
    CHECK(e.problem().find("of memory") != std::string::npos);
    CHECK(e.fix().find("nodes_per_diameter to") != std::string::npos);
  }
}

TEST_CASE("Resources: files that would not fit on the disk are refused, naming the outputs to drop", "[resources]") {
  sim::RunResources r;
  r.disk_bytes = 1e30, r.frame_bytes = 1e28, r.frames = 100;
  try {
    sim::check_disk(r, "/tmp");
    FAIL("accepted");
  } catch (const IoError& e) {
    CHECK(e.fix().find("output.vtk = false") != std::string::npos);
  }
  r.disk_bytes = 1.0;
  CHECK_NOTHROW(sim::check_disk(r, "/tmp/a/folder/not/made/yet"));
}
