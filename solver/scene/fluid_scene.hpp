#pragma once
// A fluid-only scene (kind = "fluid"): a rectangle of fluid with fixed solid obstacles and boundary sides,
// in SI units. It is the LBM part of the sinkhole scene; the coupled scene (grains) extends it.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/lbm/lattice.hpp"
#include "solver/scene/settings.hpp"
#include "solver/units/unit_system.hpp"

namespace suffosion::scene {

struct SideSpec {
  lbm::SideType type = lbm::SideType::wall;
  double pressure_si = 0.0;                 // Pa, excess over hydrostatic, on a pressure side
  std::array<double, 2> velocity_si{0, 0};  // m/s, of a wall side
};

struct BoxObstacle {  // solid rectangle [min, max] in metres
  std::array<double, 2> min{0, 0}, max{0, 0};
};

struct DiskObstacle {  // solid disk, hydraulic radius in metres
  std::array<double, 2> centre{0, 0};
  double radius_si = 0.0;
};

// Random non-overlapping disks of the grain size filling a box (random sequential addition), each drawn
// solid over hydraulic_ratio of its radius: a fixed stand-in for a granular layer.
struct DiskLayer {
  std::array<double, 2> min{0, 0}, max{0, 0};
  double area_fraction = 0.5;       // target area fraction of the full-size disks (RSA jams near 0.55)
  double hydraulic_ratio = 0.8;     // fluid sees disks of this fraction of the grain radius
  double radius_spread = 0.2;       // radii uniform in [(1 - s) r, (1 + s) r]
  std::uint64_t seed = 1;
};

struct FluidScene {
  std::string name = "fluid";
  std::string source;  // file name, or "embedded:<name>"
  double length_si = 0.0, height_si = 0.0;
  units::UnitInputs units;
  units::UnitLimits limits;
  bool raise_speed = false;
  double smagorinsky = 0.0;  // C_s of the subgrid viscosity (lbm::LatticeConfig); 0: none
  std::string precision = "double";  // "double" or "float" storage
  std::array<SideSpec, 4> sides;     // indexed by lbm::Side
  std::array<double, 2> acceleration_si{0, 0};  // m/s^2 body acceleration on the fluid (Guo force)
  std::vector<BoxObstacle> boxes;
  std::vector<DiskObstacle> disks;
  std::vector<DiskLayer> layers;
  double duration_si = 0.0;
  double output_interval_si = 0.0;  // 0: only the final state
  bool write_vtk = true;
  bool write_png = true;
  std::vector<std::array<double, 2>> probes;  // m

  double pressure_scale_si() const;  // the largest pressure difference between sides
  std::string resolved_toml() const;  // every value, defaults filled in
};

// Reads and checks a fluid scene; throws SceneError (key, problem, fix) on the first bad value.
FluidScene read_fluid_scene(const std::string& toml_text, const std::string& source_name, const Settings& settings = {});
FluidScene read_fluid_scene_file(const std::string& path);

// The demo scene compiled into the program (data/scenes/demo_fluid.toml).
const std::string& demo_fluid_scene_text();

// The unit system of the scene, checked; raises the lattice speed when the scene asks for it (`note`
// says what was chosen). Throws UnitsError otherwise.
units::UnitSystem resolve_units(FluidScene& scene, std::string& note);

// Lattice size and the solid mask (y-major, 1 = solid) of the scene at the unit system's dx.
struct SceneGrid {
  int nx = 0, ny = 0;
  double dx_si = 0.0;
  std::vector<std::uint8_t> solid;
  std::vector<DiskObstacle> placed_disks;  // disks from layers, as placed
};
SceneGrid rasterise(const FluidScene& scene, const units::UnitSystem& u);

lbm::LatticeConfig lattice_config(const FluidScene& scene, const units::UnitSystem& u, int nx, int ny);

}  // namespace suffosion::scene
