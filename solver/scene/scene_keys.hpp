#pragma once
// Each scene key declared once. A scene kind lists its keys in one function of a visitor (sinkhole_keys in
// sinkhole_scene.cpp): table, key, field, default, range, unit and meaning. The visitors below read a scene
// document into the fields (every problem collected, not only the first), write the resolved scene, and
// describe the keys for the generated reference (docs/user/scenes.md, `suffosion keys`).
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "solver/core/error.hpp"
#include "solver/scene/settings.hpp"
#include "solver/scene/toml_reader.hpp"

namespace suffosion::scene {

// Reads every key into its field, a missing one taking its default; a bad value is collected and the
// reading goes on, so that finish() reports every problem of the scene at once.
class KeyReader : DocumentReader {
 public:
  explicit KeyReader(TableReader root) : DocumentReader(std::move(root)) {}
  void number(const char* table, const char* key, double& field, double fallback, double min, double max,
              const char* unit, const char* meaning);
  void required_number(const char* table, const char* key, double& field, double min, double max, const char* unit,
                       const char* meaning);
  template <class Int>
  void integer(const char* table, const char* key, Int& field, std::int64_t fallback, std::int64_t min,
               std::int64_t max, const char*) {
    std::int64_t v = fallback;
    attempt([&] { v = this->table(table).integer(key, fallback, min, max); });
    field = Int(v);
  }
  void boolean(const char* table, const char* key, bool& field, bool fallback, const char* meaning);
  // A list of numbers, each in [min, max].
  void numbers(const char* table, const char* key, std::vector<double>& field, const std::vector<double>& fallback,
               double min, double max, const char* unit, const char* meaning);
  void text(const char* table, const char* key, std::string& field, const std::string& fallback,
            const std::vector<std::string>& allowed, const char* meaning);
  // A key whose only value is `value` ([scene] kind of a scene read as one kind).
  void fixed_text(const char* table, const char* key, const std::string& value, const char* meaning);
  // A text that names a folder (TableReader::folder_name).
  void folder_name(const char* table, const char* key, std::string& field, const std::string& fallback, const char* meaning);
  // A key with no default, one of several ways to give a quantity: absent, the field is NaN (a number) or
  // -1 (an integer, whose range starts at 0 or above), and the writer leaves it out; `absent` says, for the
  // reference, what holds then.
  void optional_number(const char* table, const char* key, double& field, double min, double max, const char* unit,
                       const char* absent, const char* meaning);
  void optional_integer(const char* table, const char* key, std::int64_t& field, std::int64_t min, std::int64_t max,
                        const char* meaning);
  // "file:line: table.key" where a key is written, for a problem found across keys (add_problem).
  std::string place(const char* table, const char* key) { return this->table(table).place(key); }
  // A problem found across keys, reported with the others by finish().
  void add_problem(SceneError problem) {
    attempt([&] { throw problem; });
  }
  // The unknown keys of every table, then every problem at once (DocumentReader::finish).
  using DocumentReader::finish;
};

// Writes every field as its key into a TOML table: the resolved scene.
class KeyWriter {
 public:
  void number(const char* table, const char* key, double field, double, double, double, const char*, const char*) {
    put(table, key, field);
  }
  void required_number(const char* table, const char* key, double field, double, double, const char*, const char*) {
    put(table, key, field);
  }
  template <class Int>
  void integer(const char* table, const char* key, const Int& field, std::int64_t, std::int64_t, std::int64_t,
               const char*) {
    put(table, key, std::int64_t(field));
  }
  void boolean(const char* table, const char* key, bool field, bool, const char*) { put(table, key, field); }
  void numbers(const char* table, const char* key, const std::vector<double>& field, const std::vector<double>&,
               double, double, const char*, const char*) {
    toml::array list;
    for (double v : field) list.push_back(v);
    put(table, key, std::move(list));
  }
  void text(const char* table, const char* key, const std::string& field, const std::string&,
            const std::vector<std::string>&, const char*) {
    put(table, key, field);
  }
  void fixed_text(const char* table, const char* key, const std::string& value, const char*) { put(table, key, value); }
  void folder_name(const char* table, const char* key, const std::string& field, const std::string&, const char*) {
    put(table, key, field);
  }
  void optional_number(const char* table, const char* key, double field, double, double, const char*, const char*,
                       const char*) {
    if (!std::isnan(field)) put(table, key, field);
  }
  void optional_integer(const char* table, const char* key, std::int64_t field, std::int64_t min, std::int64_t,
                        const char*) {
    if (field >= min) put(table, key, field);
  }
  const toml::table& result() const { return out_; }

