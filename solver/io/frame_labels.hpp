#pragma once
// A run's frame as a reader can read it on its own: the picture scaled up to at least 800 pixels wide
// (whole pixels, nearest neighbour), a title with the quantity and its unit, the simulated time, a scale
// bar in metres and, for a colour map, a colour bar with numbers.
#include <cmath>
#include <string>

#include "solver/io/png_writer.hpp"

namespace suffosion::io {

struct FrameLabels {
  std::string title;       // what the picture shows, with its unit
  double time_s = NAN;     // the simulated time (NaN: none drawn)
  double width_m = 0.0;    // the picture's width in metres, for the scale bar (0: none)
  bool colour_bar = false; // viridis from bar_min (bottom) to bar_max (top)
  double bar_min = 0.0, bar_max = 1.0;
  std::string bar_label;
};

RgbImage labelled_frame(const RgbImage& picture, const FrameLabels& labels, int min_width = 800);

}  // namespace suffosion::io
