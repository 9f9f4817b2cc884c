#pragma once
// A system of cohesive disks: grains, walls and bonds, advanced by velocity Verlet. SI, per unit thickness.
//
// Step (velocity Verlet, Allen & Tildesley 2017, sec. 3.2.1):
//   v += F/m dt/2, omega += T/I dt/2;  x += v dt;  (rebuild neighbours if needed);  F = F(x, v);
//   v += F/m dt/2, omega += T/I dt/2.
// The dashpots see the half-step velocity; that keeps the scheme explicit and second order for the
// conservative part (`suffosion verify dem` measures it).
//
// Forces are computed in two passes, race-free and independent of the thread count (bit-identical
// results at any number of threads): each pair and bond writes its force into its own slot, then each grain
// sums its slots in a fixed order from an incidence list. Only what the system holds is computed: a system
// without bonds keeps no bond arrays, damage off costs one test per bond.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/core/checkpoint.hpp"
#include "solver/dem/contact_law.hpp"
#include "solver/dem/grains.hpp"
#include "solver/dem/neighbours.hpp"

namespace suffosion::dem {

struct DemConfig {
  ContactLaw contact;                       // grain-grain and grain-wall contacts
  BondLaw bond;                             // used only when bonds are made
  std::array<double, 2> gravity{0.0, -9.81};  // m/s^2
  double solid_density = 2500.0;            // kg/m^3
  double fluid_density = 0.0;               // kg/m^3; > 0: immersed, grains feel (rho_s - rho_f) g
  double time_step = 1.5e-5;                // s
  double safety = 0.15;                     // dt <= safety * 2 sqrt(m_min / k_max)
  double skin = 0.0;                        // m, neighbour-list skin; 0: 0.2 r_min
  double max_initial_overlap = 0.1;         // refuse grains overlapping by more than this fraction of r_min
};

class DemSystem {
 public:
  // Checks the time step against the critical step of the stiffest contact and throws SceneError
  // (key dem.time_step) with the largest allowed step when it is exceeded; refuses grains that overlap
  // at start by more than max_initial_overlap (their repulsion would fling them apart).
  DemSystem(Grains grains, std::vector<Wall> walls, const DemConfig& config);

  // safety * 2 sqrt(m_min / k_max), k_max the stiffest normal spring (contacts, and bonds when `bonded`).
  static double max_time_step(const Grains& g, const DemConfig& c, bool bonded);

  // Bonds every pair whose gap d - (r_i + r_j) is at most gap_fraction * min(r_i, r_j), at rest length
  // max(d, r_i + r_j); returns the count.
  // Re-checks the time step with the bond stiffness.
  std::size_t bond_contacts(double gap_fraction);

  // Throws InstabilityError when a grain moves more than a quarter of the smallest radius in one step
  // (how a step above the critical one shows first).
  void step();
  void run(std::int64_t steps) {
    for (std::int64_t s = 0; s < steps; ++s) step();
  }
  // Removes the grains whose flag is 0, with their bonds; returns how many were removed.
  std::size_t remove_grains(const std::vector<std::uint8_t>& keep);

  // Checkpoints (core/checkpoint.hpp): the whole state, lists and histories included, so that a resumed
  // run continues bit for bit. load() goes onto a system made from the same scene (walls, configuration).
  void save(CheckpointWriter& out) const;
  void load(CheckpointReader& in);

  const Grains& grains() const { return g_; }
  Grains& grains() { return g_; }  // positions or velocities changed from outside: call moved()
  void moved() {
    rebuild_neighbours();
    compute_forces(0.0);
  }
  const Bonds& bonds() const { return bonds_; }
  std::vector<Wall>& walls() { return walls_; }
  const DemConfig& config() const { return config_; }
  double time() const { return double(steps_) * config_.time_step; }
  std::int64_t steps() const { return steps_; }

