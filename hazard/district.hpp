#pragma once
// A district: the sites of one area that share a site file's priors and differ where a survey says so,
// as a CSV of one row per site (data/sites/checy_streets.csv): `id` (required), `name`, and any of
// thickness_m, unit_weight_kn_m3, porosity, grain_diameter_mm, cohesion_kpa, friction_angle_deg,
// conduit_width_m, water_table_depth_m. A cell holds that site's value (it replaces the base's
// distribution); an empty cell keeps the base's. Units as in the site file.
#include <string>
#include <vector>

#include "hazard/site.hpp"

namespace suffosion::hazard {

// The base site once per row, with the row's values; SceneError naming the file, line and column for an
// unknown column, a missing id, a repeated id or a value out of its range.
std::vector<Site> read_district(const Site& base, const std::string& csv_path);

}  // namespace suffosion::hazard
