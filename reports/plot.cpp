#include "reports/plot.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace suffosion::reports {

namespace {

using io::draw_line;
using io::fill;
constexpr io::Rgb black{0, 0, 0};

std::string tick_label(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0.0;
  char buf[32];
  const double a = std::max(std::abs(v), step);
  if (a >= 1e5 || a < 1e-3)
    std::snprintf(buf, sizeof buf, "%.2g", v);
  else {
    const int decimals = std::max(0, -int(std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

}  // namespace

std::vector<double> nice_ticks(double min, double max, int target) {
  std::vector<double> ticks;
  if (!(max > min) || !std::isfinite(min) || !std::isfinite(max)) return ticks;
  const double raw = (max - min) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(min / step - 1e-9) * step; v <= max + 1e-9 * step; v += step) ticks.push_back(v);
  return ticks;
}

io::Rgb series_colour(int k) {
  static constexpr io::Rgb palette[] = {{0, 114, 178},  {213, 94, 0},   {0, 158, 115},  {204, 121, 167},
                                    {230, 159, 0},  {86, 180, 233}, {0, 0, 0},      {240, 228, 66}};
  return palette[std::size_t(k) % 8];
}

Plot::Plot(int width, int height, Axis x, Axis y, std::string title)
    : image_(width, height), x_(std::move(x)), y_(std::move(y)), title_(std::move(title)) {
  if (!(x_.max > x_.min)) x_.max = x_.min + 1.0;
  if (!(y_.max > y_.min)) y_.max = y_.min + 1.0;
  left_ = 110, right_ = width - 30, top_ = 50, bottom_ = height - 70;
}

int Plot::px(double x) const { return left_ + int(std::lround((x - x_.min) / (x_.max - x_.min) * (right_ - left_))); }
int Plot::py(double y) const { return bottom_ - int(std::lround((y - y_.min) / (y_.max - y_.min) * (bottom_ - top_))); }

void Plot::heatmap(const std::vector<double>& values, int nx, int ny, double vmin, double vmax,
                   const std::string& bar_label) {
  colour_bar_ = true;
  bar_min_ = vmin, bar_max_ = vmax > vmin ? vmax : vmin + 1.0;
  bar_label_ = bar_label;
  right_ = image_.width - 150;  // room for the colour bar
  for (int y = top_; y < bottom_; ++y)
    for (int x = left_; x < right_; ++x) {
      const int i = std::min(nx - 1, (x - left_) * nx / (right_ - left_));
      const int j = std::min(ny - 1, (bottom_ - 1 - y) * ny / (bottom_ - top_));
      const double v = values[std::size_t(j) * std::size_t(nx) + std::size_t(i)];
      if (std::isfinite(v)) image_.set(x, y, io::viridis((v - bar_min_) / (bar_max_ - bar_min_)));
    }
}

void Plot::add_legend(const std::string& text, io::Rgb colour) {
  if (!text.empty()) legend_.push_back({text, colour});
}

void Plot::line(const std::vector<double>& x, const std::vector<double>& y, io::Rgb colour, const std::string& legend) {
  for (std::size_t k = 1; k < std::min(x.size(), y.size()); ++k) {
    if (!std::isfinite(y[k - 1]) || !std::isfinite(y[k])) continue;
    draw_line(image_, std::clamp(px(x[k - 1]), left_, right_), std::clamp(py(y[k - 1]), top_, bottom_),
              std::clamp(px(x[k]), left_, right_), std::clamp(py(y[k]), top_, bottom_), colour, 2);
  }
  add_legend(legend, colour);
}

void Plot::points(const std::vector<double>& x, const std::vector<double>& y, io::Rgb colour, const std::string& legend,
                  int half) {
  for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) {
    if (!std::isfinite(y[k])) continue;
    const int cx = px(x[k]), cy = py(y[k]);
    if (cx >= left_ && cx <= right_ && cy >= top_ && cy <= bottom_)
      fill(image_, cx - half, cy - half, cx + half + 1, cy + half + 1, colour);
  }
  add_legend(legend, colour);
}

void Plot::vertical_marker(double x, io::Rgb colour, const std::string& legend) {
  const int c = px(x);
  if (c >= left_ && c <= right_)
    for (int y = top_; y < bottom_; y += 8) draw_line(image_, c, y, c, std::min(bottom_, y + 4), colour, 2);
  add_legend(legend, colour);
}

void Plot::horizontal_marker(double y, io::Rgb colour, const std::string& legend) {
  const int r = py(y);
  if (r >= top_ && r <= bottom_)
    for (int x = left_; x < right_; x += 8) draw_line(image_, x, r, std::min(right_, x + 4), r, colour, 2);
  add_legend(legend, colour);
}

io::RgbImage Plot::finish() {
  // frame, ticks, grid-free
  draw_line(image_, left_, top_, right_, top_, black);
  draw_line(image_, left_, bottom_, right_, bottom_, black);
  draw_line(image_, left_, top_, left_, bottom_, black);
  draw_line(image_, right_, top_, right_, bottom_, black);
  const auto xt = nice_ticks(x_.min, x_.max, 6), yt = nice_ticks(y_.min, y_.max, 6);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : xt) {
    const int c = px(v);
    draw_line(image_, c, bottom_, c, bottom_ + 6, black);
    const std::string s = tick_label(v, xstep);
    draw_text(image_, c - text_width(s) / 2, bottom_ + 10, s, black);
  }
  for (double v : yt) {
    const int r = py(v);
    draw_line(image_, left_ - 6, r, left_, r, black);
    const std::string s = tick_label(v, ystep);
    draw_text(image_, left_ - 10 - text_width(s), r - 7, s, black);
  }
  draw_text(image_, (left_ + right_ - text_width(x_.label)) / 2, bottom_ + 38, x_.label, black);
  draw_text(image_, 12, (top_ + bottom_ + text_width(y_.label)) / 2, y_.label, black, 2, true);
  draw_text(image_, (left_ + right_ - text_width(title_)) / 2, 14, title_, black);
  if (colour_bar_) {
    const int bx0 = right_ + 20, bx1 = bx0 + 20;
    for (int y = top_; y < bottom_; ++y)
      fill(image_, bx0, y, bx1, y + 1, io::viridis(double(bottom_ - 1 - y) / double(bottom_ - top_ - 1)));
    draw_line(image_, bx0, top_, bx1, top_, black);
    draw_line(image_, bx0, bottom_, bx1, bottom_, black);
    draw_line(image_, bx0, top_, bx0, bottom_, black);
    draw_line(image_, bx1, top_, bx1, bottom_, black);
    const auto bt = nice_ticks(bar_min_, bar_max_, 5);
    const double bstep = bt.size() > 1 ? bt[1] - bt[0] : 1.0;
    for (double v : bt) {
      const int r = bottom_ - int(std::lround((v - bar_min_) / (bar_max_ - bar_min_) * (bottom_ - top_)));
      draw_line(image_, bx1, r, bx1 + 5, r, black);
      draw_text(image_, bx1 + 8, r - 7, tick_label(v, bstep), black);
    }
    draw_text(image_, image_.width - 24, (top_ + bottom_ + text_width(bar_label_)) / 2, bar_label_, black, 2, true);
  }
  // legend, top right inside the frame, on a light box
  if (!legend_.empty()) {
    int w = 0;
    for (const auto& e : legend_) w = std::max(w, text_width(e.text));
    const int x0 = right_ - w - 40, y0 = top_ + 8;
    fill(image_, x0 - 6, y0 - 6, right_ - 6, y0 + 20 * int(legend_.size()), io::Rgb{245, 245, 245});
    for (std::size_t k = 0; k < legend_.size(); ++k) {
      const int y = y0 + 20 * int(k);
      fill(image_, x0, y + 5, x0 + 20, y + 9, legend_[k].colour);
      draw_text(image_, x0 + 26, y, legend_[k].text, black);
    }
  }
  return image_;
}

}  // namespace suffosion::reports
