#include "traction_test.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "scene/packing.hpp"

namespace suffosion::calibration {

namespace {
double time_step(const TractionSpec& t) {
  const double r_min = t.mean_radius * (1.0 - t.radius_spread);
  const double m_min = 2500.0 * M_PI * r_min * r_min;
  return 0.15 * 2.0 * std::sqrt(m_min / t.normal_stiffness);
}
dem::DemConfig test_laws(const TractionSpec& t) {
  dem::DemConfig laws = scene::cover_soil_laws(time_step(t), t.bond_strength, t.mean_radius);
  laws.contact.kn = laws.bond.kn = t.normal_stiffness;
  laws.contact.kt = laws.bond.kt = 0.25 * t.normal_stiffness;
  laws.contact.mu = t.friction;
  return laws;
}
double wave_speed(const TractionSpec& t) {
  return 2.0 * t.mean_radius * std::sqrt(t.normal_stiffness / (2500.0 * M_PI * t.mean_radius * t.mean_radius));
}
}  // namespace

dem::Grains make_traction_sample(const TractionSpec& t) {
  if (!(t.length > 2.0 * t.grip_width + 4.0 * t.mean_radius))
    throw SceneError("traction.length", "the sample is not longer than its two grips and two grains",
                     "lengthen the sample or narrow the grips (traction.grip_width)");
  // Deposited and trimmed as the sinkhole sample is.
  dem::DemConfig laws = test_laws(t);
  dem::Grains g =
      scene::make_packing(scene::unbonded_sample(t.length, t.height, t.mean_radius, t.radius_spread, t.seed, laws)).grains();
  // Without gravity the settled packing springs back a little: let it, in its box (a mould: out of it the
  // grains drift apart and an 8 cm x 4 cm sample kept 1.1 bonds per grain instead of 1.6), before the bonds
  // are made, or bonds made at the compressed distances start in tension (a sample at C = 10 N/m broke at
  // 9 Pa that way). Then the mould goes.
  laws.gravity = {0.0, 0.0};
  dem::DemSystem free(std::move(g), scene::box_walls(t.length, t.height + 2.0 * t.mean_radius), laws);
  free.run(std::int64_t(std::ceil(10.0 * t.length / wave_speed(t) / laws.time_step)));
  g = free.grains();
  for (std::size_t k = 0; k < g.size(); ++k) g.vx[k] = g.vy[k] = g.omega[k] = 0.0;
  return g;
}

TractionResult run_traction_test(const TractionSpec& t, const dem::Grains* sample) {
  if (!(t.bond_strength > 0.0))
    throw SceneError("traction.bond_strength", "a traction test needs bonds", "give a positive bond strength C");
  Stopwatch clock;
  dem::Grains g = sample ? *sample : make_traction_sample(t);
  dem::DemConfig laws = test_laws(t);
  laws.gravity = {0.0, 0.0};
  const double dt = laws.time_step;
  const double bond_gap = scene::PackingSpec{}.bond_gap;  // the sinkhole sample's

  // Grips, and the pull: each platen moves at half the rate, apart.
  const double failure_strain = t.bond_strength / (t.normal_stiffness * 2.0 * t.mean_radius);
  const double speed = failure_strain * t.length / (t.wave_passes * t.length / wave_speed(t));  // m/s, grip separation
  std::vector<std::int8_t> grip(g.size(), 0);  // -1 left, +1 right
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (g.x[k] - g.r[k] < t.grip_width) grip[k] = -1;
    else if (g.x[k] + g.r[k] > t.length - t.grip_width) grip[k] = 1;
    if (!grip[k]) continue;
    g.driven[k] = dem::drive_all;
    g.vx[k] = 0.5 * speed * grip[k];
    g.vy[k] = g.omega[k] = 0.0;
  }
  dem::DemSystem s(std::move(g), {}, laws);
  TractionResult r;
  r.bonds = s.bond_contacts(bond_gap);
  r.grains = s.grains().size();

  // Pull until the force has fallen to a third of its peak, or to five nominal failure strains.
  const auto record_every = std::max<std::int64_t>(1, std::int64_t(failure_strain * t.length / speed / dt / 200.0));
  const double max_time = 5.0 * failure_strain * t.length / speed;
  while (s.time() < max_time) {
    s.step();
    double pull = 0.0;  // force of the sample on the right grip, tension positive
    for (std::size_t k = 0; k < s.grains().size(); ++k)
      if (grip[k] > 0) pull -= s.grains().fx[k];
    const double stress = pull / t.height, opening = speed * s.time();
    if (stress > r.peak_stress) r.peak_stress = stress, r.peak_displacement = opening;
    if (s.steps() % record_every == 0) r.displacement.push_back(opening), r.stress.push_back(stress);
    if (r.peak_stress > 0.0 && stress < r.peak_stress / 3.0 && opening > r.peak_displacement) break;
  }
  r.kappa = r.peak_stress * 2.0 * t.mean_radius / t.bond_strength;
  r.steps = s.steps();
  r.wall_s = clock.seconds();
  return r;
}

}  // namespace suffosion::calibration
