#pragma once
// Contact and bond laws of the discrete elements, as pure functions (architecture.md rule 1).
// Disks in 2D, per unit thickness, SI units throughout the dem folder: lengths m, masses kg/m, forces N/m,
// moments N (N m per m), stiffnesses N/m per m.
//
// Contact between disks i and j, n the unit vector from i to j, t = (-n_y, n_x), overlap delta > 0:
//   normal (Kelvin-Voigt):  F_n = k_n delta - gamma_n v_n            (repulsive positive; v_n = relative
//                            normal velocity of j from i, separating positive; gamma_n = 2 zeta sqrt(m* k_n))
//   tangential, one of two model slots (rule 5):
//     viscous-regularised Coulomb:  F_t = -sign(v_t) min(gamma_t |v_t|, mu F_n)   (no history)
//     spring with Coulomb cap:      F_t = -(k_t xi + gamma_t v_t), |F_t| <= mu F_n, xi the accumulated
//                                   tangential displacement (rescaled when sliding), as LAMMPS hooke/history
//   contact moment: the tangential force at the contact point, lever arms r_i and r_j.
//
// Bond (Delenne et al. 2004), between grains bonded at distance d0: normal spring in tension and
// compression, tangential spring, rotational spring, each with viscous damping; it fails irreversibly when
//   zeta = F_n/C_n + (F_t/C_t)^2 + (M/C_m)^2 - 1 >= 0      (F_n tension positive; C_n = C_t = C, C_m = l C).
// Subcritical damage (after Silvani, Desoyer & Bonelli 2009; our law, documented in damage_rate):
// thresholds are scaled by (1 - D) and D grows while the bond is loaded above a fraction of its strength.
#include <algorithm>
#include <cmath>

