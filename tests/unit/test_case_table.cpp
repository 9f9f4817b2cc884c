// The tables of `suffosion verify`: aligned text for a terminal, Markdown for docs/validation.md.
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

#include "reports/case_table.hpp"

using namespace suffosion::reports;

namespace {
// What a table prints, through a temporary file (the table writes to a FILE*, as to stdout).
std::string printed(TableStyle style) {
  std::FILE* f = std::tmpfile();
  REQUIRE(f != nullptr);
  {
    CaseTable t(f, style, "Cases", {{"n", 4}, {"name", 6, true}, {"error", 9}});
    t.row({"16", "a|b", cell("%.2e", 1.5e-3)});
    t.note("   observed order: 2.0");
    t.row({"32", "c", cell("%.2e", 3.75e-4)});
  }
  std::rewind(f);
  std::string text;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, f)) text += buffer;
  std::fclose(f);
  return text;
}
}  // namespace

TEST_CASE("a verify table prints aligned text, or Markdown with its notes after the rows", "[unit][reports]") {
  CHECK(printed(TableStyle::text) ==
        "Cases\n"
        "   n name       error\n"
        "  16 a|b     1.50e-03\n"
        "   observed order: 2.0\n"
        "  32 c       3.75e-04\n"
        "\n");
  CHECK(printed(TableStyle::markdown) ==
        "Cases\n\n"
        "| n | name | error |\n"
        "|---|---|---|\n"
        "| 16 | a\\|b | 1.50e-03 |\n"
        "| 32 | c | 3.75e-04 |\n"
        "\nobserved order: 2.0\n"
        "\n");
}
