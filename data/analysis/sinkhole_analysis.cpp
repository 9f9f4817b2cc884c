#include "analysis/sinkhole_analysis.hpp"

#pragma GCC diagnostic ignored "-Wstringop-truncation"  // fast-cpp-csv-parser's strncpy, bounded by design
#include <libfccp/csv.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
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
    ::io::CSVReader<6, ::io::trim_chars<' '>, ::io::no_quote_escape<','>, ::io::throw_on_overflow> in(path);
    in.read_header(::io::ignore_missing_column, "time_s", position_column, "solid_fraction", "bond_density_per_m2",
                   "broken_bond_density_per_m2", "surface_height_m");
    for (const char* c : {"time_s", position_column.c_str(), "solid_fraction"})
      if (!in.has_column(c))
        throw IoError(path + ":1", std::string("column ") + c + " is missing", "this is not a profile file of this version");
    const bool has_bonds = in.has_column("bond_density_per_m2");
    const bool has_breaks = in.has_column("broken_bond_density_per_m2");
    const bool has_surface = in.has_column("surface_height_m");
    double t = 0, x = 0, v = 0, b = 0, broken = 0, surface = 0;
    std::vector<double> frame_positions;
    while (in.read_row(t, x, v, b, broken, surface)) {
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
      p.solid_fraction.push_back(v);
      if (has_bonds) p.bond_density.push_back(b);
      if (has_breaks) p.break_density.push_back(broken);
      if (has_surface) p.surface_height.push_back(surface);
    }
    if (p.times.size() == 1) p.positions = frame_positions;
    // a last frame cut short by a killed run is dropped, not read as data
    if (!p.times.empty() && frame_positions.size() != p.positions.size()) {
      p.times.pop_back();
      p.solid_fraction.resize(p.times.size() * p.positions.size());
      if (has_bonds) p.bond_density.resize(p.solid_fraction.size());
      if (has_breaks) p.break_density.resize(p.solid_fraction.size());
      if (has_surface) p.surface_height.resize(p.solid_fraction.size());
    }
  } catch (const ::io::error::base& e) {
    throw IoError(path, std::string("malformed profile file: ") + e.what(), "fix or remove that line");
  }
  if (p.times.empty()) throw IoError(path, "the profile file holds no frame", "re-run the scene");
  return p;
}

double SinkholeAnalysis::lambda_width() const {
  return regime.onset.found && lambda().found && !lambda().at_edge ? lambda().width : NAN;
}

std::size_t SinkholeAnalysis::variants_agreeing() const {
  return std::size_t(std::count_if(rule_sensitivity.begin(), rule_sensitivity.end(),
                                   [&](const analysis::RuleVariant& v) { return v.call.regime == regime.regime; }));
}

