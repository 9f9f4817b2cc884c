#include "data/lab/lab_results.hpp"

#pragma GCC diagnostic ignored "-Wstringop-truncation"  // fast-cpp-csv-parser's strncpy, bounded by design
#include <libfccp/csv.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/core/error.hpp"

namespace suffosion::data {

namespace {

const char* const columns[] = {"test", "sample_id", "normal_stress_pa", "peak_stress_pa", "sample_length_m",
                               "sample_height_m", "grain_diameter_m", "curve_file"};

// A column named with another unit: say which name to use.
std::string unit_hint(const std::string& name) {
  for (const char* stem : {"normal_stress", "peak_stress"})
    if (name.rfind(stem, 0) == 0) return std::string("give stresses in Pa: name the column ") + stem + "_pa";
  for (const char* stem : {"sample_length", "sample_height", "grain_diameter"})
    if (name.rfind(stem, 0) == 0) return std::string("give lengths in m: name the column ") + stem + "_m";
  return "the columns are: test, sample_id, normal_stress_pa, peak_stress_pa, sample_length_m, sample_height_m, "
         "grain_diameter_m, curve_file";
}

}  // namespace

std::vector<LabResult> read_lab_results(const std::string& path) {
  std::string text;
  {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw IoError(path, "cannot read the lab file", "check the path");
    std::ostringstream all;
    all << file.rdbuf();
    text = all.str();
  }
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // the UTF-8 mark a spreadsheet's export may start with
  // The header first, by hand, for messages that name what is wrong with it.
  {
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.empty() || line[0] == '#') continue;
      std::size_t start = 0;
      while (start <= line.size()) {
        const std::size_t comma = std::min(line.find(',', start), line.size());
        std::string name = line.substr(start, comma - start);
        while (!name.empty() && (name.back() == ' ' || name.back() == '\r')) name.pop_back();
        while (!name.empty() && name.front() == ' ') name.erase(0, 1);
        bool known = false;
        for (const char* c : columns) known = known || name == c;
        if (!known)
          throw IoError(path + ":" + std::to_string(number), "unknown column '" + name + "'", unit_hint(name));
        start = comma + 1;
      }
      break;
    }
  }
  std::vector<LabResult> out;
  try {
    ::io::CSVReader<8, ::io::trim_chars<' ', '\t', '\r'>, ::io::double_quote_escape<',', '"'>, ::io::throw_on_overflow,
                    ::io::single_and_empty_line_comment<'#'>>
        in(path, text.data(), text.data() + text.size());
    in.read_header(::io::ignore_missing_column, columns[0], columns[1], columns[2], columns[3], columns[4], columns[5],
                   columns[6], columns[7]);
    for (const char* required : {"test", "sample_id", "peak_stress_pa"})
      if (!in.has_column(required))
        throw IoError(path, std::string("the column ") + required + " is missing", "add it to the header line");
    std::string f[8];
    while (in.read_row(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7])) {
      LabResult r;
      r.line = int(in.get_file_line());
      const std::string where = path + ":" + std::to_string(r.line);
      auto number = [&](int k, bool required, double& value) {
        if (f[k].empty()) {
          if (required) throw IoError(where, std::string("column ") + columns[k] + " is empty", "give its value");
          return;
        }
        errno = 0;
        char* end = nullptr;
        value = std::strtod(f[k].c_str(), &end);
        if (end == f[k].c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
          throw IoError(where, std::string("column ") + columns[k] + ": '" + f[k] + "' is not a number",
                        "write a plain number in SI units (e.g. 1250 or 1.25e3)");
      };
      r.test = f[0];
      r.sample_id = f[1];
      if (r.test != "traction" && r.test != "shear")
        throw IoError(where, "column test: '" + r.test + "' is neither traction nor shear", "write traction or shear");
      number(2, r.test == "shear", r.normal_stress);
      number(3, true, r.peak_stress);
      number(4, false, r.sample_length);
      number(5, false, r.sample_height);
      number(6, false, r.grain_diameter);
      r.curve_file = f[7];
      if (!(r.peak_stress > 0.0))
        throw IoError(where, "column peak_stress_pa: the peak stress must be positive", "check the value and its sign");
      if (r.test == "shear" && r.normal_stress < 0.0)
        throw IoError(where, "column normal_stress_pa: a shear test's normal stress is compressive, >= 0",
                      "give its magnitude");
      for (int k : {4, 5, 6})  // given, a size is positive: 0 would stand for the default 4 cm x 2 cm sample
        if (!f[k].empty() && !((k == 4 ? r.sample_length : k == 5 ? r.sample_height : r.grain_diameter) > 0.0))
          throw IoError(where, std::string("column ") + columns[k] + ": a size must be positive",
                        "give the size in metres, or leave the cell empty for the default");
      out.push_back(r);
    }
  } catch (const ::io::error::base& e) {
    // fast-cpp-csv-parser's message names the file, the line and the column.
    throw IoError(path, std::string("malformed lab file: ") + e.what(), "fix that line");
  }
  if (out.empty()) throw IoError(path, "the lab file holds no result", "add one line per test below the header");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (auto& r : out)
    if (!r.curve_file.empty()) r.curve = read_lab_curve((folder / r.curve_file).string());
  return out;
}

LabCurve read_lab_curve(const std::string& path) {
  if (!std::ifstream(path)) throw IoError(path, "cannot read the lab curve", "check the curve_file column and the path");
  LabCurve c;
  try {
    ::io::CSVReader<2, ::io::trim_chars<' ', '\t', '\r'>, ::io::no_quote_escape<','>, ::io::throw_on_overflow,
                    ::io::single_and_empty_line_comment<'#'>>
        in(path);
    in.read_header(::io::ignore_extra_column, "displacement_m", "stress_pa");
    double u = 0.0, s = 0.0;
    while (in.read_row(u, s)) {
      const std::string where = path + ":" + std::to_string(in.get_file_line());
      if (!std::isfinite(u) || !std::isfinite(s)) throw IoError(where, "a value is not finite", "write plain numbers");
      if (!c.displacement.empty() && u < c.displacement.back())
        throw IoError(where, "column displacement_m goes back", "give the curve in the order it was measured");
      c.displacement.push_back(u);
      c.stress.push_back(s);
    }
  } catch (const ::io::error::base& e) {
    throw IoError(path, std::string("malformed lab curve: ") + e.what(),
                  "write plain numbers under the header displacement_m,stress_pa (m, Pa), one point per line");
  }
  if (c.displacement.empty()) throw IoError(path, "the lab curve holds no point", "add one line per point below the header");
  return c;
}

}  // namespace suffosion::data
