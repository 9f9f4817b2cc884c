#pragma once
// The tables of `suffosion verify`, printed row by row as their cases finish (a case may take minutes):
// aligned columns for a terminal, or Markdown (`verify … --markdown`) for the tables of docs/validation.md,
// which are this output pasted as the program prints it.
#include <cstdio>
#include <string>
#include <vector>

namespace suffosion::reports {

enum class TableStyle { text, markdown };

struct TableColumn {
  std::string header;
  int width = 0;      // text style: the column's width (0: as wide as its cells)
  bool left = false;  // text style: left-aligned (default: right-aligned, as numbers)
};

class CaseTable {
 public:
  // Prints the title (a line of text, a paragraph in Markdown) and the header row. `separator` and `indent`
  // lay out the text style only.
  CaseTable(std::FILE* out, TableStyle style, const std::string& title, std::vector<TableColumn> columns,
            std::string separator = " ", std::string indent = "");
  CaseTable(const CaseTable&) = delete;
  CaseTable& operator=(const CaseTable&) = delete;
  ~CaseTable();  // finish()
  // One row, one cell per column, flushed at once.
  void row(const std::vector<std::string>& cells);
  // A line about the rows (an observed order): printed at once as text, after the table in Markdown (a line
  // inside a Markdown table would end it).
  void note(const std::string& text);
  // Ends the table: the Markdown notes, then a blank line. Idempotent.
  void finish();

 private:
  std::string line(const std::vector<std::string>& cells) const;
  std::FILE* out_;
  TableStyle style_;
  std::vector<TableColumn> columns_;
  std::string separator_, indent_;
  std::vector<std::string> notes_;
  bool finished_ = false;
};

// printf-formatted text of one cell ("%.4e" of an error, "%lld" of a count).
std::string cell(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace suffosion::reports
