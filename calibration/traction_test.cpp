#include "calibration/traction_test.hpp"

#include <algorithm>
#include <cmath>

#include "solver/core/error.hpp"
#include "solver/core/timer.hpp"
#include "solver/scene/packing.hpp"

namespace suffosion::calibration {

TractionResult run_traction_test(const TractionSpec& t, const dem::Grains* sample) {
  const SampleSpec& s = t.sample;
  if (!(s.bond_strength > 0.0))
    throw SceneError("traction.bond_strength", "a traction test needs bonds", "give a positive bond strength C");
  if (!(s.length > 2.0 * t.grip_width + 4.0 * s.mean_radius))
    throw SceneError("traction.length", "the sample is not longer than its two grips and two grains",
                     "lengthen the sample or narrow the grips (traction.grip_width)");
  if (!(t.wave_passes > 0.0))
    throw SceneError("traction.wave_passes", "the loading rate must be positive", "give a positive number of wave passes");
  Stopwatch clock;
  dem::Grains g = sample ? *sample : make_test_sample(s);
  const dem::DemConfig laws = test_laws(s);
  const double dt = laws.time_step;
  const double bond_gap = scene::PackingSpec{}.bond_gap;  // the sinkhole sample's

  // Grips, and the pull: each platen moves at half the rate, apart.
  const double failure_strain = s.bond_strength / (s.normal_stiffness * 2.0 * s.mean_radius);
  const double speed = failure_strain * s.length / (t.wave_passes * s.length / grain_wave_speed(s));  // m/s, grip separation
  std::vector<std::int8_t> grip(g.size(), 0);  // -1 left, +1 right
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (g.x[k] - g.r[k] < t.grip_width) grip[k] = -1;
    else if (g.x[k] + g.r[k] > s.length - t.grip_width) grip[k] = 1;
    if (!grip[k]) continue;
    g.driven[k] = dem::drive_all;
    g.vx[k] = 0.5 * speed * grip[k];
    g.vy[k] = g.omega[k] = 0.0;
  }
  dem::DemSystem sys(std::move(g), {}, laws);
  TractionResult r;
  r.bonds = sys.bond_contacts(bond_gap);
  r.grains = sys.grains().size();

  // Pull until the force has fallen to a third of its peak, or to five nominal failure strains.
  const auto record_every = std::max<std::int64_t>(1, std::int64_t(failure_strain * s.length / speed / dt / 200.0));
  const double max_time = 5.0 * failure_strain * s.length / speed;
  while (sys.time() < max_time) {
    sys.step();
    double pull = 0.0;  // force of the sample on the right grip, tension positive
    for (std::size_t k = 0; k < sys.grains().size(); ++k)
      if (grip[k] > 0) pull -= sys.grains().fx[k];
    const double stress = pull / s.height, opening = speed * sys.time();
    if (stress > r.peak_stress) r.peak_stress = stress, r.peak_displacement = opening;
    if (sys.steps() % record_every == 0) r.displacement.push_back(opening), r.stress.push_back(stress);
    if (r.peak_stress > 0.0 && stress < r.peak_stress / 3.0 && opening > r.peak_displacement) break;
  }
  r.kappa = r.peak_stress * 2.0 * s.mean_radius / s.bond_strength;
  r.steps = sys.steps();
  r.wall_s = clock.seconds();
  return r;
}

}  // namespace suffosion::calibration
