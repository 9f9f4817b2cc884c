#include "reports/atlas_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <tuple>

#include "hazard/assessment.hpp"
#include "reports/plot.hpp"
#include "reports/risk_report.hpp"
#include "solver/core/error.hpp"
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

// The regime model's frontiers in the plane of the plot's axes (features(a, b): the model's features at the
// point a, b of the axes, the third held): the cells of a 400 x 300 grid over the axes whose most likely
// regime differs from their right or upper neighbour's.
template <class FeaturesAt>
void model_frontier(Plot& plot, const Axis& x, const Axis& y, const hazard::RegimeModel& model, FeaturesAt features) {
  constexpr int nx = 400, ny = 300;
  std::vector<int> most(nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const hazard::RegimeProbabilities p =
          model.probabilities(features(x.min + (i + 0.5) * (x.max - x.min) / nx, y.min + (j + 0.5) * (y.max - y.min) / ny));
      most[std::size_t(j * nx + i)] = int(std::max_element(p.begin(), p.end()) - p.begin());
    }
  std::vector<double> fx, fy;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int here = most[std::size_t(j * nx + i)];
      if ((i + 1 < nx && most[std::size_t(j * nx + i + 1)] != here) || (j + 1 < ny && most[std::size_t((j + 1) * nx + i)] != here))
        fx.push_back(x.min + (i + 1.0) * (x.max - x.min) / nx), fy.push_back(y.min + (j + 1.0) * (y.max - y.min) / ny);
    }
  if (!fx.empty()) plot.points(fx, fy, io::Rgb{40, 40, 40}, "MODEL FRONTIER", 1);
}

// A phase diagram in two of the log groups, every run a marker coloured by its regime, the model's frontier
// with the third group held at `third` (log10); `features(x, y)` orders the three as the model's features.
template <class X, class Y, class Features>
void phase_in_groups(const std::string& path, const hazard::Atlas& atlas, const hazard::RouteModel* model,
                     const std::string& x_label, X x_of, const std::string& y_label, Y y_of, const std::string& title,
                     Features features) {
  Range xr, yr;
  for (const hazard::AtlasRun& r : atlas.runs) xr.add(x_of(r)), yr.add(y_of(r));
  const Axis x = xr.padded(x_label, 0.05, 0.05);
  const Axis y = yr.padded(y_label, 0.05, legend_room);
  Plot plot(960, 700, x, y, title);
  if (model) model_frontier(plot, x, y, model->model, features);
  regime_points(plot, atlas, x_of, y_of, marker_step(xr));
  io::write_png(path, plot.finish());
}

const char* const log_pi_p = "LOG10 PI_P: PRESSURE DROP OVER BUOYANT COVER WEIGHT";

void phase_similarity(const std::string& path, const hazard::Atlas& atlas, const hazard::RouteModel* model,
                      double median_pi_delta) {
  const double third = std::log10(median_pi_delta);
  phase_in_groups(
      path, atlas, model, log_pi_p, [](const hazard::AtlasRun& r) { return std::log10(r.pi_p); },
      "LOG10 PI_C: COHESION OVER BUOYANT COVER WEIGHT", [](const hazard::AtlasRun& r) { return std::log10(r.pi_c); },
      model ? "THE ATLAS IN THE SIMILARITY GROUPS, THE MODEL AT PI_DELTA = " + risk_number(median_pi_delta)
            : std::string("THE ATLAS IN THE SIMILARITY GROUPS"),
      [&](double a, double b) { return hazard::Features{a, b, third}; });
}

// Pi_P against Pi_Delta (the paper's Fig. 11 in the similarity groups, every cover and Coh at once), the
// model's frontier at the runs' median Pi_c.
void phase_pi_delta(const std::string& path, const hazard::Atlas& atlas, const hazard::RouteModel* model,
                    double median_pi_c) {
  const double third = std::log10(median_pi_c);
  phase_in_groups(
      path, atlas, model, "LOG10 PI_DELTA: ORIFICE OVER COVER THICKNESS",
      [](const hazard::AtlasRun& r) { return std::log10(r.pi_delta); }, log_pi_p,
      [](const hazard::AtlasRun& r) { return std::log10(r.pi_p); },
      model ? "PI_P AGAINST PI_DELTA, THE MODEL AT PI_C = " + risk_number(median_pi_c) : std::string("PI_P AGAINST PI_DELTA"),
      [&](double a, double b) { return hazard::Features{b, third, a}; });
}

