#pragma once
// Plots as PNG pictures, with axes, ticks, labels and colour bars, for the analysis and the reports: a
// heat map (spatio-temporal diagrams) and line plots (series against time, objective against evaluation).
// Text is drawn with the built-in font of solver/io/picture_text.hpp.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "solver/io/picture_text.hpp"
#include "solver/io/png_writer.hpp"

namespace suffosion::reports {

struct Axis {
  double min = 0.0, max = 1.0;
  std::string label;
};

// The span of plotted values (non-finite ones skipped), and an axis over it with 5 % headroom.
struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  // from_zero: the axis starts at 0 (or below, for negative values).
  Axis axis(const std::string& label, bool from_zero) const {
    const double a = from_zero ? std::min(0.0, lo) : lo, b = hi > a ? hi : a + 1.0;
    return {a, b + 0.05 * (b - a), label};
  }
  // An axis with `below` and `above` of the span as margins: markers on the extreme values stay whole, and
  // room above the data keeps the legend (the frame's top right corner) off the markers.
  Axis padded(const std::string& label, double below, double above) const {
    const double b = hi > lo ? hi : lo + 1.0, span = b - lo;
    return {lo - below * span, b + above * span, label};
  }
};

// Tick positions of [min, max]: multiples of 1, 2 or 5 x 10^k, about `target` of them.
std::vector<double> nice_ticks(double min, double max, int target = 5);

class Plot {
 public:
  Plot(int width, int height, Axis x, Axis y, std::string title);

  // values[j * nx + i]: cell i of nx along x (from x.min), j of ny along y (from y.min), viridis between
  // vmin and vmax; NaN cells stay white. Adds a colour bar labelled `bar_label`.
  void heatmap(const std::vector<double>& values, int nx, int ny, double vmin, double vmax,
               const std::string& bar_label);
  void line(const std::vector<double>& x, const std::vector<double>& y, io::Rgb colour, const std::string& legend = "");
  // Square markers 2 half + 1 pixels wide.
  void points(const std::vector<double>& x, const std::vector<double>& y, io::Rgb colour, const std::string& legend = "",
              int half = 3);
  void vertical_marker(double x, io::Rgb colour, const std::string& legend = "");
  void horizontal_marker(double y, io::Rgb colour, const std::string& legend = "");

  // Draws the axes, ticks, labels, legend and title over what was plotted, and returns the picture.
  io::RgbImage finish();

 private:
  int px(double x) const;  // pixel column of abscissa x
  int py(double y) const;  // pixel row of ordinate y
  void add_legend(const std::string& text, io::Rgb colour);

  io::RgbImage image_;
  Axis x_, y_;
  std::string title_;
  int left_, right_, top_, bottom_;  // the plotting frame, in pixels
  struct Entry {
    std::string text;
    io::Rgb colour;
  };
  std::vector<Entry> legend_;
  bool colour_bar_ = false;
  double bar_min_ = 0, bar_max_ = 1;
  std::string bar_label_;
};

using io::draw_text;  // solver/io/picture_text.hpp
using io::text_width;

// Distinct line colours (Okabe & Ito 2008, colour-blind safe).
io::Rgb series_colour(int k);

}  // namespace suffosion::reports
