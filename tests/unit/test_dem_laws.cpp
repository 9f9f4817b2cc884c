// Contact and bond laws of the discrete elements: restitution, contact time, bond failure on its surface.
#include <catch2/catch.hpp>

#include <cmath>

#include "solver/core/error.hpp"
#include "solver/dem/system.hpp"

using namespace suffosion::dem;

namespace {

constexpr double r0 = 1.5e-3, rho_s = 2500.0;

DemConfig no_gravity(double dt) {
  DemConfig c;
  c.gravity = {0.0, 0.0};
  c.time_step = dt;
  c.contact.kn = 4e6;
  c.contact.kt = 1e6;
  c.contact.mu = 0.0;
  c.contact.tangential = TangentialModel::viscous_coulomb;
  c.bond.kn = 4e6;
  c.bond.kt = 1e6;
  c.bond.zeta = 0.0;
  c.bond.strength = 10.0;
  c.bond.moment_arm = r0;
  return c;
}

// Two equal disks at distance d on the x axis.
Grains pair_at(double d) {
  Grains g;
  g.add(0.0, 0.0, r0, rho_s);
  g.add(d, 0.0, r0, rho_s);
  return g;
}

// Two touching disks, bonded, both driven (velocities prescribed); returns the system.
DemSystem bonded_pair(const DemConfig& c) {
  Grains g = pair_at(2 * r0);
  g.driven = {drive_all, drive_all};
  DemSystem s(g, {}, c);
  REQUIRE(s.bond_contacts(0.01) == 1);
  return s;
}

// Drives the bonded pair until the bond breaks; returns the loads (fn, ft, moment) of the step before the
// break and of the breaking step.
struct Break {
  double fn_before, ft_before, m_before, zeta_before;
  double fn_at, ft_at, m_at, zeta_at;
  long steps;
};
Break drive_to_failure(DemSystem& s, long max_steps = 10000000) {
  Break b{};
  const BondLaw& law = s.config().bond;
  for (long k = 0; k < max_steps; ++k) {
    const Bonds& bd = s.bonds();
    b.fn_before = bd.fn[0], b.ft_before = bd.ft[0], b.m_before = bd.moment[0];
    s.step();
    if (s.bonds().broken[0]) {
      b.fn_at = bd.fn[0], b.ft_at = bd.ft[0], b.m_at = bd.moment[0];
      b.zeta_before = bond_yield(law, b.fn_before, b.ft_before, b.m_before);
      b.zeta_at = bond_yield(law, b.fn_at, b.ft_at, b.m_at);
      b.steps = k + 1;
      return b;
    }
  }
  FAIL("the bond never broke");
  return b;
}

}  // namespace

TEST_CASE("damping ratio and restitution coefficient are inverse", "[unit][dem]") {
  for (double e : {0.1, 0.5, 0.9}) CHECK(restitution_from_damping_ratio(damping_ratio_from_restitution(e)) == Approx(e));
  CHECK(damping_ratio_from_restitution(1.0) == 0.0);
  const double m_star = 0.5 * rho_s * M_PI * r0 * r0;
  const double k = stiffness_from_contact_time(1e-4, m_star, 0.2);
  CHECK(contact_duration(k, m_star, 0.2) == Approx(1e-4));
}

