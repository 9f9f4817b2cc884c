#include "reports/sinkhole_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <ostream>
#include <sstream>

#include "reports/plot.hpp"
#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"

namespace suffosion::reports {

namespace fs = std::filesystem;
using data::ProfileSeries;
using data::SinkholeAnalysis;
using data::ZoneWidths;

namespace {

// The spatio-temporal diagram of one quantity of the central column (heights in cm above the floor), with the
// surface level, the cavity top, the highest broken bond and t0 drawn over it.
template <class Frame>
void write_space_time_png(const fs::path& file, const ProfileSeries& column, Frame at, double vmax,
                          const std::string& quantity, const std::string& title, const analysis::ErosionHistory& h,
                          const analysis::Onset& onset) {
  const auto nt = int(column.times.size()), nz = int(column.positions.size());
  std::vector<double> grid(std::size_t(nt) * std::size_t(nz));
  for (int k = 0; k < nt; ++k)
    for (int b = 0; b < nz; ++b) grid[std::size_t(b) * std::size_t(nt) + std::size_t(k)] = at(std::size_t(k))[b];
  const double dz = column.positions.size() > 1 ? column.positions[1] - column.positions[0] : 1.0;
  Plot plot(1100, 700, {column.times.front(), column.times.back(), "TIME (S)"},
                {100 * (column.positions.front() - 0.5 * dz), 100 * (column.positions.back() + 0.5 * dz),
                 "HEIGHT ABOVE THE FLOOR (CM)"},
                title);
  plot.heatmap(grid, nt, nz, 0.0, vmax, quantity);
  std::vector<double> surface_cm, front_cm, cavity_cm, zone_cm;
  for (std::size_t k = 0; k < h.time.size(); ++k)
    surface_cm.push_back(100 * h.surface[k]), front_cm.push_back(100 * h.front[k]), cavity_cm.push_back(100 * h.cavity[k]);
  for (double z : h.damaged_zone) zone_cm.push_back(100 * z);
  plot.line(h.time, surface_cm, {255, 255, 255}, "SURFACE");
  plot.line(h.time, front_cm, {213, 94, 0}, "HIGHEST BROKEN BOND");
  if (!zone_cm.empty()) plot.line(h.time, zone_cm, {0, 158, 115}, "DAMAGED ZONE TOP");
  plot.line(h.time, cavity_cm, {240, 228, 66}, "CAVITY TOP");
  if (onset.found) plot.vertical_marker(onset.t0, {255, 0, 0}, "T0");
  io::write_png(file.string(), plot.finish());
}

std::string width_text(const analysis::Width& w) {
  if (!w.found) return "no zone";
  return std::to_string(w.width) + (w.at_edge ? " m or more (the zone reaches a side wall of the sample)" : " m");
}

}  // namespace

void write_sinkhole_report(const SinkholeAnalysis& a, std::ostream& log) {
  const fs::path dir(a.folder);
  const ProfileSeries& column = a.column;
  const ProfileSeries& across = a.across;
  const analysis::ErosionHistory& h = a.history;
  const std::size_t nz = column.positions.size();
  const auto solid_at = [&](std::size_t k) { return across.solid_at(k); };
  const auto bonds_at = [&](std::size_t k) { return across.bonds_at(k); };
  write_space_time_png(dir / "space_time_column.png", column, [&](std::size_t k) { return column.solid_at(k); }, 1.0,
                       "SOLID FRACTION", a.scene_name + ": CENTRAL COLUMN", h, a.regime.onset);
  if (a.bonds.available) {
    // colour scale of both: the largest intact density of the first frame (bonds per cm^2), so that a bin
    // whose bonds all broke has the colour its intact bonds had
    const double vmax = 1e-4 * *std::max_element(column.bond_density.begin(), column.bond_density.begin() + std::ptrdiff_t(nz));
    const auto diagram = [&](const std::vector<double>& per_m2, const char* file, const std::string& quantity,
                             const std::string& title) {
      std::vector<double> per_cm2(per_m2.size());
      for (std::size_t k = 0; k < per_cm2.size(); ++k) per_cm2[k] = 1e-4 * per_m2[k];
      write_space_time_png(
          dir / file, column, [&](std::size_t k) { return per_cm2.data() + k * nz; }, vmax > 0 ? vmax : 1.0, quantity,
          a.scene_name + title, h, a.regime.onset);
    };
    diagram(column.bond_density, "space_time_bonds.png", "INTACT BONDS PER CM2", ": CENTRAL COLUMN, BONDS");
    if (!column.break_density.empty())
      diagram(column.break_density, "space_time_breaks.png", "BONDS BROKEN PER CM2 WHERE THEY BROKE",
              ": CENTRAL COLUMN, BROKEN BONDS");
  }
  if (a.regime.onset.found) {
    // Both quantities as a fraction of their undisturbed cover mean, so that one axis carries them.
    const std::size_t nb = across.positions.size(), k0 = data::frame_at(across, a.regime.onset.t0);
    std::vector<double> x_cm;
    for (double x : across.positions) x_cm.push_back(100 * x);
    Plot plot(1100, 600, {x_cm.front(), x_cm.back(), "X FROM THE ORIFICE AXIS (CM)"},
                  {0.0, 1.3, "FRACTION OF THE UNDISTURBED MEAN"}, a.scene_name + ": COVER AVERAGE AT T0");
    const auto draw = [&](const auto& at, int colour, const std::string& name) {
      const double* ref = at(0);
      const double mean = std::accumulate(ref, ref + nb, 0.0) / double(nb);
      std::vector<double> r0(nb), r1(nb);
      for (std::size_t b = 0; b < nb; ++b) r0[b] = ref[b] / mean, r1[b] = at(k0)[b] / mean;
      plot.line(x_cm, r0, series_colour(colour + 4), name + " UNDISTURBED");
      plot.line(x_cm, r1, series_colour(colour), name + " AT T0");
    };
    draw(solid_at, 0, "SOLID FRACTION");
    if (a.bonds.available) draw(bonds_at, 2, "INTACT BONDS");
    const analysis::Width& w = a.lambda();
    if (w.found) {
      plot.vertical_marker(100 * w.x_left, series_colour(1), "LAMBDA (10 %)");
      plot.vertical_marker(100 * w.x_right, series_colour(1));
    }
    io::write_png((dir / "profile_at_t0.png").string(), plot.finish());
  }
  if (a.trough.available) {
    // The ground as an engineer would see it: the cover's surface at the start, at t0 and at the end, in cm
    // above the cover's base, with the trough at the end (drop > d) marked.
    const std::size_t nb = across.positions.size(), last = across.times.size() - 1;
    std::vector<double> x_cm;
    for (double x : across.positions) x_cm.push_back(100 * x);
    const auto surface_cm = [&](std::size_t k) {
      std::vector<double> z(nb);
      for (std::size_t b = 0; b < nb; ++b) z[b] = 100 * across.surface_at(k)[b];
      return z;
    };
    Range y;
    for (std::size_t k : {std::size_t(0), last})
      for (double z : surface_cm(k)) y.add(z);
    Plot plot(1100, 600, {x_cm.front(), x_cm.back(), "X FROM THE ORIFICE AXIS (CM)"}, y.axis("SURFACE ABOVE THE COVER BASE (CM)", true),
              a.scene_name + ": THE SURFACE");
    plot.line(x_cm, surface_cm(0), series_colour(4), "AT THE START");
    if (a.regime.onset.found) plot.line(x_cm, surface_cm(data::frame_at(across, a.regime.onset.t0)), series_colour(2), "AT T0");
    plot.line(x_cm, surface_cm(last), series_colour(0), "AT THE END");
    if (a.trough.at_end.found) {
      plot.vertical_marker(100 * a.trough.at_end.x_left, series_colour(1), "TROUGH (DROP > D)");
      plot.vertical_marker(100 * a.trough.at_end.x_right, series_colour(1));
    }
    io::write_png((dir / "surface.png").string(), plot.finish());
  }

  std::ostringstream md, csv;
  md.precision(4);
  csv.precision(8);
  md << "# Erosion analysis: " << a.scene_name << "\n\n";
  if (a.partial)
    md << "**The partial series of a failed run, not a result.** The run stopped at " << a.partial_until << " s of its "
       << a.duration << " s: " << a.failure
       << ". What follows reads the series up to there (FAILED.txt says what to change).\n\n";
  md << "Regime: **" << analysis::regime_name(a.regime.regime) << "** (confidence " << a.regime.confidence
     << "; the rule's line: " << a.regime.decided_by << ")\n\n"
     << "Evidence: " << a.regime.evidence << ".\n\n| quantity | value |\n|---|---|\n"
     << "| cover H, grain diameter d | " << a.cover_height << " m, " << a.grain_diameter << " m |\n";
  if (a.regime.onset.found) md << "| t0 (surface down by 0.5 d) | " << a.regime.onset.t0 << " s |\n";
  else md << "| t0 | none: the surface held (final drop " << a.regime.onset.final_drop << " m) |\n";
  const auto time_or_never = [](double t) { return std::isnan(t) ? std::string("never") : std::to_string(t) + " s"; };
  md << "| first broken bond over the orifice (t_1) | " << time_or_never(a.regime.t_first_break) << " |\n"
     << "| damage front at the surface (t_f) | " << time_or_never(a.regime.t_front) << " |\n"
     << "| highest broken bond | " << a.regime.max_front << " m above the floor |\n";
  if (!std::isnan(a.regime.max_zone))
    md << "| damaged zone over the orifice (the damage front), highest top | " << a.regime.max_zone
       << " m above the floor, from "
       << (column.break_density.empty() ? "the intact bonds' loss (a run recorded before bond breaks were)"
                                        : "where bonds broke")
       << " |\n";
  md << "| cavity top (open void over the orifice), highest" << (a.regime.onset.found ? " before t0" : "") << " | "
     << a.regime.max_cavity << " m above the floor |\n";
  const analysis::Width& lambda = a.lambda();
  const std::string source = a.lambda_from_bonds() ? "intact-bond density" : "solid fraction";
  if (!std::isnan(a.lambda_width()))
    md << "| lambda (" << source << ", loss > 10 %) | " << lambda.width << " m = " << lambda.width / a.cover_height
       << " H (Sowers: 0.667 H) |\n";
  else if (a.lambda_at_wall())
    md << "| lambda (" << source << ", loss > 10 %) | not measured: the zone reaches a side wall of the sample, "
       << "so the sample bounds it (" << lambda.width << " m = " << lambda.width / a.cover_height
       << " H or more); a wider sample (sample.length) would measure it |\n";
  for (const ZoneWidths* z : {&a.bonds, &a.solid}) {
    if (!z->available) continue;
    const std::string name = z == &a.bonds ? "intact-bond density" : "solid fraction";
    for (const auto& [th, w] : z->sensitivity)
      md << "| width at t0, " << name << ", loss > " << 100 * th << " % | " << width_text(w) << " |\n";
    md << "| width at the end, " << name << ", loss > 10 % | " << width_text(z->at_end) << " |\n";
  }
  if (!std::isnan(a.porosity)) md << "| cover porosity at the start | " << a.porosity << " |\n";
  if (a.trough.available) {
    const auto trough_text = [](const analysis::Trough& t) {
      if (!t.found) return std::string("none over the orifice");
      std::ostringstream o;
      o.precision(4);
      o << t.width << (t.at_edge ? " m or more (it reaches a side wall)" : " m") << " wide, " << t.max_depth
        << " m deep, " << t.area << " m2";
      return o.str();
    };
    md << "| surface trough at the end (drop > d) | " << trough_text(a.trough.at_end) << " |\n";
    if (a.regime.onset.found) md << "| surface trough at t0 (drop > d) | " << trough_text(a.trough.at_t0) << " |\n";
    const char* names[3] = {"0.5 d", "d", "2 d"};
    for (std::size_t k = 0; k < a.trough.sensitivity.size() && k < 3; ++k)
      md << "| trough width at the end, drop > " << names[k] << " | "
         << (a.trough.sensitivity[k].found ? std::to_string(a.trough.sensitivity[k].width) + " m" : std::string("none"))
         << " |\n";
  }
  md << "\nThe call with one of the rule's numbers moved (the others at their defaults; docs/model/analysis.md, \"Erosion "
        "analysis\"): the same regime in "
     << a.variants_agreeing() << " of " << a.rule_sensitivity.size()
     << ".\n\n| number | moved to | regime (confidence) |\n|---|---|---|\n";
  for (const analysis::RuleVariant& v : a.rule_sensitivity)
    md << "| " << v.key << " | " << v.value << " | " << analysis::regime_name(v.call.regime) << " ("
       << v.call.confidence << ")" << (v.call.regime == a.regime.regime ? "" : " **changed**") << " |\n";
  md << "\nlambda is read from the " << source
     << (a.lambda_from_bonds() ? " (the damage zone, like the paper's force-network images at t0)"
                               : " (the cover has no bonds, or its run predates the bond profiles)")
     << ".\n\nPictures: `space_time_column.png`" << (a.bonds.available ? ", `space_time_bonds.png`" : "")
     << (column.break_density.empty() ? "" : ", `space_time_breaks.png`")
     << (a.regime.onset.found ? ", `profile_at_t0.png`" : "") << (a.trough.available ? ", `surface.png`" : "") << ".\n";
  csv << "key,value\n";
  if (a.partial) csv << "partial_series_of_failed_run_until_s," << a.partial_until << "\n";  // not a result
  for (const auto& [k, v] : a.numbers()) csv << k << "," << v << "\n";
  io::write_file_atomic((dir / "analysis.md").string(), md.str());
  io::write_file_atomic((dir / "analysis.csv").string(), csv.str());
  if (a.partial)
    log << "the run failed (" << a.failure << "); its partial series to " << a.partial_until
        << " s, read (not a result):\n";
  log << "regime: " << analysis::regime_name(a.regime.regime) << " (confidence " << a.regime.confidence << ", "
      << a.regime.decided_by << "): " << a.regime.evidence << "\n";
  log << "the same regime with each of the rule's numbers moved: " << a.variants_agreeing() << " of "
      << a.rule_sensitivity.size();
  std::string changed;
  for (const analysis::RuleVariant& v : a.rule_sensitivity)
    if (v.call.regime != a.regime.regime) {
      std::ostringstream one;
      one.precision(3);
      one << (changed.empty() ? "; changed by " : ", ") << v.key << " " << v.value << " ("
          << analysis::regime_name(v.call.regime) << ")";
      changed += one.str();
    }
  log << changed << "\n";
  if (a.trough.available && a.trough.at_end.found)
    log << "surface trough at the end: " << a.trough.at_end.width << " m wide"
        << (a.trough.at_end.at_edge ? " or more (it reaches a side wall)" : "") << ", " << a.trough.at_end.max_depth
        << " m deep\n";
  if (!std::isnan(a.lambda_width()))
    log << "t0 = " << a.regime.onset.t0 << " s, lambda = " << lambda.width << " m = " << lambda.width / a.cover_height
        << " H (" << source << ")\n";
  else if (a.lambda_at_wall())
    log << "t0 = " << a.regime.onset.t0 << " s, lambda not measured: the zone (" << source
        << ") reaches a side wall of the sample, " << lambda.width << " m or more\n";
}

}  // namespace suffosion::reports
