#include "data/analysis/sinkhole_analysis.hpp"

#pragma GCC diagnostic ignored "-Wstringop-truncation"  // fast-cpp-csv-parser's strncpy, bounded by design
#include <libfccp/csv.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "data/store/results_store.hpp"
#include "solver/core/error.hpp"
#include "solver/scene/sinkhole_scene.hpp"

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

}  // namespace

std::size_t frame_at(const ProfileSeries& p, double t) {
  std::size_t k = 0;
  while (k + 1 < p.times.size() && p.times[k] < t - 1e-12) ++k;
  return k;
}

SinkholeAnalysis analyse_sinkhole_run(const std::string& run_dir, bool failed_continuation) {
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

  a.scene_name = sc.name;
  a.duration = sc.duration;
  a.column = column;
  a.across = across;
  a.history = std::move(h);
  return a;
}

}  // namespace suffosion::data
