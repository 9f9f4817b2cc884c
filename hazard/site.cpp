#include "hazard/site.hpp"

#pragma GCC diagnostic ignored "-Wstringop-truncation"  // fast-cpp-csv-parser's strncpy, bounded by design
#include <libfccp/csv.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>


#include "solver/core/error.hpp"
#include "solver/scene/toml_reader.hpp"

namespace suffosion::hazard {

namespace {

using scene::TableReader;

// Reads a site file's tables, collecting every problem, so that one pass names all.
class SiteReader : public scene::DocumentReader {
 public:
  explicit SiteReader(TableReader root) : DocumentReader(std::move(root)) {}

  // A number or a distribution table, in the key's unit, times `to_si` into SI; checked against the
  // physical range [min, max] (open where asked) over its 0.1-99.9 % quantiles.
  SiteInput input(TableReader& t, const std::string& key, bool required, double fallback, double to_si, double min,
                  double max, bool open_min, bool open_max, const std::string& example) {
    SiteInput in;
    in.value = Distribution::fixed(fallback);
    attempt([&] {
      if (!t.has(key)) {
        if (required)
          throw SceneError(t.place(key), "required input is missing",
                           "add " + key + " = " + example + " to the [" + t.path() + "] table (docs/user/sites.md)");
        return;
      }
      Distribution d;
      if (t.is_table(key)) {
        TableReader dist = t.table(key);
        d = distribution(dist, key, t.place(key));
        in.source = dist.text("source", "", {});
        dist.finish();
      } else {
        d = Distribution::fixed(t.number(key, -INFINITY, INFINITY));
      }
      const std::string problem = describe_problem(d, min, max, open_min, open_max);
      if (!problem.empty())
        throw SceneError(t.place(key), problem,
                         "give a value or a distribution inside the physical range, e.g. " + key + " = " + example);
      in.value = d;
    });
    in.value = scaled(in.value, to_si);
    return in;
  }

 private:
  // {value} | {min, max} | {min, mode, max} | {mean, sd} | {median, gsd} | {log10_min, log10_max}
  static Distribution distribution(TableReader& t, const std::string& key, const std::string& where) {
    const double any_lo = -INFINITY, any_hi = INFINITY;
    Distribution d;
    const bool has_value = t.has("value"), has_min = t.has("min"), has_max = t.has("max"), has_mode = t.has("mode"),
               has_mean = t.has("mean"), has_sd = t.has("sd"), has_median = t.has("median"), has_gsd = t.has("gsd"),
               has_log = t.has("log10_min") || t.has("log10_max");
    const int forms = int(has_value) + int(has_min || has_max || has_mode) + int(has_mean || has_sd) +
                      int(has_median || has_gsd) + int(has_log);
    if (forms != 1)
      throw SceneError(where, forms == 0 ? "a distribution table names no parameters" : "mixes two kinds of distribution",
                       "write one of {value = x}, {min = a, max = b}, {min = a, mode = m, max = b}, {mean = m, sd = s}, "
                       "{median = m, gsd = g}, {log10_min = a, log10_max = b} for " + key);
    if (has_value) {
      d = Distribution::fixed(t.number("value", any_lo, any_hi));
    } else if (has_min || has_max || has_mode) {
      const double a = t.number("min", any_lo, any_hi), b = t.number("max", any_lo, any_hi);
      d = has_mode ? Distribution{DistributionKind::triangular, a, b, t.number("mode", any_lo, any_hi)}
                   : Distribution{DistributionKind::uniform, a, b, 0.0};
    } else if (has_mean || has_sd) {
      d = {DistributionKind::normal, t.number("mean", any_lo, any_hi), t.number("sd", any_lo, any_hi), 0.0};
    } else if (has_median || has_gsd) {
      d = {DistributionKind::lognormal, t.number("median", any_lo, any_hi), t.number("gsd", any_lo, any_hi), 0.0};
    } else {
      d = {DistributionKind::log_uniform, t.number("log10_min", any_lo, any_hi), t.number("log10_max", any_lo, any_hi), 0.0};
    }
    return d;
  }

