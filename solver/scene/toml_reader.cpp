#include "solver/scene/toml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/core/error.hpp"

namespace suffosion::scene {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

namespace {
constexpr const char* settings_source = "--set";

std::string where(const std::string& source, const toml::node& node, const std::string& key) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict, its bug 105329) on string + string chains
  // once this is inlined.
  const auto& src = node.source();
  std::string at;
  if (src.path && *src.path == settings_source) {
    at = settings_source;
    at += ' ';
  } else {
    at = source;
    if (src.begin.line > 0) at += ":" + std::to_string(src.begin.line);
    at += ": ";
  }
  at += key;
  return at;
}
std::string show(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
}  // namespace

// The first unknown key met, with the keys each table was read for (table path -> keys).
struct KeyRegistry {
  std::map<std::string, std::set<std::string>> read;
  bool has_unknown = false;
  std::string reference = "docs/user/scenes.md";  // the page that lists the keys
  std::string unknown_where, unknown_table, unknown_key;
};

TableReader::TableReader(const toml::table* table, std::string path, std::string source,
                         std::shared_ptr<KeyRegistry> keys)
    : table_(table), path_(std::move(path)), source_(std::move(source)), keys_(std::move(keys)) {}

bool TableReader::has(const std::string& key) const { return table_ && table_->contains(key); }

bool TableReader::is_table(const std::string& key) const {
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  return node && node->is_table();
}

std::string TableReader::place(const std::string& key) const {
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  if (node) return where(source_, *node, key_path(key));
  std::string at = source_;
  at += ": ";
  at += key_path(key);
  return at;
}

const toml::node* TableReader::get(const std::string& key) {
  read_.insert(key);
  if (!table_) return nullptr;
  return table_->get(key);
}

double TableReader::number(const std::string& key, double min, double max) {
  if (!has(key))
    throw SceneError(source_ + ": " + key_path(key), "required value is missing",
                     "add " + key + " = <number> to the [" + path_ + "] table");
  return number(key, 0.0, min, max);
}

double TableReader::number(const std::string& key, double fallback, double min, double max) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  std::optional<double> v = node->value<double>();  // integers convert too
  if (!v || !node->is_number())
    throw SceneError(where(source_, *node, key_path(key)), "expected a number",
                     "write a number, e.g. " + key + " = " + show(fallback));
  if (!std::isfinite(*v) || *v < min || *v > max)
    throw SceneError(where(source_, *node, key_path(key)),
                     "value " + show(*v) + " is out of range [" + show(min) + ", " + show(max) + "]",
                     "choose a value in that range");
  return *v;
}

std::int64_t TableReader::integer(const std::string& key, std::int64_t fallback, std::int64_t min,
                                  std::int64_t max) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  if (!node->is_integer())
    throw SceneError(where(source_, *node, key_path(key)), "expected an integer",
                     "write a whole number, e.g. " + key + " = " + std::to_string(fallback));
  const std::int64_t v = *node->value<std::int64_t>();
  if (v < min || v > max)
    throw SceneError(where(source_, *node, key_path(key)),
                     "value " + std::to_string(v) + " is out of range [" + std::to_string(min) + ", " +
                         std::to_string(max) + "]",
                     "choose a value in that range");
  return v;
}

bool TableReader::boolean(const std::string& key, bool fallback) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  if (!node->is_boolean())
    throw SceneError(where(source_, *node, key_path(key)), "expected true or false",
                     "write " + key + " = " + (fallback ? "true" : "false"));
  return *node->value<bool>();
}

std::string TableReader::text(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  if (!node->is_string())
    throw SceneError(where(source_, *node, key_path(key)), "expected a quoted string",
                     "write " + key + " = \"" + fallback + "\"");
  std::string v = *node->value<std::string>();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
    throw SceneError(where(source_, *node, key_path(key)), "\"" + v + "\" is not one of " + list,
                     "use one of the listed values");
  }
  return v;
}

