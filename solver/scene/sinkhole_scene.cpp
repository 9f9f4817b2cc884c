#include "solver/scene/sinkhole_scene.hpp"

#include <climits>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "solver/core/error.hpp"
#include "solver/dem/system.hpp"
#include "solver/scene/scene_keys.hpp"
#include "solver/scene/toml_reader.hpp"
#include "solver/units/cohesion_number.hpp"

namespace suffosion::scene {

namespace {
double grain_gravity() {
  const dem::DemConfig dem;  // the grains' gravity, which the scene does not set
  return std::hypot(dem.gravity[0], dem.gravity[1]);
}
}  // namespace

double SinkholeScene::bond_strength() const {
  if (!std::isnan(given_bond_strength)) return given_bond_strength;
  if (calibration_run >= 0)  // a guard: the study layer reads the calibration before anything asks for C
    throw SceneError(source + ": sample.calibration_run",
                     "the bond strength of calibration run " + std::to_string(calibration_run) + " was not read from the store",
                     "run the scene with `suffosion run`, `ensemble` or `map`, which read it");
  return units::bond_strength_for(cohesion_number, solid_density, units.fluid_density_si, grain_gravity(), mean_radius);
}

double SinkholeScene::cohesion() const {
  if (!std::isnan(cohesion_number)) return cohesion_number;
  return units::cohesion_number(given_bond_strength, solid_density, units.fluid_density_si, grain_gravity(), mean_radius);
}

std::string scene_kind(const std::string& toml_text, const std::string& source_name, const Settings& settings) {
  Document doc = Document::from_text(toml_text, source_name, settings);
  TableReader root = doc.root();
  TableReader head = root.table("scene");
  return head.text("kind", "fluid", {"fluid", "sinkhole", "traction", "shear"});
}

namespace {

// Every key of a sinkhole scene, once: the reader, the resolved scene and the key reference visit this list.
// Scene is SinkholeScene (read into) or const SinkholeScene (written out, described).
template <class Scene, class Keys>
void sinkhole_keys(Scene& s, Keys& k) {
  k.folder_name("scene", "name", s.name, "sinkhole", "the run's name: its default folder out/<name> and its row in the store");
  k.fixed_text("scene", "kind", "sinkhole", "the scene kind (fluid, sinkhole, traction, shear)");

  k.boolean("physics", "fluid", s.fluid, true, "false: dry, no lattice is made, a step is dem.substeps DEM steps of dem.time_step");
  k.boolean("physics", "bonds", s.bonds, true, "false (or Coh = 0): cohesionless, no bonds are made");

  k.number("sample", "length", s.length, 0.40, 0.005, 10.0, "m", "L, the sample's width between the side walls");
  k.number("sample", "height", s.height, 0.135, 0.003, 10.0, "m", "H, the cover's thickness after deposition and trimming");
  k.number("sample", "mean_radius", s.mean_radius, 1.5e-3, 1e-5, 0.1, "m", "r, the grains' mean radius");
  k.number("sample", "radius_spread", s.radius_spread, 0.2, 0.0, 0.5, "–",
           "radii uniform in r (1 ± spread); 0.2 gives the paper's r_max / r_min = 1.5");
  k.number("sample", "solid_density", s.solid_density, 2500.0, 1.0, 1e5, "kg/m³", "ρs, the grains' density");
  k.integer("sample", "seed", s.seed, 1, 0, INT64_MAX, "the packing: each seed deposits another one");
  k.optional_number("sample", "cohesion_number", s.cohesion_number, 0.0, 1e9, "–", "95 (without C)",
                    "Coh = C / ((ρs − ρf) g π r²), which sets the bond strength C");
  k.optional_number("sample", "bond_strength", s.given_bond_strength, 0.0, 1e9, "N/m", "none",
                    "C, the bonds' strength per metre of thickness, instead of Coh");
  k.optional_integer("sample", "calibration_run", s.calibration_run, 1, INT64_MAX,
                     "C from this finished calibration of the run's store (its fitted C, for grains of its radius), "
                     "instead of Coh");
  k.number("sample", "deposition_step", s.deposition_step, 1.5e-5, 1e-9, 1.0, "s",
           "the DEM step of the dry deposition, its own so that every lattice speed and resolution runs on one packing");

  k.number("geometry", "orifice", s.orifice, 0.045, 0.0, 10.0, "m", "Δ, the orifice's width over the conduit");
  k.number("geometry", "conduit_height", s.conduit_height, 0.06, 0.001, 10.0, "m", "the conduit's height below the floor");
  k.number("geometry", "wall_thickness", s.wall_thickness, 0.003, 1e-4, 1.0, "m", "the floor slab's thickness");
  k.number("geometry", "water_height", s.water_height, 0.052, 0.001, 10.0, "m", "the water above the cover");

  k.number("fluid", "viscosity", s.units.viscosity_si, 4e-5, 1e-9, 1.0, "m²/s", "ν, kinematic (the paper's: 40 × water's)");
  k.number("fluid", "density", s.units.fluid_density_si, 1000.0, 1e-3, 1e5, "kg/m³", "ρf");
  k.number("fluid", "inlet_pressure", s.inlet_pressure, 1000.0, -1e7, 1e7, "Pa",
           "P_inlet at the top, excess over hydrostatic (the flood)");
  k.number("fluid", "outlet_pressure", s.outlet_pressure, 0.0, -1e7, 1e7, "Pa", "at the conduit's bottom, excess over hydrostatic");
  k.number("fluid", "ramp_time", s.ramp_time, 0.02, 0.0, 1e4, "s", "the inlet pressure rises linearly to its value over this time");
  k.number("fluid", "velocity_scale", s.units.velocity_scale_si, 0.5, 0.0, 1e4, "m/s",
           "the largest speed expected, for the Mach check");

  k.number("lattice", "nodes_per_diameter", s.units.nodes_per_diameter, 10.0, 2.0, 200.0, "–", "resolution: lattice nodes per mean grain diameter");
  k.number("lattice", "lattice_speed", s.units.lattice_speed_si, 10.0, 1e-3, 1e5, "m/s", "c = dx / dt");
  k.number("lattice", "magic", s.units.magic, 3.0 / 16.0, 1e-4, 10.0, "–", "Λ, the TRT magic parameter");
  k.text("lattice", "precision", s.precision, "double", {"double", "float"}, "storage of the populations");
  k.boolean("lattice", "raise_speed", s.raise_speed, false, "raise c to the smallest one that passes the Mach and compressibility checks");
  k.number("lattice", "smagorinsky", s.smagorinsky, 0.0, 0.0, 1.0, "–", "C_s of the subgrid viscosity; 0: none");
  k.boolean("lattice", "interpolated_bounce_back", s.interpolated_bounce_back, false, "Bouzidi's interpolation on the links into grains");
  k.number("lattice", "max_lattice_velocity", s.limits.max_lattice_velocity, 0.1, 1e-4, 0.5, "–", "the Mach check's limit on U / c");
  k.number("lattice", "max_compressibility", s.limits.max_compressibility, 0.05, 1e-4, 1.0, "–",
           "the limit on ΔP / (ρ c_s²), the compressibility error");

  k.number("dem", "normal_stiffness", s.normal_stiffness, 4e6, 1.0, 1e12, "N/m", "k_n of contacts and bonds, per metre of thickness");
  k.number("dem", "stiffness_ratio", s.stiffness_ratio, 0.25, 0.0, 10.0, "–", "k_t / k_n");
  k.number("dem", "restitution", s.restitution, 0.3, 0.01, 1.0, "–", "the normal coefficient of restitution");
  k.number("dem", "friction", s.friction, 0.5, 0.0, 10.0, "–", "μ, the contacts' Coulomb friction");
  bond_law_keys(k, s.moment_arm, s.damage_rate, s.damage_threshold, s.damage_exponent);
  k.number("dem", "hydraulic_ratio", s.hydraulic_ratio, 0.8, 0.1, 1.0, "–", "the grains' radius as the fluid sees it, over their radius");
  k.integer("dem", "substeps", s.dem_substeps, 2, 1, 1000, "DEM steps per fluid step");
  k.number("dem", "time_step", s.dem_time_step, 1.5e-5, 1e-9, 1.0, "s", "the DEM step of a dry scene (a wet one: the fluid step / substeps)");
  k.number("dem", "fluid_force_relaxation", s.force_relaxation, 1.0, 1e-3, 1.0, "–", "the weight of each new fluid load; 1: none");
  k.boolean("dem", "fill_dead_ends", s.fill_dead_ends, true, "dead-end fluid nodes beside a grain join it");
  k.boolean("dem", "average_wall_velocity", s.average_wall_velocity, true,
            "the bounce-back sees the grain's mean velocity over the last step");

  k.required_number("run", "duration", s.duration, 1e-6, 1e4, "s", "the simulated time");

  k.number("output", "interval", s.output_interval, 0.01, 0.0, 1e4, "s", "between pictures and VTK frames");
  k.number("output", "series_interval", s.series_interval, 0.005, 0.0, 1e4, "s", "between rows of the series and profiles; 0: at output.interval");
  k.number("output", "checkpoint_interval", s.checkpoint_interval, 0.5, 0.0, 1e4, "s", "between checkpoints; 0: only when interrupted");
  k.boolean("output", "keep_final_state", s.keep_final_state, true, "a finished run keeps checkpoint.bin, to be continued to a longer duration");
  k.boolean("output", "vtk", s.write_vtk, true, "write VTK frames");
  k.boolean("output", "png", s.write_png, true, "write pictures");
}

}  // namespace

SinkholeScene read_sinkhole_scene(const std::string& text, const std::string& source_name, const Settings& settings) {
  Document doc = Document::from_text(text, source_name, settings);
  SinkholeScene s;
  s.source = source_name;
  KeyReader reader(doc.root());
  sinkhole_keys(s, reader);
  settle_bond_strength_ways(reader, settings, s.cohesion_number, s.given_bond_strength, s.calibration_run);
  if (std::isnan(s.cohesion_number) && std::isnan(s.given_bond_strength) && s.calibration_run < 0) s.cohesion_number = 95.0;
  reader.finish();
  if (s.orifice >= s.length)
    throw SceneError(source_name + ": geometry.orifice", "the orifice is as wide as the sample or wider",
                     "make geometry.orifice smaller than sample.length");
  if (s.units.fluid_density_si >= s.solid_density)
    throw SceneError(source_name + ": fluid.density", "the grains would float (fluid as dense as the grains)",
                     "use a fluid density below sample.solid_density");
  s.units.pressure_scale_si = std::abs(s.inlet_pressure - s.outlet_pressure);
  s.units.grain_diameter_si = 2.0 * s.mean_radius;
  return s;
}

std::string SinkholeScene::resolved_toml() const {
  KeyWriter writer;
  sinkhole_keys(*this, writer);
  std::ostringstream o;
  o << "# Resolved scene: every value used by the run, defaults filled in (suffosion)\n"
    << "# bond strength C = ";
  if (calibration_run >= 0 && std::isnan(given_bond_strength))
    o << "that of calibration run " << calibration_run << ", not yet read from the store\n";
  else
    o << bond_strength() << " N/m ("
      << (!bond_strength_source.empty()     ? bond_strength_source
          : !std::isnan(cohesion_number) ? std::string("from the cohesion number")
                                         : std::string("given"))
      << ")\n";
  o << writer.result() << "\n";
  return o.str();
}

std::map<std::string, std::string> sinkhole_key_units() {
  const SinkholeScene defaults;
  KeyDescriber describer;
  sinkhole_keys(defaults, describer);
  return describer.units();
}

std::string sinkhole_key_reference() {
  const SinkholeScene defaults;
  KeyDescriber describer;
  sinkhole_keys(defaults, describer);
  return describer.markdown();
}

}  // namespace suffosion::scene
