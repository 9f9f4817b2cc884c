#include "analysis/regime_map.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <set>
#include <sstream>

#include "io/plot.hpp"
#include "io/png_writer.hpp"
#include "io/vtk_writer.hpp"

namespace suffosion::data {

std::string map_point_folder(const std::vector<std::string>& keys, const std::vector<std::string>& values) {
  std::string name;
  for (std::size_t k = 0; k < keys.size() && k < values.size(); ++k) {
    if (k) name += "__";
    name += keys[k];
    name += "=";
    name += values[k];
  }
  return name;
}

namespace {

// Half the smallest gap between the distinct values of one axis (1 when there is a single value): the room
// a point's markers may spread over, and the axis margin.
double half_gap(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  double gap = INFINITY;
  for (std::size_t k = 1; k < v.size(); ++k) gap = std::min(gap, v[k] - v[k - 1]);
  return std::isfinite(gap) ? 0.5 * gap : std::max(1.0, 0.5 * std::abs(v.empty() ? 1.0 : v[0]));
}

void write_map_png(const std::string& path, const std::string& scene_name, const std::vector<std::string>& keys,
                   const std::vector<MapPoint>& points) {
  const bool two_keys = keys.size() > 1;
  std::vector<double> xs, ys;
  std::set<std::uint64_t> seeds;
  for (const MapPoint& p : points) {
    xs.push_back(p.values[0]);
    if (two_keys) ys.push_back(p.values[1]);
    for (const EnsembleMember& m : p.members) seeds.insert(m.seed);
  }
  if (!two_keys)
    for (std::uint64_t s : seeds) ys.push_back(double(s));
  if (xs.empty() || ys.empty()) return;
  const double hx = half_gap(xs), hy = half_gap(ys);
  const auto [x_lo, x_hi] = std::minmax_element(xs.begin(), xs.end());
  const auto [y_lo, y_hi] = std::minmax_element(ys.begin(), ys.end());
  // Room above the highest row for the legend (four lines in the frame's top right corner).
  const double y_top = *y_hi + hy + 0.4 * (*y_hi - *y_lo + 2.0 * hy);
  io::Plot plot(900, 560, {*x_lo - hx, *x_hi + hx, keys[0]}, {*y_lo - hy, y_top, two_keys ? keys[1] : "SEED"},
                "REGIMES OF " + scene_name);
  // One marker per run: at (value, seed) with one key; with two, the seeds of a point side by side over
  // 0.8 of the room between points.
  const std::vector<std::uint64_t> seed_order(seeds.begin(), seeds.end());
  for (int r = 0; r < 4; ++r) {
    std::vector<double> mx, my;
    for (const MapPoint& p : points)
      for (const EnsembleMember& m : p.members) {
        if (int(m.regime) != r) continue;
        if (!two_keys) {
          mx.push_back(p.values[0]), my.push_back(double(m.seed));
          continue;
        }
        const auto at = double(std::find(seed_order.begin(), seed_order.end(), m.seed) - seed_order.begin());
        const double n = double(seed_order.size());
        mx.push_back(p.values[0] + (n > 1 ? 0.8 * hx * (2.0 * at / (n - 1) - 1.0) : 0.0));
        my.push_back(p.values[1]);
      }
    const auto regime = analysis::Regime(r);
    const io::Rgb colour = regime == analysis::Regime::undecided ? io::Rgb{150, 150, 150} : io::series_colour(r);
    plot.points(mx, my, colour, analysis::regime_name(regime), 7);
  }
  // Beside, then renamed over the last one: a map stopped while drawing keeps its previous picture.
  const std::string fresh = path + ".part";
  io::write_png(fresh, plot.finish());
  std::filesystem::rename(fresh, path);
}

}  // namespace

void write_regime_map(const std::string& dir, const std::string& scene_name, const std::vector<std::string>& keys,
                      const std::vector<MapPoint>& points) {
  std::ostringstream csv;
  csv << std::setprecision(8);
  for (const std::string& k : keys) csv << k << ",";
  csv << "runs,failed,stable_cavity,dropout,subsidence,undecided,majority,majority_share,t0_mean_s,"
         "lambda_over_h_mean,eroded_mass_mean_kg_m\n";
  for (const MapPoint& p : points) {
    for (double v : p.values) csv << v << ",";
    const EnsembleSummary& s = p.summary;
    csv << s.runs << "," << p.failed << "," << s.count[0] << "," << s.count[1] << "," << s.count[2] << "," << s.count[3]
        << "," << majority_label(s) << "," << s.majority_share << "," << s.t0.mean << ","
        << s.lambda.mean / p.cover_height << "," << s.eroded_mass.mean << "\n";
  }
  io::write_file_atomic(dir + "/map.csv", csv.str());

  std::ostringstream md;
  md << "# Regime map of " << scene_name << "\n\n"
     << "Each point is an ensemble over the same packings (its folder holds ensemble.md, and a folder per seed "
        "with the run's analysis.md). Majority: the regime of more than half of the point's runs; undecided "
        "when more than half are, split when no regime has that. Picture: map.png (every run a marker, coloured by its "
        "regime).\n\n|";
  for (const std::string& k : keys) md << " " << k << " |";
  md << " runs | stable cavity | dropout | subsidence | undecided | majority | t0 mean (s) | lambda / H mean | "
        "eroded mean (kg/m) | failed | the rule's lines |\n|";
  for (std::size_t k = 0; k < keys.size() + 11; ++k) md << "---|";
  md << "\n";
  for (const MapPoint& p : points) {
    const EnsembleSummary& s = p.summary;
    md << "|";
    for (double v : p.values) md << " " << report_number(v, 6) << " |";
    md << " " << s.runs << " | " << s.count[0] << " | " << s.count[1] << " | " << s.count[2] << " | " << s.count[3]
       << " | " << majority_label(s);
    if (s.majority != analysis::Regime::undecided) md << " (" << report_number(100.0 * s.majority_share, 3) << " %)";
    md << " | " << report_number(s.t0.mean) << " | " << report_number(s.lambda.mean / p.cover_height, 3) << " | "
       << report_number(s.eroded_mass.mean) << " | " << p.failed << " | " << lines_text(s) << " |\n";
  }
  io::write_file_atomic(dir + "/map.md", md.str());
  write_map_png(dir + "/map.png", scene_name, keys, points);
}

}  // namespace suffosion::data
