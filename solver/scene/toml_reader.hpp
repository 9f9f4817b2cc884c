#pragma once
// Reading scene values from TOML with the checks every scene key gets: type, range, unknown keys.
// Errors carry the key path ("fluid.viscosity") and, for unknown keys, the nearest known key.
#include <array>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "solver/core/error.hpp"
#include "solver/scene/settings.hpp"

namespace suffosion::scene {

// The keys every table of one document was read for, shared by its TableReaders, so that a key put in
// the wrong table is pointed to the table it belongs to (toml_reader.cpp).
struct KeyRegistry;

// A view of one table of a scene file that remembers which keys were read, so that finish() can refuse
// the keys nobody asked for (a typo must not be silently ignored).
class TableReader {
 public:
  // `keys`: the document's registry (Document::root passes it on to the tables); null for a lone table.
  TableReader(const toml::table* table, std::string path, std::string source,
              std::shared_ptr<KeyRegistry> keys = nullptr);

  bool has(const std::string& key) const;
  bool is_table(const std::string& key) const;  // present and a table (an inline one too)
  // "file:line: table.key" where the key is written (without the line when it is absent), for messages.
  std::string place(const std::string& key) const;
  double number(const std::string& key, double fallback, double min, double max);
  double number(const std::string& key, double min, double max);  // required
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t min, std::int64_t max);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);
  // A text that names a folder (a run's name): letters, digits, '_', '-' and '.' (not first), at most 100.
  std::string folder_name(const std::string& key, const std::string& fallback);
  std::array<double, 2> pair(const std::string& key, std::array<double, 2> fallback);
  std::vector<std::array<double, 2>> pairs(const std::string& key);
  // A list of numbers, each in [min, max]; `fallback` when the key is absent.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback, double min, double max);
  // A list of texts; `fallback` when the key is absent.
  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& fallback);
  TableReader table(const std::string& key);  // a missing table reads as empty
  std::vector<TableReader> array_of_tables(const std::string& key);

  // Refuses the first key of this table that was never read (SceneError: the key, and the nearest key
  // of its table or the table where a key of that name was read). The tables of a document defer it to
  // the root's finish(), which readers call last, so that the hint knows every table's keys.
  void finish() const;
  const std::string& path() const { return path_; }

 private:
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const toml::node* get(const std::string& key);

  const toml::table* table_;
  std::string path_, source_;
  std::set<std::string> read_;
  std::shared_ptr<KeyRegistry> keys_;
};

// A whole scene document, parsed from text (a file's contents or embedded defaults), settings applied.
class Document {
 public:
  static Document from_text(const std::string& text, const std::string& source_name, const Settings& settings = {});
  // The page that lists the document's keys, named in the fix for an unknown key (default: the scenes').
  void set_key_reference(std::string page) { key_reference_ = std::move(page); }
  ~Document();
  Document(Document&&) noexcept;
  TableReader root();
  const std::string& source() const { return source_; }

 private:
  Document();
  std::unique_ptr<toml::table> table_;
  std::string source_;
  std::string key_reference_ = "docs/user/scenes.md";
};

// The whole text of an input file; SceneError naming the file, `what` it is and `fix` when it cannot be read.
std::string read_text_file(const std::string& path, const std::string& what,
                           const std::string& fix = "check the path and that it is readable");

// A reader of a whole document that collects every problem before it stops (scene::KeyReader, the site
// reader): its tables by name, each read once, and attempt() around each read.
class DocumentReader {
 public:
  explicit DocumentReader(TableReader root) : root_(std::move(root)) {}
  TableReader& root() { return root_; }
  TableReader& table(const std::string& name);
  // Runs `read`; a SceneError it throws is kept and the reading goes on.
  template <class F>
  void attempt(F&& read) {
    try {
      read();
    } catch (const SceneError& e) {
      problems_.push_back(e);
    }
  }
  // The unknown keys of every table, then: nothing when all is well; else one SceneError, the first
  // problem's place, problem and fix, followed by every other problem, one per line.
  void finish();

 private:
  TableReader root_;
  std::vector<std::pair<std::string, TableReader>> tables_;
  std::vector<SceneError> problems_;
};

// Levenshtein distance, for "did you mean" hints.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace suffosion::scene
