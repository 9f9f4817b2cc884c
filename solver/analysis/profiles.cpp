#include "solver/analysis/profiles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace suffosion::analysis {

int ProfileGeometry::column_bins() const { return std::max(1, int(std::lround((z_max - z_min) / bin))); }
int ProfileGeometry::across_bins() const { return std::max(1, int(std::lround(length / bin))); }

Profiles sample_profiles(const dem::Grains& g, const dem::Bonds& bonds, const std::vector<dem::BondBreak>& breaks,
                         const ProfileGeometry& p) {
  constexpr int cells_per_bin = 8;
  const double h = p.bin / cells_per_bin;
  const double y0 = p.floor_y + std::min(p.z_min, 0.0), y1 = p.floor_y + std::max(p.z_max, p.cover_height);
  const int nx = p.across_bins() * cells_per_bin, ny = int(std::ceil((y1 - y0) / h));
  std::vector<std::uint8_t> solid(std::size_t(nx) * std::size_t(ny), 0);
  for (std::size_t k = 0; k < g.size(); ++k) {
    // cells whose centre (y0 + (j + 1/2) h) lies within r of the grain's centre
    const double r = g.r[k];
    const int i0 = std::max(0, int(std::ceil((g.x[k] - r) / h - 0.5)));
    const int i1 = std::min(nx - 1, int(std::floor((g.x[k] + r) / h - 0.5)));
    const int j0 = std::max(0, int(std::ceil((g.y[k] - r - y0) / h - 0.5)));
    const int j1 = std::min(ny - 1, int(std::floor((g.y[k] + r - y0) / h - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      const double dy = y0 + (j + 0.5) * h - g.y[k];
      for (int i = i0; i <= i1; ++i) {
        const double dx = (i + 0.5) * h - g.x[k];
        if (dx * dx + dy * dy <= r * r) solid[std::size_t(j) * std::size_t(nx) + std::size_t(i)] = 1;
      }
    }
  }
  auto row_of = [&](double z) { return (p.floor_y + z - y0) / h; };  // fractional cell row of height z

  Profiles out;
  out.column.assign(std::size_t(p.column_bins()), 0.0);
  const int ci0 = std::max(0, int(std::ceil(p.column_x0 / h - 0.5)));
  const int ci1 = std::min(nx - 1, int(std::floor(p.column_x1 / h - 0.5)));
  for (std::size_t b = 0; b < out.column.size(); ++b) {
    const int j0 = std::max(0, int(std::lround(row_of(p.z_min + double(b) * p.bin))));
    const int j1 = std::min(ny, int(std::lround(row_of(p.z_min + double(b + 1) * p.bin))));
    std::size_t n = 0, s = 0;
    for (int j = j0; j < j1; ++j)
      for (int i = ci0; i <= ci1; ++i, ++n) s += solid[std::size_t(j) * std::size_t(nx) + std::size_t(i)];
    out.column[b] = n ? double(s) / double(n) : 0.0;
  }
  out.across.assign(std::size_t(p.across_bins()), 0.0);
  const int lj0 = std::max(0, int(std::lround(row_of(0.0)))), lj1 = std::min(ny, int(std::lround(row_of(p.cover_height))));
  for (std::size_t b = 0; b < out.across.size(); ++b) {
    std::size_t n = 0, s = 0;
    for (int j = lj0; j < lj1; ++j)
      for (int i = int(b) * cells_per_bin; i < int(b + 1) * cells_per_bin; ++i, ++n)
        s += solid[std::size_t(j) * std::size_t(nx) + std::size_t(i)];
    out.across[b] = n ? double(s) / double(n) : 0.0;
  }
  // The surface: per cell column the top of its highest solid cell, averaged over the bin's columns.
  out.surface.assign(out.across.size(), 0.0);
  for (std::size_t b = 0; b < out.surface.size(); ++b) {
    double sum = 0.0;
    for (int i = int(b) * cells_per_bin; i < int(b + 1) * cells_per_bin; ++i) {
      int top = 0;  // rows below the highest solid cell's top; 0: no grain in this cell column
      for (int j = ny - 1; j >= 0 && top == 0; --j)
        if (solid[std::size_t(j) * std::size_t(nx) + std::size_t(i)]) top = j + 1;
      sum += y0 + top * h - p.floor_y;
    }
    out.surface[b] = sum / cells_per_bin;
  }

  // Intact bonds, each at the midpoint of its grains' centres, counted in the same bins (half-open); the
  // broken ones at the place they broke, in the column's bins.
  out.column_bonds.assign(out.column.size(), 0.0);
  out.across_bonds.assign(out.across.size(), 0.0);
  out.column_breaks.assign(out.column.size(), 0.0);
  auto count_in_column = [&](double x, double z, std::vector<double>& bins) {
    if (!(x >= p.column_x0 && x < p.column_x1)) return;
    const double k = std::floor((z - p.z_min) / p.bin);
    if (k >= 0 && k < double(bins.size())) bins[std::size_t(k)] += 1.0;
  };
  for (const dem::BondBreak& b : breaks) count_in_column(b.x, b.y - p.floor_y, out.column_breaks);
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    if (bonds.broken[b]) continue;
    const auto i = std::size_t(bonds.i[b]), j = std::size_t(bonds.j[b]);
    const double x = 0.5 * (g.x[i] + g.x[j]), z = 0.5 * (g.y[i] + g.y[j]) - p.floor_y;
    count_in_column(x, z, out.column_bonds);
    if (z >= 0.0 && z < p.cover_height) {
      const double k = std::floor(x / p.bin);
      if (k >= 0 && k < double(out.across_bonds.size())) out.across_bonds[std::size_t(k)] += 1.0;
    }
  }
  for (auto* column : {&out.column_bonds, &out.column_breaks})
    for (double& v : *column) v /= p.bin * (p.column_x1 - p.column_x0);
  for (double& v : out.across_bonds) v /= p.bin * p.cover_height;
  return out;
}

}  // namespace suffosion::analysis