std::map<std::string, double> SinkholeAnalysis::numbers() const {
  std::map<std::string, double> m;
  m["regime_code"] = double(int(regime.regime));
  m["regime_confidence"] = regime.confidence;
  if (!rule_sensitivity.empty()) {
    m["rule_variants"] = double(rule_sensitivity.size());
    m["rule_variants_agreeing"] = double(variants_agreeing());
  }
  if (regime.onset.found) m["t0_s"] = regime.onset.t0;
  if (!std::isnan(regime.t_first_break)) m["t_first_break_s"] = regime.t_first_break;
  if (!std::isnan(regime.t_front)) m["t_front_s"] = regime.t_front;
  m["cavity_top_max_m"] = regime.max_cavity;
  m["broken_bond_max_m"] = regime.max_front;
  if (!std::isnan(regime.max_zone)) m["damaged_zone_max_m"] = regime.max_zone;
  if (!std::isnan(regime.ageing_bonds)) {  // recorded by all but the oldest runs; a bond life of +inf is stored as absent
    m["ageing_bonds_end"] = regime.ageing_bonds;
    if (std::isfinite(regime.bond_life)) m["bond_life_end_s"] = regime.bond_life;
  }
  m["surface_drop_final_m"] = regime.onset.final_drop;
  m["late_erosion_fraction"] = regime.late_erosion;
  m["lambda_from_bonds"] = lambda_from_bonds() ? 1.0 : 0.0;
  // A width whose zone reaches a side wall of the sample is stored under its key + "_lower_bound": the
  // sample bounds it (Width::at_edge), and a reader of `key` takes what it finds there for a measure.
  const auto put_width = [&m](const std::string& key, const analysis::Width& w) {
    if (w.found) m[w.at_edge ? key + "_lower_bound" : key] = w.width;
  };
  put_width("lambda_m", lambda());
  if (lambda().found && !lambda().at_edge) m["lambda_over_h"] = lambda().width / cover_height;
  for (const auto& [th, w] : lambda_source().sensitivity)
    put_width("lambda_m_at_" + std::to_string(int(std::lround(100 * th))) + "pc", w);
  put_width("lambda_solid_fraction_m", solid.at_t0);
  put_width("lambda_bond_density_m", bonds.at_t0);
  put_width("disturbed_width_end_m", solid.at_end);
  put_width("damaged_width_end_m", bonds.at_end);
  if (!std::isnan(porosity)) m["porosity"] = porosity;
  // The trough's width under the same rule as lambda's: at a side wall, "_lower_bound".
  const auto put_trough = [&m](const std::string& suffix, const analysis::Trough& t) {
    m[t.at_edge ? "trough_width" + suffix + "_m_lower_bound" : "trough_width" + suffix + "_m"] = t.found ? t.width : 0.0;
    m["trough_depth" + suffix + "_m"] = t.max_depth;
    m["trough_area" + suffix + "_m2"] = t.area;
  };
  if (trough.available) {
    put_trough("", trough.at_end);
    if (regime.onset.found) put_trough("_t0", trough.at_t0);
    const char* names[3] = {"_at_half_d", "_at_1_d", "_at_2_d"};
    for (std::size_t k = 0; k < trough.sensitivity.size() && k < 3; ++k) {
      const analysis::Trough& t = trough.sensitivity[k];
      m[t.at_edge ? std::string("trough_width_m") + names[k] + "_lower_bound" : std::string("trough_width_m") + names[k]] =
          t.found ? t.width : 0.0;
    }
  }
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

// The widths of the zone where the quantity (values at(k), one frame per time) has fallen below its first
// frame: at t0 (when the surface caved in) for the three thresholds, and at the last frame.
template <class Frame>
ZoneWidths zone_widths(const ProfileSeries& p, Frame at, const analysis::Onset& onset) {
  ZoneWidths z;
  const std::size_t nb = p.positions.size(), last = p.times.size() - 1;
  const std::vector<double> reference(at(0), at(0) + nb), end(at(last), at(last) + nb);
  z.available = std::any_of(reference.begin(), reference.end(), [](double v) { return v > 0.0; });
  if (!z.available) return z;
  z.at_end = analysis::collapse_width(p.positions, reference, end, 0.0);
  if (!onset.found) return z;
  const std::size_t k = frame_at(p, onset.t0);
  const std::vector<double> now(at(k), at(k) + nb);
  z.at_t0 = analysis::collapse_width(p.positions, reference, now, 0.0);
  for (double th : {0.05, 0.10, 0.20}) {
    analysis::WidthRule rule;
    rule.threshold = th;
    z.sensitivity.emplace_back(th, analysis::collapse_width(p.positions, reference, now, 0.0, rule));
  }
  return z;
}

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
  io::Plot plot(1100, 700, {column.times.front(), column.times.back(), "TIME (S)"},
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

SinkholeAnalysis analyse_sinkhole_run(const std::string& run_dir, std::ostream& log, bool failed_continuation) {
  const fs::path run(run_dir);
  // A failed continuation's own scene (its longer run.duration) is in failed_partial/ with its series.
  const fs::path scene_file = (failed_continuation ? run / "failed_partial" : run) / "scene.resolved.toml";
  const scene::SinkholeScene sc = scene::read_sinkhole_scene(read_text(scene_file), scene_file.string());
  SinkholeAnalysis a;
  a.cover_height = sc.height;
  a.grain_diameter = 2.0 * sc.mean_radius;
  // The folder of a failed run: its series, if it wrote any, are in failed_partial/ (the header above).
  a.partial = failed_continuation || (!fs::exists(run / "timeseries.csv") && fs::exists(run / "FAILED.txt"));
  if (a.partial) {
    const std::string report = read_text(run / "FAILED.txt");
    const std::size_t first = report.find('\n') + 1;  // after "This run failed; ..." or "The continuation ..."
    a.failure = report.substr(first, report.find('\n', first) - first);
    if (!fs::exists(run / "failed_partial" / "timeseries.csv"))
      throw IoError((run / "FAILED.txt").string(),
                    "the run failed before it wrote a series (" + a.failure + "): there is nothing to analyse",
                    "change the scene as FAILED.txt says and run it again");
  }
  const fs::path dir = a.partial ? run / "failed_partial" : run;  // the series read, the analysis written
  a.folder = dir.string();

  std::vector<std::string> q;
  std::vector<std::vector<double>> rows;
  read_series_csv((dir / "timeseries.csv").string(), q, rows);
  const ProfileSeries column = read_profile_csv((dir / "profiles_column.csv").string(), "height_m");
  const std::size_t nz = column.positions.size();
  const std::vector<double> column_reference(column.solid_at(0), column.solid_at(0) + nz);
  // The damaged zone needs the bond profile of a bonded cover (a cohesionless one, or a run recorded before
  // has none: its damage front stays the highest broken bond).
  const bool bonded = !column.bond_density.empty() &&
                      std::any_of(column.bonds_at(0), column.bonds_at(0) + nz, [](double v) { return v > 0.0; });
  const std::vector<double> bond_reference =
      bonded ? std::vector<double>(column.bonds_at(0), column.bonds_at(0) + nz) : std::vector<double>{};
  if (a.partial && !rows.empty()) a.partial_until = rows.back()[0];
  analysis::ErosionHistory h;
  for (const auto& r : rows) {
    h.time.push_back(r[0]);
    h.eroded.push_back(r[1]);
    h.surface.push_back(r[3]);
    h.front.push_back(r[4]);
    h.ageing_bonds.push_back(r[9]);
    h.failure_rate.push_back(r[10]);
    const std::size_t k = frame_at(column, r[0]);  // the profiles are written with the series rows
    // a void above the surface is the open air of a column that has drained, not a cavity
    h.cavity.push_back(std::min(r[3], analysis::cavity_top(column.positions, column_reference,
                                                           std::vector<double>(column.solid_at(k), column.solid_at(k) + nz),
                                                           sc.height)));
    if (bonded && !column.break_density.empty())
      h.damaged_zone.push_back(analysis::damaged_zone_top_of_breaks(
          column.positions, std::vector<double>(column.breaks_at(k), column.breaks_at(k) + nz)));
    else if (bonded)  // a run recorded in earlier versions: the zone from the intact bonds' loss
      h.damaged_zone.push_back(analysis::damaged_zone_top(
          column.positions, bond_reference, std::vector<double>(column.bonds_at(k), column.bonds_at(k) + nz)));
  }
  a.regime = analysis::classify_regime(h, a.grain_diameter);
  a.rule_sensitivity = analysis::regime_sensitivity(h, a.grain_diameter);

  const ProfileSeries across = read_profile_csv((dir / "profiles_across.csv").string(), "x_m");
  const auto solid_at = [&](std::size_t k) { return across.solid_at(k); };
  const auto bonds_at = [&](std::size_t k) { return across.bonds_at(k); };
  a.solid = zone_widths(across, solid_at, a.regime.onset);
  if (!across.bond_density.empty()) a.bonds = zone_widths(across, bonds_at, a.regime.onset);
  {
    const std::size_t nb = across.positions.size();
    a.porosity = 1.0 - std::accumulate(across.solid_at(0), across.solid_at(0) + nb, 0.0) / double(nb);
    if (!across.surface_height.empty()) {
      const std::vector<double> reference(across.surface_at(0), across.surface_at(0) + nb);
      const auto trough_at = [&](std::size_t k, double depth) {
        return analysis::surface_trough(across.positions, reference,
                                        std::vector<double>(across.surface_at(k), across.surface_at(k) + nb), 0.0,
                                        0.5 * sc.orifice, depth);
      };
      const std::size_t last = across.times.size() - 1;
      a.trough.available = true;
      a.trough.at_end = trough_at(last, a.grain_diameter);
      if (a.regime.onset.found) a.trough.at_t0 = trough_at(frame_at(across, a.regime.onset.t0), a.grain_diameter);
      for (double f : {0.5, 1.0, 2.0}) a.trough.sensitivity.push_back(trough_at(last, f * a.grain_diameter));
    }
  }

  write_space_time_png(dir / "space_time_column.png", column, [&](std::size_t k) { return column.solid_at(k); }, 1.0,
                       "SOLID FRACTION", sc.name + ": CENTRAL COLUMN", h, a.regime.onset);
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
          sc.name + title, h, a.regime.onset);
    };
    diagram(column.bond_density, "space_time_bonds.png", "INTACT BONDS PER CM2", ": CENTRAL COLUMN, BONDS");
    if (!column.break_density.empty())
      diagram(column.break_density, "space_time_breaks.png", "BONDS BROKEN PER CM2 WHERE THEY BROKE",
              ": CENTRAL COLUMN, BROKEN BONDS");
  }
  if (a.regime.onset.found) {
    // Both quantities as a fraction of their undisturbed cover mean, so that one axis carries them.
    const std::size_t nb = across.positions.size(), k0 = frame_at(across, a.regime.onset.t0);
    std::vector<double> x_cm;
    for (double x : across.positions) x_cm.push_back(100 * x);
    io::Plot plot(1100, 600, {x_cm.front(), x_cm.back(), "X FROM THE ORIFICE AXIS (CM)"},
                  {0.0, 1.3, "FRACTION OF THE UNDISTURBED MEAN"}, sc.name + ": COVER AVERAGE AT T0");
    const auto draw = [&](const auto& at, int colour, const std::string& name) {
      const double* ref = at(0);
      const double mean = std::accumulate(ref, ref + nb, 0.0) / double(nb);
      std::vector<double> r0(nb), r1(nb);
      for (std::size_t b = 0; b < nb; ++b) r0[b] = ref[b] / mean, r1[b] = at(k0)[b] / mean;
      plot.line(x_cm, r0, io::series_colour(colour + 4), name + " UNDISTURBED");
      plot.line(x_cm, r1, io::series_colour(colour), name + " AT T0");
    };
    draw(solid_at, 0, "SOLID FRACTION");
    if (a.bonds.available) draw(bonds_at, 2, "INTACT BONDS");
    const analysis::Width& w = a.lambda();
    if (w.found) {
      plot.vertical_marker(100 * w.x_left, io::series_colour(1), "LAMBDA (10 %)");
      plot.vertical_marker(100 * w.x_right, io::series_colour(1));
    }
    io::write_png((dir / "profile_at_t0.png").string(), plot.finish());
  }

  std::ostringstream md, csv;
  md.precision(4);
  csv.precision(8);
  md << "# Erosion analysis: " << sc.name << "\n\n";
  if (a.partial)
    md << "**The partial series of a failed run, not a result.** The run stopped at " << a.partial_until << " s of its "
       << sc.duration << " s: " << a.failure
       << ". What follows reads the series up to there (FAILED.txt says what to change).\n\n";
  md << "Regime: **" << analysis::regime_name(a.regime.regime) << "** (confidence " << a.regime.confidence
     << "; the rule's line: " << a.regime.decided_by << ")\n\n"
     << "Evidence: " << a.regime.evidence << ".\n\n| quantity | value |\n|---|---|\n"
     << "| cover H, grain diameter d | " << sc.height << " m, " << a.grain_diameter << " m |\n";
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
    md << "| lambda (" << source << ", loss > 10 %) | " << lambda.width << " m = " << lambda.width / sc.height
       << " H (Sowers: 0.667 H) |\n";
  else if (a.lambda_at_wall())
    md << "| lambda (" << source << ", loss > 10 %) | not measured: the zone reaches a side wall of the sample, "
       << "so the sample bounds it (" << lambda.width << " m = " << lambda.width / sc.height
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
     << (a.regime.onset.found ? ", `profile_at_t0.png`" : "") << ".\n";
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
    log << "t0 = " << a.regime.onset.t0 << " s, lambda = " << lambda.width << " m = " << lambda.width / sc.height
        << " H (" << source << ")\n";
  else if (a.lambda_at_wall())
    log << "t0 = " << a.regime.onset.t0 << " s, lambda not measured: the zone (" << source
        << ") reaches a side wall of the sample, " << lambda.width << " m or more\n";
  return a;
}

}  // namespace suffosion::data
