#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "solver/analysis/groups.hpp"

using namespace suffosion::analysis;

namespace {
// The paper's dropout scene: H = 13.5 cm, 3 mm disks, P = 1 kPa, orifice 4.5 cm, Coh = 95, a 2D packing's
// porosity of 0.18 and the tensile kappa of random packings.
CoverQuantities paper_dropout() {
  CoverQuantities q;
  q.cover_thickness = 0.135;
  q.porosity = 0.18;
  q.solid_density = 2500.0;
  q.fluid_density = 1000.0;
  q.gravity = 9.81;
  q.excess_pressure = 1000.0;
  q.conduit_width = 0.045;
  q.grain_diameter = 3e-3;
  q.bond_strength = 95.0 * 1500.0 * 9.81 * M_PI * 1.5e-3 * 1.5e-3;  // Coh 95
  q.kappa = 0.45;
  return q;
}
}  // namespace

TEST_CASE("the groups of the paper's dropout scene", "[unit][groups]") {
  const Groups g = groups(paper_dropout());
  CHECK(g.buoyant_unit_weight == Approx(0.82 * 1500.0 * 9.81));
  CHECK(g.pressure == Approx(1000.0 / (0.82 * 1500.0 * 9.81 * 0.135)));  // 0.614, the seed's "0.6"
  CHECK(g.conduit == Approx(1.0 / 3.0));
  CHECK(g.cohesion_number == Approx(95.0));
  CHECK(g.macro_cohesion == Approx(0.45 * paper_dropout().bond_strength / 3e-3));
  CHECK(g.cohesion == Approx(g.macro_cohesion / (g.buoyant_unit_weight * 0.135)));
  CHECK(g.trapdoor == Approx(g.cohesion / g.conduit));
  CHECK(g.thickness_in_grains == Approx(45.0));
  CHECK(g.pressure_thickness == Approx(135.0));
}

TEST_CASE("the groups do not move when lengths and stresses are scaled together", "[unit][groups]") {
  // A 13.5 cm model and a 9.45 m cover (s = 70): lengths times s, pressures and cohesion times s, so the
  // bond strength C = c d / kappa times s^2. Only the dimensional P H moves, by s^2.
  const CoverQuantities lab = paper_dropout();
  for (double s : {0.1, 7.0, 70.0, 1000.0}) {
    CoverQuantities field = lab;
    field.cover_thickness *= s;
    field.conduit_width *= s;
    field.grain_diameter *= s;
    field.excess_pressure *= s;
    field.bond_strength *= s * s;
    const Groups a = groups(lab), b = groups(field);
    CHECK(b.pressure == Approx(a.pressure).epsilon(1e-12));
    CHECK(b.conduit == Approx(a.conduit).epsilon(1e-12));
    CHECK(b.cohesion == Approx(a.cohesion).epsilon(1e-12));
    CHECK(b.trapdoor == Approx(a.trapdoor).epsilon(1e-12));
    CHECK(b.cohesion_number == Approx(a.cohesion_number).epsilon(1e-12));
    CHECK(b.thickness_in_grains == Approx(a.thickness_in_grains).epsilon(1e-12));
    CHECK(b.pressure_thickness_per_bond == Approx(a.pressure_thickness_per_bond).epsilon(1e-12));
    CHECK(b.macro_cohesion == Approx(s * a.macro_cohesion).epsilon(1e-12));
    CHECK(b.pressure_thickness == Approx(s * s * a.pressure_thickness).epsilon(1e-12));
  }
}

TEST_CASE("a site's cohesion goes to a bond strength and back, and a field cover is weak beside the model",
          "[unit][groups]") {
  // 10 kPa over a 10 m cover of 0.1 mm grains, a 2 m flood over a 1 m conduit.
  const double c = 10e3, d = 1e-4, kappa = 0.45;
  const double C = bond_strength_for_cohesion(c, kappa, d);
  CHECK(macro_cohesion(C, kappa, d) == Approx(c));
  CoverQuantities site = paper_dropout();
  site.cover_thickness = 10.0;
  site.porosity = 0.4;
  site.solid_density = 2650.0;
  site.excess_pressure = 1000.0 * 9.81 * 2.0;
  site.conduit_width = 1.0;
  site.grain_diameter = d;
  site.bond_strength = C;
  const Groups g = groups(site);
  CHECK(g.macro_cohesion == Approx(c));
  CHECK(g.cohesion == Approx(c / (0.6 * 1650.0 * 9.81 * 10.0)));  // 0.10: inside the field's 0.013-0.44
  CHECK(g.cohesion < groups(paper_dropout()).cohesion / 5.0);    // the model at Coh 95 is 0.89
  CHECK(g.cohesion_number > 1e4);                               // a grain-scale number that does not transfer
}

TEST_CASE("groups refuse a quantity out of its range and name it", "[unit][groups]") {
  const auto refused = [](auto change, const char* name) {
    CoverQuantities q = paper_dropout();
    change(q);
    try {
      groups(q);
      FAIL("accepted: " << name);
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Catch::Contains(name));
    }
  };
  refused([](CoverQuantities& q) { q.cover_thickness = 0.0; }, "cover thickness");
  refused([](CoverQuantities& q) { q.porosity = 1.0; }, "porosity");
  refused([](CoverQuantities& q) { q.solid_density = 900.0; }, "solid density");
  refused([](CoverQuantities& q) { q.excess_pressure = NAN; }, "excess pressure");
  refused([](CoverQuantities& q) { q.conduit_width = -1.0; }, "conduit width");
  refused([](CoverQuantities& q) { q.kappa = INFINITY; }, "kappa");
  refused([](CoverQuantities& q) { q.bond_strength = 0.0; }, "bond strength");
}