std::string TableReader::folder_name(const std::string& key, const std::string& fallback) {
  const std::string v = text(key, fallback, {});
  const bool plain = !v.empty() && v.size() <= 100 && v.front() != '.' &&
                     v.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") ==
                         std::string::npos;
  if (!plain)
    throw SceneError(where(source_, *get(key), key_path(key)),
                     "\"" + v + "\" cannot name a folder: it names the run's default folder out/<name>",
                     "use up to 100 letters, digits, '_', '-' and '.' (not first), e.g. " + key + " = \"" + fallback + "\"");
  return v;
}

std::array<double, 2> TableReader::pair(const std::string& key, std::array<double, 2> fallback) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  const toml::array* arr = node->as_array();
  if (!arr || arr->size() != 2 || !(*arr)[0].is_number() || !(*arr)[1].is_number())
    throw SceneError(where(source_, *node, key_path(key)), "expected a pair of numbers [x, y]",
                     "write " + key + " = [" + show(fallback[0]) + ", " + show(fallback[1]) + "]");
  const std::array<double, 2> v{*(*arr)[0].value<double>(), *(*arr)[1].value<double>()};
  if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
    throw SceneError(where(source_, *node, key_path(key)), "[" + show(v[0]) + ", " + show(v[1]) + "] is not a pair of finite numbers",
                     "write finite numbers (no nan or inf), e.g. " + key + " = [" + show(fallback[0]) + ", " + show(fallback[1]) + "]");
  return v;
}

std::vector<std::array<double, 2>> TableReader::pairs(const std::string& key) {
  std::vector<std::array<double, 2>> out;
  const toml::node* node = get(key);
  if (!node) return out;
  const toml::array* arr = node->as_array();
  if (!arr)
    throw SceneError(where(source_, *node, key_path(key)), "expected a list of [x, y] pairs",
                     "write " + key + " = [[x1, y1], [x2, y2]]");
  for (const auto& item : *arr) {
    const toml::array* p = item.as_array();
    if (!p || p->size() != 2 || !(*p)[0].is_number() || !(*p)[1].is_number())
      throw SceneError(where(source_, item, key_path(key)), "expected a pair of numbers [x, y]",
                       "write each entry as [x, y] in metres");
    const std::array<double, 2> v{*(*p)[0].value<double>(), *(*p)[1].value<double>()};
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
      throw SceneError(where(source_, item, key_path(key)), "[" + show(v[0]) + ", " + show(v[1]) + "] is not a pair of finite numbers",
                       "write each entry as [x, y] in metres, finite numbers (no nan or inf)");
    out.push_back(v);
  }
  return out;
}

