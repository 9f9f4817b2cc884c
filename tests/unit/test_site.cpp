// Site files: the shipped one reads, and malformed ones are refused with the key, the line and a fix
// (docs/user/sites.md).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "hazard/site.hpp"
#include "solver/core/error.hpp"

using namespace suffosion;
using namespace suffosion::hazard;

namespace {

const std::string base = R"(schema = "suffosion.site/1"
[site]
id = "test_site"
[cover]
thickness_m = 8.0
unit_weight_kn_m3 = 19.5
porosity = 0.35
grain_diameter_mm = 0.2
cohesion_kpa = 8.0
friction_angle_deg = 30.0
[conduit]
width_m = 0.5
[hydrology]
water_table_depth_m = 5.0
[[flood]]
name = "flood"
peak_head_m = 1.0
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("The shipped Checy site reads, in SI units", "[hazard]") {
  const Site s = read_site_file(std::string(SUFFOSION_SOURCE_DIR) + "/data/sites/checy_2016.toml");
  CHECK(s.id == "checy_2016");
  CHECK(s.thickness.value.kind == DistributionKind::triangular);
  CHECK(s.thickness.value.c == 8.0);
  CHECK(s.unit_weight.value.a == Approx(19500.0));         // kN/m^3 -> N/m^3
  CHECK(s.cohesion.value.b == Approx(20000.0));            // kPa -> Pa
  CHECK(s.grain_diameter.value.a == Approx(2e-4));         // mm -> m
  CHECK(s.conduit_width.value.a == Approx(-1.3));          // log10 m
  CHECK(s.floods.size() == 3);
  CHECK(s.floods[1].peak_head.value.quantile(0.7) == 0.0);
  CHECK_FALSE(s.thickness.source.empty());
  CHECK(s.observed.find("data/field/checy_2016.csv") != std::string::npos);  // resolved against the site's folder
}

TEST_CASE("A base site reads with its defaults", "[hazard]") {
  const Site s = read_site(base, "base.toml");
  CHECK(s.samples == 4000);
  CHECK(s.out_of_domain == OutOfDomain::flag);
  CHECK(s.shape_factor.value.a == 1.0);
  CHECK(s.atlas.empty());
}

TEST_CASE("Malformed site files are refused with the key, the line and a fix", "[hazard]") {
  // (change to the base site, text the error's place or problem must hold)
  const std::vector<std::pair<std::pair<std::string, std::string>, std::string>> cases = {
      {{"schema = \"suffosion.site/1\"\n", ""}, "schema"},
      {{"suffosion.site/1", "suffosion.site/9"}, "schema"},
      {{"thickness_m = 8.0", "thicknes_m = 8.0"}, "thicknes_m"},
      {{"thickness_m = 8.0", "thickness_m = -1.0"}, "cover.thickness_m"},
      {{"thickness_m = 8.0", "thickness_m = {min = 5, mode = 20, max = 15}"}, "mode"},
      {{"thickness_m = 8.0", "thickness_m = {min = 5, max = 2}"}, "below max"},
      {{"thickness_m = 8.0", "thickness_m = {mean = 8, median = 8, sd = 1}"}, "mixes"},
      {{"thickness_m = 8.0", "thickness_m = {}"}, "names no parameters"},
      {{"thickness_m = 8.0", "thickness_m = \"eight\""}, "expected a number"},
      {{"thickness_m = 8.0", "thickness_m = nan"}, "cover.thickness_m"},
      {{"thickness_m = 8.0", "thickness_m = {min = 5, max = 15, sorce = \"x\"}"}, "sorce"},
      {{"porosity = 0.35", "porosity = 1.2"}, "cover.porosity"},
      {{"porosity = 0.35", "porosity = {mean = 0.35, sd = 0.3}"}, "leaves the physical range"},
      {{"unit_weight_kn_m3 = 19.5", "unit_weight_kn_m3 = 9.0"}, "cover.unit_weight_kn_m3"},
      {{"grain_diameter_mm = 0.2", "grain_diameter_mm = {median = 0.2, gsd = 0.5}"}, "gsd"},
      {{"friction_angle_deg = 30.0", "friction_angle_deg = 70.0"}, "friction_angle_deg"},
      {{"width_m = 0.5\n", ""}, "conduit.width_m"},
      {{"water_table_depth_m = 5.0", "water_table_depth_m = -1.0"}, "water_table_depth_m"},
      {{"[[flood]]\nname = \"flood\"\npeak_head_m = 1.0\n", ""}, "flood"},
      {{"peak_head_m = 1.0", "peak_head_m = -2.0"}, "peak_head_m"},
      {{"peak_head_m = 1.0\n", "peak_head_m = 1.0\n[[flood]]\nname = \"flood\"\npeak_head_m = 2.0\n"}, "two floods"},
      {{"peak_head_m = 1.0", "head_csv = \"no_such_heads.csv\""}, "no_such_heads.csv"},
      {{"peak_head_m = 1.0", "peak_head_m = 1.0\nhead_csv = \"x.csv\""}, "peak_head_m"},
      {{"id = \"test_site\"", "id = \"test site!\""}, "site.id"},
      {{"cohesion_kpa = 8.0", "cohesion_kpa = 8.0\ncalibration_run = 3"}, "calibration_run"},
      {{"friction_angle_deg = 30.0", "friction_angle_deg = 30.0\nwater_table_depth_m = 5.0"}, "hydrology"},
      {{"[site]", "[site"}, "not valid TOML"},
      {{"peak_head_m = 1.0\n", "peak_head_m = 1.0\n[assessment]\nsamples = 10\n"}, "assessment.samples"},
      {{"peak_head_m = 1.0\n", "peak_head_m = 1.0\n[assessment]\nsamples = 1001\n"}, "multiple of 8"},
      {{"peak_head_m = 1.0\n", "peak_head_m = 1.0\n[assessment]\nout_of_domain = \"ignore\"\n"}, "out_of_domain"},
      {{"peak_head_m = 1.0\n", "peak_head_m = 1.0\n[assessment]\nprobability_classes = [0.5, 0.1]\n"}, "probability_classes"},
  };
  REQUIRE(cases.size() >= 20);
  for (const auto& [change, expected] : cases) {
    const std::string text = replaced(base, change.first, change.second);
    INFO("site:\n" << text);
    try {
      read_site(text, "bad.toml");
      FAIL("accepted");
    } catch (const SceneError& e) {
      const std::string all = e.where() + " " + e.problem() + " " + e.fix();
      INFO("error: " << e.what());
      CHECK(all.find(expected) != std::string::npos);
      CHECK_FALSE(e.fix().empty());
      INFO("where: " << e.where());
      CHECK(e.where().find("bad.toml") == 0);
    }
  }
}

TEST_CASE("Every problem of a site file is named at once, each with its line", "[hazard]") {
  std::string text = replaced(base, "porosity = 0.35", "porosity = 2.0");
  text = replaced(text, "friction_angle_deg = 30.0", "friction_angle_deg = 90.0");
  try {
    read_site(text, "bad.toml");
    FAIL("accepted");
  } catch (const SceneError& e) {
    CHECK(e.where() == "bad.toml:7: cover.porosity");
    CHECK(std::string(e.what()).find("bad.toml:10: cover.friction_angle_deg") != std::string::npos);
  }
}

TEST_CASE("Head histories: read, and refused when broken", "[hazard]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "suffosion_heads_test";
  std::filesystem::create_directories(dir);
  const auto write = [&](const char* name, const char* text) {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  };
  const HeadHistory h = read_head_history(write("ok.csv", "# a flood\ntime_s,surface_head_m\n0,0\n86400,1.5\n172800,2\n259200,0.5\n345600,0\n"));
  CHECK(h.peak() == 2.0);
  CHECK(h.fastest_recession() == Approx(1.5 / 86400.0));
  CHECK(h.time_flooded() == Approx(4 * 86400.0));
  const std::vector<std::pair<std::string, std::string>> broken = {
      {"time_s,surface_head_m\n0,0\n10,1\n5,2\n", ":4"},                   // time goes back, on line 4
      {"time_s,surface_head_m\n0,0\n10,-1\n", "below the ground"},
      {"time_s,surface_head_m\n0,0\n", "at least two rows"},
      {"time,head\n0,0\n1,1\n", "not a head history"},
      {"time_s,surface_head_m\n0,0\n1,abc\n", "not a head history"},
      {"time_s,surface_head_m\n0,0\n1,nan\n", "nan"},
  };
  int k = 0;
  for (const auto& [text, expected] : broken) {
    const std::string file = write(("bad" + std::to_string(k++) + ".csv").c_str(), text.c_str());
    try {
      read_head_history(file);
      FAIL("accepted: " << text);
    } catch (const SceneError& e) {
      INFO(e.what());
      CHECK((e.where() + " " + e.problem()).find(expected) != std::string::npos);
    }
  }
  std::filesystem::remove_all(dir);
}
