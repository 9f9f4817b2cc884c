#include "solver/scene/scene_keys.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace suffosion::scene {

namespace {
std::string quoted(const std::string& text) {
  std::string q = "\"";
  q += text;
  q += "\"";
  return q;
}
}  // namespace

void KeyReader::number(const char* table, const char* key, double& field, double fallback, double min, double max,
                       const char*, const char*) {
  field = fallback;
  attempt([&] { field = this->table(table).number(key, fallback, min, max); });
}

void KeyReader::required_number(const char* table, const char* key, double& field, double min, double max, const char*,
                                const char*) {
  attempt([&] { field = this->table(table).number(key, min, max); });
}

void KeyReader::boolean(const char* table, const char* key, bool& field, bool fallback, const char*) {
  field = fallback;
  attempt([&] { field = this->table(table).boolean(key, fallback); });
}

void KeyReader::numbers(const char* table, const char* key, std::vector<double>& field,
                        const std::vector<double>& fallback, double min, double max, const char*, const char*) {
  field = fallback;
  attempt([&] { field = this->table(table).numbers(key, fallback, min, max); });
}

void KeyReader::text(const char* table, const char* key, std::string& field, const std::string& fallback,
                     const std::vector<std::string>& allowed, const char*) {
  field = fallback;
  attempt([&] { field = this->table(table).text(key, fallback, allowed); });
}

void KeyReader::fixed_text(const char* table, const char* key, const std::string& value, const char*) {
  attempt([&] { this->table(table).text(key, value, {value}); });
}

void KeyReader::folder_name(const char* table, const char* key, std::string& field, const std::string& fallback,
                            const char*) {
  field = fallback;
  attempt([&] { field = this->table(table).folder_name(key, fallback); });
}

void KeyReader::optional_number(const char* table, const char* key, double& field, double min, double max, const char*,
                                const char*, const char*) {
  field = std::nan("");
  attempt([&] {
    TableReader& t = this->table(table);
    if (t.has(key)) field = t.number(key, min, max);
  });
}

void KeyReader::optional_integer(const char* table, const char* key, std::int64_t& field, std::int64_t min,
                                 std::int64_t max, const char*) {
  field = -1;
  attempt([&] {
    TableReader& t = this->table(table);
    if (t.has(key)) field = t.integer(key, -1, min, max);
  });
}

namespace {

// Of `keys`, the one that `settings` sets when it sets exactly one of them, else "".
std::string only_way_set(const Settings& settings, const std::vector<std::string>& keys) {
  std::string found;
  int ways = 0;
  for (const std::string& key : keys) {
    bool set = false;
    for (const std::string& setting : settings) {
      std::string name = setting.substr(0, setting.find('='));
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      set = set || name == key;
    }
    if (set) ++ways, found = key;
  }
  return ways == 1 ? found : "";
}

}  // namespace

void settle_bond_strength_ways(KeyReader& reader, const Settings& settings, double& cohesion_number,
                               double& bond_strength, std::int64_t& calibration_run) {
  const std::string set =
      only_way_set(settings, {"sample.cohesion_number", "sample.bond_strength", "sample.calibration_run"});
  if (!set.empty()) {
    if (set != "sample.cohesion_number") cohesion_number = std::nan("");
    if (set != "sample.bond_strength") bond_strength = std::nan("");
    if (set != "sample.calibration_run") calibration_run = -1;
  }
  const bool given[3] = {!std::isnan(cohesion_number), !std::isnan(bond_strength), calibration_run >= 0};
  const char* keys[3] = {"cohesion_number", "bond_strength", "calibration_run"};
  int count = 0;
  for (int k = 0; k < 3; ++k)
    if (given[k] && ++count == 2)
      reader.add_problem(SceneError(reader.place("sample", keys[k]),
                                    "the bond strength is given twice (of sample.cohesion_number, "
                                    "sample.bond_strength and sample.calibration_run, give one)",
                                    "remove the others from the scene, or --set the one to use alone"));
}

