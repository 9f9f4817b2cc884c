#include "solver/io/frame_labels.hpp"

#include <algorithm>
#include <cstdio>

#include "solver/io/colormap.hpp"
#include "solver/io/picture_text.hpp"

namespace suffosion::io {

namespace {
constexpr Rgb black{0, 0, 0};

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

// A length of 1, 2 or 5 x 10^k metres near a fifth of `width`.
double scale_length(double width) {
  const double target = width / 5.0, magnitude = std::pow(10.0, std::floor(std::log10(target)));
  double best = magnitude;
  for (double m : {1.0, 2.0, 5.0})
    if (m * magnitude <= target) best = m * magnitude;
  return best;
}
}  // namespace

RgbImage labelled_frame(const RgbImage& picture, const FrameLabels& labels, int min_width) {
  const int scale = std::max(1, (min_width + picture.width - 1) / std::max(1, picture.width));
  const int pw = picture.width * scale, ph = picture.height * scale;
  const int left = 16, top = 56, bottom = labels.width_m > 0.0 ? 48 : 16, right = labels.colour_bar ? 170 : 16;
  RgbImage out(left + pw + right, top + ph + bottom);
  for (int y = 0; y < ph; ++y)
    for (int x = 0; x < pw; ++x) {
      const std::size_t k = (std::size_t(y / scale) * std::size_t(picture.width) + std::size_t(x / scale)) * 3;
      out.set(left + x, top + y, {picture.pixels[k], picture.pixels[k + 1], picture.pixels[k + 2]});
    }
  draw_text(out, left, 10, labels.title, black);
  if (std::isfinite(labels.time_s)) {
    char t[48];
    std::snprintf(t, sizeof t, "T = %.4f S", labels.time_s);
    draw_text(out, left, 32, t, black);
  }
  if (labels.colour_bar) {
    const int bx = left + pw + 16, bw = 20;
    for (int y = 0; y < ph; ++y) fill(out, bx, top + y, bx + bw, top + y + 1, viridis(1.0 - double(y) / std::max(1, ph - 1)));
    for (int k = 0; k <= 4; ++k) {  // five numbers, bottom to top
      const double v = labels.bar_min + (labels.bar_max - labels.bar_min) * k / 4.0;
      const int y = top + ph - 1 - int(std::lround(double(ph - 1) * k / 4.0));
      draw_line(out, bx + bw, y, bx + bw + 5, y, black);
      draw_text(out, bx + bw + 8, std::clamp(y - 7, 0, out.height - 14), number(v), black);
    }
    draw_text(out, out.width - 20, top + ph / 2 + text_width(labels.bar_label) / 2, labels.bar_label, black, 2, true);
  }
  if (labels.width_m > 0.0) {
    const double length = scale_length(labels.width_m);
    const int pixels = int(std::lround(length / labels.width_m * pw)), y = top + ph + 14;
    fill(out, left, y, left + pixels, y + 6, black);
    draw_text(out, left + pixels + 10, y - 4, number(length) + " M", black);
  }
  return out;
}

}  // namespace suffosion::io