  // The distribution of k X.
  static Distribution scaled(Distribution d, double k) {
    switch (d.kind) {
      case DistributionKind::value:
      case DistributionKind::uniform:
      case DistributionKind::triangular: d.a *= k, d.b *= k, d.c *= k; break;
      case DistributionKind::normal: d.a *= k, d.b *= k; break;
      case DistributionKind::lognormal: d.a *= k; break;
      case DistributionKind::log_uniform: d.a += std::log10(k), d.b += std::log10(k); break;
    }
    return d;
  }

};

std::string resolve(const std::string& site_path, const std::string& file) {
  if (file.empty()) return file;
  const std::filesystem::path p(file);
  if (p.is_absolute()) return file;
  return (std::filesystem::path(site_path).parent_path() / p).lexically_normal().string();
}

}  // namespace

double HeadHistory::peak() const {
  double h = 0.0;
  for (double v : head_m) h = std::max(h, v);
  return h;
}

double HeadHistory::fastest_recession() const {
  double fastest = 0.0;
  for (std::size_t k = 1; k < time_s.size(); ++k)
    fastest = std::max(fastest, (head_m[k - 1] - head_m[k]) / (time_s[k] - time_s[k - 1]));
  return fastest;
}

double HeadHistory::time_flooded() const {
  double t = 0.0;
  for (std::size_t k = 1; k < time_s.size(); ++k)
    if (head_m[k - 1] > 0.0 || head_m[k] > 0.0) t += time_s[k] - time_s[k - 1];
  return t;
}

HeadHistory read_head_history(const std::string& path) {
  HeadHistory h;
  h.file = path;
  try {
    io::CSVReader<2, io::trim_chars<' ', '\t'>, io::no_quote_escape<','>, io::throw_on_overflow,
                  io::single_and_empty_line_comment<'#'>>
        in(path);
    in.read_header(io::ignore_no_column, "time_s", "surface_head_m");
    double t = 0.0, head = 0.0;
    while (in.read_row(t, head)) {
      const std::string at = path + ":" + std::to_string(in.get_file_line());
      if (!std::isfinite(t) || !std::isfinite(head))
        throw SceneError(at, "a time or head is not a finite number", "write plain numbers (no nan or inf)");
      if (head < 0.0)
        throw SceneError(at, "surface_head_m = " + std::to_string(head) + " is below the ground",
                         "give the water above the ground surface, 0 when dry (the water table is the site's "
                         "hydrology.water_table_depth_m)");
      if (!h.time_s.empty() && !(t > h.time_s.back()))
        throw SceneError(at, "time_s does not increase", "give the rows in time order, each time once");
      h.time_s.push_back(t), h.head_m.push_back(head);
    }
  } catch (const io::error::base& e) {
    throw SceneError(path, std::string("not a head history CSV: ") + e.what(),
                     "give a CSV with the header time_s,surface_head_m and one row per time");
  }
  if (h.time_s.size() < 2)
    throw SceneError(path, "a head history needs at least two rows", "give the head at two times or more");
  return h;
}

Site read_site(const std::string& text, const std::string& path) {
  scene::Document doc = scene::Document::from_text(text, path);
  doc.set_key_reference("docs/user/sites.md");
  SiteReader r(doc.root());
  Site s;
  s.file = path;
  r.attempt([&] {
    const std::string schema = r.root().text("schema", "", {"suffosion.site/1"});
    if (schema.empty())
      throw SceneError(path + ": schema", "the site file names no schema", "add schema = \"suffosion.site/1\" at its top");
  });
  TableReader& site = r.table("site");
  r.attempt([&] {
    s.id = site.text("id", "", {});
    if (s.id.empty() || s.id.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
                            std::string::npos)
      throw SceneError(site.place("id"), "\"" + s.id + "\" is not an id of letters, digits, '_' and '-'",
                       "write id = \"my_site\" (it names the report's folder)");
  });
  r.attempt([&] { s.name = site.text("name", s.id, {}); });
  r.attempt([&] { s.notes = site.text("notes", "", {}); });

  TableReader& cover = r.table("cover");
  s.thickness = r.input(cover, "thickness_m", true, 0.0, 1.0, 0.0, 1.0e3, true, false, "{min = 5, mode = 8, max = 15}");
  s.unit_weight = r.input(cover, "unit_weight_kn_m3", true, 0.0, 1.0e3, 10.0, 30.0, true, false, "{mean = 19.5, sd = 0.5}");
  s.porosity = r.input(cover, "porosity", true, 0.0, 1.0, 0.0, 1.0, true, true, "{mean = 0.35, sd = 0.03}");
  s.grain_diameter = r.input(cover, "grain_diameter_mm", true, 0.0, 1.0e-3, 0.0, 1.0e3, true, false, "{median = 0.2, gsd = 2}");
  r.attempt([&] { s.calibration_run = cover.integer("calibration_run", -1, 1, INT64_MAX); });
  s.cohesion = r.input(cover, "cohesion_kpa", s.calibration_run < 0, 0.0, 1.0e3, 0.0, 1.0e4, true, false,
                       "{min = 2, mode = 8, max = 20}");
  r.attempt([&] {
    if (s.calibration_run >= 0 && cover.has("cohesion_kpa"))
      throw SceneError(cover.place("calibration_run"), "the cohesion is given twice (cohesion_kpa and calibration_run)",
                       "keep one: the calibration's fitted strength or your own cohesion_kpa");
  });
  s.friction_angle = r.input(cover, "friction_angle_deg", true, 0.0, 1.0, 0.0, 60.0, false, false, "{mean = 30, sd = 3}");

  TableReader& conduit = r.table("conduit");
  s.conduit_width = r.input(conduit, "width_m", true, 0.0, 1.0, 0.0, 1.0e3, true, false, "{log10_min = -1.3, log10_max = 0.3}");
  TableReader& hydrology = r.table("hydrology");
  s.water_table_depth = r.input(hydrology, "water_table_depth_m", true, 0.0, 1.0, 0.0, 1.0e3, false, false, "5");
  r.attempt([&] {
    const std::vector<TableReader> floods = r.root().array_of_tables("flood");
    if (floods.empty())
      throw SceneError(path + ": flood", "the site names no flood to assess",
                       "add a [[flood]] table with name = \"...\" and peak_head_m = ... (0 for none)");
    for (TableReader f : floods) {
      Flood flood;
      r.attempt([&] { flood.name = f.text("name", "", {}); });
      if (flood.name.empty()) flood.name = "flood " + std::to_string(s.floods.size() + 1);
      r.attempt([&] {
        const std::string csv = f.text("head_csv", "", {});
        if (csv.empty()) {
          flood.peak_head = r.input(f, "peak_head_m", true, 0.0, 1.0, 0.0, 100.0, false, false, "{min = 0, max = 2.5}");
          return;
        }
        if (f.has("peak_head_m"))
          throw SceneError(f.place("peak_head_m"), "a flood with a head_csv takes its peak from it",
                           "keep one of head_csv and peak_head_m");
        try {
          flood.history = read_head_history(resolve(path, csv));
        } catch (const SceneError& e) {
          throw SceneError(f.place("head_csv"), e.where() + ": " + e.problem(),
                           e.fix() + " (a relative path starts from the site file's folder)");
        }
        flood.peak_head.value = Distribution::fixed(flood.history.peak());
        flood.peak_head.source = csv;
      });
      for (const Flood& other : s.floods)
        if (other.name == flood.name)
          r.attempt([&] {
            throw SceneError(f.place("name"), "two floods are named \"" + flood.name + "\"",
                             "give each [[flood]] its own name");
          });
      f.finish();
      s.floods.push_back(std::move(flood));
    }
  });

  TableReader& assessment = r.table("assessment");
  r.attempt([&] {
    s.samples = assessment.integer("samples", 4000, 64, 10000000);
    if (s.samples % 8 != 0)  // 8 replicate hypercubes (sampling.hpp)
      throw SceneError(assessment.place("samples"), std::to_string(s.samples) + " is not a multiple of 8",
                       "give a multiple of 8 (the samples are 8 independent hypercubes), e.g. " +
                           std::to_string((s.samples / 8 + 1) * 8));
  });
  r.attempt([&] { s.seed = assessment.integer("seed", 1, 0, INT64_MAX); });
  s.shape_factor = r.input(assessment, "shape_factor", false, 1.0, 1.0, 0.0, 10.0, true, false, "{min = 0.5, max = 1.0}");
  r.attempt([&] {
    s.out_of_domain = assessment.text("out_of_domain", "flag", {"flag", "refuse"}) == "refuse" ? OutOfDomain::refuse
                                                                                              : OutOfDomain::flag;
  });
  r.attempt([&] {
    const std::vector<double> t = assessment.numbers("probability_classes", {0.1, 0.5}, 0.0, 1.0);
    if (t.size() != 2 || !(t[0] < t[1]))
      throw SceneError(assessment.place("probability_classes"), "expected two increasing thresholds",
                       "write probability_classes = [0.1, 0.5] (low below the first, high from the second)");
    s.probability_moderate = t[0], s.probability_high = t[1];
  });
  r.attempt([&] {
    s.atlas_as_written = assessment.text("atlas", "", {});
    s.atlas = resolve(path, s.atlas_as_written);
  });
  TableReader& observed = r.table("observed");
  r.attempt([&] {
    s.observed_as_written = observed.text("field", "", {});
    s.observed = resolve(path, s.observed_as_written);
  });
  r.finish();
  return s;
}

Site read_site_file(const std::string& path) {
  return read_site(scene::read_text_file(path, "site file", "check the path (data/sites/ holds examples)"), path);
}

}  // namespace suffosion::hazard
