#include "calibration/lab_sample.hpp"

#include <cmath>

#include "solver/core/error.hpp"
#include "solver/scene/packing.hpp"

namespace suffosion::calibration {

dem::DemConfig test_laws(const SampleSpec& s) {
  const double r_min = s.mean_radius * (1.0 - s.radius_spread);
  const double m_min = s.grain_density * M_PI * r_min * r_min;
  dem::DemConfig laws = scene::cover_soil_laws(0.15 * 2.0 * std::sqrt(m_min / s.normal_stiffness), s.bond_strength,
                                               s.mean_radius);
  laws.contact.kn = laws.bond.kn = s.normal_stiffness;
  laws.contact.kt = laws.bond.kt = 0.25 * s.normal_stiffness;
  laws.contact.mu = s.friction;
  laws.bond.moment_arm = s.moment_arm > 0.0 ? s.moment_arm : s.mean_radius;
  laws.bond.damage_rate = s.damage_rate;
  laws.bond.damage_threshold = s.damage_threshold;
  laws.bond.damage_exponent = s.damage_exponent;
  laws.solid_density = s.grain_density;
  laws.gravity = {0.0, 0.0};
  return laws;
}

double grain_wave_speed(const SampleSpec& s) {
  return 2.0 * s.mean_radius * std::sqrt(s.normal_stiffness / (s.grain_density * M_PI * s.mean_radius * s.mean_radius));
}

dem::Grains make_test_sample(const SampleSpec& s) {
  if (!(s.length > 0.0 && s.height > 0.0 && s.mean_radius > 0.0 && s.normal_stiffness > 0.0))
    throw SceneError("sample", "the sample's length, height, grain radius and stiffness must be positive",
                     "give positive sizes (m) and stiffness (N/m)");
  SampleSpec preparation = s;
  preparation.friction = SampleSpec{}.friction;
  dem::DemConfig laws = test_laws(preparation);
  laws.gravity = dem::DemConfig{}.gravity;  // deposited under gravity, as the sinkhole sample
  dem::Grains g = scene::make_packing(scene::unbonded_sample(s.length, s.height, s.mean_radius, s.radius_spread, s.seed,
                                                             laws)).grains();
  // Without gravity the settled packing springs back a little: let it, in its box (a mould: out of it the
  // grains drift apart and an 8 cm x 4 cm sample kept 1.1 bonds per grain instead of 1.6), before the bonds
  // are made, or bonds made at the compressed distances start in tension (a sample at C = 10 N/m broke at
  // 9 Pa that way). Then the mould goes.
  laws.gravity = {0.0, 0.0};
  dem::DemSystem relax(std::move(g), scene::box_walls(s.length, s.height + 2.0 * s.mean_radius), laws);
  relax.run(std::int64_t(std::ceil(10.0 * s.length / grain_wave_speed(s) / laws.time_step)));
  g = relax.grains();
  for (std::size_t k = 0; k < g.size(); ++k) g.vx[k] = g.vy[k] = g.omega[k] = 0.0;
  return g;
}

}  // namespace suffosion::calibration