std::string key_number(double x) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

void KeyDescriber::number(const char* table, const char* key, double, double fallback, double min, double max,
                          const char* unit, const char* meaning) {
  rows_.push_back({table, key, unit, key_number(fallback), range(key_number(min), key_number(max)), meaning});
}

void KeyDescriber::required_number(const char* table, const char* key, double, double min, double max,
                                   const char* unit, const char* meaning) {
  rows_.push_back({table, key, unit, "required", range(key_number(min), key_number(max)), meaning});
}

void KeyDescriber::optional_number(const char* table, const char* key, double, double min, double max,
                                   const char* unit, const char* absent, const char* meaning) {
  rows_.push_back({table, key, unit, absent, range(key_number(min), key_number(max)), meaning});
}

void KeyDescriber::optional_integer(const char* table, const char* key, std::int64_t, std::int64_t min,
                                    std::int64_t max, const char* meaning) {
  rows_.push_back({table, key, "", "none", range(std::to_string(min), std::to_string(max)), meaning});
}

std::string KeyDescriber::range(const std::string& min, const std::string& max) {
  std::string r = "[";
  r += min;
  r += ", ";
  r += max;
  r += "]";
  return r;
}

void KeyDescriber::boolean(const char* table, const char* key, bool, bool fallback, const char* meaning) {
  rows_.push_back({table, key, "", fallback ? "true" : "false", "true, false", meaning});
}

void KeyDescriber::numbers(const char* table, const char* key, const std::vector<double>&,
                           const std::vector<double>& fallback, double min, double max, const char* unit,
                           const char* meaning) {
  std::string list = "[";
  for (std::size_t k = 0; k < fallback.size(); ++k) {
    if (k) list += ", ";
    list += key_number(fallback[k]);
  }
  list += "]";
  std::string each = "each in ";
  each += range(key_number(min), key_number(max));
  rows_.push_back({table, key, unit, list, each, meaning});
}

void KeyDescriber::text(const char* table, const char* key, const std::string&, const std::string& fallback,
                        const std::vector<std::string>& allowed, const char* meaning) {
  std::string values;
  for (const std::string& a : allowed) {
    values += values.empty() ? "\"" : ", \"";
    values += a;
    values += "\"";
  }
  rows_.push_back({table, key, "", quoted(fallback), allowed.empty() ? "any text" : values, meaning});
}

void KeyDescriber::fixed_text(const char* table, const char* key, const std::string& value, const char* meaning) {
  rows_.push_back({table, key, "", quoted(value), quoted(value), meaning});
}

void KeyDescriber::folder_name(const char* table, const char* key, const std::string&, const std::string& fallback,
                               const char* meaning) {
  rows_.push_back({table, key, "", quoted(fallback), "letters, digits, _ - . (not first), up to 100", meaning});
}

std::map<std::string, std::string> KeyDescriber::units() const {
  std::map<std::string, std::string> out;
  for (const KeyDescription& r : rows_) {
    std::string key = r.table;  // appended piece by piece (GCC 12's -Wrestrict on + chains)
    key += ".";
    key += r.key;
    static const std::string dimensionless = "1", flag = "bool";
    if (!r.unit.empty()) out.emplace(key, r.unit == "–" ? dimensionless : r.unit);
    else if (r.range == "true, false") out.emplace(key, flag);
    else if (!r.range.empty() && r.range.front() == '[') out.emplace(key, dimensionless);  // a count or a seed
  }
  return out;
}

std::string KeyDescriber::markdown() const {
  std::ostringstream md;
  md << "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const KeyDescription& r : rows_)
    md << "| `" << r.table << "." << r.key << "` | " << (r.unit.empty() ? "–" : r.unit) << " | " << r.default_value
       << " | " << r.range << " | " << r.meaning << " |\n";
  return md.str();
}

}  // namespace suffosion::scene
