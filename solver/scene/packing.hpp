#pragma once
// Sample making (physics.md section 4): polydisperse disks deposited under gravity in a box, left to come
// to rest (kinetic-energy criterion), trimmed to the height H, then bonded at every contact. Seeded and
// reproducible; no fluid (dry deposition).
#include <cstdint>
#include <string>

#include "solver/dem/system.hpp"

namespace suffosion::scene {

struct PackingSpec {
  double length = 0.40;          // m, box width L
  double height = 0.135;         // m, sample height H after trimming
  double mean_radius = 1.5e-3;   // m
  double radius_spread = 0.2;    // radii uniform in [(1 - s) r, (1 + s) r] (s = 0.2: r_max/r_min = 1.5)
  std::uint64_t seed = 1;
  dem::DemConfig dem;            // laws and time step used to deposit (dry: its fluid density is ignored)
  double deposition_friction = 0.1;  // friction while depositing (low friction: denser packings)
  double rest_energy = 1e-7;     // at rest when kinetic energy < rest_energy * N m g r_mean
  double max_time = 5.0;         // s of simulated deposition before giving up
  double bond_gap = 0.05;        // bond pairs whose gap is at most this fraction of the smaller radius
  bool bond = true;
};

// The spec of an unbonded sample of the given size and grains, deposited with the laws `dem` (the
// sinkhole sample and the lab-test samples are all made this way; each bonds it where it needs to).
inline PackingSpec unbonded_sample(double length, double height, double mean_radius, double radius_spread,
                                   std::uint64_t seed, const dem::DemConfig& dem) {
  PackingSpec ps;
  ps.length = length;
  ps.height = height;
  ps.mean_radius = mean_radius;
  ps.radius_spread = radius_spread;
  ps.seed = seed;
  ps.dem = dem;
  ps.bond = false;
  return ps;
}

struct PackingReport {
  std::size_t grains = 0, bonds = 0;
  double solid_fraction = 0.0;   // grain area / (L H)
  double settle_time = 0.0;      // s simulated
  std::int64_t steps = 0;
  double wall_s = 0.0;
};

// The grain laws used for the paper's cover soil (physics.md section 2; the paper gives no stiffness,
// friction or damping): k_n = 4e6 N/m keeps the DEM step of 1.5e-5 s (2 DEM steps per LBM step at c = 10 m/s)
// under 0.15 of the critical step of the lightest grain, with overlaps near 0.2 % of r at forces of the
// order of C; k_t = k_n / 4; restitution 0.3; friction 0.5; bonds as stiff as contacts, C_m = r C.
dem::DemConfig cover_soil_laws(double time_step, double bond_strength, double mean_radius = 1.5e-3);

// Walls of the box: bottom (y = 0) and the two sides (x = 0, x = L), up to the given height.
std::vector<dem::Wall> box_walls(double length, double height);

// Throws SceneError when the grains do not come to rest within max_time (with the energy reached).
dem::DemSystem make_packing(const PackingSpec& spec, PackingReport* report = nullptr);

}  // namespace suffosion::scene