TEST_CASE("two-disk impact: restitution and contact duration match the spring-dashpot formulas",
          "[unit][dem]") {
  // Reference: e = exp(-pi zeta / sqrt(1 - zeta^2)), t_c = pi / sqrt(k/m* - (gamma/2m*)^2). Tolerance 1 %.
  for (double e_target : {0.3, 0.5, 0.9}) {
    DemConfig c = no_gravity(1e-7);
    c.contact.zeta_n = damping_ratio_from_restitution(e_target);
    Grains g = pair_at(2 * r0 + 1e-6);
    g.vx = {0.05, -0.05};
    DemSystem s(g, {}, c);
    long in_contact = 0;
    while (s.grains().vx[0] > 0.0 || s.contacts() > 0) {
      s.step();
      in_contact += s.contacts() > 0;
      REQUIRE(s.steps() < 2000000);
    }
    while (s.contacts() > 0) s.step();
    const double e = (s.grains().vx[1] - s.grains().vx[0]) / 0.1;
    const double m_star = 0.5 * s.grains().mass[0];
    INFO("target e " << e_target << ", measured " << e);
    CHECK(e == Approx(e_target).epsilon(0.01));
    CHECK(double(in_contact) * c.time_step == Approx(contact_duration(c.contact.kn, m_star, c.contact.zeta_n)).epsilon(0.01));
  }
}

TEST_CASE("a bond fails in pure tension at C", "[unit][dem]") {
  DemSystem s = bonded_pair(no_gravity(1e-6));
  s.grains().vx[1] = 1e-3;  // pull j away: the tension grows by kn v dt = 0.004 N/m per step
  const Break b = drive_to_failure(s);
  CHECK(b.fn_before < 10.0);
  CHECK(b.fn_at >= 10.0);
  CHECK(b.fn_at - 10.0 <= 4e6 * 1e-3 * 1e-6 * 1.0001);
}

TEST_CASE("a bond fails in pure shear at C and in pure bending at l C", "[unit][dem]") {
  SECTION("shear: j moves across the bond") {
    DemSystem s = bonded_pair(no_gravity(1e-6));
    s.grains().vy[1] = 1e-3;
    const Break b = drive_to_failure(s);
    // The bond also stretches by xi^2 / (2 d0) as j moves sideways: a tension of 0.07 N/m at failure.
    CHECK(std::abs(b.ft_at) == Approx(10.0).epsilon(0.01));
    CHECK(b.zeta_before < 0.0);
    CHECK(b.zeta_at >= 0.0);
  }
  SECTION("bending: the grains counter-rotate (no tangential slip)") {
    DemSystem s = bonded_pair(no_gravity(1e-6));
    s.grains().omega = {-0.5, 0.5};
    const Break b = drive_to_failure(s);
    CHECK(std::abs(b.ft_at) < 1e-9);
    CHECK(std::abs(b.m_at) == Approx(10.0 * r0).epsilon(1e-3));
    CHECK(b.zeta_at >= 0.0);
  }
}

TEST_CASE("combined loads fail on the yield surface, and a broken bond never heals", "[unit][dem]") {
  DemSystem s = bonded_pair(no_gravity(1e-6));
  s.grains().vx[1] = 0.7e-3;  // tension and shear together
  s.grains().vy[1] = 0.7e-3;
  const Break b = drive_to_failure(s);
  CHECK(b.fn_at > 0.5);
  CHECK(std::abs(b.ft_at) > 0.5);
  CHECK(b.zeta_before < 0.0);
  CHECK(b.zeta_at >= 0.0);
  CHECK(b.zeta_at < 0.01);
  // The break is logged once, at the grains' midpoint at the end of the breaking step.
  REQUIRE(s.bond_breaks().size() == 1);
  CHECK(s.bond_breaks()[0].time == Approx(s.time()));
  CHECK(s.bond_breaks()[0].x == Approx(0.5 * (s.grains().x[0] + s.grains().x[1])));
  CHECK(s.bond_breaks()[0].y == Approx(0.5 * (s.grains().y[0] + s.grains().y[1])));
  CHECK(s.bonds().broken[0] == 1);
  // Push the grains back into contact: repulsion as a contact, the bond stays broken.
  s.grains().vx[1] = -0.05;
  s.grains().vy[1] = 0.0;
  for (int k = 0; k < 400; ++k) s.step();
  CHECK(s.intact_bonds() == 0);
  CHECK(s.contacts() == 1);
  CHECK(s.grains().fx[1] > 0.0);
  CHECK(s.bond_breaks().size() == 1);
  // A grain taken out takes its bond with it; the log of the break stays.
  s.remove_grains({1, 0});
  CHECK(s.bonds().size() == 0);
  CHECK(s.bond_breaks().size() == 1);
}

