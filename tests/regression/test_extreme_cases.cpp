// Stiff and extreme cases: each runs stably or is refused before it starts, with the fix.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "solver/core/error.hpp"
#include "solver/lbm/lattice.hpp"
#include "solver/scene/fluid_scene.hpp"
#include "solver/sim/fluid_run.hpp"
#include "solver/units/unit_system.hpp"

using namespace suffosion;
namespace fs = std::filesystem;

namespace {
std::string demo_with(const std::string& from, const std::string& to) {
  std::string text = scene::demo_fluid_scene_text();
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}
}  // namespace

namespace {
// Taylor-Green vortex of amplitude u0 on 48^2 periodic nodes at tau = 0.5001; returns the amplitude after
// `steps` steps, or throws InstabilityError.
template <class T>
double taylor_green_near_half(double u0, int steps) {
  lbm::LatticeConfig c;
  c.nx = c.ny = 48;
  c.omega_plus = 1.0 / 0.5001;
  c.omega_minus = lbm::omega_minus_from_magic(c.omega_plus, 3.0 / 16.0);
  for (auto& s : c.sides) s.type = lbm::SideType::periodic;
  const double k = 2 * M_PI / 48;
  lbm::Lattice<T> lat(c);
  lat.initialise_with([&](int x, int y, double& rho, double& ux, double& uy) {
    rho = 1.0;
    ux = -u0 * std::cos(k * x) * std::sin(k * y);
    uy = u0 * std::sin(k * x) * std::cos(k * y);
  });
  for (int s = 0; s < steps; ++s) lat.step();
  return std::abs(lat.moments(12, 0).ux);
}
}  // namespace

TEST_CASE("tau = 0.5001 runs stably within the grid-Reynolds limit the unit system enforces",
          "[regression][extreme]") {
  // nu_lb = 3.3e-5: u0 = 0.002 is a grid Reynolds number u0 / nu_lb = 60, the limit. It must run
  // 20 000 steps without growing, in double and float.
  CHECK(taylor_green_near_half<double>(0.002, 20000) < 1.001 * 0.002);
  CHECK(taylor_green_near_half<float>(0.002, 20000) < 1.001 * 0.002);
  // At grid Reynolds number 900 the same flow blows up, which is why the unit system refuses it
  // (test_units: "tau = 0.5001 is warned ..."); the sweep stops it at the step it goes wrong.
  CHECK_THROWS_AS(taylor_green_near_half<double>(0.03, 20000), InstabilityError);
}

TEST_CASE("a scene at lattice velocity 0.3 is refused before it runs", "[regression][extreme]") {
  scene::FluidScene s =
      scene::read_fluid_scene(demo_with("velocity_scale = 0.2", "velocity_scale = 3.0"), "fast.toml");
  const fs::path out = fs::temp_directory_path() / "suffosion_test_fast";
  fs::remove_all(out);
  sim::FluidRunOptions opt;
  opt.out_dir = out.string();
  std::ostringstream log;
  CHECK_THROWS_WITH(sim::run_fluid_scene(s, opt, log),
                    Catch::Contains("fluid.velocity_scale") && Catch::Contains("raise lattice.lattice_speed to at least 30"));
  CHECK_FALSE(fs::exists(out / "summary.md"));
}

TEST_CASE("34 kPa at c = 10 m/s is refused, or run at the raised speed when the scene allows it",
          "[regression][extreme]") {
  const std::string text = demo_with("pressure = 200.0", "pressure = 34000.0");
  scene::FluidScene refused = scene::read_fluid_scene(text, "p34.toml");
  std::string note;
  CHECK_THROWS_WITH(scene::resolve_units(refused, note),
                    Catch::Contains("compressibility") && Catch::Contains("45.17"));
  scene::FluidScene raised = scene::read_fluid_scene(
      demo_with("precision = \"double\"", "precision = \"double\"\nraise_speed = true"), "p34.toml");
  raised.sides[3].pressure_si = 34000.0;  // edited after reading: the unit check must see it
  const units::UnitSystem u = scene::resolve_units(raised, note);
  CHECK(u.inputs().lattice_speed_si == Approx(std::sqrt(3 * 34000.0 / (1000 * 0.05))).epsilon(1e-6));
  CHECK_THAT(note, Catch::Contains("x the steps"));
}

TEST_CASE("a run that goes unstable leaves FAILED.txt and no result that looks valid", "[regression][extreme]") {
  // A huge body force at tau close to 1/2: the fluid accelerates past the hard velocity limit.
  scene::FluidScene s = scene::read_fluid_scene(
      demo_with("velocity_scale = 0.2", "velocity_scale = 0.2\nacceleration = [0.0, -2000.0]"), "blowup.toml");
  s.duration_si = 0.03;
  s.output_interval_si = 0.003;
  const fs::path out = fs::temp_directory_path() / "suffosion_test_blowup";
  fs::remove_all(out);
  sim::FluidRunOptions opt;
  opt.out_dir = out.string();
  std::ostringstream log;
  const sim::FluidRunResult r = sim::run_fluid_scene(s, opt, log);
  CHECK(r.status == "failed");
  CHECK_THAT(r.message, Catch::Contains("step") && Catch::Contains("lattice node"));
  // The velocity excess names the scene's lattice speed that would hold the speed reached.
  CHECK_THAT(r.message, Catch::Contains("for this scene") && Catch::Contains("set lattice.lattice_speed = "));
  CHECK(fs::exists(out / "FAILED.txt"));
  CHECK_FALSE(fs::exists(out / "summary.md"));
  CHECK_FALSE(fs::exists(out / "fluid.pvd"));
  bool frame_left = false;
  for (const auto& e : fs::directory_iterator(out)) frame_left |= e.path().extension() == ".vti";
  CHECK_FALSE(frame_left);
  CHECK(fs::exists(out / "failed_partial"));
}
