#include "hazard/atlas.hpp"

#pragma GCC diagnostic ignored "-Wstringop-truncation"  // fast-cpp-csv-parser's strncpy, bounded by design
#include <libfccp/csv.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>


#include "hazard/shipped_atlas.hpp"
#include "solver/core/csv_number.hpp"
#include "solver/core/error.hpp"
#include "solver/scene/toml_reader.hpp"

namespace suffosion::hazard {

namespace {

std::string fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  std::ostringstream s;
  s << std::hex;
  s.width(16);
  s.fill('0');
  s << h;
  return s.str();
}

double cell(const std::string& text, const std::string& where, const char* column) {
  return csv_number(text, where + ": " + column, "export the atlas again with `suffosion export` (it writes plain numbers)");
}

analysis::Regime regime_of(const std::string& name) {
  for (analysis::Regime r : {analysis::Regime::stable_cavity, analysis::Regime::dropout, analysis::Regime::subsidence})
    if (name == analysis::regime_name(r)) return r;
  return analysis::Regime::undecided;
}

}  // namespace

Atlas read_atlas(const std::string& csv_text, const std::string& source) {
  Atlas atlas;
  atlas.source = source;
  atlas.hash = fnv1a(csv_text);
  constexpr int columns = 19;
  try {
    io::CSVReader<columns, io::trim_chars<>, io::double_quote_escape<',', '"'>, io::throw_on_overflow> in(
        source, csv_text.data(), csv_text.data() + csv_text.size());
    // The sizes may be missing: an export has a result's column only when some run has that result.
    in.read_header(io::ignore_extra_column | io::ignore_missing_column, "id", "kind", "status", "regime",
                   "scene.sample.height", "scene.sample.length", "scene.run.duration", "scene.sample.cohesion_number",
                   "scene.fluid.inlet_pressure", "group.kappa", "group.pi_p", "group.pi_delta", "group.pi_c",
                   "group.coh", "group.h_over_d", "group.p_h_over_c", "result.lambda_m", "result.trough_width_m",
                   "wall_s");
    for (const char* required :
         {"id", "kind", "status", "regime", "scene.sample.height", "scene.sample.length", "scene.run.duration",
          "scene.sample.cohesion_number", "scene.fluid.inlet_pressure", "group.kappa", "group.pi_p", "group.pi_delta",
          "group.pi_c", "group.coh", "group.h_over_d", "group.p_h_over_c", "wall_s"})
      if (!in.has_column(required))
        throw SceneError(source + ":1", std::string("not an atlas export: the column ") + required + " is missing",
                         "give the CSV `suffosion export --kappa-run ID` writes (data/atlas/export.sh); an export "
                         "without --kappa has no group.* columns");
    std::string id, kind, status, regime, h, l, duration, coh, p, kappa, pi_p, pi_delta, pi_c, g_coh, h_over_d, ph,
        lambda, trough, wall;
    while (in.read_row(id, kind, status, regime, h, l, duration, coh, p, kappa, pi_p, pi_delta, pi_c, g_coh, h_over_d,
                       ph, lambda, trough, wall)) {
      const std::string at = source + ":" + std::to_string(in.get_file_line());
      if (kind != "sinkhole" || status != "finished" || regime.empty() || pi_p.empty()) {
        ++atlas.skipped;
        continue;
      }
      AtlasRun r;
      r.id = std::int64_t(cell(id, at, "id"));
      r.regime = regime_of(regime);
      r.cover_thickness = cell(h, at, "scene.sample.height");
      r.sample_length = cell(l, at, "scene.sample.length");
      r.duration = cell(duration, at, "scene.run.duration");
      r.pi_c = cell(pi_c, at, "group.pi_c"), r.coh = cell(g_coh, at, "group.coh");
      // a scene that gave C (sample.bond_strength or a calibration) has no Coh of its own: its group's
      r.cohesion_number = coh.empty() ? r.coh : cell(coh, at, "scene.sample.cohesion_number");
      r.inlet_pressure = cell(p, at, "scene.fluid.inlet_pressure");
      const double k = cell(kappa, at, "group.kappa");
      r.pi_p = cell(pi_p, at, "group.pi_p"), r.pi_delta = cell(pi_delta, at, "group.pi_delta");
      r.p_h_over_c = cell(ph, at, "group.p_h_over_c");
      r.orifice_grains = r.pi_delta * cell(h_over_d, at, "group.h_over_d");
      r.collapse_width = cell(lambda, at, "result.lambda_m");
      r.trough_width = cell(trough, at, "result.trough_width_m");
      r.wall_s = cell(wall, at, "wall_s");
      if (atlas.kappa == 0.0) atlas.kappa = k;
      if (std::abs(k - atlas.kappa) > 1e-12 * atlas.kappa)
        throw SceneError(at + ": group.kappa", "the runs' groups use different kappa values",
                         "export the atlas again with one --kappa or --kappa-run for every run");
      for (double v : {r.cover_thickness, r.pi_p, r.pi_delta, r.pi_c, r.coh, r.p_h_over_c, r.orifice_grains})
        if (!(v > 0.0) || !std::isfinite(v))
          throw SceneError(at, "a run's thickness or group is not a positive number",
                           "export the atlas again (`data/atlas/export.sh`)");
      atlas.runs.push_back(r);
    }
  } catch (const io::error::base& e) {
    throw SceneError(source, std::string("not an atlas export: ") + e.what(),
                     "give the CSV `suffosion export --kappa-run ID` writes (data/atlas/export.sh); an export "
                     "without --kappa has no group.* columns");
  }
  // The lower bounds: a size the walls cut short is exported as <name>_lower_bound, the size itself empty;
  // the collapse's onset and the lattice's resolution and storage, for the atlas's report (an export made
  // before text values were exported has no precision: double, as every run then).
  // And the runs continued to a longer duration: their continuation (result.continues_run) is the same
  // packing run longer, so the shorter run is left out.
  std::vector<std::int64_t> continued;
  {
    io::CSVReader<7, io::trim_chars<>, io::double_quote_escape<',', '"'>, io::throw_on_overflow> in(
        source, csv_text.data(), csv_text.data() + csv_text.size());
    in.read_header(io::ignore_extra_column | io::ignore_missing_column, "id", "result.lambda_m_lower_bound",
                   "result.trough_width_m_lower_bound", "result.continues_run", "result.t0_s",
                   "scene.lattice.nodes_per_diameter", "scene.lattice.precision");
    std::string id, lambda_lb, trough_lb, continues, t0, nodes, precision;
    while (in.read_row(id, lambda_lb, trough_lb, continues, t0, nodes, precision)) {
      const std::string at = source + ":" + std::to_string(in.get_file_line());
      if (!continues.empty()) continued.push_back(std::int64_t(cell(continues, at, "result.continues_run")));
      for (AtlasRun& r : atlas.runs)
        if (std::to_string(r.id) == id) {
          r.t0 = cell(t0, at, "result.t0_s");
          if (!nodes.empty()) r.nodes_per_diameter = cell(nodes, at, "scene.lattice.nodes_per_diameter");
          r.float_storage = precision == "float";
          if (!lambda_lb.empty() && std::isnan(r.collapse_width))
            r.collapse_width = cell(lambda_lb, at, "result.lambda_m_lower_bound"), r.collapse_width_lower_bound = true;
          if (!trough_lb.empty() && std::isnan(r.trough_width))
            r.trough_width = cell(trough_lb, at, "result.trough_width_m_lower_bound"), r.trough_width_lower_bound = true;
        }
    }
  }
  const std::size_t before = atlas.runs.size();
  std::erase_if(atlas.runs, [&](const AtlasRun& r) {
    return std::find(continued.begin(), continued.end(), r.id) != continued.end();
  });
  atlas.skipped += before - atlas.runs.size();
  std::copy_if(atlas.runs.begin(), atlas.runs.end(), std::back_inserter(atlas.coarse_runs), coarse_lattice);
  std::erase_if(atlas.runs, coarse_lattice);
  if (atlas.runs.empty())
    throw SceneError(source, "the atlas holds no finished sinkhole run with groups",
                     "export a store whose sinkhole runs have finished, with --kappa-run ID");
  return atlas;
}

Atlas read_atlas_file(const std::string& path) {
  return read_atlas(scene::read_text_file(path, "atlas", "check the path of the site's assessment.atlas"), path);
}

Atlas shipped_atlas() {
  return read_atlas(std::string(shipped_atlas_csv()), "the shipped atlas (data/atlas/atlas_runs.csv, built in)");
}

}  // namespace suffosion::hazard
