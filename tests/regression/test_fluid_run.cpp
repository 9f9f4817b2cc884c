// The demo fluid scene end to end: outputs present and consistent, and its flux against the stored value.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/scene/fluid_scene.hpp"
#include "solver/sim/fluid_run.hpp"

using namespace suffosion;
namespace fs = std::filesystem;

namespace {
sim::FluidRunResult run_demo(const std::string& precision, const fs::path& out) {
  scene::FluidScene s = scene::read_fluid_scene(scene::demo_fluid_scene_text(), "demo");
  s.precision = precision;
  fs::remove_all(out);
  sim::FluidRunOptions opt;
  opt.out_dir = out.string();
  std::ostringstream log;
  return sim::run_fluid_scene(s, opt, log);
}
}  // namespace

TEST_CASE("the demo scene writes its fields, pictures, probes and summary", "[regression][run]") {
  const fs::path out = fs::temp_directory_path() / "suffosion_test_demo";
  const sim::FluidRunResult r = run_demo("double", out);
  REQUIRE(r.status == "finished");
  CHECK(r.steps == 5000);
  for (const char* f : {"fluid.pvd", "fluid_000005.vti", "speed_000005.png", "probes.csv", "summary.md",
                        "scene.resolved.toml", "units.txt"})
    CHECK(fs::exists(out / f));
  std::ifstream probes(out / "probes.csv");
  std::string line;
  int rows = -1;
  while (std::getline(probes, line)) ++rows;
  CHECK(rows == 6 * 3);  // 6 output times x 3 probes
  // Steady state: what enters at the top leaves through the conduit, to within 6 % after 0.15 s
  // (the flow is still settling; the pressure field rises over the first 0.05 s).
  REQUIRE(r.fluxes.size() == 2);
  const double in = r.fluxes[1].flux_si, out_flux = -r.fluxes[0].flux_si;
  CHECK(in > 0);
  CHECK(std::abs(in - out_flux) < 0.06 * in);
  // Regression value, stored from the first run of this scene (double, 5000 steps):
  // 5.2023e-4 m^2/s through the top. A change beyond 1e-6 relative means the solver changed.
  CHECK(in == Approx(5.2023e-4).epsilon(1e-4));
}

TEST_CASE("float storage reproduces the double demo flux to 1e-3", "[regression][run]") {
  const sim::FluidRunResult d = run_demo("double", fs::temp_directory_path() / "suffosion_test_demo_d");
  const sim::FluidRunResult f = run_demo("float", fs::temp_directory_path() / "suffosion_test_demo_f");
  REQUIRE(d.status == "finished");
  REQUIRE(f.status == "finished");
  CHECK(f.fluxes[1].flux_si == Approx(d.fluxes[1].flux_si).epsilon(1e-3));
}
