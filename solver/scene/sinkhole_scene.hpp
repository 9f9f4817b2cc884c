#pragma once
// The sinkhole scene (kind = "sinkhole", physics.md sections 1-2): a bonded sample of height H and length L
// on a bottom wall with an orifice of width `orifice` above a conduit, water above it held at
// inlet_pressure, the conduit's bottom at outlet_pressure. SI units. Grains that reach the conduit's
// bottom are removed and counted as eroded.
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "solver/dem/contact_law.hpp"
#include "solver/scene/settings.hpp"
#include "solver/units/unit_system.hpp"

namespace suffosion::scene {

struct SinkholeScene {
  std::string name = "sinkhole", source;
  // physics the scene needs ([physics]): what it does not need is neither allocated nor computed
  bool fluid = true;   // false: dry, no lattice
  bool bonds = true;   // false (or Coh = 0): cohesionless, no bonds
  // sample
  double length = 0.40, height = 0.135, mean_radius = 1.5e-3, radius_spread = 0.2;
  double solid_density = 2500.0;
  std::uint64_t seed = 1;
  // The bonds' strength C, given one of three ways (at most one; none: Coh = 95): the cohesion number
  // Coh = C / ((rho_s - rho_f) g pi r^2), C itself (N/m), or a calibration of the store, whose fitted C the
  // study layer puts into given_bond_strength before the run (data::resolve_bond_strength).
  double cohesion_number = 95.0;      // NaN when C is given
  double given_bond_strength = NAN;   // N/m; NaN when Coh is given
  std::int64_t calibration_run = -1;  // -1: none
  std::string bond_strength_source;   // where a given C came from (a calibration), for the resolved scene
  // s, DEM step of the dry deposition that makes the sample. Its own step, not the run's: the packing
  // depends on the step it was deposited with, and a resolution ladder or a raised lattice speed must
  // compare runs on one packing. 1.5e-5 s is the run's DEM step at the paper's c = 10 m/s, 10 nodes per
  // 3 mm grain and 2 sub-steps, though not to the bit (that was dx / c / 2 in floating point, one bit
  // more), and the deposition is chaotic: another packing. The paper scenes pin the old bits.
  double deposition_step = 1.5e-5;
  // geometry
  double orifice = 0.045, conduit_height = 0.06, wall_thickness = 0.003, water_height = 0.052;
  // fluid
  double inlet_pressure = 1000.0, outlet_pressure = 0.0;  // Pa, excess over hydrostatic
  double ramp_time = 0.02;  // s over which the inlet pressure rises to its value
  // lattice and fluid properties (units.*), and their limits; the velocity scale of a sinkhole scene is checked
  units::UnitInputs units{.velocity_scale_si = 0.5};
  units::UnitLimits limits;
  bool raise_speed = false;
  double smagorinsky = 0.0;  // C_s of the subgrid viscosity (lbm::LatticeConfig); 0: none
  std::string precision = "double";  // lattice storage: "double" or "float"
  bool interpolated_bounce_back = false;  // Bouzidi on the links into grains (lbm::LatticeConfig)
  // grains
  double normal_stiffness = 4e6, stiffness_ratio = 0.25, restitution = 0.3, friction = 0.5;
  double moment_arm = 0.0;  // 0: the mean radius
  double damage_rate = 0.0, damage_threshold = 0.5, damage_exponent = 2.0;
  double hydraulic_ratio = 0.8;
  double force_relaxation = 1.0;  // weight of each new fluid load (1: none); see coupling::CouplingConfig
  bool fill_dead_ends = true;     // dead-end fluid nodes beside a grain join it; see coupling::CouplingConfig
  bool average_wall_velocity = true;  // the bounce-back sees the grain's mean velocity over the last step
  int dem_substeps = 2;
  double dem_time_step = 1.5e-5;  // s, DEM step of a dry scene (a wet one takes the LBM step / substeps)
  // run and outputs
  double duration = 0.1, output_interval = 0.01;  // s; pictures and VTK frames at output_interval
  double series_interval = 0.005;  // s: time series and profiles (0: at output_interval)
  double checkpoint_interval = 0.5;  // s between checkpoints (0: only when interrupted)
  // A finished run keeps its state at the end (checkpoint.bin), so that it can be continued with a longer
  // duration (sim::SinkholeRunOptions::resume); false: a finished run removes it (an interrupted run always
  // keeps its checkpoint).
  bool keep_final_state = true;
  bool write_vtk = true, write_png = true;

  double bond_strength() const;  // C, given or from Coh: C = Coh (rho_s - rho_f) g pi r^2 (N/m)
  double cohesion() const;       // Coh, given or from C
  bool bonded() const { return bonds && bond_strength() > 0.0; }
  double total_height() const { return conduit_height + wall_thickness + height + water_height; }
  std::string resolved_toml() const;
};

// Reads and checks a sinkhole scene; one SceneError naming every bad or unknown key (the first one's key,
// line and fix, then the others).
SinkholeScene read_sinkhole_scene(const std::string& toml_text, const std::string& source_name,
                                  const Settings& settings = {});

// The sinkhole keys as a Markdown table (key, unit, default, range, meaning), from the one list the reader
// and the resolved scene use: the reference in docs/user/scenes.md.
std::string sinkhole_key_reference();
// The unit of every numeric sinkhole key (KeyDescriber::units), for the store's run_params.
std::map<std::string, std::string> sinkhole_key_units();

// "fluid", "sinkhole", or a lab test of the calibration, "traction" or "shear" (calibration/lab_test_scene.hpp):
// the [scene] kind of a scene text (default "fluid").
std::string scene_kind(const std::string& toml_text, const std::string& source_name, const Settings& settings = {});

}  // namespace suffosion::scene
