#pragma once
// Profiles of a cover: the quantities behind the spatio-temporal diagrams and the collapse width.
//   - Solid fraction: where the grains are. Defined for cohesionless covers too, and a cavity is a plain
//     void in it whether its walls broke or not; but a cover that has cracked and not yet moved looks intact.
//   - Intact-bond density (bonds per m^2, a bond counted at the midpoint of its grains' centres): where the
//     cover is still cemented. It shows the damage zone before anything moves, which is what the paper's
//     force-network images show at t0 (a broken, unloaded zone draws no force lines), so the collapse width
//     of a bonded cover is read from it (data/analysis/sinkhole_analysis.hpp).
//   - Surface height of the cover (m above its base, per horizontal bin): the mean, over the bin's sampling
//     cells' columns, of the top of the highest solid cell, or the bottom of the sampled range where a column
//     holds no grain. The trough an engineer would see at the ground is read from it (data/analysis).
//   - Broken-bond density of the column (bonds per m^2, each counted where it broke: the midpoint of its
//     grains' centres then, dem::BondBreak): where the cover has been damaged so far. It only grows, and
//     stays where the breaks happened however the grains move afterwards; the intact-bond density also
//     changes where intact bonds move from bin to bin with their grains (a cover settling over the
//     orifice). The damaged zone over the orifice is read from it (analysis/erosion.hpp).
//
// The solid fraction is computed by point sampling on cells of side bin / 8: a cell is solid when its centre lies
// inside a grain (the full radius, not the hydraulic one). With bins of one grain radius a grain spans 16 cells across,
// and a disk's sampled area is within about 1 % of pi r^2 (the test on a square packing of disks of 8 cells
// in radius checks 3 %).

#include <vector>

#include "solver/dem/grains.hpp"

namespace suffosion::analysis {

struct ProfileGeometry {
  double length = 0.4;                     // m; the horizontal profile spans x in [0, length]
  double column_x0 = 0.0, column_x1 = 0.0; // m: the central column (over the orifice)
  double floor_y = 0.0;                    // m: heights z are measured from here
  double cover_height = 0.135;             // m: H, the layer z in [0, H) averaged for the horizontal profile
  double z_min = 0.0, z_max = 0.135;       // m: range of the column profile (z_min < 0 reaches into the conduit)
  double bin = 1.5e-3;                     // m: bin size of both profiles
  int column_bins() const;
  int across_bins() const;
};

struct Profiles {
  std::vector<double> column;  // solid fraction of the central column, per height bin from z_min up
  std::vector<double> across;  // solid fraction of the layer 0 <= z < H, per x bin from x = 0
  std::vector<double> column_bonds, across_bonds;  // intact bonds per m^2, same bins
  std::vector<double> column_breaks;               // bonds broken so far per m^2, where they broke
  std::vector<double> surface;  // m above the cover's base, per x bin (the bins of `across`)
};

Profiles sample_profiles(const dem::Grains& grains, const dem::Bonds& bonds, const std::vector<dem::BondBreak>& breaks,
                         const ProfileGeometry& geometry);

}  // namespace suffosion::analysis
