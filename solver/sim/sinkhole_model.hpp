#pragma once
// The state of a sinkhole simulation and its step, apart from the outputs (sinkhole_run writes those):
// the sample (deposited dry, trimmed to H, bonded, placed on the floor with its orifice), the fluid (when
// the scene has one) coupled to it, the inlet ramp and the erosion at the conduit's bottom.
//
// What a scene does not need is not made: a dry scene (physics.fluid = false) has no lattice and no
// coupler, and its step is one DEM step; a cohesionless one (Coh = 0 or physics.bonds = false) has no bonds.
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include "solver/core/checkpoint.hpp"
#include "solver/coupling/coupler.hpp"
#include "solver/dem/system.hpp"
#include "solver/lbm/lattice.hpp"
#include "solver/scene/packing.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "solver/units/unit_system.hpp"

namespace suffosion::sim {

// The checks a sinkhole scene passes before anything is allocated: the units of a wet scene (tau, Mach
// number, compressibility; a raised lattice speed is written back into the scene, and notes go to `log`) and
// the DEM step against the lightest grain. Returns the unit system, null for a dry scene. SceneError /
// UnitsError with the key and the fix.
std::unique_ptr<units::UnitSystem> check_sinkhole_scene(scene::SinkholeScene& scene, std::ostream& log);

template <class T>
class SinkholeModel {
 public:
  // Checks the units (fluid scenes) and the DEM step; SceneError / UnitsError with the key and the fix.
  // Notes (a raised lattice speed, warnings) go to `log`.
  // With `resume`, the state is read from a checkpoint written by save() for the same scene, instead of
  // depositing a new sample.
  SinkholeModel(scene::SinkholeScene scene, std::ostream& log, CheckpointReader* resume = nullptr);
  void save(CheckpointWriter& out) const;

  void step();  // one LBM step with its DEM sub-steps (dry: one DEM step), then the erosion

  const scene::SinkholeScene& scene() const { return scene_; }  // as run: a raised lattice speed included
  const units::UnitSystem* units() const { return units_.get(); }  // null when dry
  const dem::DemSystem& dem() const { return *dem_; }
  const lbm::Lattice<T>* lattice() const { return lattice_.get(); }  // null when dry
  // The lattice to step on its own (the coupled benchmark's pure-fluid step with the model's mask); the model
  // is out of step with its fluid after that.
  lbm::Lattice<T>* mutable_lattice() { return lattice_.get(); }
  const coupling::Coupler<T>* coupler() const { return coupler_.get(); }
  const scene::PackingReport& packing() const { return packing_; }

  double dt() const { return dt_; }  // s, one step
  std::int64_t steps() const { return steps_; }
  double time() const { return double(steps_) * dt_; }
  double floor_y() const { return floor_y_; }
  double orifice_left() const { return left_; }
  double orifice_right() const { return right_; }

  // Observables, in m above the floor over the orifice zone (surface, front), kg/m, m^2/s per m.
  double surface_level() const;   // top of the grains
  double damage_front() const;    // highest broken bond
  double orifice_flux() const;    // fluid through the orifice, downwards positive (0 when dry)
  // The ageing bonds of the zone a sinkhole over this orifice could take: within orifice/2 + H of its axis
  // (the paper's widest collapses are about H wide).
  dem::DemSystem::BondAgeing bond_ageing() const {
    const double reach = 0.5 * (right_ - left_) + scene_.height;
    return dem_->bond_ageing(0.5 * (left_ + right_) - reach, 0.5 * (left_ + right_) + reach);
  }
  double eroded_mass() const { return eroded_mass_; }
  std::size_t bonds_initial() const { return bonds_initial_; }
  std::size_t grains_initial() const { return grains_initial_; }

 private:
  double inlet_density(double t) const;

  scene::SinkholeScene scene_;
  std::unique_ptr<units::UnitSystem> units_;
  scene::PackingReport packing_;
  std::unique_ptr<dem::DemSystem> dem_;
  std::unique_ptr<lbm::Lattice<T>> lattice_;
  std::unique_ptr<coupling::Coupler<T>> coupler_;
  double dt_ = 0.0, floor_y_ = 0.0, left_ = 0.0, right_ = 0.0;
  int orifice_row_ = -1;
  std::int64_t steps_ = 0;
  double eroded_mass_ = 0.0;
  std::size_t bonds_initial_ = 0, grains_initial_ = 0;
};

extern template class SinkholeModel<float>;
extern template class SinkholeModel<double>;

}  // namespace suffosion::sim