std::vector<double> TableReader::numbers(const std::string& key, const std::vector<double>& fallback, double min,
                                         double max) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  const toml::array* arr = node->as_array();
  if (!arr || arr->empty())
    throw SceneError(where(source_, *node, key_path(key)), "expected a list of numbers", "write " + key + " = [1, 2, 3]");
  std::vector<double> out;
  for (const auto& item : *arr) {
    if (!item.is_number())
      throw SceneError(where(source_, item, key_path(key)), "expected a number", "write plain numbers in the list");
    const double v = *item.value<double>();
    if (!(v >= min && v <= max))
      throw SceneError(where(source_, item, key_path(key)),
                       "value " + std::to_string(v) + " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]",
                       "give values within that range");
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> TableReader::texts(const std::string& key, const std::vector<std::string>& fallback) {
  const toml::node* node = get(key);
  if (!node) return fallback;
  const toml::array* arr = node->as_array();
  if (!arr)
    throw SceneError(where(source_, *node, key_path(key)), "expected a list of texts", "write " + key + " = [\"a\", \"b\"]");
  std::vector<std::string> out;
  for (const auto& item : *arr) {
    if (!item.is_string())
      throw SceneError(where(source_, item, key_path(key)), "expected a text", "write each entry in double quotes");
    out.push_back(*item.value<std::string>());
  }
  return out;
}

TableReader TableReader::table(const std::string& key) {
  const toml::node* node = get(key);
  if (node && !node->is_table())
    throw SceneError(where(source_, *node, key_path(key)), "expected a table",
                     "write it as a [" + key_path(key) + "] section");
  return TableReader(node ? node->as_table() : nullptr, key_path(key), source_, keys_);
}

std::vector<TableReader> TableReader::array_of_tables(const std::string& key) {
  std::vector<TableReader> out;
  const toml::node* node = get(key);
  if (!node) return out;
  const toml::array* arr = node->as_array();
  if (!arr || !arr->is_array_of_tables())
    throw SceneError(where(source_, *node, key_path(key)), "expected an array of tables",
                     "write each entry as a [[" + key_path(key) + "]] section");
  for (std::size_t k = 0; k < arr->size(); ++k)
    out.emplace_back((*arr)[k].as_table(), key_path(key) + "[" + std::to_string(k) + "]", source_, keys_);
  return out;
}

void TableReader::finish() const {
  std::string unknown;  // the first key of this table nobody read
  const toml::node* at = nullptr;
  if (table_)
    for (const auto& [k, v] : *table_)
      if (!read_.count(std::string(k.str()))) {
        unknown = std::string(k.str()), at = &v;
        break;
      }
  KeyRegistry local;
  KeyRegistry& keys = keys_ ? *keys_ : local;
  keys.read[path_].insert(read_.begin(), read_.end());
  if (at && !keys.has_unknown) {
    keys.has_unknown = true;
    keys.unknown_where = where(source_, *at, key_path(unknown));
    keys.unknown_table = path_, keys.unknown_key = unknown;
  }
  const bool last = !keys_ || path_.empty();  // a lone table, or the document's root: every table is known
  if (!last || !keys.has_unknown) return;
  auto path_of = [](const std::string& table, const std::string& key) { return table.empty() ? key : table + "." + key; };
  // A key of that name in another table first (a key in the wrong table), then a close one in its own.
  std::string fix = "remove it (";
  fix += keys.reference;
  fix += " lists the keys of each table)";
  std::size_t best = 4;  // suggest only close matches
  for (const auto& known : keys.read[keys.unknown_table]) {
    const std::size_t d = edit_distance(keys.unknown_key, known);
    if (d < best) best = d, fix = "did you mean " + path_of(keys.unknown_table, known) + "?";
  }
  for (const auto& [table, names] : keys.read)
    if (table != keys.unknown_table && names.count(keys.unknown_key)) {
      fix = "it is a key of the [" + table + "] table: write " + path_of(table, keys.unknown_key);
      break;
    }
  throw SceneError(keys.unknown_where, "unknown key", fix);
}

Document::Document() = default;
Document::~Document() = default;
Document::Document(Document&&) noexcept = default;

namespace {
// One "table.key=value" setting into the document's table.
void apply_setting(toml::table& root, const std::string& setting) {
  const std::size_t eq = setting.find('=');
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  const std::string path = eq == std::string::npos ? "" : trim(setting.substr(0, eq));
  const std::string value = eq == std::string::npos ? "" : trim(setting.substr(eq + 1));
  if (path.empty() || value.empty() || path.find_first_of(" \t\"'[]") != std::string::npos)
    throw SceneError(std::string(settings_source) + " " + setting, "a setting is table.key=value",
                     "write it as, for example, --set sample.cohesion_number=45");
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + value, std::string_view(settings_source));
  } catch (const toml::parse_error& e) {
    throw SceneError(std::string(settings_source) + " " + path, "the value '" + value + "' is not a TOML value (" +
                     std::string(e.description()) + ")",
                     "give a number, true or false, a quoted string (\"float\") or a list ([1, 2])");
  }
  toml::table* table = &root;
  std::size_t begin = 0;
  for (std::size_t dot = path.find('.'); dot != std::string::npos; begin = dot + 1, dot = path.find('.', begin)) {
    const std::string name = path.substr(begin, dot - begin);
    toml::node* node = table->get(name);
    if (!node) node = &table->insert_or_assign(name, toml::table{}).first->second;
    table = node->as_table();
    if (!table)
      throw SceneError(std::string(settings_source) + " " + path, "'" + name + "' is a value, not a table",
                       "name a key inside a table, such as sample.cohesion_number");
  }
  table->insert_or_assign(path.substr(begin), std::move(*parsed.get("value")));
}
}  // namespace

