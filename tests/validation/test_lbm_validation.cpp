// Validation of the fluid solver against analytic and published results. Each case states its
// reference and its tolerance; [long] cases run on demand (ctest -L long).
#include <catch2/catch.hpp>

#include "solver/verify/lbm_cases.hpp"

using namespace suffosion::verify;

TEST_CASE("force-driven Poiseuille with Lambda = 3/16 matches the parabola to round-off", "[validation][lbm]") {
  // Reference: u(y) = G y (h - y) / (2 rho nu) with the walls half-way between nodes. TRT with Lambda = 3/16
  // and Guo forcing is exact for this flow (Ginzburg & d'Humieres 2003), so double reaches ~1e-14 and float
  // its storage round-off.
  for (int h : {8, 16}) {
    const auto d = poiseuille_force(h, Precision::dual);
    INFO("h = " << h << ", double max error " << d.max_error);
    CHECK(d.max_error < 1e-12);
    const auto f = poiseuille_force(h, Precision::single);
    INFO("float max error " << f.max_error);
    CHECK(f.max_error < 5e-5);
  }
  // Another Lambda is not exact: the wall sits off half-way, an error of order 1/h^2 (a check that the
  // round-off result above is not a property of any parameter).
  const auto other = poiseuille_force(8, Precision::dual, 1.0 / 4.0, 1.2);
  CHECK(other.max_error > 1e-4);
}

TEST_CASE("pressure-driven Poiseuille (Zou-He) matches the parabola up to the O(u^2) inertia term",
          "[validation][lbm]") {
  // Reference: the same parabola at the local pressure gradient. The weakly compressible flow accelerates
  // along the channel (rho u is constant, rho falls), which adds rho u du/dx ~ 3 u^2 of the gradient:
  // the error must be below 2e-3 at u_max = 0.02 and fall as u_max^2 (factor 4 when u_max halves).
  const auto a = poiseuille_pressure(8, Precision::dual, 3.0 / 16.0, 0.9, 0.02);
  const auto b = poiseuille_pressure(8, Precision::dual, 3.0 / 16.0, 0.9, 0.01);
  INFO("max errors " << a.max_error << " and " << b.max_error);
  CHECK(a.max_error < 2e-3);
  CHECK(a.max_error / b.max_error == Approx(4.0).epsilon(0.1));
}

TEST_CASE("Taylor-Green vortex decay converges at second order in dx", "[validation][lbm]") {
  // Reference: u = u0 exp(-2 nu k^2 t) (periodic box), diffusive scaling. Observed order from n = 16..128
  // must lie within [1.9, 2.2], in double and in float.
  for (Precision p : {Precision::dual, Precision::single}) {
    std::vector<double> n, e;
    for (int size : {16, 32, 64, 128}) {
      const auto r = taylor_green(size, p);
      n.push_back(size);
      e.push_back(r.l2_error);
    }
    const double order = observed_order(n, e);
    INFO("observed order " << order);
    CHECK(order > 1.9);
    CHECK(order < 2.2);
    CHECK(e.back() < 3e-4);
  }
}

TEST_CASE("cylinder-array permeability within 3 % of Sangani & Acrivos at 20 nodes per diameter",
          "[validation][lbm]") {
  // Reference: Sangani & Acrivos 1982, exact drag of square arrays (and, where it holds, their formula).
  for (double c : {0.1, 0.2}) {
    const auto r = cylinder_array(20, c, Precision::dual);
    INFO("c = " << c << ": K/a^2 = " << r.k_over_a2 << ", exact " << r.exact << ", formula " << r.formula);
    CHECK(std::abs(r.error_exact) < 0.03);
    CHECK(std::abs(r.error_formula) < 0.03);
  }
  // c = 0.3: the staircase cylinder needs 40 nodes per diameter for 3 % (5.4 % at 20); the formula itself
  // is 14 % above the exact value there, so only the exact value is a reference.
  const auto r = cylinder_array(40, 0.3, Precision::dual);
  INFO("c = 0.3: K/a^2 = " << r.k_over_a2 << ", exact " << r.exact);
  CHECK(std::abs(r.error_exact) < 0.03);
}

TEST_CASE("permeability converges with resolution (long form)", "[validation][lbm][long]") {
  // At c = 0.1 the error against the exact value must shrink from 10 to 40 nodes per diameter and stay
  // within 1.5 % at 40 and 80.
  const auto a = cylinder_array(10, 0.1, Precision::dual);
  const auto b = cylinder_array(40, 0.1, Precision::dual);
  const auto c = cylinder_array(80, 0.1, Precision::dual);
  CHECK(std::abs(b.error_exact) < std::abs(a.error_exact));
  CHECK(std::abs(b.error_exact) < 0.015);
  CHECK(std::abs(c.error_exact) < 0.015);
}
