#include "calibration/lab_test_scene.hpp"

#include <sstream>

#include "solver/scene/toml_reader.hpp"

namespace suffosion::calibration {

LabTestScene read_lab_test_scene(const std::string& text, const std::string& source_name,
                                 const scene::Settings& settings) {
  scene::Document doc = scene::Document::from_text(text, source_name, settings);
  scene::TableReader root = doc.root();
  LabTestScene s;
  s.source = source_name;
  scene::TableReader head = root.table("scene");
  s.kind = head.text("kind", "traction", {"traction", "shear"});
  s.name = head.text("name", s.kind + "_test", {});
  head.finish();

  SampleSpec sample = s.kind == "traction" ? s.traction.sample : s.shear.sample;
  scene::TableReader t = root.table("sample");
  sample.length = t.number("length", sample.length, 0.005, 10.0);
  sample.height = t.number("height", sample.height, 0.003, 10.0);
  sample.mean_radius = t.number("mean_radius", sample.mean_radius, 1e-5, 0.1);
  sample.radius_spread = t.number("radius_spread", sample.radius_spread, 0.0, 0.5);
  sample.seed = std::uint64_t(t.integer("seed", std::int64_t(sample.seed), 0, INT64_MAX));
  sample.bond_strength = t.number("bond_strength", sample.bond_strength, s.kind == "traction" ? 1e-9 : 0.0, 1e9);
  sample.friction = t.number("friction", sample.friction, 0.0, 10.0);
  sample.normal_stiffness = t.number("normal_stiffness", sample.normal_stiffness, 1.0, 1e12);
  sample.grain_density = t.number("grain_density", sample.grain_density, 1.0, 1e5);
  t.finish();
  s.traction.sample = s.shear.sample = sample;

  scene::TableReader tr = root.table("traction");
  s.traction.grip_width = tr.number("grip_width", s.traction.grip_width, 0.0, 10.0);
  s.traction.wave_passes = tr.number("wave_passes", s.traction.wave_passes, 1.0, 1e6);
  tr.finish();
  scene::TableReader sh = root.table("shear");
  s.normal_stresses = sh.numbers("normal_stresses", {1000.0, 2000.0, 4000.0}, 0.0, 1e9);
  s.shear.inertial_number = sh.number("inertial_number", s.shear.inertial_number, 1e-5, 0.1);
  s.shear.max_travel = sh.number("max_travel", s.shear.max_travel, 1e-3, 0.49);
  sh.finish();
  root.finish();
  return s;
}

std::string LabTestScene::resolved_toml() const {
  const SampleSpec& p = sample();
  std::ostringstream o;
  o.precision(10);
  o << "[scene]\nname = \"" << name << "\"\nkind = \"" << kind << "\"\n\n[sample]\nlength = " << p.length
    << "\nheight = " << p.height << "\nmean_radius = " << p.mean_radius << "\nradius_spread = " << p.radius_spread
    << "\nseed = " << p.seed << "\nbond_strength = " << p.bond_strength << "\nfriction = " << p.friction
    << "\nnormal_stiffness = " << p.normal_stiffness << "\ngrain_density = " << p.grain_density << "\n\n";
  if (kind == "traction") {
    o << "[traction]\ngrip_width = " << traction.grip_width << "\nwave_passes = " << traction.wave_passes << "\n";
  } else {
    o << "[shear]\nnormal_stresses = [";
    for (std::size_t k = 0; k < normal_stresses.size(); ++k) o << (k ? ", " : "") << normal_stresses[k];
    o << "]\ninertial_number = " << shear.inertial_number << "\nmax_travel = " << shear.max_travel << "\n";
  }
  return o.str();
}

}  // namespace suffosion::calibration
