#include "reports/ensemble_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <set>
#include <sstream>

#include "reports/plot.hpp"
#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"

namespace suffosion::reports {

using data::lines_text;
using data::majority_label;
using data::report_number;
using data::SpreadOf;

namespace {

std::string spread_text(const SpreadOf& s, const char* unit) {
  if (s.count == 0) return "none";
  std::ostringstream o;
  o << report_number(s.mean) << " " << unit << " (sd " << report_number(s.sd, 2) << ", " << report_number(s.min)
    << " to " << report_number(s.max) << ", " << s.count << (s.count == 1 ? " run)" : " runs)");
  return o.str();
}

}  // namespace

void write_ensemble_report(const std::string& dir, const std::string& scene_name, double cover_height,
                           const std::vector<EnsembleMember>& members, const EnsembleSummary& summary,
                           const std::vector<std::string>& failed) {
  std::ostringstream csv;
  csv << "seed,grains,regime,confidence,decided_by,t0_s,lambda_m,lambda_over_h,eroded_mass_kg_m,"
         "rule_variants_agreeing,rule_variants,wall_s\n";
  csv << std::setprecision(8);
  for (const EnsembleMember& m : members)  // decided_by has no commas (RegimeCall::decided_by)
    csv << m.seed << "," << m.grains << "," << analysis::regime_name(m.regime) << "," << m.confidence << ","
        << m.decided_by << "," << m.t0 << "," << m.lambda << "," << m.lambda / cover_height << "," << m.eroded_mass
        << "," << m.variants_agreeing << "," << m.variants << "," << m.wall_s << "\n";
  io::write_file_atomic(dir + "/ensemble.csv", csv.str());

  std::ostringstream md;
  md << "# Ensemble of " << scene_name << " over " << summary.runs << " packings\n\n"
     << "The same scene on the packings of seeds " << (members.empty() ? 0 : members.front().seed) << " to "
     << (members.empty() ? 0 : members.back().seed)
     << " (sample.seed), each run analysed as `suffosion run` does (its folder seed_N holds analysis.md).\n\n"
     << "| seed | grains | regime | confidence | the rule's line | the same with the rule's numbers moved | t0 (s) "
        "| lambda (m) | lambda / H | eroded (kg/m) | wall (s) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const EnsembleMember& m : members)
    md << "| " << m.seed << " | " << m.grains << " | " << analysis::regime_name(m.regime) << " | "
       << report_number(m.confidence, 2) << " | " << m.decided_by << " | "
       << (m.variants ? std::to_string(m.variants_agreeing) + " of " + std::to_string(m.variants) : std::string("-"))
       << " | " << report_number(m.t0) << " | " << report_number(m.lambda) << " | "
       << report_number(m.lambda / cover_height, 3) << " | " << report_number(m.eroded_mass) << " | "
       << report_number(m.wall_s) << " |\n";
  md << "\n| summary | |\n|---|---|\n| runs per regime | ";
  for (int r = 0; r < 4; ++r)
    md << (r ? ", " : "") << analysis::regime_name(analysis::Regime(r)) << " " << summary.count[r];
  md << " |\n| runs per line of the rule | " << lines_text(summary) << " |\n| majority (more than half of the runs) | "
     << (summary.majority == analysis::Regime::undecided
             ? std::string("none: the packings disagree, or most runs are undecided")
             : std::string(analysis::regime_name(summary.majority)) + " (" +
                   report_number(100.0 * summary.majority_share, 3) + " % of the runs)")
     << " |\n| t0 | " << spread_text(summary.t0, "s") << " |\n| lambda at t0 | " << spread_text(summary.lambda, "m")
     << (summary.lambda.count ? " = " + report_number(summary.lambda.mean / cover_height, 3) + " H" : std::string())
     << " |\n| eroded mass at the end | " << spread_text(summary.eroded_mass, "kg/m") << " |\n";
  bool shorter = false;
  for (const EnsembleMember& m : members)
    if (!m.shorter_run.empty()) {
      if (!shorter)
        md << "\nCounted from a shorter run (the continuation failed; its folder holds that run and FAILED.txt):\n\n";
      shorter = true;
      md << "- seed " << m.seed << ": " << m.shorter_run << "\n";
    }
  if (!failed.empty()) {
    md << "\nLeft out, the run failed (its folder holds FAILED.txt):\n\n";
    for (const std::string& f : failed) md << "- " << f << "\n";
  }
  io::write_file_atomic(dir + "/ensemble.md", md.str());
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
  Plot plot(900, 560, {*x_lo - hx, *x_hi + hx, keys[0]}, {*y_lo - hy, y_top, two_keys ? keys[1] : "SEED"},
                "REGIMES OF " + scene_name);
  // One marker per run: at (value, seed) with one key; with two, the seeds of a point side by side, close
  // (over a quarter of the half gap to the next point), so that a point's seeds read as one point.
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
        mx.push_back(p.values[0] + (n > 1 ? 0.25 * hx * (2.0 * at / (n - 1) - 1.0) : 0.0));
        my.push_back(p.values[1]);
      }
    const auto regime = analysis::Regime(r);
    const io::Rgb colour = regime == analysis::Regime::undecided ? io::Rgb{150, 150, 150} : series_colour(r);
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

}  // namespace suffosion::reports
