#pragma once
// The LBM-DEM coupling (physics.md section 5), one step:
//   map the grains onto the lattice (a node is solid inside a grain's hydraulic disk, hydraulic_ratio x r;
//   uncovered nodes are refilled) -> LBM collide and stream, links into grains bouncing back with the grain's
//   surface velocity -> force and torque on each grain by momentum exchange -> dem_substeps DEM steps with
//   those loads held.
// Units: the lattice works in lattice units, the DEM in SI; this class converts at the boundary:
//   lengths x / dx, velocities u dt / dx, angular velocity omega dt; forces per unit thickness
//   F_si = F_lb rho_f dx^3 / dt^2, torques T_si = T_lb rho_f dx^4 / dt^2.
// Node (i, j) of the lattice sits at origin + (i, j) dx.
#include <array>
#include <cstdint>
#include <vector>

#include "solver/dem/system.hpp"
#include "solver/lbm/lattice.hpp"

namespace suffosion::coupling {

struct CouplingConfig {
  double dx_si = 3e-4;            // m
  double dt_si = 3e-5;            // s, the LBM step
  double fluid_density_si = 1000.0;
  double origin_x_si = 0.0, origin_y_si = 0.0;  // m, position of node (0, 0)
  double hydraulic_ratio = 0.8;   // the fluid sees disks of this fraction of the grain radius
  int dem_substeps = 2;           // DEM steps per LBM step; dem time step x substeps must equal dt_si
  // Weight a of each new fluid load: F <- (1 - a) F + a F_new (1: none). The explicit momentum-exchange
  // coupling was seen to go unstable in packed bonded samples (1-node gaps between grains, or between a
  // grain and a wall): a = 0.2 (a lag of about 5 LBM steps) kept the demo sinkhole stable; see docs/decisions.md.
  double force_relaxation = 1.0;
  // Fluid nodes beside a grain with at most one open neighbour among their eight (dead ends: the 1-node
  // pockets a hydraulic radius of 0.8 r leaves between a grain and a wall) join that grain while they stay
  // dead ends. They carry no flow, but the population trapped in one resonated with the grain's motion
  // through the explicit coupling: in the paper's scene |u| grew 1.3x every 250 steps in such a pocket at
  // the side wall until the run stopped at |u| = 0.4 (step 7911), whatever the magic parameter (1/12, 3/16,
  // 1/4) and with or without the torque fed back.
  bool fill_dead_ends = true;
  // The velocity of a grain's surface in the bounce-back is the mean of its velocities at the start of
  // this LBM step and of the last (the grain's mean velocity over the last step, as its displacement is).
  // Off, the fluid sees the velocity of now. docs/decisions.md says what it cures.
  bool average_wall_velocity = true;
};

// Wall-clock seconds spent in each part of the step, summed over the steps done.
struct CouplingTiming {
  double mapping = 0;   // grains onto nodes
  double topology = 0;  // the lattice's spans and links of changed rows, refill
  double fluid = 0, forces = 0, grains = 0;
  double repainted = 0;  // grains repainted (moved by their margin), summed over the steps
  double removal = 0;    // eroded grains taken out: the lattice's nodes renamed, the DEM's arrays compacted
  double removals = 0;   // how many times grains were taken out
};

template <class T>
class Coupler {
 public:
  // Throws SceneError when the DEM step times the sub-steps differ from the LBM step.
  Coupler(lbm::Lattice<T>& lattice, dem::DemSystem& dem, const CouplingConfig& config);

  void step();
  // Removes the grains whose flag is 0 (eroded): their nodes turn fluid; the others keep their nodes and
  // their bodies. Returns the number removed.
  std::size_t remove_grains(const std::vector<std::uint8_t>& keep);
  // The lattice body of grain k (its index in the DEM): the grain's number at the start, kept for its life.
  std::int32_t body_of(std::size_t k) const { return body_of_[k]; }
  const CouplingTiming& timing() const { return timing_; }
  // Checkpoints: the cover of every node, the fluid loads held on the grains, the timing; the lattice and
  // the grains save their own (load the grains first: this constructor resets the loads).
  void save(CheckpointWriter& out) const;
  void load(CheckpointReader& in);
  double force_scale() const { return config_.fluid_density_si * config_.dx_si * config_.dx_si * config_.dx_si /
                                       (config_.dt_si * config_.dt_si); }

 private:
  void update_bodies();
  void advance_wall_velocities();  // once per step, before the mapping
  void map_grains();
  // The columns [first, last] of row y inside the disk of centre (cx, cy) and radius rh (nodes), within the
  // lattice; first > last when none.
  std::array<int, 2> disk_row(double cx, double cy, double rh, int y) const;
  // Tags the nodes that grain k's disk leaves (its own nodes outside its new disk) -2 - body, into `left`
  // (room for its bounding box); returns how many.
  std::size_t release_grain(std::size_t k, std::int32_t* left);
  // What painting a node asks of the lattice: turn it solid (it was fluid) and give it to the grain's body,
  // or only give it to the body. Kept until every grain has painted, then done in the grains' order (the
  // lattice's changes are not made from two threads).
  struct PaintedNode {
    std::int32_t idx;
    bool turns_solid;
  };
  // Paints grain k's hydraulic disk at its body position (the nodes it left released beforehand) into the
  // cover, the lattice's changes into `changes` (room for its bounding box; returns how many), and records
  // where it was painted and how far it may move before its node set can change.
  std::size_t paint_grain(std::size_t k, PaintedNode* changes);
  std::size_t box_nodes(std::size_t k) const;  // nodes of grain k's bounding box, at most
  // Calls f(index) for every node that grain k covers in its disk at its last painting (its pockets apart).
  template <class F>
  void for_own_nodes(std::size_t k, F&& f);
  void apply_fluid_loads();
  void fill_dead_ends();  // during map_grains: pockets join their grain

  lbm::Lattice<T>& lattice_;
  dem::DemSystem& dem_;
  CouplingConfig config_;
  std::vector<std::int32_t> cover_;    // body covering each interior node (y * nx + x), or -1
  // Body of each grain. The DEM renumbers its grains when some are removed, the lattice's bodies keep their
  // numbers: a removal then changes only the removed grains' nodes. (Formerly every grain after a
  // removed one took a new number, and its nodes and links in the lattice with it: in the paper dropout's
  // collapse, grains leave every few steps, and each time most of the cover's links were rebuilt.)
  std::vector<std::int32_t> body_of_;
  std::vector<std::int32_t> pockets_;  // covered nodes outside every disk: dead ends filled by fill_dead_ends
  // Per grain, in lattice units: the centre where its disk was last painted, and its margin, the smallest
  // distance from a node of its bounding box (grown by one) to its circle. While the grain stays closer
  // than the margin to that centre no node can cross its circle, so its nodes are left as they are: in a
  // settled cover almost every grain, which made painting every disk every step the largest serial part
  // of the coupled step. A negative margin asks for a painting.
  std::vector<double> painted_x_, painted_y_, margin_;
  std::vector<double> wall_vx_, wall_vy_, wall_omega_;  // m/s, rad/s: what the bounce-back sees, per grain
  std::vector<double> last_vx_, last_vy_, last_omega_;  // the grains' velocities at the last mapping
  CouplingTiming timing_;
};

extern template class Coupler<float>;
extern template class Coupler<double>;

}  // namespace suffosion::coupling
