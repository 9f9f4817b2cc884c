// Validation of the discrete elements against analytic results (issue 3); each case states its reference
// and its tolerance.
#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "verify/dem_cases.hpp"

using namespace suffosion::verify;

TEST_CASE("an undamped contact conserves energy over 100 impacts", "[validation][dem]") {
  // Reference: elastic impacts return all kinetic energy. Velocity Verlet at dt = t_c/20 keeps the
  // change within 1e-3 after 100 impacts (measured 3.4e-4), at t_c/50 within 1e-4 (measured 5.5e-6).
  CHECK(std::abs(bouncing_energy_error(100, 0.05)) < 1e-3);
  CHECK(std::abs(bouncing_energy_error(100, 0.02)) < 1e-4);
}

TEST_CASE("the integrator converges at second order on a vibrating bonded lattice", "[validation][dem]") {
  // Reference: the same run at a 16x finer step. Observed order over dt = 0.05 ... 0.0125 dt_crit in
  // [1.8, 2.2].
  std::vector<double> dt, err;
  for (double f : {0.05, 0.025, 0.0125}) {
    const auto r = lattice_vibration(f);
    dt.push_back(f);
    err.push_back(r.position_error);
  }
  const double order = -observed_order(dt, err);
  INFO("observed order " << order);
  CHECK(order > 1.8);
  CHECK(order < 2.2);
}

TEST_CASE("a step far above the critical one stops with a clear error", "[validation][dem]") {
  CHECK_THROWS_AS(lattice_vibration(0.4), suffosion::InstabilityError);
}

TEST_CASE("an ideal bonded hexagonal lattice fails at the lattice formulas", "[validation][dem]") {
  // Reference: sigma_t = C/(sqrt(3) r) along a row, sqrt(3) C/(2 r) across (derived in dem_cases.hpp).
  // Tolerance 0.5 % (measured -0.02 % and +0.03 %).
  const auto along = hexagonal_strength(true);
  const auto across = hexagonal_strength(false);
  INFO("along " << along.peak_stress << " / " << along.reference << ", across " << across.peak_stress << " / "
                << across.reference);
  CHECK(std::abs(along.relative_error) < 5e-3);
  CHECK(std::abs(across.relative_error) < 5e-3);
}
