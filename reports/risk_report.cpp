#include "reports/risk_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "reports/plot.hpp"
#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"

namespace suffosion::reports {

using hazard::Assessment;
using hazard::Quantiles;
using hazard::RouteResult;
using hazard::RuleResult;
using hazard::ScenarioResult;

std::string risk_number(double x) {
  if (!std::isfinite(x)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

namespace {

std::string md_number(double x) {
  const std::string s = risk_number(x);
  return s.empty() ? "-" : s;
}
std::string band(double lo, double hi) {  // appended piece by piece: GCC 12's -Wrestrict is wrong on + chains
  std::string b = "[";
  b += md_number(lo);
  b += "-";
  b += md_number(hi);
  b += "]";
  return b;
}
std::string pct(double x) { return md_number(100.0 * x) + " %"; }
const char* regime_label[3] = {"stable cavity", "dropout", "subsidence"};

std::string warnings_text(const Assessment& a) {
  std::string w;
  for (const std::string& code : a.warnings) {
    if (!w.empty()) w += ";";
    w += code;
  }
  return w;
}

std::string verdict_of(const Assessment& a, const ScenarioResult& s, const RouteResult& r) {
  std::string v = "P(collapse | " + s.flood + ") = " + md_number(r.collapse) + " " + band(r.collapse_low, r.collapse_high);
  v += "; D50 = " + md_number(r.collapse_diameter.p50) + " m " + band(r.collapse_diameter.p10, r.collapse_diameter.p90);
  v += " given a collapse; class " + r.diameter_class + " / " + r.probability_class;
  if (a.out_of_domain) v += "; OUTSIDE THE ATLAS (" + pct(1.0 - r.in_domain) + " of the samples)";
  return v;
}

const char* csv_header =
    "schema_version,site_id,flood,route,samples,seed,atlas_hash,code_version,"
       "cover_thickness_m_p05,cover_thickness_m_p50,cover_thickness_m_p95,peak_head_m_p50,head_drop_m_p50,"
       "conduit_width_m_p50,cohesion_pa_p50,grain_diameter_m_p50,pi_p_p50,pi_c_p50,pi_delta_p50,in_domain_share,"
       "p_stable,p_stable_lo,p_stable_hi,p_dropout,p_dropout_lo,p_dropout_hi,p_subsidence,p_subsidence_lo,"
       "p_subsidence_hi,p_collapse,p_collapse_lo,p_collapse_hi,p_collapse_mc_error,"
       "d_p05_m,d_p50_m,d_p95_m,d_collapse_p10_m,d_collapse_p50_m,d_collapse_p90_m,p_d_gt_3m,p_d_gt_10m,"
       "d_sowers_p50_m,d_paper_p50_m,d_terzaghi_p50_m,d_drumm_undrained_p50_m,d_drumm_drained_p50_m,"
       "class_diameter,class_probability,warnings\n";

std::string csv_rows(const Assessment& a, const RiskProvenance& p) {
  std::ostringstream o;
  for (const ScenarioResult& s : a.scenarios)
    for (const RouteResult& r : s.routes) {
      const auto n = [](double x) { return risk_number(x); };
      o << "suffosion.risk/1," << a.site.id << ",\"" << s.flood << "\"," << hazard::route_key(r.route) << ","
        << a.site.samples << "," << a.site.seed << "," << a.atlas_hash << "," << p.code_version << ","
        << n(s.thickness.p05) << "," << n(s.thickness.p50) << "," << n(s.thickness.p95) << "," << n(s.peak_head.p50)
        << "," << n(s.head_drop.p50) << "," << n(s.conduit.p50) << "," << n(s.cohesion.p50) << "," << n(s.grain.p50)
        << "," << n(s.pi_p.p50) << "," << n(s.pi_c.p50) << "," << n(s.pi_delta.p50) << "," << n(r.in_domain);
      for (int k = 0; k < 3; ++k)
        o << "," << n(r.probability[std::size_t(k)]) << "," << n(r.low[std::size_t(k)]) << "," << n(r.high[std::size_t(k)]);
      o << "," << n(r.collapse) << "," << n(r.collapse_low) << "," << n(r.collapse_high) << "," << n(r.collapse_error)
        << "," << n(r.diameter.p05) << "," << n(r.diameter.p50) << "," << n(r.diameter.p95) << ","
        << n(r.collapse_diameter.p10) << "," << n(r.collapse_diameter.p50) << "," << n(r.collapse_diameter.p90) << ","
        << n(r.exceed_3m) << "," << n(r.exceed_10m);
      for (const RuleResult& rule : s.rules) o << "," << n(rule.diameter.p50);
      o << ",\"" << r.diameter_class << "\"," << r.probability_class << "," << warnings_text(a) << "\n";
    }
  return o.str();
}

std::string csv_text(const Assessment& a, const RiskProvenance& p) { return csv_header + csv_rows(a, p); }

std::string rules_table(const ScenarioResult& s) {
  std::ostringstream md;
  md << "| rule | D (m), 5 / 50 / 95 % | note | source |\n|---|---|---|---|\n";
  for (const RuleResult& r : s.rules) {
    std::string note;
    if (r.share_without > 0.0) note += pct(r.share_without) + " of the samples stable at every void size; ";
    if (r.share_beyond > 0.0) note += pct(r.share_beyond) + " beyond the chart (h/D > 10, extrapolated)";
    md << "| " << r.name << " | " << md_number(r.diameter.p05) << " / " << md_number(r.diameter.p50) << " / "
       << md_number(r.diameter.p95) << " | " << (note.empty() ? "-" : note) << " | " << r.source << " |\n";
  }
  return md.str();
}

// Which size family the route's median collapse diameter lies nearer: thickness-proportional (Sowers, the
// paper) or cohesion-controlled spans (Terzaghi, Drumm), by the distance of the logs.
std::string family_paragraph(const ScenarioResult& s, const RouteResult& r) {
  const double d = r.collapse_diameter.p50;
  if (!std::isfinite(d)) return "No collapse is predicted on this route, so no family can be named.\n";
  const auto distance = [&](std::initializer_list<int> rules) {
    double best = INFINITY;
    for (int k : rules)
      if (std::isfinite(s.rules[std::size_t(k)].diameter.p50))
        best = std::min(best, std::abs(std::log(d / s.rules[std::size_t(k)].diameter.p50)));
    return best;
  };
  const double thickness = distance({0, 1}), span = distance({2, 3, 4});
  std::ostringstream o;
  o << "The atlas's median collapse diameter, " << md_number(d) << " m, lies nearer the "
    << (thickness < span ? "thickness-proportional rules (Sowers' 2/3 H, the paper's lambda = H)"
                         : "cohesion-controlled spans (Terzaghi, Drumm et al.)")
    << ": a factor " << md_number(std::exp(std::min(thickness, span))) << " from the nearest of them, against "
    << md_number(std::exp(std::max(thickness, span))) << " from the other family. ";
  o << (thickness < span
            ? "Its size scales with the cover, as the 2D runs' troughs and collapses span their cover's thickness or more.\n"
            : "Its size is set by the cover's strength more than by its thickness.\n");
  return o.str();
}

void figure_probabilities(const std::string& path, const Assessment& a) {
  const double n = double(a.scenarios.size());
  std::string floods = "FLOOD:";
  for (std::size_t f = 0; f < a.scenarios.size(); ++f) {  // piece by piece: GCC 12's -Wrestrict on + chains
    floods += ' ';
    floods += std::to_string(f + 1);
    floods += ' ';
    floods += a.scenarios[f].flood;
  }
  Plot plot(1000, 600, {0.5, n + 0.5, floods}, {0.0, 1.3, "PROBABILITY"},
            "REGIME PROBABILITIES, 5-95 % BANDS: LEFT SIMILARITY, RIGHT P H ROUTE");
  for (int k = 0; k < 3; ++k) {
    std::vector<double> x, y;
    for (std::size_t f = 0; f < a.scenarios.size(); ++f)
      for (std::size_t r = 0; r < a.scenarios[f].routes.size(); ++r) {
        const RouteResult& rr = a.scenarios[f].routes[r];
        const double at = double(f + 1) + 0.08 * (k - 1) + (r == 0 ? 0.0 : 0.28);
        x.push_back(at), y.push_back(rr.probability[std::size_t(k)]);
        plot.line({at, at}, {rr.low[std::size_t(k)], rr.high[std::size_t(k)]}, series_colour(k));
      }
    plot.points(x, y, series_colour(k), regime_label[k], 5);
  }
  io::write_png(path, plot.finish());
}

void figure_diameters(const std::string& path, const Assessment& a) {
  const ScenarioResult& s = a.scenarios.front();
  std::vector<std::pair<double, double>> items;
  for (std::size_t k = 0; k < s.collapse_sizes.size(); ++k) items.emplace_back(s.collapse_sizes[k], s.collapse_weights[k]);
  std::sort(items.begin(), items.end());
  double total = 0.0;
  for (const auto& it : items) total += it.second;
  std::vector<double> x, y;
  double cum = 0.0;
  Range xr;
  for (const auto& it : items) {
    cum += it.second;
    const double lx = std::log10(std::max(it.first, 1e-3));
    x.push_back(lx), y.push_back(cum / total), xr.add(lx);
  }
  for (const RuleResult& r : s.rules) xr.add(std::log10(std::max(r.diameter.p50, 1e-3)));
  xr.add(std::log10(0.5)), xr.add(std::log10(3.0));
  Plot plot(960, 600, xr.axis("LOG10 DIAMETER (M)", false), {0.0, 1.6, "CUMULATIVE PROBABILITY GIVEN A COLLAPSE"},
            "DIAMETER GIVEN A COLLAPSE (" + s.flood + ") WITH THE RULES MEDIANS");
  plot.line(x, y, series_colour(0), "ATLAS, SIMILARITY ROUTE");
  for (std::size_t k = 0; k < s.rules.size(); ++k)
    if (std::isfinite(s.rules[k].diameter.p50))
      plot.vertical_marker(std::log10(s.rules[k].diameter.p50), series_colour(int(k) + 1), s.rules[k].key);
  plot.vertical_marker(std::log10(0.5), {0, 0, 0}, "CHECY 0.5-3 M");
  plot.vertical_marker(std::log10(3.0), {0, 0, 0});
  io::write_png(path, plot.finish());
}

void figure_phase_diagram(const std::string& path, const Assessment& a) {
  Range xr, yr;
  for (const auto& f : a.atlas_features) xr.add(f[0]), yr.add(f[1]);
  for (const auto& f : a.scenarios.front().cloud) xr.add(f[0]), yr.add(f[1]);
  // margins, and room above for the five-line legend
  Plot plot(960, 700, xr.padded("LOG10 PI_P: PRESSURE DROP OVER BUOYANT COVER WEIGHT", 0.05, 0.05),
            yr.padded("LOG10 PI_C: COHESION OVER BUOYANT COVER WEIGHT", 0.05, 0.4),
            "THE SITE SAMPLES (GREY) ON THE ATLAS RUNS");
  std::vector<double> cx, cy;
  for (const auto& f : a.scenarios.front().cloud) cx.push_back(f[0]), cy.push_back(f[1]);
  plot.points(cx, cy, {170, 170, 170}, "SITE SAMPLES", 1);
  const char* names[4] = {"STABLE CAVITY", "DROPOUT", "SUBSIDENCE", "UNDECIDED"};
  for (int k = 0; k < 4; ++k) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < a.atlas_features.size(); ++i)
      if (int(a.atlas_regimes[i]) == k) x.push_back(a.atlas_features[i][0]), y.push_back(a.atlas_features[i][1]);
    if (!x.empty()) plot.points(x, y, series_colour(k), names[k], 5);
  }
  io::write_png(path, plot.finish());
}

void figure_sizes(const std::string& path, const Assessment& a) {
  Range xr, yr;
  std::vector<double> lx, ly, tx, ty;
  for (const hazard::AtlasRun& r : a.atlas_sizes) {
    const double h = std::log10(r.cover_thickness);
    if (r.regime == analysis::Regime::dropout && std::isfinite(r.collapse_width))
      lx.push_back(h), ly.push_back(r.collapse_width / r.cover_thickness);
    if (r.regime == analysis::Regime::subsidence && std::isfinite(r.trough_width))
      tx.push_back(h), ty.push_back(r.trough_width / r.cover_thickness);
  }
  for (double v : lx) xr.add(v);
  for (double v : tx) xr.add(v);
  for (double v : ly) yr.add(v);
  for (double v : ty) yr.add(v);
  xr.add(std::log10(5.0)), xr.add(std::log10(15.0)), yr.add(0.0);
  Plot plot(960, 600, xr.axis("LOG10 COVER THICKNESS H (M)", false), yr.axis("SIZE / H", true),
            "SIZE OVER COVER THICKNESS: THE ATLAS, THE RULES AND CHECY");
  if (!tx.empty()) plot.points(tx, ty, series_colour(2), "SUBSIDENCE TROUGH W/H", 4);
  if (!lx.empty()) plot.points(lx, ly, series_colour(1), "DROPOUT LAMBDA/H", 4);
  plot.horizontal_marker(2.0 / 3.0, series_colour(4), "SOWERS 2/3");
  plot.horizontal_marker(1.0, series_colour(5), "PAPER 1");
  // Chécy: 0.5-3 m holes over 5-15 m of cover, D/H from 0.5/15 to 3/5.
  plot.line({std::log10(5.0), std::log10(15.0)}, {3.0 / 5.0, 3.0 / 15.0}, {0, 0, 0}, "CHECY D/H RANGE");
  plot.line({std::log10(5.0), std::log10(15.0)}, {0.5 / 5.0, 0.5 / 15.0}, {0, 0, 0});
  io::write_png(path, plot.finish());
}

void figure_heads(const std::string& path, const Assessment& a) {
  Range xr, yr;
  for (const hazard::Flood& f : a.site.floods)
    for (std::size_t k = 0; k < f.history.time_s.size(); ++k) xr.add(f.history.time_s[k] / 86400.0), yr.add(f.history.head_m[k]);
  Plot plot(960, 500, xr.axis("TIME (DAYS)", true), yr.axis("WATER ABOVE THE GROUND (M)", true), "HEAD HISTORIES");
  int k = 0;
  for (const hazard::Flood& f : a.site.floods) {
    if (f.history.time_s.empty()) continue;
    std::vector<double> days;
    for (double t : f.history.time_s) days.push_back(t / 86400.0);
    plot.line(days, f.history.head_m, series_colour(k++), f.name);
  }
  io::write_png(path, plot.finish());
}

void figure_district(const std::string& path, const std::vector<Assessment>& sites) {
  const double n = double(sites.size());
  Plot plot(std::max(960, int(60 * sites.size()) + 200), 600, {0.5, n + 0.5, "SITE (THE ORDER OF DISTRICT.MD)"},
            {0.0, 1.3, "P(COLLAPSE)"}, "P(COLLAPSE) PER SITE, FIRST FLOOD, 5-95 % BANDS: SIMILARITY (LEFT), P H (RIGHT)");
  for (std::size_t route = 0; route < 2; ++route) {
    std::vector<double> x, y;
    for (std::size_t k = 0; k < sites.size(); ++k) {
      const RouteResult& r = sites[k].scenarios.front().routes[route];
      const double at = double(k + 1) + (route == 0 ? -0.1 : 0.1);
      x.push_back(at), y.push_back(r.collapse);
      plot.line({at, at}, {r.collapse_low, r.collapse_high}, series_colour(int(route)));
    }
    plot.points(x, y, series_colour(int(route)), route == 0 ? "SIMILARITY GROUPS" : "P H GROUPING", 5);
  }
  io::write_png(path, plot.finish());
}

}  // namespace

std::vector<std::string> write_district_summary(const std::string& dir, const std::vector<Assessment>& sites,
                                                const std::string& code_version, const std::string& command) {
  std::filesystem::create_directories(dir);
  RiskProvenance p;
  p.code_version = code_version;
  std::string csv = csv_header;
  std::ostringstream md;
  md << "# District: " << sites.size() << " sites\n\nEach site's report is in its folder; the first flood and the "
        "similarity route here.\n\n| site | H (m) | conduit (m) | P(collapse) | D50 given a collapse (m) | classes | "
        "inside the atlas | flags |\n|---|---|---|---|---|---|---|---|\n";
  for (const Assessment& a : sites) {
    csv += csv_rows(a, p);
    const ScenarioResult& s = a.scenarios.front();
    const RouteResult& r = s.routes.front();
    md << "| [" << a.site.name << "](" << a.site.id << "/risk.md) | " << md_number(s.thickness.p50) << " | "
       << md_number(s.conduit.p50) << " | " << md_number(r.collapse) << " " << band(r.collapse_low, r.collapse_high)
       << " | " << md_number(r.collapse_diameter.p50) << " " << band(r.collapse_diameter.p10, r.collapse_diameter.p90)
       << " | " << r.diameter_class << " / " << r.probability_class << " | " << pct(r.in_domain) << " | "
       << warnings_text(a) << " |\n";
  }
  md << "\nFigure: `district.png`. All rows of every site: `district.csv` (the risk.csv schema).\n\n## Reproduce\n\n"
        "```sh\n" << command << "\n```\n\n- code version " << code_version << ".\n";
  const std::string d = dir + "/";
  io::write_file_atomic(d + "district.md", md.str());
  io::write_file_atomic(d + "district.csv", csv);
  figure_district(d + "district.png", sites);
  return {d + "district.md", d + "district.csv", d + "district.png"};
}

std::string risk_verdict(const Assessment& a) {
  return verdict_of(a, a.scenarios.front(), a.scenarios.front().routes.front());
}

std::vector<std::string> write_risk_report(const std::string& dir, const Assessment& a, const RiskProvenance& p) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> files;
  const ScenarioResult& first = a.scenarios.front();
  const RouteResult& main_route = first.routes.front();
  std::ostringstream md;
  md << "# Sinkhole risk: " << a.site.name << "\n\n**" << risk_verdict(a) << "**\n\n";
  if (a.out_of_domain)
    md << "> **Outside the atlas.** " << pct(1.0 - main_route.in_domain)
       << " of this site's samples lie outside the simulated runs (see *Groups*): the model's numbers below are "
          "extrapolations, and the reference rules come first.\n\n";
  md << "## What this says\n\n"
     << "- The probabilities are those of a collapse **given a conduit of the stated width under the site** during "
        "the stated flood; they are not a probability that a sinkhole opens somewhere on the site, nor per year.\n"
     << "- They rest on 2D lattice-Boltzmann / discrete-element simulations of a 8.5-18.5 cm cover of 3 mm disks "
        "(the regime atlas, " << a.atlas_runs << " runs), carried to the site through dimensionless groups, and on "
        "priors where the site is not known (see *Inputs*).\n"
     << "- The diameter is that of the hole at the surface: a dropout's collapse width or a subsidence's trough, "
        "times H and a 2D-to-3D shape factor. A stable cavity leaves no hole at the surface.\n"
     << "- Not predicted: when a sinkhole opens (the simulations' times do not scale to a site) and exactly where.\n\n";
  if (a.out_of_domain) md << "## The reference rules (first, as the site is outside the atlas)\n\n" << rules_table(first) << "\n";

