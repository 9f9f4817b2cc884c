#pragma once
// What a sinkhole run will take before it runs: its memory, its disk and its wall time, from the scene
// and its units, with coefficients measured on this machine kind (Debian 12, 2 cores) for the paper's
// dropout scene at 10 nodes per diameter (1333 x 833 nodes, 6245 grains, double):
//   memory  283 B a lattice node at its peak (80 MB of populations, 315 MB resident); float saves 36 B
//   disk    a frame: 17 B a node of VTK (pressure, velocity, mask) and 190 B a grain, 1.2 MB of pictures;
//           the final state 9 x sizeof(T) + 13.5 B a node; the series and profiles under 1 MB
//   time    4.1-5.1 ns a node and step on 2 threads (the coupled step standing and in the collapse,
//           docs/performance.md), twice that on one
// A run whose memory passes 80 % of the machine's is refused before anything is allocated.
#include <string>

#include "solver/scene/sinkhole_scene.hpp"
#include "solver/units/unit_system.hpp"

namespace suffosion::sim {

struct RunResources {
  double nodes = 0.0, grains = 0.0, steps = 0.0, frames = 0.0;
  double memory_bytes = 0.0;
  double disk_bytes = 0.0, frame_bytes = 0.0;
  double wall_low_s = 0.0, wall_high_s = 0.0;  // on `threads` threads
  int threads = 1;
};

// The grains of a packing of area fraction 0.83 over the sample: L H / (pi r^2 (1 + spread^2 / 3)) x 0.83.
double expected_grains(double length, double height, double mean_radius, double radius_spread);

// `units`: the wet scene's (null for a dry one); `threads`: those the run will use.
RunResources estimate_resources(const scene::SinkholeScene& s, const units::UnitSystem* units, int threads);

// The machine's physical memory and the free space of the file system that holds `folder`, bytes.
double machine_memory_bytes();
double free_disk_bytes(const std::string& folder);

// Throws SceneError when the run needs more than 80 % of the machine's memory, naming the keys to change.
void check_memory(const scene::SinkholeScene& s, const RunResources& r);
// Throws IoError when the run's files would not fit on the disk that holds `folder`.
void check_disk(const RunResources& r, const std::string& folder);

// "315 MB", "1.2 GB"
std::string bytes_text(double bytes);

}  // namespace suffosion::sim
