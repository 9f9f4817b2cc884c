// Unit system: the paper's lattice numbers (physics.md section 2) and the refusals.
#include <catch2/catch.hpp>

#include "solver/core/error.hpp"
#include "solver/units/unit_system.hpp"

using suffosion::UnitsError;
using namespace suffosion::units;

namespace {
UnitInputs paper() {
  UnitInputs in;  // r = 1.5 mm, 10 nodes per diameter, c = 10 m/s, nu = 4e-5 m^2/s, rho_f = 1000 kg/m^3
  in.grain_diameter_si = 3e-3;
  in.nodes_per_diameter = 10;
  in.lattice_speed_si = 10;
  in.viscosity_si = 4e-5;
  in.fluid_density_si = 1000;
  return in;
}
}  // namespace

TEST_CASE("paper resolution gives dx = 0.3 mm, dt = 3e-5 s, nu_lb = 0.0133, tau = 0.54", "[unit][units]") {
  UnitSystem u(paper());
  CHECK(u.dx_si() == Approx(3e-4).epsilon(1e-12));
  CHECK(u.dt_si() == Approx(3e-5).epsilon(1e-12));
  CHECK(u.nu_lb() == Approx(4e-5 * 3e-5 / 9e-8).epsilon(1e-12));
  CHECK(u.tau() == Approx(0.54).epsilon(1e-12));
  // Lambda = (1/omega+ - 1/2)(1/omega- - 1/2) = 3/16
  CHECK((1 / u.omega_plus() - 0.5) * (1 / u.omega_minus() - 0.5) == Approx(3.0 / 16.0).epsilon(1e-12));
  u.check();
}

TEST_CASE("compressibility error of the paper's pressures at c = 10 m/s", "[unit][units]") {
  UnitInputs in = paper();
  in.pressure_scale_si = 1000;  // 1 kPa: 1000 / (1000 * 100 / 3) = 3 %
  CHECK(UnitSystem(in).compressibility() == Approx(0.03).epsilon(1e-12));
  in.pressure_scale_si = 9600;  // Fig. 10: 28.8 %
  CHECK(UnitSystem(in).compressibility() == Approx(0.288).epsilon(1e-12));
  // about c = 25 m/s keeps 9.6 kPa near 5 %
  in.lattice_speed_si = 25;
  CHECK(UnitSystem(in).compressibility() == Approx(0.0461).epsilon(1e-3));
}

TEST_CASE("a lattice velocity of 0.3 is refused with the key and the speed that passes", "[unit][units]") {
  UnitInputs in = paper();
  in.velocity_scale_si = 3.0;  // u_lb = 0.3
  UnitSystem u(in);
  CHECK(u.lattice_velocity() == Approx(0.3));
  CHECK(u.acoustic_mach() == Approx(0.3 * std::sqrt(3.0)));
  try {
    u.check();
    FAIL("a lattice velocity of 0.3 was accepted");
  } catch (const UnitsError& e) {
    CHECK(e.where() == "fluid.velocity_scale");
    CHECK_THAT(e.fix(), Catch::Contains("lattice.lattice_speed") && Catch::Contains("30"));
  }
}

TEST_CASE("34 kPa at c = 10 m/s is refused, and raising the speed picks the smallest c that passes", "[unit][units]") {
  UnitInputs in = paper();
  in.pressure_scale_si = 34000;  // 102 % compressibility error
  UnitSystem u(in);
  CHECK(u.compressibility() == Approx(1.02));
  REQUIRE_THROWS_AS(u.check(), UnitsError);
  // c >= sqrt(3 dP / (rho 0.05)) = sqrt(2040) = 45.17 m/s
  CHECK(u.min_lattice_speed_si() == Approx(std::sqrt(2040.0)));
  std::string note;
  UnitSystem raised = u.with_raised_speed({}, note);
  CHECK(raised.inputs().lattice_speed_si == Approx(std::sqrt(2040.0)).epsilon(1e-8));
  CHECK(raised.compressibility() <= 0.05);
  CHECK_NOTHROW(raised.check());
  CHECK_THAT(note, Catch::Contains("4.52") && Catch::Contains("steps"));
  // tau falls to 0.5088 < 0.51: warned, not refused
  CHECK(raised.tau() == Approx(0.5 + 3 * 4e-5 / (std::sqrt(2040.0) * 3e-4)).epsilon(1e-9));
  CHECK(raised.warnings().size() == 1);
}

TEST_CASE("tau = 0.5001 is warned with the speed that restores 0.51, and tau <= 1/2 is refused", "[unit][units]") {
  UnitInputs in = paper();
  // tau - 1/2 = 3 nu / (c dx)  ->  c = 3 nu / (1e-4 dx) gives tau = 0.5001
  in.lattice_speed_si = 3 * 4e-5 / (1e-4 * 3e-4);
  UnitSystem u(in);
  CHECK(u.tau() == Approx(0.5001).epsilon(1e-9));
  CHECK_NOTHROW(u.check());
  REQUIRE(u.warnings().size() == 1);
  CHECK_THAT(u.warnings()[0], Catch::Contains("lattice.lattice_speed") && Catch::Contains("40"));
  // At that tau a flow of 0.1 m/s has a grid Reynolds number U dx / nu = 0.75: allowed. At 8 m/s it is 60.
  in.velocity_scale_si = 10.0;  // 75: refused, with the resolution that passes
  try {
    UnitSystem(in).check();
    FAIL("grid Reynolds number 75 accepted");
  } catch (const UnitsError& e) {
    CHECK(e.where() == "lattice.nodes_per_diameter");
    CHECK_THAT(e.fix(), Catch::Contains("at least 13"));
  }
  in.velocity_scale_si = 0.0;
  in.viscosity_si = 1e-300;  // tau rounds to exactly 1/2
  REQUIRE_THROWS_AS(UnitSystem(in).check(), UnitsError);
}

TEST_CASE("non-positive inputs are refused with their key", "[unit][units]") {
  UnitInputs in = paper();
  in.viscosity_si = -1;
  try {
    UnitSystem u(in);
    FAIL("negative viscosity accepted");
  } catch (const UnitsError& e) {
    CHECK(e.where() == "fluid.viscosity");
  }
}

TEST_CASE("a run past the hard velocity limit is told the lattice speed that would hold it", "[unit][units]") {
  const UnitSystem u(paper());  // c = 10 m/s; tau = 0.51 at c = 3 nu / (0.01 dx) = 40 m/s
  // |u| = 0.41 against 0.4: 4.1 m/s; 1.5 x 4.1 / 0.4 = 15.375, rounded up to 15.5 m/s.
  const std::string held = u.speed_advice({0.41, 0.4});
  CHECK_THAT(held, Catch::Contains("reached 4.1 m/s") && Catch::Contains("set lattice.lattice_speed = 15.5") &&
                       Catch::Contains("1.55x the steps"));
  // 1.2 (12 m/s) would need 45 m/s, past the 40 m/s where tau reaches 0.51: a finer lattice instead.
  const std::string finer = u.speed_advice({1.2, 0.4});
  CHECK_THAT(finer, Catch::Contains("would need 45 m/s") && Catch::Contains("above the 40 m/s") &&
                        Catch::Contains("raise lattice.nodes_per_diameter"));
  CHECK(u.speed_advice({}).empty());  // NaN or negative density: no speed to name
}