 private:
  template <class V>
  void put(const char* table, const char* key, V value) {
    if (!out_.contains(table)) out_.insert(table, toml::table{});
    out_[table].as_table()->insert(key, std::move(value));
  }
  toml::table out_;
};

// One row of the key reference.
struct KeyDescription {
  std::string table, key, unit, default_value, range, meaning;
};

// Describes every key: its default ("required" when it has none), its range or allowed values, its unit.
class KeyDescriber {
 public:
  void number(const char* table, const char* key, double, double fallback, double min, double max, const char* unit,
              const char* meaning);
  void required_number(const char* table, const char* key, double, double min, double max, const char* unit,
                       const char* meaning);
  template <class Int>
  void integer(const char* table, const char* key, const Int&, std::int64_t fallback, std::int64_t min,
               std::int64_t max, const char* meaning) {
    rows_.push_back({table, key, "", std::to_string(fallback), range(std::to_string(min), std::to_string(max)), meaning});
  }
  void boolean(const char* table, const char* key, bool, bool fallback, const char* meaning);
  void numbers(const char* table, const char* key, const std::vector<double>&, const std::vector<double>& fallback,
               double min, double max, const char* unit, const char* meaning);
  void text(const char* table, const char* key, const std::string&, const std::string& fallback,
            const std::vector<std::string>& allowed, const char* meaning);
  void fixed_text(const char* table, const char* key, const std::string& value, const char* meaning);
  void folder_name(const char* table, const char* key, const std::string&, const std::string& fallback, const char* meaning);
  void optional_number(const char* table, const char* key, double, double min, double max, const char* unit,
                       const char* absent, const char* meaning);
  void optional_integer(const char* table, const char* key, std::int64_t, std::int64_t min, std::int64_t max,
                        const char* meaning);
  const std::vector<KeyDescription>& rows() const { return rows_; }
  // The rows as a Markdown table: table.key, unit, default, range, meaning.
  std::string markdown() const;
  // The unit of every numeric key, "table.key" -> SI unit ("1" for a dimensionless number or a count,
  // "bool" for a flag stored as 0 or 1); text keys have none.
  std::map<std::string, std::string> units() const;

 private:
  // "[min, max]", appended piece by piece (GCC 12's -Wrestrict warns on chains of + with literals)
  static std::string range(const std::string& min, const std::string& max);
  std::vector<KeyDescription> rows_;
};

// The bonds' law beyond C, in [dem] of a sinkhole scene and of a lab test, declared once for both kinds (the
// defaults: bending at the mean radius, no damage). Number is double (read) or const double (written).
template <class Keys, class Number>
void bond_law_keys(Keys& k, Number& moment_arm, Number& damage_rate, Number& damage_threshold, Number& damage_exponent) {
  k.number("dem", "moment_arm", moment_arm, 0.0, 0.0, 1.0, "m", "ℓ of the bonds' bending threshold C_m = ℓ C; 0: the mean radius");
  k.number("dem", "damage_rate", damage_rate, 0.0, 0.0, 1e6, "1/s", "of the bonds' subcritical damage; 0: no damage");
  k.number("dem", "damage_threshold", damage_threshold, 0.5, 0.0, 0.999, "–", "the load ratio below which a bond does not age");
  k.number("dem", "damage_exponent", damage_exponent, 2.0, 0.0, 100.0, "–", "the power of the load ratio in the damage rate");
}

// A bond strength given in [sample] as Coh (cohesion_number), as C (bond_strength) or from a calibration
// (calibration_run), in a sinkhole or a lab scene, read by the KeyReader (NaN or -1: not given). A --set of
// exactly one of them replaces the file's others (`--set sample.bond_strength=2` on a scene that gives Coh);
// two left are a problem for the reader, at the second.
void settle_bond_strength_ways(KeyReader& reader, const Settings& settings, double& cohesion_number,
                               double& bond_strength, std::int64_t& calibration_run);

// A number as the references show it: the shortest text that reads back to the same double.
std::string key_number(double x);

}  // namespace suffosion::scene