namespace suffosion::dem {

enum class TangentialModel { viscous_coulomb, spring_coulomb };

struct ContactLaw {
  double kn = 4.0e6;        // N/m per m
  double zeta_n = 0.0;      // normal damping ratio (from the restitution coefficient)
  double kt = 1.0e6;        // N/m per m, tangential spring (spring_coulomb only)
  double gamma_t = 0.0;     // N s/m per m, tangential viscosity
  double mu = 0.5;          // Coulomb friction coefficient
  TangentialModel tangential = TangentialModel::spring_coulomb;
};

struct BondLaw {
  double kn = 4.0e6;        // N/m per m, normal
  double kt = 1.0e6;        // N/m per m, tangential
  double kr = 0.0;          // N m/rad per m, rotational (set from kn and the radii when 0: see bond_stiffness)
  double zeta = 0.1;        // damping ratio of the bond's normal, tangential and rotational springs
  double strength = 10.0;   // C, N/m
  double moment_arm = 1.5e-3;  // l, m: C_m = l C
  // Subcritical damage; off when rate == 0 (then it costs nothing).
  double damage_rate = 0.0;       // 1/s: dD/dt at a load ratio of 1
  double damage_threshold = 0.5;  // load ratio below which the bond does not age
  double damage_exponent = 2.0;
};

// Damping ratio that gives restitution coefficient e for a linear spring-dashpot:
// zeta = -ln e / sqrt(pi^2 + ln^2 e)  (e = exp(-pi zeta / sqrt(1 - zeta^2))).
inline double damping_ratio_from_restitution(double e) {
  if (e >= 1.0) return 0.0;
  const double l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}
inline double restitution_from_damping_ratio(double zeta) {
  return std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
}
// Normal stiffness for a contact duration t_c between grains of reduced mass m* (damping ratio zeta):
// t_c = pi / (omega0 sqrt(1 - zeta^2)), omega0 = sqrt(k/m*)  ->  k = m* (pi / (t_c sqrt(1 - zeta^2)))^2.
inline double stiffness_from_contact_time(double t_c, double m_star, double zeta) {
  const double w = M_PI / (t_c * std::sqrt(1.0 - zeta * zeta));
  return m_star * w * w;
}
inline double contact_duration(double kn, double m_star, double zeta) {
  const double w0 = std::sqrt(kn / m_star);
  return M_PI / (w0 * std::sqrt(1.0 - zeta * zeta));
}

// Normal contact force (repulsive positive) for overlap delta and separating normal velocity vn.
inline double normal_force(const ContactLaw& c, double delta, double vn, double m_star) {
  const double gamma_n = 2.0 * c.zeta_n * std::sqrt(m_star * c.kn);
  return c.kn * delta - gamma_n * vn;
}

// Tangential force on j (along t) for relative tangential velocity vt; xi is the tangential spring
// elongation, advanced by vt dt and rescaled when the Coulomb cap holds (spring_coulomb).
inline double tangential_force(const ContactLaw& c, double fn, double vt, double dt, double& xi) {
  const double cap = c.mu * std::max(fn, 0.0);
  if (c.tangential == TangentialModel::viscous_coulomb) {
    const double f = std::min(c.gamma_t * std::abs(vt), cap);
    return vt > 0 ? -f : f;
  }
  xi += vt * dt;
  double f = -(c.kt * xi + c.gamma_t * vt);
  if (std::abs(f) > cap) {
    f = f > 0 ? cap : -cap;
    xi = c.kt > 0 ? -(f + c.gamma_t * vt) / c.kt : 0.0;  // elongation consistent with the capped force
  }
  return f;
}

// Failure function of the bond's parabolic yield surface at damage D: >= 0 means broken.
// fn_tension: normal force, tension positive; ft: tangential force; m: moment.
inline double bond_yield(const BondLaw& b, double fn_tension, double ft, double m, double damage = 0.0) {
  const double c = b.strength * (1.0 - damage);
  if (!(c > 0.0)) return 1.0;  // no strength left
  const double cm = b.moment_arm * c;
  return fn_tension / c + (ft / c) * (ft / c) + (m / cm) * (m / cm) - 1.0;
}

// Damage rate of an intact bond (1/s): with the load ratio eta = 1 + bond_yield at zero damage (eta = 1 on
// the intact yield surface), dD/dt = rate * ((eta - eta0) / (1 - eta0))^p for eta > eta0, else 0.
// A bond held at a constant load ratio eta fails when D reaches 1 or when the shrunken surface meets the
// load, whichever first; at eta = 1 - 0 it fails after about 1/rate seconds.
inline double damage_rate(const BondLaw& b, double fn_tension, double ft, double m) {
  if (b.damage_rate <= 0.0) return 0.0;
  const double eta = 1.0 + bond_yield(b, fn_tension, ft, m, 0.0);
  if (eta <= b.damage_threshold) return 0.0;
  return b.damage_rate * std::pow((eta - b.damage_threshold) / (1.0 - b.damage_threshold), b.damage_exponent);
}

// Time (s) an intact bond has left at its present loads held: D grows at damage_rate until the shrunken
// yield surface meets the load, at the D_c that solves F_n s + (F_t^2 + (M/l)^2) s^2 = 1 for s = 1/(C (1 - D_c))
// (D_c = 1 when no such s exists, as under pure compression). +inf when the bond does not age, 0 when it is
// already at its limit. This is what makes a quiet cavity stable or not under subcritical damage: a vault
// whose bonds still age fails later, however still it looks now.
inline double bond_remaining_life(const BondLaw& b, double fn_tension, double ft, double m, double damage) {
  const double rate = damage_rate(b, fn_tension, ft, m);
  if (!(rate > 0.0)) return INFINITY;
  const double a = ft * ft + (m / b.moment_arm) * (m / b.moment_arm);
  double d_crit = 1.0;
  if (a > 0.0) {
    const double s = (-fn_tension + std::sqrt(fn_tension * fn_tension + 4.0 * a)) / (2.0 * a);
    d_crit = std::clamp(1.0 - 1.0 / (s * b.strength), 0.0, 1.0);
  } else if (fn_tension > 0.0) {
    d_crit = std::clamp(1.0 - fn_tension / b.strength, 0.0, 1.0);
  }
  return std::max(0.0, d_crit - damage) / rate;
}

}  // namespace suffosion::dem
