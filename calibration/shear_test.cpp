#include "calibration/shear_test.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>

#include "solver/core/error.hpp"
#include "solver/core/timer.hpp"
#include "solver/scene/packing.hpp"

namespace suffosion::calibration {

namespace {
// Wall indices of the split box.
enum : std::size_t { bottom, lower_left, lower_right, upper_left, upper_right, platen, wall_count };
}  // namespace

ShearResult run_shear_test(const ShearSpec& t, const dem::Grains* sample) {
  const SampleSpec& s = t.sample;
  if (!(t.normal_stress >= 0.0))
    throw SceneError("shear.normal_stress", "the normal stress must be zero or positive", "give sigma_n >= 0 (Pa)");
  if (!(t.inertial_number > 0.0 && t.inertial_number <= 0.1))
    throw SceneError("shear.inertial_number", "the inertial number must lie in (0, 0.1]",
                     "give 1e-3 or less for a quasi-static test");
  if (!(t.max_travel > 0.0 && t.max_travel < 0.5))
    throw SceneError("shear.max_travel", "the travel must lie in (0, 0.5) of the length", "give 0.1 (10 % of L)");
  if (!(s.bond_strength >= 0.0))
    throw SceneError("shear.bond_strength", "the bond strength cannot be negative", "give C >= 0 (0: no bonds)");
  Stopwatch clock;
  dem::Grains g = sample ? *sample : make_test_sample(s);
  const dem::DemConfig laws = test_laws(s);
  const double dt = laws.time_step, d = 2.0 * s.mean_radius;
  double top = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) top = std::max(top, g.y[k] + g.r[k]);
  const double split = 0.5 * s.height, high = top + 2.0 * d, L = s.length;
  std::vector<dem::Wall> walls(wall_count);
  walls[bottom] = {0.0, 0.0, L, 0.0};
  walls[lower_left] = {0.0, 0.0, 0.0, split};
  walls[lower_right] = {L, 0.0, L, split};
  walls[upper_left] = {0.0, split, 0.0, high};
  walls[upper_right] = {L, split, L, high};
  walls[platen] = {-L, top, 2.0 * L, top};  // wider than the box: it stays over the grains as it moves
  dem::DemSystem sys(std::move(g), walls, laws);
  ShearResult r;
  if (s.bond_strength > 0.0) r.bonds = sys.bond_contacts(scene::PackingSpec{}.bond_gap);
  r.grains = sys.grains().size();

