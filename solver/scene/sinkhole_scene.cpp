#include "scene/sinkhole_scene.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "dem/system.hpp"
#include "scene/toml_reader.hpp"
#include "units/cohesion_number.hpp"

namespace suffosion::scene {

double SinkholeScene::bond_strength() const {
  const dem::DemConfig dem;  // the grains' gravity, which the scene does not set
  return units::bond_strength_for(cohesion_number, solid_density, units.fluid_density_si,
                                  std::hypot(dem.gravity[0], dem.gravity[1]), mean_radius);
}

std::string scene_kind(const std::string& toml_text, const std::string& source_name, const Settings& settings) {
  Document doc = Document::from_text(toml_text, source_name, settings);
  TableReader root = doc.root();
  TableReader head = root.table("scene");
  return head.text("kind", "fluid", {"fluid", "sinkhole", "traction", "shear"});
}

SinkholeScene read_sinkhole_scene(const std::string& text, const std::string& source_name, const Settings& settings) {
  Document doc = Document::from_text(text, source_name, settings);
  TableReader root = doc.root();
  SinkholeScene s;
  s.source = source_name;
  TableReader head = root.table("scene");
  s.name = head.text("name", "sinkhole", {});
  head.text("kind", "sinkhole", {"sinkhole"});
  head.finish();

  TableReader physics = root.table("physics");
  s.fluid = physics.boolean("fluid", true);
  s.bonds = physics.boolean("bonds", true);
  physics.finish();

  TableReader sample = root.table("sample");
  s.length = sample.number("length", 0.40, 0.005, 10.0);
  s.height = sample.number("height", 0.135, 0.003, 10.0);
  s.mean_radius = sample.number("mean_radius", 1.5e-3, 1e-5, 0.1);
  s.radius_spread = sample.number("radius_spread", 0.2, 0.0, 0.5);
  s.solid_density = sample.number("solid_density", 2500.0, 1.0, 1e5);
  s.seed = std::uint64_t(sample.integer("seed", 1, 0, INT64_MAX));
  s.cohesion_number = sample.number("cohesion_number", 95.0, 0.0, 1e9);
  s.deposition_step = sample.number("deposition_step", 1.5e-5, 1e-9, 1.0);
  sample.finish();

  TableReader geo = root.table("geometry");
  s.orifice = geo.number("orifice", 0.045, 0.0, 10.0);
  s.conduit_height = geo.number("conduit_height", 0.06, 0.001, 10.0);
  s.wall_thickness = geo.number("wall_thickness", 0.003, 1e-4, 1.0);
  s.water_height = geo.number("water_height", 0.052, 0.001, 10.0);
  geo.finish();
  if (s.orifice >= s.length)
    throw SceneError(source_name + ": geometry.orifice", "the orifice is as wide as the sample or wider",
                     "make geometry.orifice smaller than sample.length");

  TableReader fluid = root.table("fluid");
  s.units.viscosity_si = fluid.number("viscosity", 4e-5, 1e-9, 1.0);
  s.units.fluid_density_si = fluid.number("density", 1000.0, 1e-3, 1e5);
  s.inlet_pressure = fluid.number("inlet_pressure", 1000.0, -1e7, 1e7);
  s.outlet_pressure = fluid.number("outlet_pressure", 0.0, -1e7, 1e7);
  s.ramp_time = fluid.number("ramp_time", 0.02, 0.0, 1e4);
  s.units.velocity_scale_si = fluid.number("velocity_scale", 0.5, 0.0, 1e4);
  fluid.finish();
  if (s.units.fluid_density_si >= s.solid_density)
    throw SceneError(source_name + ": fluid.density", "the grains would float (fluid as dense as the grains)",
                     "use a fluid density below sample.solid_density");
  s.units.pressure_scale_si = std::abs(s.inlet_pressure - s.outlet_pressure);
  s.units.grain_diameter_si = 2.0 * s.mean_radius;

  TableReader lat = root.table("lattice");
  s.units.nodes_per_diameter = lat.number("nodes_per_diameter", 10.0, 2.0, 200.0);
  s.units.lattice_speed_si = lat.number("lattice_speed", 10.0, 1e-3, 1e5);
  s.units.magic = lat.number("magic", 3.0 / 16.0, 1e-4, 10.0);
  s.precision = lat.text("precision", "double", {"double", "float"});
  s.raise_speed = lat.boolean("raise_speed", false);
  s.smagorinsky = lat.number("smagorinsky", 0.0, 0.0, 1.0);
  s.interpolated_bounce_back = lat.boolean("interpolated_bounce_back", false);
  s.limits.max_lattice_velocity = lat.number("max_lattice_velocity", 0.1, 1e-4, 0.5);
  s.limits.max_compressibility = lat.number("max_compressibility", 0.05, 1e-4, 1.0);
  lat.finish();

  TableReader dem = root.table("dem");
  s.normal_stiffness = dem.number("normal_stiffness", 4e6, 1.0, 1e12);
  s.stiffness_ratio = dem.number("stiffness_ratio", 0.25, 0.0, 10.0);
  s.restitution = dem.number("restitution", 0.3, 0.01, 1.0);
  s.friction = dem.number("friction", 0.5, 0.0, 10.0);
  s.moment_arm = dem.number("moment_arm", 0.0, 0.0, 1.0);
  s.damage_rate = dem.number("damage_rate", 0.0, 0.0, 1e6);
  s.damage_threshold = dem.number("damage_threshold", 0.5, 0.0, 0.999);
  s.damage_exponent = dem.number("damage_exponent", 2.0, 0.0, 100.0);
  s.hydraulic_ratio = dem.number("hydraulic_ratio", 0.8, 0.1, 1.0);
  s.dem_substeps = int(dem.integer("substeps", 2, 1, 1000));
  s.dem_time_step = dem.number("time_step", 1.5e-5, 1e-9, 1.0);
  s.force_relaxation = dem.number("fluid_force_relaxation", 1.0, 1e-3, 1.0);
  s.fill_dead_ends = dem.boolean("fill_dead_ends", true);
  s.average_wall_velocity = dem.boolean("average_wall_velocity", true);
  dem.finish();

  TableReader run = root.table("run");
  s.duration = run.number("duration", 1e-6, 1e4);
  run.finish();
  TableReader out = root.table("output");
  s.output_interval = out.number("interval", 0.01, 0.0, 1e4);
  s.series_interval = out.number("series_interval", 0.005, 0.0, 1e4);
  s.checkpoint_interval = out.number("checkpoint_interval", 0.5, 0.0, 1e4);
  s.keep_final_state = out.boolean("keep_final_state", true);
  s.write_vtk = out.boolean("vtk", true);
  s.write_png = out.boolean("png", true);
  out.finish();
  root.finish();
  return s;
}

std::string SinkholeScene::resolved_toml() const {
  toml::table t;
  t.insert("scene", toml::table{{"name", name}, {"kind", "sinkhole"}});
  t.insert("physics", toml::table{{"fluid", fluid}, {"bonds", bonds}});
  t.insert("sample", toml::table{{"length", length}, {"height", height}, {"mean_radius", mean_radius},
                                 {"radius_spread", radius_spread}, {"solid_density", solid_density},
                                 {"seed", std::int64_t(seed)}, {"cohesion_number", cohesion_number},
                                 {"deposition_step", deposition_step}});
  t.insert("geometry", toml::table{{"orifice", orifice}, {"conduit_height", conduit_height},
                                   {"wall_thickness", wall_thickness}, {"water_height", water_height}});
  t.insert("fluid", toml::table{{"viscosity", units.viscosity_si}, {"density", units.fluid_density_si},
                                {"inlet_pressure", inlet_pressure}, {"outlet_pressure", outlet_pressure}, {"ramp_time", ramp_time},
                                {"velocity_scale", units.velocity_scale_si}});
  t.insert("lattice", toml::table{{"nodes_per_diameter", units.nodes_per_diameter},
                                  {"lattice_speed", units.lattice_speed_si}, {"magic", units.magic},
                                  {"precision", precision}, {"raise_speed", raise_speed}, {"smagorinsky", smagorinsky},
                                  {"interpolated_bounce_back", interpolated_bounce_back},
                                  {"max_lattice_velocity", limits.max_lattice_velocity},
                                  {"max_compressibility", limits.max_compressibility}});
  t.insert("dem", toml::table{{"normal_stiffness", normal_stiffness}, {"stiffness_ratio", stiffness_ratio},
                              {"restitution", restitution}, {"friction", friction}, {"moment_arm", moment_arm},
                              {"damage_rate", damage_rate}, {"damage_threshold", damage_threshold},
                              {"damage_exponent", damage_exponent}, {"hydraulic_ratio", hydraulic_ratio},
                              {"fluid_force_relaxation", force_relaxation}, {"fill_dead_ends", fill_dead_ends},
                              {"average_wall_velocity", average_wall_velocity},
                              {"substeps", std::int64_t(dem_substeps)}, {"time_step", dem_time_step}});
  t.insert("run", toml::table{{"duration", duration}});
  t.insert("output", toml::table{{"interval", output_interval},
                                 {"series_interval", series_interval},
                                 {"checkpoint_interval", checkpoint_interval},
                                 {"keep_final_state", keep_final_state},
                                 {"vtk", write_vtk},
                                 {"png", write_png}});
  std::ostringstream o;
  o << "# Resolved scene: every value used by the run, defaults filled in (suffosion)\n"
    << "# bond strength C = " << bond_strength() << " N/m (from the cohesion number)\n"
    << t << "\n";
  return o.str();
}

}  // namespace suffosion::scene
