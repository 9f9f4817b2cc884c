#pragma once
// Drawing on an RgbImage: rectangles, lines and text in a built-in 5 x 7 pixel font (upper case, digits, a
// few signs; lower case is drawn as upper case), so that pictures need nothing beyond libpng. The frames
// of a run (frame_labels.hpp) and the plots of the reports (reports/plot.hpp) draw with it.
#include <string>

#include "solver/io/png_writer.hpp"

namespace suffosion::io {

// The pixels [x0, x1) x [y0, y1), clipped to the image.
void fill(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour);
// Bresenham's line, `thick` pixels wide.
void draw_line(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour, int thick = 1);
// Draws `text` with its top-left corner at (x, y), `scale` pixels per font pixel; vertical text runs
// upwards from (x, y) (its bottom-left corner).
void draw_text(RgbImage& image, int x, int y, const std::string& text, Rgb colour, int scale = 2, bool vertical = false);
int text_width(const std::string& text, int scale = 2);

}  // namespace suffosion::io
