#include "reports/case_table.hpp"

#include <algorithm>
#include <cstdarg>

namespace suffosion::reports {

namespace {
// A cell of a Markdown table: its '|' escaped.
std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}
}  // namespace

std::string cell(const char* format, ...) {
  char buffer[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

CaseTable::CaseTable(std::FILE* out, TableStyle style, const std::string& title, std::vector<TableColumn> columns,
                     std::string separator, std::string indent)
    : out_(out), style_(style), columns_(std::move(columns)), separator_(std::move(separator)), indent_(std::move(indent)) {
  std::vector<std::string> headers;
  for (const TableColumn& c : columns_) headers.push_back(c.header);
  if (!title.empty()) std::fprintf(out_, style_ == TableStyle::markdown ? "%s\n\n" : "%s\n", title.c_str());
  std::fprintf(out_, "%s\n", line(headers).c_str());
  if (style_ == TableStyle::markdown) {
    std::string rule = "|";
    for (std::size_t k = 0; k < columns_.size(); ++k) rule += "---|";
    std::fprintf(out_, "%s\n", rule.c_str());
  }
  std::fflush(out_);
}

CaseTable::~CaseTable() { finish(); }

std::string CaseTable::line(const std::vector<std::string>& cells) const {
  // appended piece by piece (GCC 12's -Wrestrict warns on chains of + with literals)
  std::string text;
  if (style_ == TableStyle::markdown) {
    text.push_back('|');
    for (const std::string& c : cells) {
      text += ' ';
      text += markdown_cell(c);
      text += " |";
    }
    return text;
  }
  text = indent_;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const TableColumn& column = k < columns_.size() ? columns_[k] : TableColumn{};
    const std::size_t width = std::size_t(column.width > 0 ? column.width : 0);
    const std::size_t pad = cells[k].size() < width ? width - cells[k].size() : 0;
    if (k) text += separator_;
    if (!column.left) text.append(pad, ' ');
    text += cells[k];
    if (column.left && k + 1 < cells.size()) text.append(pad, ' ');
  }
  return text;
}

void CaseTable::row(const std::vector<std::string>& cells) {
  std::fprintf(out_, "%s\n", line(cells).c_str());
  std::fflush(out_);
}

void CaseTable::note(const std::string& text) {
  if (style_ == TableStyle::markdown) {
    notes_.push_back(text);
  } else {
    std::fprintf(out_, "%s\n", text.c_str());
    std::fflush(out_);
  }
}

void CaseTable::finish() {
  if (finished_) return;
  finished_ = true;
  if (style_ == TableStyle::markdown) {
    for (const std::string& n : notes_)  // a paragraph each
      std::fprintf(out_, "\n%s\n", n.c_str() + std::min(n.size(), n.find_first_not_of(' ')));
  }
  std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace suffosion::reports
