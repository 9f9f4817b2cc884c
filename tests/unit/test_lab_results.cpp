// Lab files: a good one is read; bad ones are refused with the file, line, column and fix.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "data/lab/lab_results.hpp"
#include "solver/core/error.hpp"

using namespace suffosion;
namespace fs = std::filesystem;

namespace {
std::string lab_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}
const std::string header = "test,sample_id,normal_stress_pa,peak_stress_pa,sample_length_m,sample_height_m,grain_diameter_m,curve_file\n";
}  // namespace

TEST_CASE("a lab file with comments, traction and shear rows is read, with its curve file", "[unit][lab]") {
  lab_file("s1_curve.csv", "displacement_m,stress_pa\n0,0\n1e-3,4100\n");
  const auto rows = data::read_lab_results(lab_file("lab_good.csv", "# measured by nobody: a test file\n" + header +
                                                                         "traction,T1,,1200,0.04,0.02,0.003,\n"
                                                                         "\n"
                                                                         "shear,S1,5000,4100,,,,s1_curve.csv\n"));
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].test == "traction");
  CHECK(rows[0].peak_stress == 1200.0);
  CHECK(rows[0].sample_length == 0.04);
  CHECK(rows[1].normal_stress == 5000.0);
  CHECK(rows[1].sample_length == 0.0);  // not given
  CHECK(rows[1].curve_file == "s1_curve.csv");
  CHECK(rows[0].curve.displacement.empty());
  REQUIRE(rows[1].curve.stress.size() == 2);
  CHECK(rows[1].curve.stress[1] == 4100.0);
  CHECK(rows[1].line == 5);
}

TEST_CASE("bad lab files name the file, line and column, and what to change", "[unit][lab]") {
  using Catch::Contains;
  CHECK_THROWS_WITH(data::read_lab_results(lab_file("lab_text.csv", header + "traction,T1,,12oo,,,,\n")),
                    Contains("lab_text.csv:2") && Contains("peak_stress_pa") && Contains("not a number"));
  CHECK_THROWS_WITH(data::read_lab_results(lab_file("lab_unit.csv", "test,sample_id,peak_stress_kpa\ntraction,T1,1.2\n")),
                    Contains("lab_unit.csv:1") && Contains("peak_stress_kpa") && Contains("peak_stress_pa"));
  CHECK_THROWS_WITH(data::read_lab_results(lab_file("lab_missing.csv", "test,sample_id\ntraction,T1\n")),
                    Contains("peak_stress_pa is missing"));
  CHECK_THROWS_WITH(data::read_lab_results(lab_file("lab_empty.csv", "# nothing yet\n" + header)),
                    Contains("holds no result"));
  CHECK_THROWS_WITH(data::read_lab_results(lab_file("lab_shear.csv", header + "shear,S1,,4100,,,,\n")),
                    Contains("lab_shear.csv:2") && Contains("normal_stress_pa is empty"));
  CHECK_THROWS_WITH(data::read_lab_results(lab_file("lab_kind.csv", header + "tension,T1,,1200,,,,\n")),
                    Contains("neither traction nor shear"));
  CHECK_THROWS_WITH(data::read_lab_results(lab_file("lab_sign.csv", header + "traction,T1,,-5,,,,\n")),
                    Contains("must be positive"));
  CHECK_THROWS_WITH(data::read_lab_results(lab_file("lab_cols.csv", header + "traction,T1,,1200\n")),
                    Contains("lab_cols.csv"));  // too few columns: fast-cpp-csv-parser's own message
  CHECK_THROWS_WITH(data::read_lab_results((fs::temp_directory_path() / "no_such_lab.csv").string()),
                    Contains("cannot read"));
  // A size given as 0 is not the default 4 cm x 2 cm sample: it is refused, the cell may be left empty.
  CHECK_THROWS_WITH(data::read_lab_results(lab_file("lab_zero.csv", header + "traction,T1,,1200,0,0.02,0.003,\n")),
                    Contains("lab_zero.csv:2") && Contains("sample_length_m") && Contains("must be positive"));
}

TEST_CASE("a lab file saved with a UTF-8 byte-order mark reads as without it", "[unit][lab]") {
  const auto rows = data::read_lab_results(lab_file("lab_bom.csv", "\xEF\xBB\xBF" + header + "traction,T1,,1200,0.04,0.02,0.003,\n"));
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].peak_stress == 1200.0);
  CHECK(rows[0].line == 2);
}

TEST_CASE("a lab curve is read, and a bad one names the file, line and column", "[unit][lab]") {
  using Catch::Contains;
  const auto c = data::read_lab_curve(lab_file("curve_good.csv", "# displacement of the upper box\ndisplacement_m,stress_pa\n"
                                                                 "0,0\n1e-4,850\n2e-4,1200.5\n"));
  REQUIRE(c.displacement.size() == 3);
  CHECK(c.stress[2] == 1200.5);
  CHECK_THROWS_WITH(data::read_lab_curve(lab_file("curve_text.csv", "displacement_m,stress_pa\n0,0\n1e-4,8s0\n")),
                    Contains("curve_text.csv") && Contains("line \"3\"") && Contains("stress_pa"));
  CHECK_THROWS_WITH(data::read_lab_curve(lab_file("curve_back.csv", "displacement_m,stress_pa\n2e-4,0\n1e-4,850\n")),
                    Contains("curve_back.csv:3") && Contains("goes back"));
  CHECK_THROWS_WITH(data::read_lab_curve(lab_file("curve_cols.csv", "u_m,stress_pa\n0,0\n")),
                    Contains("curve_cols.csv") && Contains("displacement_m"));
  CHECK_THROWS_WITH(data::read_lab_curve(lab_file("curve_empty.csv", "displacement_m,stress_pa\n")), Contains("no point"));
  // A lab file naming a curve file that is not there.
  CHECK_THROWS_WITH(data::read_lab_results(lab_file("lab_nocurve.csv", header + "shear,S1,5000,4100,,,,absent.csv\n")),
                    Contains("absent.csv") && Contains("cannot read the lab curve"));
}
