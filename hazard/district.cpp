#include "hazard/district.hpp"

#pragma GCC diagnostic ignored "-Wstringop-truncation"  // fast-cpp-csv-parser's strncpy, bounded by design
#include <libfccp/csv.h>

#include <set>

#include "solver/core/csv_number.hpp"
#include "solver/core/error.hpp"

namespace suffosion::hazard {

namespace {
struct Column {
  const char* name;
  SiteInput Site::*input;
  double to_si, min, max;
  bool open_min;
};
// The inputs a row may set, with the site file's units and physical ranges (site.cpp).
const Column columns[] = {
    {"thickness_m", &Site::thickness, 1.0, 0.0, 1e3, true},
    {"unit_weight_kn_m3", &Site::unit_weight, 1e3, 10.0, 30.0, true},
    {"porosity", &Site::porosity, 1.0, 0.0, 1.0, true},
    {"grain_diameter_mm", &Site::grain_diameter, 1e-3, 0.0, 1e3, true},
    {"cohesion_kpa", &Site::cohesion, 1e3, 0.0, 1e4, true},
    {"friction_angle_deg", &Site::friction_angle, 1.0, 0.0, 60.0, false},
    {"conduit_width_m", &Site::conduit_width, 1.0, 0.0, 1e3, true},
    {"water_table_depth_m", &Site::water_table_depth, 1.0, 0.0, 1e3, false},
};
}  // namespace

std::vector<Site> read_district(const Site& base, const std::string& csv_path) {
  std::vector<Site> sites;
  const std::string fix = "give the columns id, name and any of thickness_m, unit_weight_kn_m3, porosity, "
                          "grain_diameter_mm, cohesion_kpa, friction_angle_deg, conduit_width_m, water_table_depth_m";
  try {
    io::CSVReader<10, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>, io::throw_on_overflow,
                  io::single_and_empty_line_comment<'#'>>
        in(csv_path);
    in.read_header(io::ignore_missing_column, "id", "name", columns[0].name, columns[1].name, columns[2].name,
                   columns[3].name, columns[4].name, columns[5].name, columns[6].name, columns[7].name);
    if (!in.has_column("id")) throw SceneError(csv_path + ":1", "the district has no id column", fix);
    std::string id, name, cells[8];
    std::set<std::string> ids;
    while (in.read_row(id, name, cells[0], cells[1], cells[2], cells[3], cells[4], cells[5], cells[6], cells[7])) {
      const std::string at = csv_path + ":" + std::to_string(in.get_file_line());
      if (id.empty() || id.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
                            std::string::npos)
        throw SceneError(at + ": id", "\"" + id + "\" is not an id of letters, digits, '_' and '-'",
                         "give each site an id (it names its report's folder)");
      if (!ids.insert(id).second) throw SceneError(at + ": id", "the id " + id + " is given twice", "give each row its own id");
      Site s = base;
      s.id = id;
      s.name = name.empty() ? id : name;
      for (int k = 0; k < 8; ++k) {
        const Column& c = columns[k];
        const double v = csv_number(cells[k], at + ": " + c.name, "write a plain number, or leave the cell empty");
        if (std::isnan(v)) continue;
        const bool below = c.open_min ? v <= c.min : v < c.min;
        if (below || v > c.max)
          throw SceneError(at + ": " + c.name, std::to_string(v) + " is outside the physical range",
                           "give a value in " + std::string(c.open_min ? "(" : "[") + std::to_string(c.min) + ", " +
                               std::to_string(c.max) + "]");
        (s.*c.input).value = Distribution::fixed(v * c.to_si);
        (s.*c.input).source = "district row " + id;
      }
      sites.push_back(std::move(s));
    }
  } catch (const io::error::base& e) {
    throw SceneError(csv_path, std::string("not a district CSV: ") + e.what(), fix);
  }
  if (sites.empty()) throw SceneError(csv_path, "the district has no site", "give one row per site");
  return sites;
}

}  // namespace suffosion::hazard
