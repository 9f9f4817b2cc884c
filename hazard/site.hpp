#pragma once
// A site file (data/sites/*.toml, docs/user/sites.md): the cover, the conduit under it, the water table and
// the floods to assess, each uncertain input a value or a distribution (distribution.hpp), in SI units
// named by the key's suffix (thickness_m, cohesion_kpa). Read with the scene reader's checks: every
// unknown key refused with the nearest known one, every error with file:line, key and fix.
#include <cstdint>
#include <string>
#include <vector>

#include "hazard/distribution.hpp"

namespace suffosion::hazard {

// A site input: its distribution in SI base units (m, Pa, N/m^3, degrees), and where its numbers come from.
struct SiteInput {
  Distribution value;
  std::string source;  // free text: a reference, "prior", "borehole BH3"
};

// A head history: the water above the ground surface against time (head_csv: time_s, surface_head_m).
struct HeadHistory {
  std::string file;
  std::vector<double> time_s, head_m;
  double peak() const;
  // The fastest fall of the head, m/s (0 for a history that never falls): the recession, when ravelling
  // is favoured (Perrin et al. 2016; Tharp 1999), reported, not used by the regime model.
  double fastest_recession() const;
  double time_flooded() const;  // s with the head above the ground
};

struct Flood {
  std::string name;
  SiteInput peak_head;   // m of water above the ground surface at the flood's peak (0: no flood)
  HeadHistory history;   // when given: peak_head is its peak
};

enum class OutOfDomain { flag, refuse };

struct Site {
  std::string file, id, name, notes;
  SiteInput thickness;          // m, H: the cover over the rockhead
  SiteInput unit_weight;        // N/m^3, saturated
  SiteInput porosity;           // 1
  SiteInput grain_diameter;     // m, d50
  SiteInput cohesion;           // Pa, c (drained c' and undrained c_u taken alike)
  SiteInput friction_angle;     // degrees
  SiteInput conduit_width;      // m, Delta: the opening in the rockhead under the cover
  SiteInput water_table_depth;  // m below the ground before the flood
  SiteInput shape_factor;       // f_3D: the 3D surface diameter over the 2D collapse width
  std::int64_t calibration_run = -1;  // cohesion from this calibration of the store (-1: from the file)
  std::vector<Flood> floods;
  std::int64_t samples = 4000;
  std::int64_t seed = 1;
  OutOfDomain out_of_domain = OutOfDomain::flag;
  double probability_moderate = 0.1, probability_high = 0.5;  // P(collapse) class thresholds
  std::string atlas;     // an atlas export CSV (resolved against the site file's folder); "" = the shipped one
  std::string observed;  // a field survey CSV (data/field/*.csv) for the field check; "" = none
  std::string atlas_as_written, observed_as_written;  // the two paths as the site file gives them (for reports)
};

// Reads and checks a site file; throws SceneError with the first problem's place, problem and fix.
// `text`: the file's contents; `path`: its name for messages and the folder relative paths start from.
Site read_site(const std::string& text, const std::string& path);
Site read_site_file(const std::string& path);

// A head history CSV (columns time_s, surface_head_m; '#' comments): times increasing, heads finite and
// >= 0, at least two rows. Throws SceneError naming the file and line.
HeadHistory read_head_history(const std::string& path);

}  // namespace suffosion::hazard