  md << "## Inputs\n\n| input | distribution (SI) | source |\n|---|---|---|\n";
  const auto input = [&](const char* name, const hazard::SiteInput& in) {
    md << "| " << name << " | " << in.value.describe() << " | " << (in.source.empty() ? "-" : in.source) << " |\n";
  };
  input("cover thickness H (m)", a.site.thickness);
  input("saturated unit weight (N/m3)", a.site.unit_weight);
  input("porosity", a.site.porosity);
  input("grain diameter d50 (m)", a.site.grain_diameter);
  input("cohesion c (Pa)", a.site.cohesion);
  input("friction angle (degrees)", a.site.friction_angle);
  input("conduit width (m)", a.site.conduit_width);
  input("water-table depth (m)", a.site.water_table_depth);
  input("2D-to-3D shape factor", a.site.shape_factor);
  for (const hazard::Flood& f : a.site.floods) {
    const std::string name = "flood \"" + f.name + "\": peak head above the ground (m)";
    input(name.c_str(), f.peak_head);
  }
  md << "\nThe head across the cover is the flood's head plus the water-table depth: the karst's head stays at the "
        "water table (dP = rho_w g (h_flood + z_wt)). " << a.site.samples << " Latin-hypercube samples, seed "
     << a.site.seed << ", the same for every flood.\n\n";
  for (const ScenarioResult& s : a.scenarios)
    if (s.time_flooded > 0.0)
      md << "- " << s.flood << ": flooded for " << md_number(s.time_flooded / 86400.0) << " days, fastest recession "
         << md_number(s.head_recession * 86400.0) << " m/day (ravelling is favoured as the head falls; not in the model).\n";

