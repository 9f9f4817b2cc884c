#pragma once
// Colour maps for pictures: perceptually uniform "viridis" (van der Walt & Smith, matplotlib 2015),
// sampled at 9 points and interpolated linearly.
#include <array>
#include <cstdint>

namespace suffosion::io {

using Rgb = std::array<std::uint8_t, 3>;

// t in [0, 1] (clamped; NaN gives magenta, so that a bad value is visible).
Rgb viridis(double t);

}  // namespace suffosion::io