  // The servo, proportional-integral on the platen's velocity: with F the grains' force on the platen and
  // e = sigma_n L - F, v = -(e + integral(e) / tau_i) / (k tau), k ~ k_n L / H the sample's vertical
  // stiffness. For a spring sample this is e'' + e' / tau + e / (tau tau_i) = 0, critically damped at
  // tau_i = 4 tau; the integral absorbs the dilation rate, so sigma_n holds without a steady error while
  // the sample dilates (a proportional servo lags by k v_dilation tau). tau = 3 wave-crossing times of H.
  const double target = t.normal_stress * L;
  const double k_sample = s.normal_stiffness * L / s.height;
  const double tau = 3.0 * s.height / grain_wave_speed(s), tau_i = 4.0 * tau;
  // The target rises linearly over 60 tau: a step in it overshot by up to 1.8 sigma_n and broke 65 % of
  // the bonds of a 4 x 2 cm sample at C = 10 N/m under 5 kPa (12 % with the ramp).
  const double ramp_time = 60.0 * tau;
  double integral = 0.0;
  auto servo = [&] {
    dem::Wall& p = sys.walls()[platen];
    const double e = target * std::min(1.0, sys.time() / ramp_time) - p.fy;
    integral += e * dt;
    p.vy = -(e + integral / tau_i) / (k_sample * tau);
  };
  // Consolidation: after the ramp, until the platen's stress has stayed within 1 % of sigma_n (or 1 Pa)
  // for 5 tau.
  const double tolerance = std::max(0.01 * target, 1.0 * L);
  const auto hold_steps = std::int64_t(std::ceil(5.0 * tau / dt));
  std::int64_t held = 0;
  const double consolidation_limit = 400.0 * tau;
  while (held < hold_steps || sys.time() < ramp_time) {
    if (sys.time() > consolidation_limit)
      throw InstabilityError(sys.steps(), "shear.normal_stress", "the servo did not settle the sample under " +
                                                        std::to_string(t.normal_stress) + " Pa",
                             "lower the normal stress or stiffen the grains (sample.normal_stiffness)");
    servo();
    sys.step();
    held = std::abs(sys.walls()[platen].fy - target) < tolerance ? held + 1 : 0;
  }
  r.bonds_intact_at_shear = sys.intact_bonds();
  // Shearing. The stresses are averaged over bins of 1/200 of the travel (about 100 steps each) and the
  // peak is the largest bin mean: the peak of the raw signal would be the peak of its stick-slip noise.
  const double p = t.normal_stress + s.bond_strength / d;
  r.shear_speed = 10.0 * t.inertial_number * std::sqrt(p / s.grain_density);
  for (std::size_t w : {upper_left, upper_right, platen}) sys.walls()[w].vx = r.shear_speed;
  const double start = sys.time(), travel = t.max_travel * L;
  constexpr int bins = 200;
  const double bin_width = travel / bins;
  double bin_shear = 0.0, bin_normal = 0.0, sum = 0.0, sum2 = 0.0;
  std::int64_t in_bin = 0, n = 0;
  while (r.displacement.size() < std::size_t(bins)) {
    servo();
    sys.step();
    const double moved = r.shear_speed * (sys.time() - start);
    double fx = 0.0;  // force of the grains on the upper box, along the shear (they resist: negative)
    for (std::size_t w : {upper_left, upper_right, platen}) fx += sys.walls()[w].fx;
    const double normal = sys.walls()[platen].fy / L;
    bin_shear += -fx / L, bin_normal += normal, ++in_bin;
    sum += normal, sum2 += normal * normal, ++n;
    if (moved >= bin_width * double(r.displacement.size() + 1)) {
      const double shear = bin_shear / double(in_bin);
      r.displacement.push_back(moved - 0.5 * bin_width);
      r.shear_stress.push_back(shear);
      r.normal_stress.push_back(bin_normal / double(in_bin));
      if (shear > r.peak_shear_stress) r.peak_shear_stress = shear, r.peak_displacement = r.displacement.back();
      bin_shear = bin_normal = 0.0, in_bin = 0;
    }
  }
  r.normal_stress_held = sum / double(n);
  r.normal_stress_spread = std::sqrt(std::max(0.0, sum2 / double(n) - r.normal_stress_held * r.normal_stress_held));
  r.steps = sys.steps();
  r.wall_s = clock.seconds();
  return r;
}

MohrCoulomb fit_mohr_coulomb(const std::vector<double>& sn, const std::vector<double>& tp) {
  const std::size_t n = std::min(sn.size(), tp.size());
  if (n < 2 || *std::max_element(sn.begin(), sn.begin() + std::ptrdiff_t(n)) ==
                   *std::min_element(sn.begin(), sn.begin() + std::ptrdiff_t(n)))
    throw SceneError("shear tests", "a Mohr-Coulomb line needs two or more normal stresses",
                     "run shear tests at two or more normal stresses (three for standard errors)");
  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, sumsq = 0;
  gsl_fit_linear(sn.data(), 1, tp.data(), 1, n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  // gsl_fit_linear's covariances are scaled by the residual variance sumsq / (n - 2).
  MohrCoulomb m;
  m.cohesion = c0;
  m.friction_angle = std::atan(c1) * 180.0 / M_PI;
  if (n > 2) {
    m.cohesion_se = std::sqrt(cov00);
    m.friction_angle_se = std::sqrt(cov11) / (1.0 + c1 * c1) * 180.0 / M_PI;  // d(atan x) = dx / (1 + x^2)
  }
  return m;
}

}  // namespace suffosion::calibration
