#pragma once
// Outputs of a grain system: VTK PolyData (.vtp: grains as points with radius, velocity and stress;
// interactions as lines with their normal force), and PNG pictures of the normal-force network
// (compression and tension in two colours, line width by magnitude, like Luu et al. 2019 Figs. 8-10) and
// of the per-grain stress determinant.
#include <cmath>
#include <string>

#include "solver/dem/stress.hpp"
#include "solver/dem/system.hpp"

namespace suffosion::io {

// Throws IoError when the file cannot be written completely.
void write_vtp(const std::string& path, const dem::DemSystem& s, const dem::GrainStress& stress);

// Region drawn (m) and the picture's resolution.
struct View {
  double x0 = 0, y0 = 0, x1 = 0.4, y1 = 0.2;
  double pixels_per_metre = 4000;
};
View view_of(const dem::DemSystem& s, double pixels_per_metre = 4000);

// The pictures of a packing, labelled (frame_labels.hpp) with the simulated time `time_s` (NaN: a packing
// outside a run).
void write_force_network_png(const std::string& path, const dem::DemSystem& s, const View& v, double time_s = NAN);
void write_stress_png(const std::string& path, const dem::DemSystem& s, const dem::GrainStress& stress, const View& v,
                      double time_s = NAN);

}  // namespace suffosion::io
