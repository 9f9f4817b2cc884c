// Validation of the discrete elements against analytic results; each case states its reference
// and its tolerance.
#include <catch2/catch.hpp>

#include "solver/core/error.hpp"
#include "solver/scene/packing.hpp"
#include "solver/verify/dem_cases.hpp"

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

TEST_CASE("the paper's 40 cm x 13.5 cm sample (long form)", "[validation][dem][long]") {
  // Deposition of r uniform in [1.2, 1.8] mm into L = 0.40 m, trimmed to H = 0.135 m. The paper reports
  // about 7000 grains; a dense random packing (fraction 0.80-0.86) of these radii holds N = phi L H / <pi r^2>,
  // 6100-6550 grains: the test checks that count and fraction agree with each other and with that range.
  suffosion::scene::PackingSpec s;
  s.dem.contact.kn = 4e6;
  s.dem.contact.kt = 1e6;
  s.dem.contact.zeta_n = suffosion::dem::damping_ratio_from_restitution(0.3);
  s.dem.bond.kn = 4e6;
  s.dem.bond.kt = 1e6;
  s.dem.time_step = 1.5e-5;
  suffosion::scene::PackingReport r;
  suffosion::scene::make_packing(s, &r);
  INFO(r.grains << " grains, solid fraction " << r.solid_fraction);
  const double mean_area = M_PI * 1.5e-3 * 1.5e-3 * (1 + 0.04 / 3);
  CHECK(double(r.grains) == Approx(r.solid_fraction * 0.40 * 0.135 / mean_area).epsilon(0.03));
  CHECK(r.solid_fraction > 0.80);
  CHECK(r.solid_fraction < 0.86);
}
