// libFuzzer target: a scene file of any kind, read as the run reads it and checked as the run checks it
// (sim::check_sinkhole_scene: the lattice units, the DEM step, the resources) before anything is allocated.
#include <sstream>
#include <string>

#include "calibration/lab_test_scene.hpp"
#include "fuzz/fuzz_support.hpp"
#include "solver/scene/fluid_scene.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "solver/scene/toml_reader.hpp"
#include "solver/sim/sinkhole_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, unsigned long size) {
  using namespace suffosion;
  const std::string text(reinterpret_cast<const char*>(data), size);
  return fuzzing::read_or_refuse([&] {
    const std::string kind = scene::scene_kind(text, "fuzzed.toml", {});
    std::ostringstream quiet;
    if (kind == "sinkhole") {
      scene::SinkholeScene s = scene::read_sinkhole_scene(text, "fuzzed.toml");  // the checks fill in a raised speed
      sim::check_sinkhole_scene(s, quiet);
    } else if (kind == "traction" || kind == "shear") {
      calibration::read_lab_test_scene(text, "fuzzed.toml", {});
    } else {
      scene::read_fluid_scene(text, "fuzzed.toml");
    }
  });
}
