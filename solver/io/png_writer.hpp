#pragma once
// PNG pictures (libpng): an RGB image, and a scalar field rendered with a colour map.
#include <cstdint>
#include <string>
#include <vector>

#include "solver/io/colormap.hpp"

namespace suffosion::io {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row-major from the top row, 3 bytes per pixel
  RgbImage(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 3, 255) {}
  void set(int x, int y, Rgb c) {
    const std::size_t k = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3;
    pixels[k] = c[0], pixels[k + 1] = c[1], pixels[k + 2] = c[2];
  }
};

// Throws IoError when the file cannot be written.
void write_png(const std::string& path, const RgbImage& image);

// A field of nx x ny values (node (0,0) at the bottom left, y up) drawn with viridis between vmin and
// vmax, solid nodes (mask != 0) in grey, one pixel a node (frame_labels.hpp adds the bar and the labels).
RgbImage render_field(const std::vector<float>& values, const std::vector<std::uint8_t>& solid, int nx, int ny,
                      double vmin, double vmax);

}  // namespace suffosion::io
