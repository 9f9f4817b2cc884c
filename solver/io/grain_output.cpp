#include "solver/io/grain_output.hpp"

#include <cstdio>

#include "solver/io/frame_labels.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"

namespace suffosion::io {

void write_vtp(const std::string& path, const dem::DemSystem& s, const dem::GrainStress& stress) {
  const dem::Grains& g = s.grains();
  const auto links = s.interactions();
  const std::size_t n = g.size(), m = links.size();
  std::ostringstream o;
  o.precision(9);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<PolyData>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n << "\" NumberOfLines=\"" << m
    << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<PointData Scalars=\"radius_m\">\n";
  auto scalar = [&](const char* name, auto&& value) {
    o << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < n; ++k) o << value(k) << (k + 1 < n ? ' ' : '\n');
    o << "</DataArray>\n";
  };
  scalar("radius_m", [&](std::size_t k) { return g.r[k]; });
  scalar("stress_xx_pa", [&](std::size_t k) { return stress.xx[k]; });
  scalar("stress_yy_pa", [&](std::size_t k) { return stress.yy[k]; });
  scalar("stress_xy_pa", [&](std::size_t k) { return stress.xy[k]; });
  scalar("stress_determinant_pa2", [&](std::size_t k) { return stress.determinant(k); });
  o << "<DataArray type=\"Float64\" Name=\"velocity_m_s\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) o << g.vx[k] << ' ' << g.vy[k] << " 0\n";
  o << "</DataArray>\n</PointData>\n<CellData Scalars=\"normal_force_n_m\">\n"
    << "<DataArray type=\"Float64\" Name=\"normal_force_n_m\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) o << "0 ";
  for (const auto& c : links) o << c.normal << ' ';
  o << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"kind\" format=\"ascii\">\n";  // 0 grain, 1 contact, 2 bond
  for (std::size_t k = 0; k < n; ++k) o << "0 ";
  for (const auto& c : links) o << (c.bond ? 2 : 1) << ' ';
  o << "\n</DataArray>\n</CellData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) o << g.x[k] << ' ' << g.y[k] << " 0\n";
  o << "</DataArray>\n</Points>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) o << k << ' ';
  o << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) o << k + 1 << ' ';
  o << "\n</DataArray>\n</Verts>\n<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : links) o << c.i << ' ' << c.j << ' ';
  o << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < m; ++k) o << 2 * (k + 1) << ' ';
  o << "\n</DataArray>\n</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  write_file_atomic(path, o.str());
}

View view_of(const dem::DemSystem& s, double pixels_per_metre) {
  const dem::Grains& g = s.grains();
  View v;
  v.pixels_per_metre = pixels_per_metre;
  if (g.size() == 0) return v;
  v.x0 = v.y0 = 1e300;
  v.x1 = v.y1 = -1e300;
  for (std::size_t k = 0; k < g.size(); ++k) {
    v.x0 = std::min(v.x0, g.x[k] - g.r[k]), v.x1 = std::max(v.x1, g.x[k] + g.r[k]);
    v.y0 = std::min(v.y0, g.y[k] - g.r[k]), v.y1 = std::max(v.y1, g.y[k] + g.r[k]);
  }
  return v;
}

namespace {

struct Canvas {
  const View& v;
  RgbImage img;
  explicit Canvas(const View& view)
      : v(view),
        img(std::max(1, int((view.x1 - view.x0) * view.pixels_per_metre)),
            std::max(1, int((view.y1 - view.y0) * view.pixels_per_metre))) {}
  double px(double x) const { return (x - v.x0) * v.pixels_per_metre; }
  double py(double y) const { return (v.y1 - y) * v.pixels_per_metre; }
  void disk(double cx, double cy, double radius, Rgb c) {  // in pixels
    for (int y = std::max(0, int(cy - radius)); y <= std::min(img.height - 1, int(cy + radius)); ++y)
      for (int x = std::max(0, int(cx - radius)); x <= std::min(img.width - 1, int(cx + radius)); ++x)
        if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= radius * radius) img.set(x, y, c);
  }
  void line(double ax, double ay, double bx, double by, double width, Rgb c) {
    const double len = std::hypot(bx - ax, by - ay);
    const int samples = std::max(1, int(2 * len));
    for (int k = 0; k <= samples; ++k) {
      const double t = double(k) / samples;
      disk(ax + t * (bx - ax), ay + t * (by - ay), 0.5 * width, c);
    }
  }
};

}  // namespace

void write_force_network_png(const std::string& path, const dem::DemSystem& s, const View& v, double time_s) {
  Canvas cv(v);
  const dem::Grains& g = s.grains();
  for (std::size_t k = 0; k < g.size(); ++k)
    cv.disk(cv.px(g.x[k]), cv.py(g.y[k]), g.r[k] * v.pixels_per_metre, {225, 225, 225});
  const auto links = s.interactions();
  double f_max = 0.0;
  for (const auto& c : links) f_max = std::max(f_max, std::abs(c.normal));
  const double r_px = 1.5e-3 * v.pixels_per_metre;
  for (const auto& c : links) {
    if (f_max <= 0.0 || c.normal == 0.0) continue;
    const auto i = std::size_t(c.i), j = std::size_t(c.j);
    const double w = std::max(0.6, 0.8 * r_px * std::abs(c.normal) / f_max);
    const Rgb colour = c.normal > 0 ? Rgb{30, 70, 200} : Rgb{220, 40, 30};  // compression blue, tension red
    cv.line(cv.px(g.x[i]), cv.py(g.y[i]), cv.px(g.x[j]), cv.py(g.y[j]), w, colour);
  }
  char title[120];
  std::snprintf(title, sizeof title, "NORMAL FORCES: BLUE COMPRESSION, RED TENSION, WIDTH TO %.3g N/M", f_max);
  FrameLabels labels;
  labels.title = title, labels.time_s = time_s, labels.width_m = v.x1 - v.x0;
  write_png(path, labelled_frame(cv.img, labels));
}

void write_stress_png(const std::string& path, const dem::DemSystem& s, const dem::GrainStress& stress, const View& v,
                      double time_s) {
  Canvas cv(v);
  const dem::Grains& g = s.grains();
  double scale = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) scale = std::max(scale, std::sqrt(std::abs(stress.determinant(k))));
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double d = stress.determinant(k);
    const double t = scale > 0 ? 0.5 + 0.5 * std::copysign(std::sqrt(std::abs(d)), d) / scale : 0.5;
    cv.disk(cv.px(g.x[k]), cv.py(g.y[k]), g.r[k] * v.pixels_per_metre, viridis(t));
  }
  FrameLabels labels;
  labels.title = "GRAIN STRESS: SIGN(DET) TIMES SQRT(ABS DET) (PA), DET THE STRESS DETERMINANT";
  labels.time_s = time_s, labels.width_m = v.x1 - v.x0;
  labels.colour_bar = true, labels.bar_min = -scale, labels.bar_max = scale, labels.bar_label = "PA";
  write_png(path, labelled_frame(cv.img, labels));
}

}  // namespace suffosion::io
