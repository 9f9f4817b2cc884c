#include "solver/analysis/groups.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/units/cohesion_number.hpp"

namespace suffosion::analysis {

namespace {
void require(bool ok, const char* quantity, double value, const char* range) {
  if (!ok) throw std::invalid_argument(std::string(quantity) + " = " + std::to_string(value) + ": must be " + range);
}
}  // namespace

double macro_cohesion(double bond_strength, double kappa, double grain_diameter) {
  return kappa * bond_strength / grain_diameter;
}

double bond_strength_for_cohesion(double cohesion, double kappa, double grain_diameter) {
  return cohesion * grain_diameter / kappa;
}

Groups groups(const CoverQuantities& q) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  require(positive(q.cover_thickness), "cover thickness H (m)", q.cover_thickness, "finite and > 0");
  require(std::isfinite(q.porosity) && q.porosity >= 0.0 && q.porosity < 1.0, "porosity n", q.porosity, "in [0, 1)");
  require(positive(q.fluid_density), "fluid density (kg/m^3)", q.fluid_density, "finite and > 0");
  require(std::isfinite(q.solid_density) && q.solid_density > q.fluid_density, "solid density (kg/m^3)",
          q.solid_density, "finite and above the fluid's");
  require(positive(q.gravity), "gravity (m/s^2)", q.gravity, "finite and > 0");
  require(std::isfinite(q.excess_pressure), "excess pressure (Pa)", q.excess_pressure, "finite");
  require(positive(q.conduit_width), "conduit width (m)", q.conduit_width, "finite and > 0");
  require(positive(q.grain_diameter), "grain diameter (m)", q.grain_diameter, "finite and > 0");
  require(positive(q.bond_strength), "bond strength C (N/m)", q.bond_strength, "finite and > 0");
  require(positive(q.kappa), "kappa", q.kappa, "finite and > 0");
  Groups g;
  const double submerged = (q.solid_density - q.fluid_density) * q.gravity;
  g.buoyant_unit_weight = (1.0 - q.porosity) * submerged;
  g.macro_cohesion = macro_cohesion(q.bond_strength, q.kappa, q.grain_diameter);
  const double weight = g.buoyant_unit_weight * q.cover_thickness;  // Pa
  g.pressure = q.excess_pressure / weight;
  g.conduit = q.conduit_width / q.cover_thickness;
  g.cohesion = g.macro_cohesion / weight;
  g.trapdoor = g.macro_cohesion / (g.buoyant_unit_weight * q.conduit_width);
  g.cohesion_number =
      units::cohesion_number(q.bond_strength, q.solid_density, q.fluid_density, q.gravity, 0.5 * q.grain_diameter);
  g.thickness_in_grains = q.cover_thickness / q.grain_diameter;
  g.pressure_thickness = q.excess_pressure * q.cover_thickness;
  g.pressure_thickness_per_bond = g.pressure_thickness / q.bond_strength;
  return g;
}

}  // namespace suffosion::analysis
