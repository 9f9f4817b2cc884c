// `suffosion assess` as a user meets it: the shipped Checy site into a risk report whose Markdown and CSV
// carry the same numbers, whose figures are at least 800 pixels wide, stored as a run of the store.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "data/store/results_store.hpp"
#include "tests/support/png.hpp"
#include "tests/support/shell.hpp"

namespace fs = std::filesystem;
using namespace suffosion;

namespace {

using testing::Outcome;
const auto shell = testing::run_shell;

std::string text_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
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
  // docs/results/checy_2016 is this report as the program writes it: every cell but the code version.
  {
    std::istringstream shipped(text_of(std::string(SUFFOSION_SOURCE_DIR) + "/docs/results/checy_2016/risk.csv"));
    std::string shipped_line;
    std::getline(shipped, shipped_line);
    CHECK(cells(shipped_line) == header);
    const std::size_t version = column("code_version");
    for (const auto& row : rows) {
      REQUIRE(std::getline(shipped, shipped_line));
      std::vector<std::string> a = cells(shipped_line), b = row;
      REQUIRE(a.size() == b.size());
      a[version] = b[version] = "";
      INFO("docs/results/checy_2016 is out of date: make it again with `suffosion assess data/sites/checy_2016.toml "
           "--out docs/results/checy_2016`");
      CHECK(a == b);
    }
  }
  // The site is outside the atlas (its conduits are narrow against its cover): the report leads with it.
  CHECK(md.find("Outside the atlas") < md.find("## What this says"));
  CHECK(md.find("## The reference rules (first") < md.find("## Inputs"));
  for (const char* png : {"regime_probabilities.png", "diameters.png", "phase_diagram.png", "size_over_thickness.png"}) {
    INFO(png);
    REQUIRE(fs::exists(dir / "checy" / png));
    CHECK(testing::png_width(dir / "checy" / png) >= 800);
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
  // Rebuilt from the store, from another folder: every file equal to the first report's, byte for byte.
  const Outcome rebuilt = shell("cd " + fs::temp_directory_path().string() + " && " + SUFFOSION_BINARY + " report 1 --out " +
                                (dir / "rebuilt").string() + " --store " + (dir / "store.sqlite").string());
  INFO(rebuilt.output);
  REQUIRE(rebuilt.code == 0);
  for (const auto& entry : fs::directory_iterator(dir / "checy")) {
    INFO(entry.path().filename());
    CHECK(text_of(dir / "rebuilt" / entry.path().filename()) == text_of(entry.path()));
  }
  const Outcome none = shell(std::string(SUFFOSION_BINARY) + " report 7 --store " + (dir / "store.sqlite").string());
  CHECK(none.code == 2);
  CHECK(none.output.find("no such run") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("assess in an empty folder: the report in out/<site id>, the store beside it, as the main job runs it",
          "[hazard]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_assess_default";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Outcome r = shell("cd " + dir.string() + " && env -u SUFFOSION_STORE " + SUFFOSION_BINARY + " assess " +
                          SUFFOSION_SOURCE_DIR + "/data/sites/checy_2016.toml");
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(fs::exists(dir / "out/checy_2016/risk.md"));
  CHECK(fs::exists(dir / "out/suffosion.sqlite"));
  CHECK(r.output.find("run 1 in out/suffosion.sqlite") != std::string::npos);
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

TEST_CASE("assess: a site, and a sinkhole scene, take their cohesion from a calibration of the store, and say how", "[hazard]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_assess_calibrated";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string store_path = (dir / "store.sqlite").string();
  std::int64_t calibration = 0, fluid = 0;
  {
    // A calibration's row as `suffosion calibrate` leaves it: its lab scene's grain radius, its fitted C, the
    // seeds' spread of C and the traction tests' kappa.
    data::ResultsStore store(store_path);
    fluid = store.begin_run("demo", "fluid", "[domain]\nlength = 1.0\n", 0, "test", (dir / "demo").string());
    store.end_run(fluid, "finished", "", 1.0, {});
    calibration = store.begin_run("lab", "calibration", "[sample]\nmean_radius = 0.0015\n", 1, "test", (dir / "cal").string());
    store.end_run(calibration, "finished", "", 1.0, {{"c_n_m", 10.0}, {"c_seed_sd_n_m", 0.5}, {"kappa", 0.3}});
  }
  const std::string site_text = text_of(std::string(SUFFOSION_SOURCE_DIR) + "/data/sites/checy_2016.toml");
  const auto site_with = [&](const std::string& run) {
    std::string t = site_text;
    const std::size_t at = t.find("cohesion_kpa = ");
    t.replace(at, t.find('\n', at) - at, "calibration_run = " + run);
    const std::size_t field = t.find("field = ");
    t.replace(field, t.find('\n', field) - field, "");  // no survey beside this copy
    const fs::path p = dir / ("site_" + run + ".toml");
    std::ofstream(p) << t;
    return p.string();
  };
  const auto assess = [&](const std::string& site) {
    return testing::run_shell(std::string(SUFFOSION_BINARY) + " assess " + site + " --out " + (dir / "out").string() +
                              " --store " + store_path);
  };
  const testing::Outcome ok = assess(site_with(std::to_string(calibration)));
  INFO(ok.output);
  REQUIRE(ok.code == 0);
  const std::string md = text_of(dir / "out/risk.md");
  // c = kappa C / d = 0.3 x 10 / 0.003 = 1000 Pa, sd 0.3 x 0.5 / 0.003 = 50 Pa.
  CHECK(md.find("| cohesion c (Pa) | normal(mean 1000, sd 50) | calibration run " + std::to_string(calibration) +
                ": C = 10 +- 0.5 N/m, kappa = 0.300") != std::string::npos);
  const testing::Outcome missing = assess(site_with("99"));
  CHECK(missing.code == 2);
  CHECK(missing.output.find("no run 99") != std::string::npos);
  const testing::Outcome not_calibration = assess(site_with(std::to_string(fluid)));
  CHECK(not_calibration.code == 2);
  CHECK(not_calibration.output.find("not a finished calibration") != std::string::npos);
  // The same calibration carried into a sinkhole scene: validate reads its C from the store.
  const testing::Outcome scene = testing::run_shell(
      std::string(SUFFOSION_BINARY) + " validate " + SUFFOSION_SOURCE_DIR + "/data/scenes/paper_dropout.toml --set " +
      "sample.calibration_run=" + std::to_string(calibration) + " --store " + store_path);
  INFO(scene.output);
  CHECK(scene.code == 0);
  CHECK(scene.output.find("bond strength C = 10 N/m") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("atlas: the shipped atlas's report, its points, fits and figures", "[hazard]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_atlas_report";
  fs::remove_all(dir);
  const Outcome r = shell(std::string(SUFFOSION_BINARY) + " atlas --out " + dir.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  const std::string md = text_of(dir / "atlas.md");
  CHECK(md.find("| H (m) | L (m) | Coh | P_inlet (Pa) |") != std::string::npos);
  CHECK(md.find("## Size laws") != std::string::npos);
  for (const auto& [png, width] : testing::png_widths(dir)) {
    INFO(png);
    CHECK(width >= 800);
  }
  // The phase diagrams (the groups, two; P H; the orifice's), the onsets, lambda / H and the widths.
  CHECK(testing::png_widths(dir).size() == 7);
  CHECK(md.find("## Resolution") != std::string::npos);
  CHECK(md.find("- Dropouts: lambda / H = ") != std::string::npos);
  CHECK(md.find("with the frontier of its regime model") != std::string::npos);
  // docs/results/atlas is this report as the program writes it (but for the folder it was written to).
  std::string shipped = text_of(std::string(SUFFOSION_SOURCE_DIR) + "/docs/results/atlas/atlas.md");
  const std::string written = "--out docs/results/atlas";
  REQUIRE(shipped.find(written) != std::string::npos);
  shipped.replace(shipped.find(written), written.size(), "--out " + dir.string());
  INFO("docs/results/atlas is out of date: make it again with `suffosion atlas --out docs/results/atlas`");
  CHECK(shipped == md);
  const Outcome bad = shell(std::string(SUFFOSION_BINARY) + " atlas --atlas " + std::string(SUFFOSION_SOURCE_DIR) +
                            "/data/field/checy_2016.csv --out " + dir.string());
  CHECK(bad.code == 2);
  CHECK(bad.output.find("not an atlas export") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("assess --district: a report per row, the district's summary, a row rebuilt, and broken rows refused", "[hazard]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_district_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string src = SUFFOSION_SOURCE_DIR;
  const std::string store = (dir / "store.sqlite").string();
  const auto assess = [&](const std::string& district, const std::string& out) {
    return shell(std::string(SUFFOSION_BINARY) + " assess " + src + "/data/sites/checy_2016.toml --district " + district +
                 " --out " + (dir / out).string() + " --store " + store);
  };
  const Outcome r = assess(src + "/data/sites/checy_streets.csv", "streets");
  INFO(r.output);
  REQUIRE(r.code == 0);
  const std::string md = text_of(dir / "streets/district.md");
  for (const char* id : {"levee_toe", "canal_bank", "school", "east_fields", "thin_cover"}) {
    CHECK(md.find(std::string("](") + id + "/risk.md)") != std::string::npos);
    CHECK(fs::exists(dir / "streets" / id / "risk.csv"));
  }
  std::istringstream csv(text_of(dir / "streets/district.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  CHECK(lines.size() == 1 + 5 * 3 * 2);  // a header, then 5 sites x 3 floods x 2 routes
  // The row's thickness is the site's: the school's 10 m cover, fixed.
  CHECK(text_of(dir / "streets/school/risk.md").find("| cover thickness H (m) | 10 | district row school |") !=
        std::string::npos);
  // A row rebuilt from the store (the school is the third assessment stored) is its report, byte for byte.
  const Outcome rebuilt = shell(std::string(SUFFOSION_BINARY) + " report 3 --out " + (dir / "rebuilt").string() +
                                " --store " + store);
  INFO(rebuilt.output);
  REQUIRE(rebuilt.code == 0);
  CHECK(text_of(dir / "rebuilt/risk.md") == text_of(dir / "streets/school/risk.md"));
  // Broken districts: the file, the line and the column, and no summary.
  const std::vector<std::pair<std::string, std::string>> broken = {
      {"id,thicknes_m\na,5\n", "thicknes_m"},
      {"name,thickness_m\nA,5\n", "no id column"},
      {"id,thickness_m\na,5\na,6\n", "given twice"},
      {"id,thickness_m\na,-5\n", "physical range"},
      {"id,porosity\na,lots\n", "not a number"},
      {"id,thickness_m\n", "no site"},
  };
  int k = 0;
  for (const auto& [text, expected] : broken) {
    const fs::path file = dir / ("bad" + std::to_string(k++) + ".csv");
    std::ofstream(file) << text;
    const Outcome bad = assess(file.string(), "bad");
    INFO(text << bad.output);
    CHECK(bad.code == 2);
    CHECK(bad.output.find(expected) != std::string::npos);
    CHECK(bad.output.find(file.filename().string()) != std::string::npos);
  }
  CHECK_FALSE(fs::exists(dir / "bad/district.md"));
  fs::remove_all(dir);
}

TEST_CASE("verify hazard: error against samples and against atlas runs, the held-out score and the Checy check", "[hazard]") {
  const Outcome r = shell("cd " + std::string(SUFFOSION_SOURCE_DIR) + " && " + SUFFOSION_BINARY + " verify hazard");
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(r.output.find("samples   P(collapse)   Monte Carlo error") != std::string::npos);
  CHECK(r.output.find("  16384 ") != std::string::npos);
  CHECK(r.output.find("atlas runs used") != std::string::npos);
  CHECK(r.output.find("held-out cover thickness") != std::string::npos);
  CHECK(r.output.find("leave-one-point-out Brier score") != std::string::npos);
  // The paper's three cases, one line per case and route, each saying whether it is the paper's regime.
  for (const char* name : {"paper_cavity ", "paper_dropout ", "paper_subsidence "}) {
    std::size_t lines = 0;
    for (std::size_t at = r.output.find(std::string("\n  ") + name); at != std::string::npos;
         at = r.output.find(std::string("\n  ") + name, at + 1))
      ++lines;
    CHECK(lines == 2);
  }
  for (const char* check : {"size    ", "regime  ", "flood   "}) CHECK(r.output.find(check) != std::string::npos);
  CHECK(r.output.find("Terzaghi") != std::string::npos);
}
