#include "solver/io/colormap.hpp"

#include <cmath>

namespace suffosion::io {

Rgb viridis(double t) {
  static constexpr double table[9][3] = {
      {68, 1, 84},    {71, 44, 122},  {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
      {39, 173, 129}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  if (std::isnan(t)) return {255, 0, 255};
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  const double s = t * 8.0;
  const int k = s >= 8.0 ? 7 : int(s);
  const double a = s - k;
  Rgb c{};
  for (int j = 0; j < 3; ++j) c[std::size_t(j)] = std::uint8_t(std::lround(table[k][j] * (1 - a) + table[k + 1][j] * a));
  return c;
}

}  // namespace suffosion::io
