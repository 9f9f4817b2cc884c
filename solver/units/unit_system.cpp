#include "solver/units/unit_system.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/core/error.hpp"

namespace suffosion::units {

namespace {
std::string fmt(double v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}
}  // namespace

UnitSystem::UnitSystem(const UnitInputs& in, UnitKeys keys) : in_(in), keys_(std::move(keys)) {
  auto positive = [](double v, const std::string& key, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw UnitsError(key, std::string(what) + " must be a positive number, got " + fmt(v),
                       "set " + key + " to a positive value");
  };
  positive(in_.nodes_per_diameter, keys_.dx, "the grain diameter in nodes");
  positive(in_.grain_diameter_si, keys_.dx, "the grain diameter");
  positive(in_.lattice_speed_si, keys_.speed, "the lattice speed");
  positive(in_.viscosity_si, keys_.viscosity, "the viscosity");
  positive(in_.fluid_density_si, "fluid.density", "the fluid density");
  positive(in_.magic, keys_.magic, "the TRT magic parameter");
  dx_si_ = in_.grain_diameter_si / in_.nodes_per_diameter;
  dt_si_ = dx_si_ / in_.lattice_speed_si;
  nu_lb_ = in_.viscosity_si * dt_si_ / (dx_si_ * dx_si_);
  tau_ = 3.0 * nu_lb_ + 0.5;
}

double UnitSystem::omega_minus() const { return 1.0 / (0.5 + in_.magic / (tau_ - 0.5)); }
double UnitSystem::acoustic_mach() const { return std::sqrt(3.0) * lattice_velocity(); }
double UnitSystem::compressibility() const { return pressure_to_density(in_.pressure_scale_si); }

double UnitSystem::pressure_to_density(double p_si) const {
  const double c = in_.lattice_speed_si;
  return p_si / (in_.fluid_density_si * c * c / 3.0);
}
double UnitSystem::density_to_pressure(double d_rho) const {
  const double c = in_.lattice_speed_si;
  return d_rho * in_.fluid_density_si * c * c / 3.0;
}

double UnitSystem::min_lattice_speed_si(const UnitLimits& limits) const {
  // u_lb = U/c <= max  ->  c >= U/max;  dP/(rho c^2/3) <= max  ->  c >= sqrt(3 dP / (rho max)).
  const double by_mach = in_.velocity_scale_si / limits.max_lattice_velocity;
  const double by_compressibility =
      std::sqrt(3.0 * in_.pressure_scale_si / (in_.fluid_density_si * limits.max_compressibility));
  return std::max(by_mach, by_compressibility);
}

double UnitSystem::max_lattice_speed_si(double tau_min) const {
  // tau = 3 nu dt/dx^2 + 1/2 = 3 nu / (c dx) + 1/2  ->  c <= 3 nu / ((tau_min - 1/2) dx).
  return 3.0 * in_.viscosity_si / ((tau_min - 0.5) * dx_si_);
}

void UnitSystem::check(const UnitLimits& limits) const {
  if (!(tau_ > 0.5))
    throw UnitsError(keys_.speed, "relaxation time tau = " + fmt(tau_, 8) + " <= 1/2: the viscosity is not positive",
                     "lower " + keys_.speed + " to at most " + fmt(max_lattice_speed_si(limits.tau_warning)) +
                         " m/s (tau >= " + fmt(limits.tau_warning) + "), or raise the viscosity or " + keys_.dx);
  if (grid_reynolds() > limits.max_grid_reynolds) {
    const double n_min = in_.nodes_per_diameter * grid_reynolds() / limits.max_grid_reynolds;
    throw UnitsError(keys_.dx,
                     "grid Reynolds number U dx / nu = " + fmt(grid_reynolds()) + " exceeds " +
                         fmt(limits.max_grid_reynolds) + ", where the TRT scheme becomes unstable as tau nears 1/2",
                     "raise " + keys_.dx + " to at least " + fmt(std::ceil(n_min)) + " (dx <= " +
                         fmt(limits.max_grid_reynolds * in_.viscosity_si / in_.velocity_scale_si) +
                         " m), or lower " + keys_.velocity_scale + " if the flow is slower");
  }
  const double c_min = min_lattice_speed_si(limits);
  if (lattice_velocity() > limits.max_lattice_velocity)
    throw UnitsError(keys_.velocity_scale,
                     "lattice velocity u = U/c = " + fmt(lattice_velocity()) + " exceeds " +
                         fmt(limits.max_lattice_velocity) + " (acoustic Mach " + fmt(acoustic_mach()) + ")",
                     "raise " + keys_.speed + " to at least " + fmt(c_min) + " m/s (or let the program do it)");
  if (compressibility() > limits.max_compressibility)
    throw UnitsError(keys_.pressure_scale,
                     "compressibility error dP/(rho c_s^2) = " + fmt(100 * compressibility()) + " % exceeds " +
                         fmt(100 * limits.max_compressibility) + " %",
                     "raise " + keys_.speed + " to at least " + fmt(c_min) + " m/s (or let the program do it)");
}

std::vector<std::string> UnitSystem::warnings(const UnitLimits& limits) const {
  std::vector<std::string> w;
  if (tau_ > 0.5 && tau_ < limits.tau_warning)
    w.push_back("tau = " + fmt(tau_, 6) + " is below " + fmt(limits.tau_warning) +
                ": the scheme is near its stability limit; lower " + keys_.speed + " below " +
                fmt(max_lattice_speed_si(limits.tau_warning)) + " m/s for margin");
  return w;
}

UnitSystem UnitSystem::with_raised_speed(const UnitLimits& limits, std::string& note) const {
  const double c_old = in_.lattice_speed_si;
  const double c_min = min_lattice_speed_si(limits);
  if (c_min <= c_old) {
    note.clear();
    return *this;
  }
  UnitInputs raised = in_;
  raised.lattice_speed_si = c_min * (1.0 + 1e-9);  // just above the bound, away from round-off
  UnitSystem out(raised, keys_);
  note = keys_.speed + " raised from " + fmt(c_old) + " to " + fmt(raised.lattice_speed_si) +
         " m/s to meet the Mach and compressibility limits: " + fmt(raised.lattice_speed_si / c_old, 3) +
         "x the steps per simulated second (tau " + fmt(tau_, 5) + " -> " + fmt(out.tau(), 5) + ")";
  return out;
}

std::string UnitSystem::speed_advice(const LatticeSpeedExcess& excess, const UnitLimits& limits) const {
  if (!(excess.reached > 0.0 && excess.limit > 0.0)) return "";
  const double c = in_.lattice_speed_si, reached_si = velocity_to_si(excess.reached);
  // u = U/c: the speed U reached sits at limit / 1.5 at c' = 1.5 U / limit, rounded up to 0.5 m/s. (The
  // flow at the higher c is not the same flow, and a jet may grow further: hence the margin.)
  const double wanted = std::ceil(2.0 * 1.5 * reached_si / excess.limit) / 2.0;
  const double c_max = max_lattice_speed_si(limits.tau_warning);
  std::string text = "the fluid reached ";
  text += fmt(reached_si, 3);
  text += " m/s there (c = ";
  text += fmt(c);
  text += " m/s): ";
  if (wanted <= c_max) {
    text += "set ";
    text += keys_.speed;
    text += " = ";
    text += fmt(wanted);
    text += " (";
    text += fmt(wanted / c, 3);
    text += "x the steps per simulated second)";
    return text;
  }
  text += keys_.speed;
  text += " would need ";
  text += fmt(wanted);
  text += " m/s, above the ";
  text += fmt(c_max);
  text += " m/s where tau falls to ";
  text += fmt(limits.tau_warning);
  text += ": raise ";
  text += keys_.dx;
  text += " (a finer lattice keeps tau at a higher c), or add lattice.smagorinsky";
  return text;
}

std::string describe_instability(const InstabilityError& e, const UnitSystem& units, const UnitLimits& limits) {
  std::string text = e.what();
  const std::string advice = units.speed_advice(e.speed_excess(), limits);
  if (!advice.empty()) {
    text += "\n  for this scene: ";
    text += advice;
  }
  return text;
}

std::string UnitSystem::report(const UnitLimits& limits) const {
  std::ostringstream s;
  s.precision(6);
  s << "lattice units\n"
    << "  dx                     " << dx_si_ << " m  (" << in_.nodes_per_diameter << " nodes per "
    << in_.grain_diameter_si << " m grain)\n"
    << "  dt                     " << dt_si_ << " s  (c = " << in_.lattice_speed_si << " m/s)\n"
    << "  steps per second       " << 1.0 / dt_si_ << "\n"
    << "  nu_lb                  " << nu_lb_ << "\n"
    << "  tau                    " << tau_ << "  (refused <= 0.5, warned < "
    << limits.tau_warning << ")\n"
    << "  omega+ / omega-        " << omega_plus() << " / " << omega_minus() << "  (Lambda = " << in_.magic << ")\n"
    << "  u_lb = U/c             " << lattice_velocity() << "  (U = " << in_.velocity_scale_si << " m/s, limit "
    << limits.max_lattice_velocity << "; acoustic Mach " << acoustic_mach() << ")\n"
    << "  grid Reynolds U dx/nu  " << grid_reynolds() << "  (limit " << limits.max_grid_reynolds << ")\n"
    << "  dP/(rho c_s^2)         " << 100 * compressibility() << " %  (dP = " << in_.pressure_scale_si
    << " Pa, limit " << 100 * limits.max_compressibility << " %)\n"
    << "  smallest passing c     " << min_lattice_speed_si(limits) << " m/s\n";
  for (const auto& w : warnings(limits)) s << "  warning: " << w << "\n";
  return s.str();
}

}  // namespace suffosion::units
