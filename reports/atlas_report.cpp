#include "reports/atlas_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "reports/plot.hpp"
#include "reports/risk_report.hpp"
#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"

namespace suffosion::reports {

namespace {

const char* regime_names[4] = {"STABLE CAVITY", "DROPOUT", "SUBSIDENCE", "UNDECIDED"};
// Room above a phase diagram's runs, a fraction of their span, for its four-line legend.
constexpr double legend_room = 0.35;

io::Rgb regime_colour(int k) { return k == 3 ? io::Rgb{150, 150, 150} : series_colour(k); }

// One marker per run at (x, y), coloured by its regime; the runs of one point (its packings) side by side,
// `step` apart along x, so that one regime does not hide another.
template <class X, class Y>
void regime_points(Plot& plot, const hazard::Atlas& atlas, X x, Y y, double step) {
  std::map<std::pair<double, double>, std::vector<std::size_t>> at_point;
  for (std::size_t k = 0; k < atlas.runs.size(); ++k) at_point[{x(atlas.runs[k]), y(atlas.runs[k])}].push_back(k);
  std::vector<double> shift(atlas.runs.size(), 0.0);
  for (const auto& [point, runs] : at_point)
    for (std::size_t j = 0; j < runs.size(); ++j) shift[runs[j]] = step * (double(j) - 0.5 * double(runs.size() - 1));
  for (int k = 0; k < 4; ++k) {
    std::vector<double> px, py;
    for (std::size_t j = 0; j < atlas.runs.size(); ++j)
      if (int(atlas.runs[j].regime) == k) px.push_back(x(atlas.runs[j]) + shift[j]), py.push_back(y(atlas.runs[j]));
    if (!px.empty()) plot.points(px, py, regime_colour(k), regime_names[k], 5);
  }
}

// The markers' step apart: about 1.2 markers of this plot's x span.
double marker_step(const Range& xr) { return 0.012 * (xr.hi > xr.lo ? xr.hi - xr.lo : 1.0); }

void phase_similarity(const std::string& path, const hazard::Atlas& atlas) {
  Range xr, yr;
  for (const hazard::AtlasRun& r : atlas.runs) xr.add(std::log10(r.pi_p)), yr.add(std::log10(r.pi_c));
  Plot plot(960, 700, xr.padded("LOG10 PI_P: PRESSURE DROP OVER BUOYANT COVER WEIGHT", 0.05, 0.05),
            yr.padded("LOG10 PI_C: COHESION OVER BUOYANT COVER WEIGHT", 0.05, legend_room),
            "THE ATLAS IN THE SIMILARITY GROUPS");
  regime_points(plot, atlas, [](const hazard::AtlasRun& r) { return std::log10(r.pi_p); },
                [](const hazard::AtlasRun& r) { return std::log10(r.pi_c); }, marker_step(xr));
  io::write_png(path, plot.finish());
}

// The paper's grouping: P H gathers its regime frontiers over H at one Coh (its Fig. 12a plots P H against
// the orifice, which this atlas does not vary). Each H's runs a little to the right of the last's.
void phase_paper(const std::string& path, const hazard::Atlas& atlas) {
  std::vector<double> heights;
  for (const hazard::AtlasRun& r : atlas.runs) heights.push_back(r.cover_thickness);
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  const auto x = [&](const hazard::AtlasRun& r) {
    const auto rank = double(std::lower_bound(heights.begin(), heights.end(), r.cover_thickness) - heights.begin());
    return std::log10(r.cohesion_number) + 0.03 * (rank - 0.5 * double(heights.size() - 1));
  };
  const auto y = [](const hazard::AtlasRun& r) { return std::log10(r.inlet_pressure * r.cover_thickness); };
  Range xr, yr;
  for (const hazard::AtlasRun& r : atlas.runs) xr.add(x(r)), yr.add(y(r));
  std::string label = "LOG10 COH, THE COVERS SIDE BY SIDE: H =";
  for (double h : heights) {  // piece by piece: GCC 12's -Wrestrict on + chains
    label += ' ';
    label += risk_number(h);
  }
  label += " M";
  Plot plot(960, 700, xr.padded(label, 0.05, 0.05), yr.padded("LOG10 P H (PA M)", 0.05, legend_room),
            "THE PAPER'S GROUPING: P H AGAINST COH");
  regime_points(plot, atlas, x, y, marker_step(xr));
  io::write_png(path, plot.finish());
}

void sizes_against_thickness(const std::string& path, const hazard::Atlas& atlas, const hazard::AtlasSummary& s) {
  Range xr, yr;
  std::vector<double> lx, ly, tx, ty;
  for (const hazard::AtlasRun& r : atlas.runs) {
    if (r.regime == analysis::Regime::dropout && std::isfinite(r.collapse_width))
      lx.push_back(r.cover_thickness), ly.push_back(r.collapse_width);
    if (r.regime == analysis::Regime::subsidence && std::isfinite(r.trough_width))
      tx.push_back(r.cover_thickness), ty.push_back(r.trough_width);
  }
  for (double v : lx) xr.add(v);
  for (double v : tx) xr.add(v);
  for (double v : ly) yr.add(v);
  for (double v : ty) yr.add(v);
  xr.add(0.0), yr.add(0.0);
  const Axis x = xr.axis("COVER THICKNESS H (M)", true);
  Plot plot(960, 600, x, yr.axis("WIDTH (M)", true), "COLLAPSE WIDTH AND TROUGH WIDTH AGAINST H");
  if (!tx.empty()) plot.points(tx, ty, series_colour(2), "SUBSIDENCE TROUGH W", 4);
  if (!lx.empty()) plot.points(lx, ly, series_colour(1), "DROPOUT LAMBDA", 4);
  const std::vector<double> ends = {0.0, x.max};
  plot.line(ends, {0.0, x.max}, series_colour(5), "PAPER LAMBDA = H");
  plot.line(ends, {0.0, 2.0 / 3.0 * x.max}, series_colour(4), "SOWERS 2/3 H");
  if (s.collapse_width.fitted) plot.line(ends, {0.0, s.collapse_width.slope * x.max}, series_colour(1), "FIT LAMBDA = S H");
  if (s.trough_width.fitted)
    plot.line(ends, {s.trough_width.intercept, s.trough_width.intercept + s.trough_width.slope * x.max}, series_colour(2),
              "FIT W = A + B H");
  io::write_png(path, plot.finish());
}

}  // namespace

std::vector<std::string> write_atlas_report(const std::string& dir, const hazard::Atlas& atlas,
                                            const hazard::AtlasSummary& s, const std::string& command) {
  std::filesystem::create_directories(dir);
  const auto n = [](double x) {
    const std::string t = risk_number(x);
    return t.empty() ? std::string("-") : t;
  };
  std::ostringstream md;
  md << "# The regime atlas\n\n" << atlas.runs.size() << " finished sinkhole runs of " << atlas.source << " (hash "
     << atlas.hash << "; " << atlas.skipped << " rows left out: failed, running or without groups), kappa = "
     << n(atlas.kappa) << ": " << s.regimes[0] << " stable cavities, " << s.regimes[1] << " dropouts, " << s.regimes[2]
     << " subsidences, " << s.regimes[3] << " undecided.\n\n"
     << "## Points\n\n| H (m) | L (m) | Coh | P_inlet (Pa) | run (s) | stable | dropout | subsidence | undecided |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const hazard::AtlasPoint& p : s.points)
    md << "| " << n(p.cover_thickness) << " | " << n(p.sample_length) << " | " << n(p.cohesion_number) << " | "
       << n(p.inlet_pressure) << " | " << n(p.duration) << " | " << p.regimes[0] << " | " << p.regimes[1] << " | "
       << p.regimes[2] << " | " << p.regimes[3] << " |\n";
  md << "\nFigures: `phase_similarity.png` (the groups the hazard module maps a site by), `phase_paper.png` (P H "
        "against Coh: the paper's grouping, which gathers its frontiers over H at one Coh; its Fig. 12a plots P H "
        "against the orifice, which this atlas does not vary).\n\n## Size laws (GSL least squares)\n\n";
  const hazard::LineFit& l = s.collapse_width;
  if (l.fitted)
    md << "- Dropouts: lambda = s H with s = " << n(l.slope) << " +- " << n(l.slope_error) << " (standard error; "
       << l.runs << " runs, residual sd " << n(l.residual_sd) << " m), against the paper's 1 and Sowers' 2/3";
  else
    md << "- Dropouts: " << l.runs << " with a measured lambda, too few for a fit";
  md << "; " << s.collapse_width_lower_bounds << " more reach the side walls (lower bounds, left out).\n";
  const hazard::LineFit& t = s.trough_width;
  if (t.fitted)
    md << "- Subsidence troughs: W = " << n(t.intercept) << " m + " << n(t.slope) << " H (slope +- " << n(t.slope_error)
       << "; " << t.runs << " runs, residual sd " << n(t.residual_sd) << " m, " << s.trough_width_lower_bounds
       << " of them lower bounds at the walls). A slope near 0 and an intercept near the sample's width say the trough "
          "follows the sample, not the cover.\n";
  else
    md << "- Subsidence troughs: " << t.runs << " runs, too few thicknesses for a line.\n";
  md << "\nFigure: `sizes_against_thickness.png`.\n\n## Made by\n\n```sh\n" << command << "\n```\n";
  const std::string d = dir + "/";
  io::write_file_atomic(d + "atlas.md", md.str());
  phase_similarity(d + "phase_similarity.png", atlas);
  phase_paper(d + "phase_paper.png", atlas);
  sizes_against_thickness(d + "sizes_against_thickness.png", atlas, s);
  return {d + "atlas.md", d + "phase_similarity.png", d + "phase_paper.png", d + "sizes_against_thickness.png"};
}

}  // namespace suffosion::reports
