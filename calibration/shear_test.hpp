#pragma once
// The simulated direct shear test: a bonded sample (lab_sample.hpp) in a split box. The bottom
// and the lower side walls are fixed; the upper side walls and the top platen move sideways together at a
// constant speed, while a servo on the platen holds the normal stress sigma_n. Sequence: consolidate under
// sigma_n, then shear. Output: the shear stress-displacement curve and its peak tau_p (per unit thickness,
// Pa), and the normal stress the servo actually held.
#include <cstdint>
#include <vector>

#include "calibration/lab_sample.hpp"

namespace suffosion::calibration {

struct ShearSpec {
  // 8 cm x 4 cm (about 370 grains): at C = 10 N/m a 4 cm x 2 cm sample (13 grains long) gave phi = 4 deg,
  // its peaks ruled by the box's ends, and a cohesionless one an apparent cohesion of 590 Pa; at 8 x 4 cm,
  // phi = 31 deg bonded and cohesionless, c = 1989 +- 74 Pa bonded, 16 +- 204 Pa cohesionless (seed 1,
  // sigma_n = 1, 2, 4 kPa).
  SampleSpec sample = [] {
    SampleSpec s;
    s.length = 0.08, s.height = 0.04;
    return s;
  }();
  double normal_stress = 5000.0;  // sigma_n, Pa (>= 0)
  // Shear speed, as the inertial number I = gamma_dot d sqrt(rho_s / p) of a shear band 10 d thick
  // (gamma_dot = v / (10 d)), with p = sigma_n + C / d (the bonds' strength as a stress): I <= 1e-3 is the
  // quasi-static regime of dense granular flow (GDR MiDi 2004). Then v = 10 I sqrt(p / rho_s). A bonded
  // sample needs slower: at 2 kPa, C = 10 N/m, halving I from 1e-3 moved the peak by -9 % (seed 1) and
  // -18 % (seed 2); from 5e-4 to 2.5e-4 by +1.9 % and -3.7 %.
  double inertial_number = 5e-4;
  double max_travel = 0.1;        // the test ends at this displacement, as a fraction of the length
};

struct ShearResult {
  double peak_shear_stress = 0.0;           // tau_p, Pa
  double peak_displacement = 0.0;           // m
  double normal_stress_held = 0.0;          // Pa: the platen's mean stress while shearing
  double normal_stress_spread = 0.0;        // Pa: its standard deviation
  double shear_speed = 0.0;                 // m/s
  std::vector<double> displacement, shear_stress, normal_stress;  // the curves, bin means (m, Pa)
  std::size_t grains = 0, bonds = 0, bonds_intact_at_shear = 0;  // some break while consolidating
  std::int64_t steps = 0;
  double wall_s = 0.0;
};

// Throws SceneError for impossible inputs. `sample`: one made by make_test_sample for spec.sample (else it
// is made here). Works without bonds too (C = 0: a cohesionless sample).
ShearResult run_shear_test(const ShearSpec& spec, const dem::Grains* sample = nullptr);

// tau_p = c + sigma_n tan(phi), by least squares (GSL's gsl_fit_linear), with standard errors from the
// residuals. Needs two or more points with different sigma_n; three or more for standard errors.
struct MohrCoulomb {
  double cohesion = 0.0, cohesion_se = 0.0;              // Pa
  double friction_angle = 0.0, friction_angle_se = 0.0;  // degrees
};
MohrCoulomb fit_mohr_coulomb(const std::vector<double>& normal_stress, const std::vector<double>& peak_shear);

}  // namespace suffosion::calibration
