#include "solver/sim/sinkhole_model.hpp"

#include "solver/sim/resources.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "solver/core/error.hpp"

namespace suffosion::sim {

std::unique_ptr<units::UnitSystem> check_sinkhole_scene(scene::SinkholeScene& s, std::ostream& log) {
  std::unique_ptr<units::UnitSystem> u;
  double dt = s.dem_time_step * s.dem_substeps;  // a dry step is dem_substeps DEM steps, as a wet one
  // Units, with the limits, from the scene as it is now (its fields may have been edited since
  // it was read).
  if (s.fluid) {
    s.units.pressure_scale_si = std::abs(s.inlet_pressure - s.outlet_pressure);
    s.units.grain_diameter_si = 2.0 * s.mean_radius;
    units::UnitKeys keys;
    keys.speed = "lattice.lattice_speed";
    keys.velocity_scale = "fluid.velocity_scale";
    keys.pressure_scale = "fluid.inlet_pressure";
    u = std::make_unique<units::UnitSystem>(s.units, keys);
    if (s.raise_speed) {
      std::string note;
      *u = u->with_raised_speed(s.limits, note);
      s.units = u->inputs();
      if (!note.empty()) log << "note: " << note << "\n";
    }
    u->check(s.limits);
    for (const auto& w : u->warnings(s.limits)) log << "warning: " << w << "\n";
    dt = u->dt_si();
  }
  // The DEM step is the step over the sub-steps, and must pass the DEM's check for the lightest grain.
  const double dem_dt = dt / s.dem_substeps;
  const double r_min = s.mean_radius * (1 - s.radius_spread);
  const double m_min = s.solid_density * M_PI * r_min * r_min;
  const double dt_max = dem::DemConfig{}.safety * 2.0 * std::sqrt(m_min / s.normal_stiffness);
  if (dem_dt > dt_max)
    throw SceneError(s.source + (s.fluid ? ": dem.substeps" : ": dem.time_step"),
                     "the DEM step " + std::to_string(dem_dt) + " s exceeds the largest stable " +
                         std::to_string(dt_max) + " s for the lightest grain",
                     s.fluid ? "raise dem.substeps to at least " + std::to_string(int(std::ceil(dt / dt_max))) +
                                   " or lower dem.normal_stiffness"
                             : "lower dem.time_step to " + std::to_string(dt_max) + " s or less");
  if (s.deposition_step > dt_max)
    throw SceneError(s.source + ": sample.deposition_step",
                     "the deposition's DEM step " + std::to_string(s.deposition_step) + " s exceeds the largest stable " +
                         std::to_string(dt_max) + " s for the lightest grain",
                     "lower sample.deposition_step to " + std::to_string(dt_max) + " s or less");
  check_memory(s, estimate_resources(s, u.get(), 1));  // before anything is allocated
  return u;
}

template <class T>
SinkholeModel<T>::SinkholeModel(scene::SinkholeScene sc, std::ostream& log, CheckpointReader* resume)
    : scene_(std::move(sc)) {
  scene::SinkholeScene& s = scene_;
  units_ = check_sinkhole_scene(s, log);
  dt_ = units_ ? units_->dt_si() : s.dem_time_step * s.dem_substeps;

  // The grains' laws.
  dem::DemConfig dc;
  dc.contact.kn = s.normal_stiffness;
  dc.contact.kt = s.stiffness_ratio * s.normal_stiffness;
  dc.contact.zeta_n = dem::damping_ratio_from_restitution(s.restitution);
  dc.contact.mu = s.friction;
  dc.bond.kn = s.normal_stiffness;
  dc.bond.kt = dc.contact.kt;
  dc.bond.strength = s.bond_strength();
  dc.bond.moment_arm = s.moment_arm > 0 ? s.moment_arm : s.mean_radius;
  dc.bond.damage_rate = s.damage_rate;
  dc.bond.damage_threshold = s.damage_threshold;
  dc.bond.damage_exponent = s.damage_exponent;
  dc.solid_density = s.solid_density;
  dc.time_step = dt_ / s.dem_substeps;

  // The sample: deposited dry with its own step (the same packing whatever the lattice), trimmed to H,
  // bonded, then placed on the floor (and immersed).
  dem::DemConfig deposition = dc;
  deposition.time_step = s.deposition_step;
  const scene::PackingSpec ps =
      scene::unbonded_sample(s.length, s.height, s.mean_radius, s.radius_spread, s.seed, deposition);
  dem::Grains grains;  // a resumed run takes its grains from the checkpoint
  if (resume)
    resume->get(packing_), resume->get(steps_), resume->get(eroded_mass_), resume->get(bonds_initial_),
        resume->get(grains_initial_);
  else
    grains = scene::make_packing(ps, &packing_).grains();
  floor_y_ = s.conduit_height + s.wall_thickness;
  const double top = s.total_height();
  if (!resume)
    for (double& y : grains.y) y += floor_y_;
  left_ = 0.5 * (s.length - s.orifice), right_ = 0.5 * (s.length + s.orifice);
  // The floor slab (top, the orifice's two sides, and its underside: grains swept sideways in the conduit
  // would otherwise rise into the slab the fluid sees as solid, squeezing the fluid out at many m/s) and the
  // side walls.
  std::vector<dem::Wall> walls = {{0.0, floor_y_, left_, floor_y_},
                                  {right_, floor_y_, s.length, floor_y_},
                                  {left_, s.conduit_height, left_, floor_y_},
                                  {right_, s.conduit_height, right_, floor_y_},
                                  {0.0, s.conduit_height, left_, s.conduit_height},
                                  {right_, s.conduit_height, s.length, s.conduit_height},
                                  {0.0, 0.0, 0.0, top},
                                  {s.length, 0.0, s.length, top}};
  dc.fluid_density = s.fluid ? s.units.fluid_density_si : 0.0;
  dem_ = std::make_unique<dem::DemSystem>(std::move(grains), walls, dc);
  if (resume) {
    dem_->load(*resume);
  } else {
    if (s.bonded()) bonds_initial_ = dem_->bond_contacts(ps.bond_gap);
    grains_initial_ = dem_->grains().size();
  }
  log << (resume ? "resumed sample: " : "sample: ") << packing_.grains << " grains (solid fraction " << packing_.solid_fraction << "), "
      << bonds_initial_ << " bonds, C = " << s.bond_strength() << " N/m (Coh = " << s.cohesion() << ")\n";
  if (!s.fluid) {
    log << "dry scene: no fluid, " << s.dem_substeps << " DEM steps of " << dc.time_step << " s per step\n";
    return;
  }

  // The fluid: inlet at the top, outlet at the conduit's bottom, side walls; the floor with its orifice.
  const double dx = units_->dx_si();
  lbm::LatticeConfig lc;
  lc.nx = int(std::lround(s.length / dx));
  lc.ny = int(std::lround(top / dx));
  lc.omega_plus = units_->omega_plus();
  lc.omega_minus = units_->omega_minus();
  lc.interpolated_bounce_back = s.interpolated_bounce_back;
  lc.smagorinsky = s.smagorinsky;
  lc.sides[3].type = lbm::SideType::pressure;
  lc.sides[3].density = inlet_density(0.0);
  lc.sides[2].type = lbm::SideType::pressure;
  lc.sides[2].density = 1.0 + units_->pressure_to_density(s.outlet_pressure);
  lattice_ = std::make_unique<lbm::Lattice<T>>(lc);
  for (int y = 0; y < lc.ny; ++y) {
    const double py = (y + 0.5) * dx;
    if (py < s.conduit_height || py > floor_y_) continue;
    if (orifice_row_ < 0) orifice_row_ = y;
    for (int x = 0; x < lc.nx; ++x) {
      const double px = (x + 0.5) * dx;
      if (px < left_ || px > right_) lattice_->set_solid(x, y, true);
    }
  }
  lattice_->initialise(1.0, 0.0, 0.0);
  coupling::CouplingConfig cc;
  cc.dx_si = dx;
  cc.dt_si = dt_;
  cc.fluid_density_si = s.units.fluid_density_si;
  cc.origin_x_si = cc.origin_y_si = 0.5 * dx;
  cc.hydraulic_ratio = s.hydraulic_ratio;
  cc.dem_substeps = s.dem_substeps;
  cc.force_relaxation = s.force_relaxation;
  cc.fill_dead_ends = s.fill_dead_ends;
  cc.average_wall_velocity = s.average_wall_velocity;
  coupler_ = std::make_unique<coupling::Coupler<T>>(*lattice_, *dem_, cc);
  if (resume) {  // after the coupler's own set-up, which the checkpoint overrides
    lattice_->load(*resume);
    coupler_->load(*resume);
  }
  log << "lattice " << lc.nx << " x " << lc.ny << " nodes (" << (sizeof(T) == 4 ? "float" : "double")
      << "), dt = " << dt_ << " s, " << s.dem_substeps << " DEM steps per LBM step\n";
}

template <class T>
void SinkholeModel<T>::save(CheckpointWriter& out) const {
  out.put(packing_), out.put(steps_), out.put(eroded_mass_), out.put(bonds_initial_), out.put(grains_initial_);
  dem_->save(out);
  if (lattice_) {
    lattice_->save(out);
    coupler_->save(out);
  }
}

// The inlet pressure rises linearly from the outlet's over ramp_time: a step would send a pressure front of
// the full load through the cover at the speed of sound.
template <class T>
double SinkholeModel<T>::inlet_density(double t) const {
  const scene::SinkholeScene& s = scene_;
  const double ramp = s.ramp_time > 0 ? std::min(1.0, t / s.ramp_time) : 1.0;
  return 1.0 + units_->pressure_to_density(s.outlet_pressure + ramp * (s.inlet_pressure - s.outlet_pressure));
}

template <class T>
void SinkholeModel<T>::step() {
  ++steps_;
  if (coupler_) {
    lattice_->set_side_density(lbm::Side::north, inlet_density(time()));
    coupler_->step();
  } else {
    dem_->run(scene_.dem_substeps);
  }
  // Grains at the conduit's bottom leave the model: eroded.
  const dem::Grains& g = dem_->grains();
  std::vector<std::uint8_t> keep(g.size(), 1);
  bool any = false;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g.y[k] < 2.0 * g.r[k]) keep[k] = 0, any = true, eroded_mass_ += g.mass[k];
  if (!any) return;
  if (coupler_) coupler_->remove_grains(keep);
  else dem_->remove_grains(keep);
}