  md << "\n## Groups: the site against the atlas\n\n"
     << "| group | the site, 5 / 50 / 95 % (" << first.flood << ") | the atlas's runs |\n|---|---|---|\n";
  {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const auto& f : a.atlas_features)
      for (int j = 0; j < 3; ++j) lo[j] = std::min(lo[j], f[std::size_t(j)]), hi[j] = std::max(hi[j], f[std::size_t(j)]);
    const Quantiles* q[3] = {&first.pi_p, &first.pi_c, &first.pi_delta};
    const char* names[3] = {"Pi_P = dP / (gamma' H)", "Pi_c = c / (gamma' H)", "Pi_Delta = Delta / H"};
    for (int j = 0; j < 3; ++j)
      md << "| " << names[j] << " | " << md_number(q[j]->p05) << " / " << md_number(q[j]->p50) << " / "
         << md_number(q[j]->p95) << " | " << md_number(std::pow(10.0, lo[j])) << " to " << md_number(std::pow(10.0, hi[j])) << " |\n";
  }
  md << "\nkappa = " << md_number(a.kappa) << " turns the runs' bond strength into a cohesion (c = kappa C / d).\n\n"
     << "| route | samples inside the atlas | outside, by group (below / above the runs) |\n|---|---|---|\n";
  for (const RouteResult& r : first.routes) {
    md << "| " << hazard::route_name(r.route) << " | " << pct(r.in_domain) << " | ";
    for (const hazard::GroupShare& g : r.outside) md << g.group << ": " << pct(g.below) << " / " << pct(g.above) << "; ";
    md << "|\n";
  }
  md << "\nInside means within the runs' range of every group and no farther from the nearest run than the runs lie "
        "from each other (standardised log groups). Figure: `phase_diagram.png`.\n\n";

  md << "## Regime probabilities\n\n| flood | route | stable cavity | dropout | subsidence | P(collapse) | Monte Carlo error |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const ScenarioResult& s : a.scenarios)
    for (const RouteResult& r : s.routes) {
      md << "| " << s.flood << " | " << hazard::route_name(r.route);
      for (int k = 0; k < 3; ++k)
        md << " | " << md_number(r.probability[std::size_t(k)]) << " " << band(r.low[std::size_t(k)], r.high[std::size_t(k)]);
      md << " | " << md_number(r.collapse) << " " << band(r.collapse_low, r.collapse_high) << " | "
         << md_number(r.collapse_error) << " |\n";
    }
  md << "\nBands: 5-95 % over " << a.bootstrap << " bootstrap refits of the regime model on the atlas's runs. The "
        "two routes' spread is model-form uncertainty: "
     << md_number(std::abs(first.routes[0].collapse - first.routes[1].collapse)) << " in P(collapse) for "
     << first.flood << ". Figure: `regime_probabilities.png`.\n\n";
  for (const hazard::ModelFit& f : a.fits)
    for (int k = 0; k < 3; ++k)
      if (f.runs[std::size_t(k)] == 0 && f.route == hazard::Route::similarity)
        md << "- The atlas has no " << regime_label[k] << " run: P(" << regime_label[k] << ") is 0 by construction, "
           << "not by evidence.\n";

  md << "\n## Diameter\n\n| flood | route | D, 5 / 50 / 95 % (m) | given a collapse, 10 / 50 / 90 % (m) | P(D > 3 m) | "
        "P(D > 10 m) |\n|---|---|---|---|---|---|\n";
  for (const ScenarioResult& s : a.scenarios)
    for (const RouteResult& r : s.routes)
      md << "| " << s.flood << " | " << hazard::route_name(r.route) << " | " << md_number(r.diameter.p05) << " / "
         << md_number(r.diameter.p50) << " / " << md_number(r.diameter.p95) << " | " << md_number(r.collapse_diameter.p10)
         << " / " << md_number(r.collapse_diameter.p50) << " / " << md_number(r.collapse_diameter.p90) << " | "
         << md_number(r.exceed_3m) << " | " << md_number(r.exceed_10m) << " |\n";
  md << "\nThe sizes per regime:\n\n"
     << "- " << a.dropout_law.name << ": median " << md_number(std::exp(a.dropout_law.intercept)) << ", log-sd "
     << md_number(a.dropout_law.spread) << "; " << a.dropout_law.source << ".\n"
     << "- " << a.subsidence_law.name << ": " << a.subsidence_law.source << "; log-sd " << md_number(a.subsidence_law.spread)
     << "; " << a.subsidence_law.lower_bounds << " of its " << a.subsidence_law.runs
     << " widths are lower bounds (the trough reached the sample's side walls).\n"
     << "- A stable cavity's void stays under the surface; its width, by Terzaghi's span, is "
     << md_number(first.hidden_void.p05) << " / " << md_number(first.hidden_void.p50) << " / "
     << md_number(first.hidden_void.p95) << " m (5 / 50 / 95 %).\n\n";
  if (!a.out_of_domain) md << "The reference rules on the same samples (" << first.flood << "):\n\n" << rules_table(first) << "\n";
  md << family_paragraph(first, main_route) << "\nFigures: `diameters.png`, `size_over_thickness.png`.\n\n";

  md << "## Classes\n\n| flood | route | diameter class | probability class |\n|---|---|---|---|\n";
  for (const ScenarioResult& s : a.scenarios)
    for (const RouteResult& r : s.routes)
      md << "| " << s.flood << " | " << hazard::route_name(r.route) << " | " << r.diameter_class << " | "
         << r.probability_class << " |\n";
  md << "\n- Diameter: SNiP 22-02-2003, Appendix Zh, on the median diameter given a collapse: A > 20 m, B 10-20 m, "
        "V 3-10 m, G <= 3 m.\n"
     << "- Probability of a collapse given the conduit and the flood: low below " << md_number(a.site.probability_moderate)
     << ", moderate to " << md_number(a.site.probability_high) << ", high above (the site file's "
        "`assessment.probability_classes`; the defaults follow the faible / moyen / fort scale of French PPRN practice, "
        "not an official threshold).\n\n";

  if (!a.field_checks.empty()) {
    md << "## Field check\n\nAgainst " << a.site.observed_as_written << " (the site file's observed.field; " << first.flood << " for size and regime):\n\n"
       << "| check | route or rule | outcome | why |\n|---|---|---|---|\n";
    for (const hazard::FieldCheck& c : a.field_checks)
      md << "| " << c.check << " | " << c.route << " | " << c.outcome << " | " << c.explanation << " |\n";
    md << "\nA failed check is a result, reported as it came out: the model was not tuned to pass it.\n\n";
  }

  md << "## The model behind the numbers\n\n| route | runs: stable / dropout / subsidence | undecided, left out | "
        "orifice under " << md_number(hazard::min_orifice_grains) << " grains, left out | "
        "Newton iterations | held out: the runs at H = ... | Brier score, model | Brier score, class frequencies |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const hazard::ModelFit& f : a.fits)
    md << "| " << hazard::route_name(f.route) << " | " << f.runs[0] << " / " << f.runs[1] << " / " << f.runs[2] << " | "
       << f.undecided << " | " << f.grain_scale << " | " << f.iterations << " | " << md_number(f.held_out_thickness) << " m (" << f.held_out_runs
       << " runs) | " << md_number(f.held_out_brier) << " | " << md_number(f.baseline_brier) << " |\n";
  md << "\nThe regime model: a multinomial logistic regression on the log groups, each group linear or a monotone "
        "linear spline (knots at its runs' quantiles), ridge-penalised on standardised groups, the form and the ridge "
        "weight chosen by leave-one-point-out cross-validation (each point of the atlas, its runs on every packing, "
        "predicted by the model fitted without it; mean Brier score, lower is better):\n\n| route | knots | points |";
  for (double ridge : hazard::ridge_candidates) md << " " << md_number(ridge) << " |";
  md << " chosen |\n|---|---|---|";
  for (std::size_t k = 0; k < hazard::ridge_candidates.size(); ++k) md << "---|";
  md << "---|\n";
  for (const hazard::ModelFit& f : a.fits)
    for (std::size_t form = 0; form < f.cross_validated_brier.size(); ++form) {
      const int knots = hazard::knot_candidates[form];
      md << "| " << hazard::route_name(f.route) << " | " << knots << " | " << f.points << " |";
      for (double score : f.cross_validated_brier[form]) md << " " << md_number(score) << " |";
      md << " " << (knots == f.knots ? "ridge " + md_number(f.ridge) : std::string()) << " |\n";
    }
  md << "\nHeld out: trained (in the chosen form, at the chosen ridge) without the tallest cover's runs, scored on them.\n\n"
     << "Monte Carlo error against run time (" << first.flood << ", similarity route):\n\n"
     << "| samples | P(collapse) | standard error | wall time (s) |\n|---|---|---|---|\n";
  for (const hazard::ConvergenceRow& c : a.convergence)
    md << "| " << c.samples << " | " << md_number(c.collapse) << " | " << md_number(c.standard_error) << " | "
       << md_number(c.seconds) << " |\n";
  md << "\nThe error comes from the spread of 8 independent Latin hypercubes; the whole assessment took "
     << md_number(a.seconds) << " s, " << md_number(a.model_seconds)
     << " s of it fitting the regime models (their cross-validation and bootstrap).\n\n";

  md << "## Limitations\n\n"
     << "- 2D against 3D: a strip's collapse against a hole's, through a shape factor that is a prior (" << a.site.shape_factor.value.describe() << ").\n"
     << "- Grain-scale groups cannot be matched: the regime model's runs have orifices " << md_number(a.orifice_grains_min)
     << "-" << md_number(a.orifice_grains_max) << " grains wide (narrower ones arch at the grain scale and are left out), "
        "a site's conduit 10^3-10^5; their Coh is " << md_number(a.coh_min) << "-" << md_number(a.coh_max)
     << ", a field cover's about 10^4.\n"
     << "- kappa, which turns a bond strength into a cohesion, was measured on one traction sample and falls with the "
        "sample's size (data/atlas/README.md).\n"
     << "- The regime's time is not predicted; the runs last 1-2 s of model time, and undecided runs are left out.\n"
     << "- The P H grouping of the paper has no physical basis; it is kept as a second route to show model-form spread.\n"
     << "- Inventory: the Chécy survey gives ranges read from a figure, not per-sinkhole data.\n";
  if (!a.warnings.empty()) md << "- Flags: `" << warnings_text(a) << "`.\n";
  md << "\n## Reproduce\n\n```sh\n" << p.command << "\n```\n\n"
     << "- code version " << p.code_version << "; atlas " << a.atlas_source << ", hash " << a.atlas_hash << " ("
     << a.atlas_runs << " runs); seed " << a.site.seed << "; " << a.site.samples << " samples; " << a.bootstrap
     << " bootstrap refits.\n";
  if (p.stored_run >= 0) md << "- stored as run " << p.stored_run << " of the results store (kind `assessment`).\n";

  const std::string d = dir + "/";
  io::write_file_atomic(d + "risk.md", md.str());
  io::write_file_atomic(d + "risk.csv", csv_text(a, p));
  files = {d + "risk.md", d + "risk.csv"};
  figure_probabilities(d + "regime_probabilities.png", a);
  figure_diameters(d + "diameters.png", a);
  figure_phase_diagram(d + "phase_diagram.png", a);
  figure_sizes(d + "size_over_thickness.png", a);
  for (const char* f : {"regime_probabilities.png", "diameters.png", "phase_diagram.png", "size_over_thickness.png"})
    files.push_back(d + f);
  bool histories = false;
  for (const hazard::Flood& f : a.site.floods) histories = histories || !f.history.time_s.empty();
  if (histories) figure_heads(d + "head_history.png", a), files.push_back(d + "head_history.png");
  return files;
}

}  // namespace suffosion::reports
