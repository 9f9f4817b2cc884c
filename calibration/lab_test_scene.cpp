#include "calibration/lab_test_scene.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <sstream>

#include "solver/core/error.hpp"
#include "solver/scene/scene_keys.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "solver/scene/toml_reader.hpp"
#include "solver/units/cohesion_number.hpp"

namespace suffosion::calibration {

namespace {


// Every key of a lab test scene, once (scene/scene_keys.hpp): the reader, the resolved scene and the key
// reference visit this list. The sample's keys go to the test's own sample, whose defaults are its kind's;
// a traction scene has no [shear] table and a shear scene no [traction] table.
template <class Scene, class Sample, class Keys>
void lab_keys(Scene& s, Sample& sample, const SampleSpec& defaults, Keys& k) {
  k.fixed_text("scene", "kind", s.kind, "the scene kind: a simulated traction or direct shear test");
  k.folder_name("scene", "name", s.name, s.kind + "_test", "the run's name: its default folder out/<name> and its row in the store");

  k.number("sample", "length", sample.length, defaults.length, 0.005, 10.0, "m", "the sample's length");
  k.number("sample", "height", sample.height, defaults.height, 0.003, 10.0, "m", "the sample's height");
  k.number("sample", "mean_radius", sample.mean_radius, defaults.mean_radius, 1e-5, 0.1, "m", "r, the grains' mean radius");
  k.number("sample", "radius_spread", sample.radius_spread, defaults.radius_spread, 0.0, 0.5, "–",
           "radii uniform in r (1 ± spread)");
  k.integer("sample", "seed", sample.seed, std::int64_t(defaults.seed), 0, INT64_MAX, "the packing");
  k.optional_number("sample", "bond_strength", s.given_bond_strength, s.kind == "traction" ? 1e-9 : 0.0, 1e9, "N/m",
                    "10 (without Coh or a calibration)",
                    "C, the bonds' strength per metre of thickness (a traction test needs bonds)");
  k.optional_number("sample", "cohesion_number", s.cohesion_number, 0.0, 1e9, "–", "none",
                    "Coh = C / ((ρs − ρw) g π r²) with water's ρw, instead of C");
  k.optional_integer("sample", "calibration_run", s.calibration_run, 1, INT64_MAX,
                     "C from this finished calibration of the run's store, instead of C");
  k.number("sample", "friction", sample.friction, defaults.friction, 0.0, 10.0, "–", "μ, the contacts' friction");
  k.number("sample", "normal_stiffness", sample.normal_stiffness, defaults.normal_stiffness, 1.0, 1e12, "N/m",
           "k_n of contacts and bonds (k_t = k_n / 4)");
  k.number("sample", "grain_density", sample.grain_density, defaults.grain_density, 1.0, 1e5, "kg/m³", "ρs");
  // the bond law as a sinkhole scene's [dem] gives it: the same keys, ranges and meanings
  scene::bond_law_keys(k, sample.moment_arm, sample.damage_rate, sample.damage_threshold, sample.damage_exponent);

  if (s.kind == "traction") {
    const TractionSpec d;
    k.number("traction", "grip_width", s.traction.grip_width, d.grip_width, 0.0, 10.0, "m", "the grips' width at each end");
    k.number("traction", "wave_passes", s.traction.wave_passes, d.wave_passes, 1.0, 1e6, "–",
             "loading rate: sound-wave passes along the sample until the nominal failure strain (larger: slower)");
  } else {
    const ShearSpec d;
    k.numbers("shear", "normal_stresses", s.normal_stresses, {1000.0, 2000.0, 4000.0}, 0.0, 1e9, "Pa",
              "σ_n of one test each; two or more give a Mohr–Coulomb line");
    k.number("shear", "inertial_number", s.shear.inertial_number, d.inertial_number, 1e-5, 0.1, "–",
             "the shearing rate as an inertial number (smaller: closer to quasi-static)");
    k.number("shear", "max_travel", s.shear.max_travel, d.max_travel, 1e-3, 0.49, "–", "the shear travel, a fraction of the length");
  }
}

SampleSpec default_sample(const std::string& kind) { return kind == "traction" ? TractionSpec{}.sample : ShearSpec{}.sample; }

}  // namespace

LabTestScene read_lab_test_scene(const std::string& text, const std::string& source_name,
                                 const scene::Settings& settings) {
  LabTestScene s;
  s.source = source_name;
  s.kind = scene::scene_kind(text, source_name, settings);
  if (s.kind != "traction" && s.kind != "shear")
    throw SceneError(source_name + ": scene.kind", "\"" + s.kind + "\" is not a lab test",
                     "give kind = \"traction\" or \"shear\"");
  scene::Document doc = scene::Document::from_text(text, source_name, settings);
  scene::KeyReader reader(doc.root());
  const SampleSpec defaults = default_sample(s.kind);
  SampleSpec sample = defaults;
  lab_keys(s, sample, defaults, reader);
  scene::settle_bond_strength_ways(reader, settings, s.cohesion_number, s.given_bond_strength, s.calibration_run);
  const bool c = !std::isnan(s.given_bond_strength), coh = !std::isnan(s.cohesion_number), run = s.calibration_run >= 0;
  reader.finish();
  if (coh) {
    const dem::DemConfig dem;  // the grains' gravity, which the scene does not set
    // the fluid of the buoyant weight: a sinkhole scene's default, water
    s.given_bond_strength = units::bond_strength_for(s.cohesion_number, sample.grain_density,
                                                     scene::SinkholeScene{}.units.fluid_density_si,
                                                     std::hypot(dem.gravity[0], dem.gravity[1]), sample.mean_radius);
    s.bond_strength_source = "from Coh = " + scene::key_number(s.cohesion_number) + ", with water";
    s.cohesion_number = NAN;
  } else if (!c && !run) {
    s.given_bond_strength = defaults.bond_strength;
  }
  sample.bond_strength = s.given_bond_strength;  // NaN until a calibration's C is taken
  s.traction.sample = s.shear.sample = sample;
  return s;
}

void LabTestScene::take_bond_strength(double c, const std::string& where_from) {
  given_bond_strength = traction.sample.bond_strength = shear.sample.bond_strength = c;
  bond_strength_source = where_from;
  calibration_run = -1;
}

std::string LabTestScene::resolved_toml() const {
  scene::KeyWriter writer;
  const SampleSpec defaults = default_sample(kind);
  lab_keys(*this, sample(), defaults, writer);
  std::ostringstream o;
  if (!bond_strength_source.empty()) o << "# bond strength C = " << given_bond_strength << " N/m (" << bond_strength_source << ")\n";
  o << writer.result() << "\n";
  return o.str();
}

LabSceneResult run_lab_scene(const LabTestScene& s) {
  if (s.calibration_run >= 0)  // a guard: `suffosion run` reads the calibration before the test
    throw SceneError(s.source + ": sample.calibration_run",
                     "the bond strength of calibration run " + std::to_string(s.calibration_run) + " was not read from the store",
                     "run the scene with `suffosion run`, which reads it");
  LabSceneResult out;
  const dem::Grains sample = make_test_sample(s.sample());
  out.grains = sample.size();
  if (s.kind == "traction") {
    out.traction = run_traction_test(s.traction, &sample);
    out.wall_s = out.traction.wall_s;
    return out;
  }
  std::vector<double> sigma, peak;
  for (double sn : s.normal_stresses) {
    ShearSpec t = s.shear;
    t.normal_stress = sn;
    out.shear.emplace_back(sn, run_shear_test(t, &sample));
    sigma.push_back(sn), peak.push_back(out.shear.back().second.peak_shear_stress);
    out.wall_s += out.shear.back().second.wall_s;
  }
  out.has_mohr_coulomb = *std::max_element(sigma.begin(), sigma.end()) > *std::min_element(sigma.begin(), sigma.end());
  if (out.has_mohr_coulomb) out.mohr_coulomb = fit_mohr_coulomb(sigma, peak);
  return out;
}

std::map<std::string, double> LabSceneResult::numbers(const std::string& kind) const {
  if (kind == "traction")
    return {{"peak_stress_pa", traction.peak_stress}, {"peak_displacement_m", traction.peak_displacement},
            {"kappa", traction.kappa}, {"grains", double(traction.grains)}, {"bonds", double(traction.bonds)}};
  std::map<std::string, double> m;
  for (const auto& [sn, r] : shear) m["peak_shear_pa_at_" + std::to_string(int(sn))] = r.peak_shear_stress;
  if (has_mohr_coulomb) {
    m["cohesion_pa"] = mohr_coulomb.cohesion, m["cohesion_se_pa"] = mohr_coulomb.cohesion_se;
    m["friction_angle_deg"] = mohr_coulomb.friction_angle, m["friction_angle_se_deg"] = mohr_coulomb.friction_angle_se;
  }
  return m;
}

std::map<std::string, std::string> lab_key_units(const std::string& kind) {
  LabTestScene s;
  s.kind = kind;
  const SampleSpec defaults = default_sample(kind);
  s.traction.sample = s.shear.sample = defaults;
  scene::KeyDescriber describer;
  lab_keys(s, s.sample(), defaults, describer);
  return describer.units();
}

std::string lab_key_reference(const std::string& kind) {
  LabTestScene s;
  s.kind = kind;
  s.name = kind + "_test";
  s.normal_stresses = {1000.0, 2000.0, 4000.0};
  const SampleSpec defaults = default_sample(kind);
  s.traction.sample = s.shear.sample = defaults;
  scene::KeyDescriber describer;
  lab_keys(s, s.sample(), defaults, describer);
  return describer.markdown();
}

}  // namespace suffosion::calibration