namespace {

// The deepest nesting a scene may have: tables, dotted keys, arrays and inline tables together. Scene files
// need three levels; the TOML parser recurses once per level, so a text nested 50 000 deep would overflow
// its stack. Checked on the text before it is parsed: brackets and dots outside strings and comments.
constexpr int max_nesting = 64;

void check_nesting(const std::string& text, const std::string& source_name) {
  int depth = 0, dots = 0, line = 1;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (c == '\n') {
      ++line, dots = 0;
    } else if (c == '#') {  // a comment, to the end of the line
      while (k + 1 < text.size() && text[k + 1] != '\n') ++k;
    } else if (c == '"' || c == '\'') {  // a string: one line, or multi-line between triple quotes
      const bool triple = text.compare(k, 3, std::string(3, c)) == 0;
      const std::string close = triple ? std::string(3, c) : std::string(1, c);
      std::size_t end = k + close.size();
      while (end < text.size() && text.compare(end, close.size(), close) != 0 && (triple || text[end] != '\n'))
        end += (c == '"' && text[end] == '\\') ? 2 : 1;
      for (std::size_t j = k; j < end && j < text.size(); ++j) line += text[j] == '\n';
      const bool closed = end < text.size() && text.compare(end, close.size(), close) == 0;
      k = closed ? end + close.size() - 1 : end - 1;  // an unclosed string: the parser will say where
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      depth = depth > 0 ? depth - 1 : 0;
    } else if (c == '.' && !(k > 0 && std::isdigit(static_cast<unsigned char>(text[k - 1])))) {
      ++dots;
    }
    if (depth + dots > max_nesting)
      throw SceneError(source_name + ":" + std::to_string(line),
                       "nested more than " + std::to_string(max_nesting) + " levels deep (tables, dotted keys, arrays)",
                       "a scene needs three levels: check that line");
  }
}

}  // namespace

Document Document::from_text(const std::string& text, const std::string& source_name, const Settings& settings) {
  Document d;
  d.source_ = source_name;
  check_nesting(text, source_name);
  try {
    d.table_ = std::make_unique<toml::table>(toml::parse(text, source_name));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw SceneError(source_name + ":" + std::to_string(b.line) + ":" + std::to_string(b.column),
                     "not valid TOML: " + std::string(e.description()), "fix the syntax at that line");
  }
  for (const std::string& s : settings) apply_setting(*d.table_, s);
  return d;
}

std::string read_text_file(const std::string& path, const std::string& what, const std::string& fix) {
  // A scene or a site is a few kB: a device (/dev/zero) or a huge file would be read until memory ran out.
  constexpr std::uintmax_t largest = 64u << 20;
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw SceneError(path, "the " + what + " is not a regular file", "give the path of a text file");
  if (const std::uintmax_t size = std::filesystem::file_size(path, ec); !ec && size > largest)
    throw SceneError(path, "the " + what + " is " + std::to_string(size >> 20) + " MB, over the 64 MB a text input may have",
                     "give the " + what + " file itself");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) throw SceneError(path, "cannot read the " + what, fix);
  return text.str();
}

TableReader& DocumentReader::table(const std::string& name) {
  for (auto& [n, t] : tables_)
    if (n == name) return t;
  tables_.emplace_back(name, root_.table(name));
  return tables_.back().second;
}

void DocumentReader::finish() {
  for (auto& entry : tables_) attempt([&] { entry.second.finish(); });
  attempt([&] { root_.finish(); });
  const std::vector<SceneError>& problems = problems_;
  if (problems.empty()) return;
  const SceneError& first = problems.front();
  std::string problem = first.problem();
  if (problems.size() > 1) {
    problem += "\n  and " + std::to_string(problems.size() - 1) + " more:";
    for (std::size_t k = 1; k < problems.size(); ++k) problem += "\n  - " + std::string(problems[k].what());
  }
  throw SceneError(first.where(), problem, first.fix());
}

TableReader Document::root() {
  auto keys = std::make_shared<KeyRegistry>();
  keys->reference = key_reference_;
  return TableReader(table_.get(), "", source_, std::move(keys));
}

}  // namespace suffosion::scene