template <class T>
double SinkholeModel<T>::surface_level() const {
  double s = 0.0;
  const dem::Grains& g = dem_->grains();
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g.x[k] > left_ && g.x[k] < right_ && g.y[k] > floor_y_) s = std::max(s, g.y[k] + g.r[k] - floor_y_);
  return s;
}

template <class T>
double SinkholeModel<T>::damage_front() const {
  double h = 0.0;
  const dem::Grains& g = dem_->grains();
  const dem::Bonds& b = dem_->bonds();
  for (std::size_t q = 0; q < b.size(); ++q) {
    if (!b.broken[q]) continue;
    const auto i = std::size_t(b.i[q]), j = std::size_t(b.j[q]);
    const double mx = 0.5 * (g.x[i] + g.x[j]), my = 0.5 * (g.y[i] + g.y[j]);
    if (mx > left_ && mx < right_) h = std::max(h, my - floor_y_);
  }
  return h;
}

template <class T>
double SinkholeModel<T>::orifice_flux() const {
  if (!lattice_) return 0.0;
  double q = 0.0;
  for (int x = 0; x < lattice_->nx(); ++x)
    if (!lattice_->is_solid(x, orifice_row_)) q -= lattice_->moments(x, orifice_row_).uy;
  return q * units_->inputs().lattice_speed_si * units_->dx_si();
}

template class SinkholeModel<float>;
template class SinkholeModel<double>;

}  // namespace suffosion::sim
