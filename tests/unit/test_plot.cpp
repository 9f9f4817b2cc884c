// Plots: ticks at round numbers, text and series drawn where they belong.
#include <catch2/catch.hpp>

#include <cmath>

#include "reports/plot.hpp"

using namespace suffosion::reports;
using suffosion::io::Rgb;
using suffosion::io::RgbImage;

namespace {
int dark_pixels(const RgbImage& im, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::size_t k = (std::size_t(y) * std::size_t(im.width) + std::size_t(x)) * 3;
      n += im.pixels[k] + im.pixels[k + 1] + im.pixels[k + 2] < 200;
    }
  return n;
}
}  // namespace

TEST_CASE("ticks fall on multiples of 1, 2 or 5 times a power of ten", "[unit][plot]") {
  const auto t = nice_ticks(0.0, 2.0, 5);
  REQUIRE(t.size() == 5);
  CHECK(t[0] == 0.0);
  CHECK(t[1] == Approx(0.5));
  CHECK(t[4] == Approx(2.0));
  const auto u = nice_ticks(-6.3, 13.5, 6);  // step 5: -5, 0, 5, 10
  REQUIRE(u.size() == 4);
  CHECK(u.front() == Approx(-5.0));
  CHECK(nice_ticks(1.0, 1.0).empty());
  CHECK(nice_ticks(0.0, NAN).empty());
}

TEST_CASE("text is drawn, unknown signs are left blank", "[unit][plot]") {
  RgbImage im(200, 40);
  draw_text(im, 2, 2, "T0 = 1.5 S", {0, 0, 0});
  CHECK(dark_pixels(im, 0, 0, 200, 40) > 50);
  RgbImage blank(200, 40);
  draw_text(blank, 2, 2, "~~~", {0, 0, 0});
  CHECK(dark_pixels(blank, 0, 0, 200, 40) == 0);
  CHECK(text_width("ABC") == 36);
}

TEST_CASE("a heat map fills the frame, leaves NaN white, and a line crosses it", "[unit][plot]") {
  Plot p(600, 400, {0.0, 1.0, "TIME (S)"}, {0.0, 1.0, "HEIGHT"}, "TEST");
  std::vector<double> v = {0.0, 0.5, NAN, 1.0};
  p.heatmap(v, 2, 2, 0.0, 1.0, "VALUE");
  p.line({0.0, 1.0}, {0.0, 1.0}, {255, 0, 0}, "DIAGONAL");
  const RgbImage im = p.finish();
  // the frame is 110..450 x 50..330: the top-left quarter is the NaN cell, white away from the diagonal
  const std::size_t k = (std::size_t(100) * 600 + 400) * 3;  // (400, 100): in the top-right cell, value 1
  CHECK(int(im.pixels[k]) > 200);                            // viridis(1) is yellow: red high
  const std::size_t w = (std::size_t(80) * 600 + 130) * 3;   // (130, 80): top-left cell, NaN
  CHECK((im.pixels[w] == 255 && im.pixels[w + 1] == 255 && im.pixels[w + 2] == 255));
  CHECK(dark_pixels(im, 0, 330, 600, 400) > 100);  // tick labels and the x label below the frame
}
