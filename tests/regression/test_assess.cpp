// `suffosion assess` as a user meets it: the shipped Checy site into a risk report whose Markdown and CSV
// carry the same numbers, whose figures are at least 800 pixels wide, stored as a run of the store.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/shell.hpp"

namespace fs = std::filesystem;
using namespace suffosion;

namespace {

using testing::Outcome;
const auto shell = testing::run_shell;

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The cells of a CSV line (quoted cells hold no quotes here).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.push_back(cell), cell.clear();
    else cell += c;
  }
  out.push_back(cell);
  return out;
}

unsigned png_width(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), 24);
  return (unsigned(header[16]) << 24) | (unsigned(header[17]) << 16) | (unsigned(header[18]) << 8) | unsigned(header[19]);
}

}  // namespace

TEST_CASE("assess: the Checy site's risk report, its CSV equal to its Markdown, stored", "[hazard]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_assess_test";
  fs::remove_all(dir);
  const std::string site = std::string(SUFFOSION_SOURCE_DIR) + "/data/sites/checy_2016.toml";
  const Outcome r = shell(std::string(SUFFOSION_BINARY) + " assess " + site + " --out " + (dir / "checy").string() +
                          " --store " + (dir / "store.sqlite").string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(r.output.find("P(collapse | June 2016 flood) = ") != std::string::npos);
  const std::string md = text_of(dir / "checy/risk.md");
  const std::string csv = text_of(dir / "checy/risk.csv");
  std::istringstream lines(csv);
  std::string header_line, line;
  std::getline(lines, header_line);
  const std::vector<std::string> header = cells(header_line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line)) rows.push_back(cells(line));
  REQUIRE(rows.size() == 6);  // 3 floods x 2 routes
  const auto column = [&](const std::string& name) {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    FAIL("no column " << name);
    return std::size_t(0);
  };
  for (const auto& row : rows) {
    REQUIRE(row.size() == header.size());
    CHECK(row[column("schema_version")] == "suffosion.risk/1");
  }
  // The verdict line's numbers are the CSV's first row (the first flood, the similarity route).
  const auto& first = rows.front();
  CHECK(first[column("route")] == "similarity");
  const std::string verdict = "P(collapse | June 2016 flood) = " + first[column("p_collapse")] + " [" +
                              first[column("p_collapse_lo")] + "-" + first[column("p_collapse_hi")] + "]; D50 = " +
                              first[column("d_collapse_p50_m")] + " m [" + first[column("d_collapse_p10_m")] + "-" +
                              first[column("d_collapse_p90_m")] + "]";
  CHECK(md.find(verdict) != std::string::npos);
  // Every row's probabilities appear in the Markdown's table as the CSV writes them.
  for (const auto& row : rows) {
    const std::string cell = "| " + row[column("p_stable")] + " [" + row[column("p_stable_lo")] + "-" + row[column("p_stable_hi")] + "]";
    CHECK(md.find(cell) != std::string::npos);
    CHECK(md.find(row[column("d_collapse_p50_m")]) != std::string::npos);
  }
  CHECK(md.find("## Field check") != std::string::npos);
  // The site is outside the atlas (its conduits are narrow against its cover): the report leads with it.
  CHECK(md.find("Outside the atlas") < md.find("## What this says"));
  CHECK(md.find("## The reference rules (first") < md.find("## Inputs"));
  for (const char* png : {"regime_probabilities.png", "diameters.png", "phase_diagram.png", "size_over_thickness.png"}) {
    INFO(png);
    REQUIRE(fs::exists(dir / "checy" / png));
    CHECK(png_width(dir / "checy" / png) >= 800);
  }
  const Outcome runs = shell(std::string(SUFFOSION_BINARY) + " runs --store " + (dir / "store.sqlite").string());
  INFO(runs.output);
  CHECK(runs.output.find("assessment") != std::string::npos);
  CHECK(runs.output.find("finished") != std::string::npos);
  // The same site again: the same report, to the byte.
  const Outcome again = shell(std::string(SUFFOSION_BINARY) + " assess " + site + " --out " + (dir / "again").string() +
                              " --store " + (dir / "store.sqlite").string());
  REQUIRE(again.code == 0);
  CHECK(text_of(dir / "again/risk.csv") == csv);
  fs::remove_all(dir);
}

TEST_CASE("assess: a broken site file is refused with its line and no report", "[hazard]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_assess_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bad.toml") << "schema = \"suffosion.site/1\"\n[site]\nid = \"x\"\n[cover]\nthickness_m = -3\n";
  const Outcome r = shell(std::string(SUFFOSION_BINARY) + " assess " + (dir / "bad.toml").string() + " --out " +
                          (dir / "out").string() + " --store " + (dir / "s.sqlite").string());
  CHECK(r.code == 2);
  CHECK(r.output.find("bad.toml:5: cover.thickness_m") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out/risk.md"));
  fs::remove_all(dir);
}