// The paper's Fig. 12a: P H against the orifice for every cover at one Coh, the Coh of the atlas with the
// most distinct (H, orifice, P_inlet) points among those run at two orifices or more; each H's runs a little
// to the right of the last's (at one H, its Fig. 11 scaled). Returns the Coh drawn (0: none).
double phase_orifice(const std::string& path, const hazard::Atlas& atlas) {
  std::map<double, std::vector<std::array<double, 3>>> points;  // Coh -> (Delta, H, P)
  for (const hazard::AtlasRun& r : atlas.runs)
    points[r.cohesion_number].push_back({r.pi_delta * r.cover_thickness, r.cover_thickness, r.inlet_pressure});
  double coh = 0.0;
  std::size_t most = 0;
  for (auto& [c, at] : points) {
    std::sort(at.begin(), at.end());
    at.erase(std::unique(at.begin(), at.end()), at.end());
    std::vector<double> orifices;
    for (const auto& p : at) orifices.push_back(p[0]);
    orifices.erase(std::unique(orifices.begin(), orifices.end()), orifices.end());
    if (orifices.size() >= 2 && at.size() > most) most = at.size(), coh = c;
  }
  if (most == 0) return 0.0;
  hazard::Atlas slice = atlas;
  std::erase_if(slice.runs, [&](const hazard::AtlasRun& r) { return r.cohesion_number != coh; });
  std::vector<double> heights;
  for (const hazard::AtlasRun& r : slice.runs) heights.push_back(r.cover_thickness);
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  Range span;
  for (const hazard::AtlasRun& r : slice.runs) span.add(r.pi_delta * r.cover_thickness);
  const double side = 0.02 * (span.hi > span.lo ? span.hi - span.lo : 0.01);
  const auto x = [&](const hazard::AtlasRun& r) {
    const auto rank = double(std::lower_bound(heights.begin(), heights.end(), r.cover_thickness) - heights.begin());
    return r.pi_delta * r.cover_thickness + side * (rank - 0.5 * double(heights.size() - 1));
  };
  const auto y = [](const hazard::AtlasRun& r) { return std::log10(r.inlet_pressure * r.cover_thickness); };
  Range xr, yr;
  for (const hazard::AtlasRun& r : slice.runs) xr.add(x(r)), yr.add(y(r));
  xr.add(0.0);
  std::string label = "ORIFICE DELTA (M), THE COVERS SIDE BY SIDE: H =";
  for (double h : heights) {
    label += ' ';
    label += risk_number(h);
  }
  label += " M";
  Plot plot(960, 700, xr.padded(label, 0.05, 0.05), yr.padded("LOG10 P H (PA M)", 0.1, legend_room),
            "P H AGAINST THE ORIFICE AT COH = " + risk_number(coh));
  regime_points(plot, slice, x, y, marker_step(xr));
  io::write_png(path, plot.finish());
  return coh;
}

// The collapse's onset against the inlet pressure, every run with a t0, coloured by regime.
void onset_against_pressure(const std::string& path, const hazard::Atlas& atlas) {
  hazard::Atlas timed = atlas;
  std::erase_if(timed.runs, [](const hazard::AtlasRun& r) { return !std::isfinite(r.t0); });
  const auto x = [](const hazard::AtlasRun& r) { return std::log10(r.inlet_pressure); };
  const auto y = [](const hazard::AtlasRun& r) { return r.t0; };
  Range xr, yr;
  for (const hazard::AtlasRun& r : timed.runs) xr.add(x(r)), yr.add(y(r));
  yr.add(0.0);
  Plot plot(960, 600, xr.padded("LOG10 P_INLET (PA)", 0.05, 0.05), yr.padded("T0: ONSET OF THE COLLAPSE (S)", 0.02, legend_room),
            "ONSET OF THE COLLAPSE AGAINST THE INLET PRESSURE");
  regime_points(plot, timed, x, y, marker_step(xr));
  io::write_png(path, plot.finish());
}