TEST_CASE("subcritical damage: a bond held at 0.8 C fails at the time the law predicts", "[unit][dem]") {
  DemConfig c = no_gravity(1e-5);
  c.bond.damage_rate = 1.0;        // 1/s
  c.bond.damage_threshold = 0.5;
  c.bond.damage_exponent = 2.0;
  DemSystem s = bonded_pair(c);
  s.grains().x[1] += 0.8 * 10.0 / 4e6;  // tension 0.8 C, held
  s.moved();
  // dD/dt = ((0.8 - 0.5) / 0.5)^2 = 0.36 /s; the surface shrunk by (1 - D) meets the load at D = 0.2:
  // failure at t = 0.2 / 0.36 = 0.556 s.
  // The remaining life the law predicts before the first step, from the bond's own loads.
  CHECK(bond_remaining_life(c.bond, 8.0, 0.0, 0.0, 0.0) == Approx(0.2 / 0.36));
  const DemSystem::BondAgeing start = s.bond_ageing(-1.0, 1.0);
  CHECK(start.bonds == 1);
  CHECK(start.failure_rate == Approx(0.36 / 0.2).epsilon(1e-3));
  CHECK(s.bond_ageing(1.0, 2.0).bonds == 0);  // outside the zone asked for
  for (int k = 0; k < 70000 && !s.bonds().broken[0]; ++k) s.step();
  REQUIRE(s.bonds().broken[0]);
  CHECK(s.time() == Approx(0.2 / 0.36).epsilon(2e-3));
  // Below the threshold the bond does not age.
  DemSystem held = bonded_pair(c);
  held.grains().x[1] += 0.4 * 10.0 / 4e6;
  held.moved();
  held.run(10000);
  CHECK(held.bonds().damage[0] == 0.0);
  CHECK(held.intact_bonds() == 1);
  CHECK(held.bond_ageing(-1.0, 1.0).bonds == 0);
  CHECK(held.bond_ageing(-1.0, 1.0).failure_rate == 0.0);
  CHECK(std::isinf(bond_remaining_life(c.bond, 4.0, 0.0, 0.0, 0.0)));
  // Tension and shear (0.3 C and 0.5 C: load ratio 0.55, dD/dt = 0.01 /s): the life ends where the shrunken
  // surface meets the load, D_c = 1 - 1/u with 0.3 u + 0.25 u^2 = 1.
  const double u = (-0.3 + std::sqrt(0.09 + 1.0)) / 0.5, d_c = 1.0 - 1.0 / u;
  const double life = bond_remaining_life(c.bond, 3.0, 5.0, 0.0, 0.1);
  CHECK(life == Approx((d_c - 0.1) / 0.01));
  CHECK(bond_yield(c.bond, 3.0, 5.0, 0.0, d_c) == Approx(0.0).margin(1e-12));
}

TEST_CASE("a time step above the critical one is refused with the largest allowed step", "[unit][dem]") {
  DemConfig c = no_gravity(1e-4);  // m = 0.0177 kg/m: 0.15 * 2 sqrt(m / 4e6) = 2.0e-5 s
  try {
    DemSystem s(pair_at(3 * r0), {}, c);
    FAIL("accepted");
  } catch (const suffosion::SceneError& e) {
    CHECK(e.where() == "dem.time_step");
    CHECK_THAT(e.fix(), Catch::Contains("at most 1.99"));
  }
  c.time_step = 1e-5;
  c.bond.kn = 4e8;  // bonds a hundred times stiffer: refused when they are made
  DemSystem s(pair_at(2 * r0), {}, c);
  CHECK_THROWS_WITH(s.bond_contacts(0.01), Catch::Contains("bond"));
}
