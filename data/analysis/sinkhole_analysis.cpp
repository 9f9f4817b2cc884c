#include "analysis/sinkhole_analysis.hpp"

#pragma GCC diagnostic ignored "-Wstringop-truncation"  // fast-cpp-csv-parser's strncpy, bounded by design
#include <libfccp/csv.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "core/error.hpp"
#include "io/plot.hpp"
#include "io/vtk_writer.hpp"
#include "scene/sinkhole_scene.hpp"
#include "store/results_store.hpp"

namespace suffosion::data {

namespace fs = std::filesystem;

ProfileSeries read_profile_csv(const std::string& path, const std::string& position_column) {
  ProfileSeries p;
  try {
    ::io::CSVReader<3, ::io::trim_chars<' '>, ::io::no_quote_escape<','>, ::io::throw_on_overflow> in(path);
    in.read_header(::io::ignore_no_column, "time_s", position_column, "solid_fraction");
    for (const char* c : {"time_s", position_column.c_str(), "solid_fraction"})
      if (!in.has_column(c))
        throw IoError(path + ":1", std::string("column ") + c + " is missing", "this is not a profile file of this version");
    double t = 0, x = 0, v = 0;
    std::vector<double> frame_positions;
    while (in.read_row(t, x, v)) {
      if (p.times.empty() || t != p.times.back()) {
        if (p.times.size() == 1) p.positions = frame_positions;
        if (p.times.size() > 1 && frame_positions.size() != p.positions.size())
          throw IoError(path + ":" + std::to_string(in.get_file_line()),
                        "the frame at t = " + std::to_string(p.times.back()) + " s has " +
                            std::to_string(frame_positions.size()) + " bins, the first had " +
                            std::to_string(p.positions.size()),
                        "the file is truncated or mixed; re-run or remove the ragged frame");
        p.times.push_back(t);
        frame_positions.clear();
      }
      frame_positions.push_back(x);
      p.values.push_back(v);
    }
    if (p.times.size() == 1) p.positions = frame_positions;
    // a last frame cut short by a killed run is dropped, not read as data
    if (!p.times.empty() && frame_positions.size() != p.positions.size()) {
      p.times.pop_back();
      p.values.resize(p.times.size() * p.positions.size());
    }
  } catch (const ::io::error::base& e) {
    throw IoError(path, std::string("malformed profile file: ") + e.what(), "fix or remove that line");
  }
  if (p.times.empty()) throw IoError(path, "the profile file holds no frame", "re-run the scene");
  return p;
}

std::map<std::string, double> SinkholeAnalysis::numbers() const {
  std::map<std::string, double> m;
  m["regime_code"] = double(int(regime.regime));
  m["regime_confidence"] = regime.confidence;
  if (regime.onset.found) m["t0_s"] = regime.onset.t0;
  if (!std::isnan(regime.t_front)) m["t_front_s"] = regime.t_front;
  m["surface_drop_final_m"] = regime.onset.final_drop;
  m["late_erosion_fraction"] = regime.late_erosion;
  if (lambda.found) {
    m["lambda_m"] = lambda.width;
    m["lambda_over_h"] = lambda.width / cover_height;
  }
  for (const auto& [th, w] : lambda_sensitivity)
    if (w.found) m["lambda_m_at_" + std::to_string(int(std::lround(100 * th))) + "pc"] = w.width;
  if (width_at_end.found) m["disturbed_width_end_m"] = width_at_end.width;
  return m;
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw IoError(p.string(), "cannot read the file", "analyse the folder of a sinkhole run (it writes this file)");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t frame_at(const ProfileSeries& p, double t) {  // the first frame at or after t
  std::size_t k = 0;
  while (k + 1 < p.times.size() && p.times[k] < t - 1e-12) ++k;
  return k;
}

}  // namespace

SinkholeAnalysis analyse_sinkhole_run(const std::string& run_dir, std::ostream& log) {
  const fs::path dir(run_dir);
  const scene::SinkholeScene sc =
      scene::read_sinkhole_scene(read_text(dir / "scene.resolved.toml"), (dir / "scene.resolved.toml").string());
  SinkholeAnalysis a;
  a.cover_height = sc.height;
  a.grain_diameter = 2.0 * sc.mean_radius;

  std::vector<std::string> q;
  std::vector<std::vector<double>> rows;
  read_series_csv((dir / "timeseries.csv").string(), q, rows);
  analysis::ErosionHistory h;
  for (const auto& r : rows) {
    h.time.push_back(r[0]);
    h.eroded.push_back(r[1]);
    h.surface.push_back(r[3]);
    h.front.push_back(r[4]);
  }
  a.regime = analysis::classify_regime(h, a.grain_diameter);

  const ProfileSeries column = read_profile_csv((dir / "profiles_column.csv").string(), "height_m");
  const ProfileSeries across = read_profile_csv((dir / "profiles_across.csv").string(), "x_m");
  const std::size_t nb = across.positions.size();
  const std::vector<double> reference(across.at(0), across.at(0) + nb);
  const std::vector<double> last(across.at(across.times.size() - 1), across.at(across.times.size() - 1) + nb);
  a.width_at_end = analysis::collapse_width(across.positions, reference, last, 0.0);
  std::vector<double> at_t0;
  if (a.regime.onset.found) {
    const std::size_t k = frame_at(across, a.regime.onset.t0);
    at_t0.assign(across.at(k), across.at(k) + nb);
    a.lambda = analysis::collapse_width(across.positions, reference, at_t0, 0.0);
    for (double th : {0.05, 0.10, 0.20}) {
      analysis::WidthRule rule;
      rule.threshold = th;
      a.lambda_sensitivity.emplace_back(th, analysis::collapse_width(across.positions, reference, at_t0, 0.0, rule));
    }
  }

  // The spatio-temporal diagram, heights in cm above the floor, with the series drawn over it.
  {
    const auto nt = int(column.times.size()), nz = int(column.positions.size());
    std::vector<double> grid(std::size_t(nt) * std::size_t(nz));
    for (int k = 0; k < nt; ++k)
      for (int b = 0; b < nz; ++b) grid[std::size_t(b) * std::size_t(nt) + std::size_t(k)] = column.at(std::size_t(k))[b];
    const double dz = column.positions.size() > 1 ? column.positions[1] - column.positions[0] : 1.0;
    io::Plot plot(1100, 700, {column.times.front(), column.times.back(), "TIME (S)"},
                  {100 * (column.positions.front() - 0.5 * dz), 100 * (column.positions.back() + 0.5 * dz),
                   "HEIGHT ABOVE THE FLOOR (CM)"},
                  sc.name + ": CENTRAL COLUMN");
    plot.heatmap(grid, nt, nz, 0.0, 1.0, "SOLID FRACTION");
    std::vector<double> surface_cm, front_cm;
    for (std::size_t k = 0; k < h.time.size(); ++k) surface_cm.push_back(100 * h.surface[k]), front_cm.push_back(100 * h.front[k]);
    plot.line(h.time, surface_cm, {255, 255, 255}, "SURFACE");
    plot.line(h.time, front_cm, {213, 94, 0}, "DAMAGE FRONT");
    if (a.regime.onset.found) plot.vertical_marker(a.regime.onset.t0, {255, 0, 0}, "T0");
    io::write_png((dir / "space_time_column.png").string(), plot.finish());
  }
  if (a.regime.onset.found) {
    std::vector<double> x_cm;
    for (double x : across.positions) x_cm.push_back(100 * x);
    io::Plot plot(1100, 600, {x_cm.front(), x_cm.back(), "X FROM THE ORIFICE AXIS (CM)"}, {0.0, 1.0, "SOLID FRACTION"},
                  sc.name + ": COVER AVERAGE AT T0");
    plot.line(x_cm, reference, io::series_colour(6), "UNDISTURBED");
    plot.line(x_cm, at_t0, io::series_colour(0), "AT T0");
    if (a.lambda.found) {
      plot.vertical_marker(100 * a.lambda.x_left, io::series_colour(1), "LAMBDA (10 %)");
      plot.vertical_marker(100 * a.lambda.x_right, io::series_colour(1));
    }
    io::write_png((dir / "profile_at_t0.png").string(), plot.finish());
  }

  std::ostringstream md, csv;
  md.precision(4);
  csv.precision(8);
  md << "# Erosion analysis: " << sc.name << "\n\n"
     << "Regime: **" << analysis::regime_name(a.regime.regime) << "** (confidence " << a.regime.confidence << ")\n\n"
     << "Evidence: " << a.regime.evidence << ".\n\n| quantity | value |\n|---|---|\n"
     << "| cover H, grain diameter d | " << sc.height << " m, " << a.grain_diameter << " m |\n";
  if (a.regime.onset.found) md << "| t0 (surface down by 0.5 d) | " << a.regime.onset.t0 << " s |\n";
  else md << "| t0 | none: the surface held (final drop " << a.regime.onset.final_drop << " m) |\n";
  md << "| damage front at the surface | "
     << (std::isnan(a.regime.t_front) ? std::string("never") : std::to_string(a.regime.t_front) + " s") << " |\n";
  if (a.lambda.found)
    md << "| lambda (loss > 10 %) | " << a.lambda.width << " m = " << a.lambda.width / sc.height << " H (Sowers: 0.667 H) |\n";
  for (const auto& [th, w] : a.lambda_sensitivity)
    md << "| lambda at " << 100 * th << " % | " << (w.found ? std::to_string(w.width) + " m" : "no zone") << " |\n";
  if (a.width_at_end.found) md << "| disturbed width at the end | " << a.width_at_end.width << " m |\n";
  md << "\nPictures: `space_time_column.png`" << (a.regime.onset.found ? ", `profile_at_t0.png`" : "") << ".\n";
  csv << "key,value\n";
  for (const auto& [k, v] : a.numbers()) csv << k << "," << v << "\n";
  io::write_file_atomic((dir / "analysis.md").string(), md.str());
  io::write_file_atomic((dir / "analysis.csv").string(), csv.str());
  log << "regime: " << analysis::regime_name(a.regime.regime) << " (confidence " << a.regime.confidence << "): "
      << a.regime.evidence << "\n";
  if (a.lambda.found)
    log << "t0 = " << a.regime.onset.t0 << " s, lambda = " << a.lambda.width << " m = " << a.lambda.width / sc.height
        << " H\n";
  return a;
}

}  // namespace suffosion::data