  // Intact bonds that age (subcritical damage) with their midpoint in x_min < x < x_max, and the largest
  // 1 / bond_remaining_life among them (1/s; 0 when none ages): the pace at which the next one fails.
  struct BondAgeing {
    std::size_t bonds = 0;
    double failure_rate = 0.0;
  };
  BondAgeing bond_ageing(double x_min, double x_max) const;
  double kinetic_energy() const;     // J/m, translation + rotation
  double elastic_energy() const;     // J/m, in contact and bond springs
  double gravity_energy() const;     // J/m, of the effective weight, zero at y = 0
  std::size_t intact_bonds() const;
  // Every bond that has broken since the start, in the order they broke (within one evaluation, in bond
  // order): its count is the run's broken bonds, the eroded grains' included.
  const std::vector<BondBreak>& bond_breaks() const { return breaks_; }
  std::size_t neighbour_rebuilds() const { return rebuilds_; }
  std::size_t contacts() const;      // pairs in contact (overlap > 0) at the last evaluation, bonded ones excluded

  // Forces of the last evaluation, pair by pair (for stress and pictures): force on j, branch i -> j.
  struct Interaction {
    std::int32_t i, j;
    double fx, fy;       // force exerted on j by i, N/m
    double normal;       // normal component, compression positive
    bool bond;
  };
  std::vector<Interaction> interactions() const;

 private:
  void rebuild_neighbours();
  // Everything that follows from the pair list (pairs_, pair_xi_) and the build positions: each pair's
  // bond, the pairs' force slots, the wall lists and the pairs' incidence lists.
  void index_pairs();
  // wall_near_ from the positions of the grains and walls at a neighbour build (x_at_build_, y_at_build_,
  // walls_at_build_); clears the tangential history of the walls left out.
  void build_wall_lists();
  // Everything that follows from the bonds (bonds_): their sorted keys, coefficients, force slots and
  // incidence lists. Called where the bonds change (made, or renumbered by a removal), not at a rebuild.
  void index_bonds();
  void set_bond_coefficients();  // bond_coef_ of the present bonds
  // After load(): IoError naming the checkpoint when its records disagree (sizes, or an index past its array).
  void check_loaded(const std::string& path) const;
  void half_kick(std::size_t k, double half);
  // Forces at the present state; the tangential springs, rotations and damage advance by dt (0: the
  // forces are only re-evaluated, as after a change made from outside).
  void compute_forces(double dt);
  double effective_gravity_factor() const;

  DemConfig config_;
  Grains g_;
  std::vector<Wall> walls_;
  Bonds bonds_;
  std::vector<BondBreak> breaks_;
  std::vector<std::uint64_t> bond_keys_;    // (i << 32 | j) of each bond, sorted, with bond_order_
  std::vector<std::int32_t> bond_order_;
  double skin_ = 0.0;
  double min_radius_ = 1.0;

  PairList pairs_;
  std::vector<double> pair_xi_;             // tangential history per pair
  std::vector<std::int32_t> pair_bond_;     // bond of the pair, or -1
  std::vector<double> pair_fx_, pair_fy_, pair_ti_, pair_tj_, pair_fn_;
  std::vector<double> bond_fx_, bond_fy_, bond_ti_, bond_tj_;
  // Per bond, fixed by its grains and the law: the rotational stiffness and the three dashpots
  // (gamma = 2 zeta sqrt(m* k), m* or I* the reduced mass or inertia of the pair).
  struct BondCoefficients {
    double kr, gamma_n, gamma_t, gamma_r;
  };
  std::vector<BondCoefficients> bond_coef_;
  std::vector<double> wall_xi_;             // tangential history per (grain, wall): [k W + w]
  // Walls near each grain, built with the pair list: wall_near_[wall_near_begin_[k] .. [k + 1]) are the
  // walls closer than r_k + skin to grain k's centre (in wall order); only they are tested in a step.
  std::vector<std::int32_t> wall_near_begin_, wall_near_;
  std::vector<double> wall_load_;           // force of the grain on the wall of each wall_near_ entry: [2e], [2e + 1]
  std::vector<Wall> walls_at_build_;        // the walls when the lists were built (moving walls: rebuild trigger)
  // Incidence: interactions of grain k are inc_[inc_begin_[k] .. inc_begin_[k+1]); an entry e >= 0 is
  // pair e with k = j, e < 0 is pair -e-1 with k = i; bonds follow in bond_inc_ the same way.
  std::vector<std::int32_t> inc_begin_, inc_, bond_inc_begin_, bond_inc_;
  std::vector<double> x_at_build_, y_at_build_;
  std::int64_t steps_ = 0;
  std::size_t rebuilds_ = 0;
};

}  // namespace suffosion::dem