// The paper's Fig. 15 as a ratio: lambda / H of the dropouts against H, the line fit with its 95 % band,
// the paper's 1 and Sowers' 2/3.
void lambda_over_thickness(const std::string& path, const hazard::Atlas& atlas, const hazard::AtlasSummary& s) {
  std::vector<double> hx, ratio;
  Range xr, yr;
  for (const hazard::AtlasRun& r : atlas.runs)
    if (r.regime == analysis::Regime::dropout && std::isfinite(r.collapse_width) && !r.collapse_width_lower_bound)
      hx.push_back(r.cover_thickness), ratio.push_back(r.collapse_width / r.cover_thickness);
  for (double v : hx) xr.add(v);
  for (double v : ratio) yr.add(v);
  const Range covers = xr;  // the fit is drawn over the runs' covers only
  xr.add(0.0), yr.add(0.0), yr.add(1.0);
  const Axis x = xr.padded("COVER THICKNESS H (M)", 0.0, 0.08);
  Plot plot(960, 600, x, yr.padded("LAMBDA / H", 0.0, legend_room), "DROPOUTS: LAMBDA / H AGAINST H");
  if (!hx.empty()) plot.points(hx, ratio, series_colour(1), "DROPOUT LAMBDA / H", 4);
  const std::vector<double> ends = {0.0, x.max};
  plot.line(ends, {1.0, 1.0}, series_colour(5), "PAPER LAMBDA = H");
  plot.line(ends, {2.0 / 3.0, 2.0 / 3.0}, series_colour(4), "SOWERS 2/3 H");
  const hazard::LineFit& f = s.lambda_over_h;
  if (f.fitted) {
    std::vector<double> gx, mid, lo, hi;
    for (int k = 0; k <= 60; ++k) {
      const double h = covers.lo + (covers.hi - covers.lo) * k / 60.0;
      gx.push_back(h), mid.push_back(f.at(h)), lo.push_back(f.at(h) - f.band95(h)), hi.push_back(f.at(h) + f.band95(h));
    }
    plot.line(gx, mid, series_colour(1), "FIT LAMBDA / H = A + B H");
    plot.line(gx, lo, series_colour(3), "ITS 95 % BAND");
    plot.line(gx, hi, series_colour(3));
  }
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
            "THE GROUPING OF THE PAPER: P H AGAINST COH");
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
  const Axis x = xr.padded("COVER THICKNESS H (M)", 0.0, 0.08);
  Plot plot(960, 600, x, yr.padded("WIDTH (M)", 0.0, legend_room + 0.15), "COLLAPSE WIDTH AND TROUGH WIDTH AGAINST H");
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
     << " subsidences, " << s.regimes[3] << " undecided. The regime model and the size laws read these; "
     << atlas.coarse_runs.size() << " more, on a lattice coarser than " << n(hazard::min_nodes_per_diameter)
     << " nodes per grain diameter (the coarsest rung of the resolution ladder that gives the paper's dropout, "
        "docs/validation.md), are in the points' tables and the resolution check only.\n\n"
     << "## Points\n\n| H (m) | L (m) | Coh | P_inlet (Pa) | orifice (m) | run (s) | nodes / d | stable | dropout | "
        "subsidence | undecided |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  // A lattice as the tables name it: its nodes per grain diameter, " float" when its populations are.
  const auto lattice = [&](double nodes, bool float_storage) {
    return (nodes > 0.0 ? n(nodes) : std::string("-")) + (float_storage ? " float" : "");
  };
  for (const hazard::AtlasPoint& p : s.points)
    md << "| " << n(p.cover_thickness) << " | " << n(p.sample_length) << " | " << n(p.cohesion_number) << " | "
       << n(p.inlet_pressure) << " | " << n(p.orifice) << " | " << n(p.duration) << " | "
       << lattice(p.nodes_per_diameter, p.float_storage) << " | " << p.regimes[0] << " | "
       << p.regimes[1] << " | " << p.regimes[2] << " | " << p.regimes[3] << " |\n";

  // Error against run time over the lattice: the points run at more than one resolution or storage.
  std::map<std::tuple<double, double, double, double, double>, std::vector<const hazard::AtlasPoint*>> scenes;
  for (const hazard::AtlasPoint& p : s.points)
    scenes[{p.cover_thickness, p.sample_length, p.cohesion_number, p.inlet_pressure, p.orifice}].push_back(&p);
  md << "\n## Resolution\n\nThe points run on more than one lattice (nodes per grain diameter; \"float\": the "
        "populations stored in float, else double), their regimes, the collapses' onsets t0 and sizes (lambda of a "
        "dropout, D; the trough of a subsidence, S; >= where the side walls bound it), run by run, and the mean "
        "wall time of a run on each:\n\n";
  const auto listed = [&](const hazard::AtlasPoint& p) {
    std::string onsets, sizes;
    for (double t : p.onsets) onsets += (onsets.empty() ? "" : ", ") + n(t);
    for (const hazard::AtlasPoint::Size& z : p.sizes)
      sizes += std::string(sizes.empty() ? "" : ", ") + (z.dropout ? "D " : "S ") + (z.lower_bound ? ">= " : "") + n(z.width);
    return std::make_pair(onsets.empty() ? "-" : onsets, sizes.empty() ? "-" : sizes);
  };
  bool any = false;
  for (const auto& [scene, points] : scenes) {
    std::vector<std::pair<double, bool>> lattices;
    for (const hazard::AtlasPoint* p : points) lattices.emplace_back(p->nodes_per_diameter, p->float_storage);
    std::sort(lattices.begin(), lattices.end());
    if (std::unique(lattices.begin(), lattices.end()) - lattices.begin() < 2) continue;
    if (!any) md << "| H (m) | Coh | P_inlet (Pa) | orifice (m) | nodes / d | run (s) | stable / dropout / subsidence / "
                    "undecided | t0 (s) | size (m) | wall per run (min) |\n|---|---|---|---|---|---|---|---|---|---|\n";
    any = true;
    for (const hazard::AtlasPoint* p : points) {
      std::size_t count = 0;
      for (std::size_t k : p->regimes) count += k;
      const auto [onsets, sizes] = listed(*p);
      md << "| " << n(p->cover_thickness) << " | " << n(p->cohesion_number) << " | " << n(p->inlet_pressure) << " | "
         << n(p->orifice) << " | " << lattice(p->nodes_per_diameter, p->float_storage) << " | " << n(p->duration)
         << " | " << p->regimes[0]
         << " / " << p->regimes[1] << " / " << p->regimes[2] << " / " << p->regimes[3] << " | "
         << onsets << " | " << sizes << " | " << n(p->wall_s / 60.0 / double(std::max<std::size_t>(count, 1))) << " |\n";
    }
  }
  if (!any) md << "None yet.\n";
  // The atlas's cost per lattice: wall time per simulated second over every run (threads as each ran).
  std::map<std::pair<double, bool>, std::pair<std::size_t, double>> cost;  // lattice -> runs, sum of wall / duration
  std::vector<hazard::AtlasRun> every_run = atlas.runs;
  every_run.insert(every_run.end(), atlas.coarse_runs.begin(), atlas.coarse_runs.end());
  for (const hazard::AtlasRun& r : every_run)
    if (r.duration > 0.0 && r.wall_s > 0.0) {
      auto& [runs, per_second] = cost[{r.nodes_per_diameter, r.float_storage}];
      ++runs, per_second += r.wall_s / r.duration;
    }
  md << "\nThe atlas's cost, over all its runs (on the threads each ran with: one or two here):\n\n"
        "| nodes / d | runs | wall time per simulated second (min) | runs of 1 s per hour |\n|---|---|---|---|\n";
  for (const auto& [at, c] : cost) {
    const double per_second = c.second / double(c.first);
    md << "| " << lattice(at.first, at.second) << " | " << c.first << " | " << n(per_second / 60.0)
       << " | " << n(3600.0 / per_second) << " |\n";
  }

  // The similarity route's regime model, for the frontier of its phase diagram (its third group, Pi_Delta,
  // at the runs' median).
  std::unique_ptr<hazard::RouteModel> model;
  std::vector<double> deltas, cohesions;
  for (const hazard::AtlasRun& r : atlas.runs) deltas.push_back(r.pi_delta), cohesions.push_back(r.pi_c);
  std::sort(deltas.begin(), deltas.end());
  std::sort(cohesions.begin(), cohesions.end());
  const double median_pi_delta = deltas[deltas.size() / 2], median_pi_c = cohesions[cohesions.size() / 2];
  try {
    model = std::make_unique<hazard::RouteModel>(hazard::fit_route_model(hazard::Route::similarity, atlas));
  } catch (const SceneError&) {
    // fewer than 2 decided runs: the diagram without a frontier
  }
  const std::string d = dir + "/";
  phase_similarity(d + "phase_similarity.png", atlas, model.get(), median_pi_delta);
  phase_pi_delta(d + "phase_pi_delta.png", atlas, model.get(), median_pi_c);
  phase_paper(d + "phase_paper.png", atlas);
  const double orifice_coh = phase_orifice(d + "phase_orifice.png", atlas);
  onset_against_pressure(d + "onset_against_pressure.png", atlas);
  lambda_over_thickness(d + "lambda_over_thickness.png", atlas, s);
  sizes_against_thickness(d + "sizes_against_thickness.png", atlas, s);

  md << "\nFigures: `phase_similarity.png` (the groups the hazard module maps a site by";
  if (model)
    md << ", with the frontier of its regime model, " << model->fit.knots << " knots per group at ridge "
       << n(model->fit.ridge) << ", at Pi_Delta = " << n(median_pi_delta) << ", the runs' median; fitted without the "
       << model->fit.grain_scale << " decided runs whose orifice spans under " << n(hazard::min_orifice_grains)
       << " grain diameters, which arch at the grain scale";
  md << "), `phase_pi_delta.png` (Pi_P against Pi_Delta, the paper's Fig. 11 in the similarity groups";
  if (model) md << ", the model's frontier at Pi_c = " << n(median_pi_c) << ", the runs' median";
  md << "), `phase_paper.png` (P H against Coh: the paper's grouping, which gathers its frontiers over H at one Coh), ";
  if (orifice_coh > 0.0)
    md << "`phase_orifice.png` (P H against the orifice for every cover at Coh = " << n(orifice_coh)
       << ", the paper's Fig. 12a; at one H, its Fig. 11), ";
  md << "`onset_against_pressure.png` (t0 against P_inlet).\n\n## Size laws (GSL least squares)\n\n";
  const hazard::LineFit& l = s.collapse_width;
  if (l.fitted)
    md << "- Dropouts: lambda = s H with s = " << n(l.slope) << " +- " << n(l.slope_error) << " (standard error; "
       << l.runs << " runs, residual sd " << n(l.residual_sd) << " m), against the paper's 1 and Sowers' 2/3";
  else
    md << "- Dropouts: " << l.runs << " with a measured lambda, too few for a fit";
  md << "; " << s.collapse_width_lower_bounds << " more reach the side walls (lower bounds, left out).\n";
  const hazard::LineFit& r = s.lambda_over_h;
  if (r.fitted)
    md << "- Dropouts: lambda / H = " << n(r.intercept) << (r.slope < 0.0 ? " - " : " + ") << n(std::abs(r.slope))
       << " H (H in m; slope +- " << n(r.slope_error) << ", " << r.runs << " runs, residual sd " << n(r.residual_sd)
       << "): at H = " << n(r.x_min) << " m " << n(r.at(r.x_min)) << " +- " << n(r.band95(r.x_min)) << ", at H = "
       << n(r.x_max) << " m " << n(r.at(r.x_max)) << " +- " << n(r.band95(r.x_max))
       << " (95 % band). A slope whose band holds 0 would say lambda scales with H, as the paper's Fig. 15 has it.\n";
  else
    md << "- Dropouts: lambda / H needs 3 dropouts at two thicknesses or more for a line.\n";
  const hazard::LineFit& t = s.trough_width;
  if (t.fitted)
    md << "- Subsidence troughs: W = " << n(t.intercept) << " m + " << n(t.slope) << " H (slope +- " << n(t.slope_error)
       << "; " << t.runs << " runs, residual sd " << n(t.residual_sd) << " m, " << s.trough_width_lower_bounds
       << " of them lower bounds at the walls). A slope near 0 says the trough does not follow the cover.\n";
  const hazard::SampleLengthCheck& w = s.trough_sample_length;
  if (w.points > 0)
    md << "- The same points on two sample lengths (" << w.points << " points): troughs of " << n(w.narrow_width)
       << " m on " << n(w.narrow_length) << " m (" << w.narrow_runs << " runs) and " << n(w.wide_width) << " m on "
       << n(w.wide_length) << " m (" << w.wide_runs << " runs): a ratio of " << n(w.wide_width / w.narrow_width)
       << " where the sample's is " << n(w.wide_length / w.narrow_length)
       << ". A ratio near the sample's says the walls set the trough; near 1, the cover does.\n";
  else
    md << "- Subsidence troughs: " << t.runs << " runs, too few thicknesses for a line.\n";
  md << "\nFigures: `lambda_over_thickness.png`, `sizes_against_thickness.png`.\n\n## Made by\n\n```sh\n" << command
     << "\n```\n";
  io::write_file_atomic(d + "atlas.md", md.str());
  std::vector<std::string> files = {d + "atlas.md", d + "phase_similarity.png", d + "phase_pi_delta.png",
                                    d + "phase_paper.png"};
  if (orifice_coh > 0.0) files.push_back(d + "phase_orifice.png");
  for (const char* f : {"onset_against_pressure.png", "lambda_over_thickness.png", "sizes_against_thickness.png"})
    files.push_back(d + f);
  return files;
}

}  // namespace suffosion::reports
