#include "data/store/results_store.hpp"

// fast-cpp-csv-parser copies file names with strncpy, which GCC 12 reports (in its inlined code, here) as a
// possible truncation; the library bounds it by design.
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#include <sqlite3.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <toml++/toml.h>

#include "solver/analysis/groups.hpp"
#include "solver/core/csv_number.hpp"
#include "solver/core/error.hpp"
#include "solver/scene/sinkhole_scene.hpp"

namespace suffosion::data {

namespace {

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr) != SQLITE_OK)
      throw IoError(path, std::string("results store: ") + sqlite3_errmsg(db), "check the file is a suffosion store");
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement& text(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.c_str(), int(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& integer(int i, std::int64_t v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Statement& blob(int i, const std::string& v) {
    sqlite3_bind_blob(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  std::string column_blob(int i) const {
    const void* b = sqlite3_column_blob(s_, i);
    return b ? std::string(static_cast<const char*>(b), std::size_t(sqlite3_column_bytes(s_, i))) : std::string();
  }
  Statement& real(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  // SQLITE_ROW or SQLITE_DONE; any other outcome throws: a read error is never taken for the end of the rows.
  int step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW || rc == SQLITE_DONE) return rc;
    throw IoError(path_, std::string("results store: ") + sqlite3_errmsg(db_) + " (SQLite code " + std::to_string(rc) + ")",
                  step_fix(rc));
  }
  void reset() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  std::string column_text(int i) const {
    const unsigned char* t = sqlite3_column_text(s_, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::int64_t column_int(int i) const { return sqlite3_column_int64(s_, i); }
  double column_real(int i) const { return sqlite3_column_double(s_, i); }
  bool column_is_null(int i) const { return sqlite3_column_type(s_, i) == SQLITE_NULL; }

 private:
  static std::string step_fix(int rc) {
    switch (rc & 0xff) {
      case SQLITE_FULL: return "free disk space";
      case SQLITE_BUSY: case SQLITE_LOCKED: return "another program holds the store: wait for it, or give another --store";
      case SQLITE_READONLY: return "the store is read-only: make it writable, or give another --store";
      case SQLITE_CORRUPT: case SQLITE_NOTADB:
        return "the store is damaged (sqlite3 FILE 'PRAGMA integrity_check' says where): restore it from a copy";
      default: return "check the file is a suffosion store on a local disk";
    }
  }
  sqlite3* db_;
  std::string path_;
  sqlite3_stmt* s_ = nullptr;
};

}  // namespace

std::string ResultsStore::hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)h);
  return buf;
}

ResultsStore::ResultsStore(const std::string& path) : path_(path) {
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw IoError(path, "cannot open the results store: " + why, "check the folder exists and is writable (--store)");
  }
  sqlite3_busy_timeout(db_, 5000);
  try {
    create_schema();
  } catch (...) {  // a constructor that throws runs no destructor: the handle is closed here
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

ResultsStore::ResultsStore(const std::string& path, ReadOnly) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw IoError(path, "cannot open the results store: " + why, "check the path (--store)");
  }
  sqlite3_busy_timeout(db_, 5000);
  try {
    int version = -1;
    bool has_runs = false;
    {
      Statement v(db_, "PRAGMA user_version", path_);
      if (v.step() == SQLITE_ROW) version = int(v.column_int(0));
      Statement t(db_, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'runs'", path_);
      has_runs = t.step() == SQLITE_ROW && t.column_int(0) == 1;
    }
    if (!has_runs)
      throw IoError(path_, "not a suffosion results store (it has no runs table)", "give the store of the runs (--store)");
    if (version != schema_version)
      throw IoError(path_,
                    "the results store has schema version " + std::to_string(version) + ", this program reads " +
                        std::to_string(schema_version),
                    version < schema_version ? "open it once with a command that writes (suffosion analyse ID), "
                                               "which migrates it, or with the suffosion that wrote it"
                                             : "read it with the suffosion that wrote it");
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

namespace {
// The runs table's columns, without the closing parenthesis. AUTOINCREMENT: an id is never given twice, so that a run whose row was deleted
// by hand (its results, series and analysis left behind) never lends them to a new run.
constexpr const char* runs_columns = R"sql(
        id INTEGER PRIMARY KEY AUTOINCREMENT,
        name TEXT NOT NULL, kind TEXT NOT NULL,
        scene TEXT NOT NULL, scene_hash TEXT NOT NULL, code_version TEXT NOT NULL, seed INTEGER,
        started TEXT NOT NULL, ended TEXT,
        status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'failed', 'interrupted')),
        reason TEXT, wall_s REAL, out_dir TEXT,
        imported_from TEXT, imported_point TEXT)sql";
}  // namespace

void ResultsStore::create_schema() {
  exec("PRAGMA journal_mode=WAL;");
  // Off while the schema is made or migrated: rebuilding the runs table (version 2 to 3) drops the table the
  // others refer to (SQLite's procedure for a table change, https://sqlite.org/lang_altertable.html).
  exec("PRAGMA foreign_keys=OFF;");
  // Read, migrated and stamped in one write transaction, so that two runs opening the same old store at
  // once migrate it once (the second waits, then finds it current).
  transaction([&] {
    int version = 0;
    {
      Statement v(db_, "PRAGMA user_version", path_);
      if (v.step() == SQLITE_ROW) version = int(v.column_int(0));
    }
    if (version > schema_version)
      throw IoError(path_,
                    "the results store has schema version " + std::to_string(version) + ", newer than this program's (" +
                        std::to_string(schema_version) + ")",
                    "open it with the suffosion that wrote it, or give another --store");
    if (version == schema_version) return;
    // Version 0: a new file, or a store made before the version was kept (its tables as below but the
    // last three, and perhaps without analyses.decided_by).
    exec(std::string("CREATE TABLE IF NOT EXISTS runs (") + runs_columns + ");");
    exec(R"sql(
      CREATE TABLE IF NOT EXISTS results (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL,
        PRIMARY KEY (run_id, key));
      CREATE TABLE IF NOT EXISTS timeseries (
        run_id INTEGER NOT NULL REFERENCES runs(id), time_s REAL NOT NULL, quantity TEXT NOT NULL, value REAL);
      CREATE INDEX IF NOT EXISTS timeseries_run ON timeseries (run_id, quantity, time_s);
      CREATE TABLE IF NOT EXISTS analyses (
        run_id INTEGER PRIMARY KEY REFERENCES runs(id), regime TEXT NOT NULL, confidence REAL,
        evidence TEXT, analysed TEXT NOT NULL, decided_by TEXT);
      CREATE TABLE IF NOT EXISTS run_params (
        run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value REAL NOT NULL, unit TEXT,
        PRIMARY KEY (run_id, key));
      CREATE TABLE IF NOT EXISTS sweeps (
        id INTEGER PRIMARY KEY, kind TEXT NOT NULL CHECK (kind IN ('ensemble', 'map', 'atlas')), name TEXT NOT NULL,
        vary TEXT NOT NULL, out_dir TEXT NOT NULL, created TEXT NOT NULL, UNIQUE (kind, out_dir));
      CREATE TABLE IF NOT EXISTS sweep_runs (
        sweep_id INTEGER NOT NULL REFERENCES sweeps(id), run_id INTEGER NOT NULL REFERENCES runs(id),
        point TEXT NOT NULL, PRIMARY KEY (sweep_id, run_id));
      CREATE TABLE IF NOT EXISTS run_files (
        run_id INTEGER NOT NULL REFERENCES runs(id), name TEXT NOT NULL, size INTEGER NOT NULL,
        hash TEXT NOT NULL, content BLOB NOT NULL, PRIMARY KEY (run_id, name));
    )sql");
    bool has_decided_by = false;
    {  // finalized before the ALTER TABLE
      Statement columns(db_, "PRAGMA table_info(analyses)", path_);
      while (columns.step() == SQLITE_ROW) has_decided_by = has_decided_by || columns.column_text(1) == "decided_by";
    }
    if (!has_decided_by) exec("ALTER TABLE analyses ADD COLUMN decided_by TEXT;");
    // The parameters of the runs stored before run_params, from their stored scenes.
    std::vector<std::pair<std::int64_t, std::string>> scenes;
    {
      Statement old(db_, "SELECT id, scene FROM runs WHERE id NOT IN (SELECT run_id FROM run_params)", path_);
      while (old.step() == SQLITE_ROW) scenes.emplace_back(old.column_int(0), old.column_text(1));
    }
    // Version 1 kept no units: the column, and the units of the sinkhole runs' keys (those of the lab
    // tests' keys are the calibration's, which this layer does not know: NULL, as for any unknown key).
    bool has_unit = false;
    {
      Statement columns(db_, "PRAGMA table_info(run_params)", path_);
      while (columns.step() == SQLITE_ROW) has_unit = has_unit || columns.column_text(1) == "unit";
    }
    if (!has_unit) exec("ALTER TABLE run_params ADD COLUMN unit TEXT;");
    for (const auto& [id, scene] : scenes) put_parameters(id, scene, {});
    Statement fill(db_,
                   "UPDATE run_params SET unit = ? WHERE unit IS NULL AND (key = ? OR key LIKE ? || '[%') AND "
                   "run_id IN (SELECT id FROM runs WHERE kind = 'sinkhole')",
                   path_);
    for (const auto& [key, unit] : scene::sinkhole_key_units()) {
      fill.text(1, unit).text(2, key).text(3, key);
      fill.step();
      fill.reset();
    }
    // Versions 0-2 gave ids again: the runs table rebuilt with AUTOINCREMENT, its next id above every id
    // any table holds (the rows a deleted run left behind included).
    bool autoincrement = false;
    {
      Statement sql(db_, "SELECT sql FROM sqlite_master WHERE type = 'table' AND name = 'runs'", path_);
      autoincrement = sql.step() == SQLITE_ROW && sql.column_text(0).find("AUTOINCREMENT") != std::string::npos;
    }
    if (!autoincrement) {
      exec(std::string("CREATE TABLE runs_autoincrement (") + runs_columns + ");");
      exec("INSERT INTO runs_autoincrement (id, name, kind, scene, scene_hash, code_version, seed, started, ended, "
           "status, reason, wall_s, out_dir) SELECT id, name, kind, scene, scene_hash, code_version, seed, started, "
           "ended, status, reason, wall_s, out_dir FROM runs;");
      exec("DROP TABLE runs; ALTER TABLE runs_autoincrement RENAME TO runs;");
      exec("DELETE FROM sqlite_sequence WHERE name = 'runs';");
      exec("INSERT INTO sqlite_sequence (name, seq) SELECT 'runs', COALESCE(MAX(id), 0) FROM (SELECT MAX(id) AS id FROM "
           "runs UNION ALL SELECT MAX(run_id) FROM results UNION ALL SELECT MAX(run_id) FROM timeseries UNION ALL "
           "SELECT MAX(run_id) FROM analyses UNION ALL SELECT MAX(run_id) FROM run_params UNION ALL SELECT "
           "MAX(run_id) FROM sweep_runs);");
    }
    // Versions 3 and 4 knew two kinds of sweep: the table rebuilt with the atlas's rounds among them.
    bool atlas_sweeps = false;
    {
      Statement sql(db_, "SELECT sql FROM sqlite_master WHERE type = 'table' AND name = 'sweeps'", path_);
      atlas_sweeps = sql.step() == SQLITE_ROW && sql.column_text(0).find("'atlas'") != std::string::npos;
    }
    if (!atlas_sweeps)
      exec(R"sql(
        CREATE TABLE sweeps_with_atlas (
          id INTEGER PRIMARY KEY, kind TEXT NOT NULL CHECK (kind IN ('ensemble', 'map', 'atlas')), name TEXT NOT NULL,
          vary TEXT NOT NULL, out_dir TEXT NOT NULL, created TEXT NOT NULL, UNIQUE (kind, out_dir));
        INSERT INTO sweeps_with_atlas SELECT id, kind, name, vary, out_dir, created FROM sweeps;
        DROP TABLE sweeps;
        ALTER TABLE sweeps_with_atlas RENAME TO sweeps;
      )sql");
    // Versions 0-5 had no imported runs: their two columns (NULL for a run of the store itself).
    bool has_imported = false;
    {
      Statement columns(db_, "PRAGMA table_info(runs)", path_);
      while (columns.step() == SQLITE_ROW) has_imported = has_imported || columns.column_text(1) == "imported_from";
    }
    if (!has_imported) exec("ALTER TABLE runs ADD COLUMN imported_from TEXT; ALTER TABLE runs ADD COLUMN imported_point TEXT;");
    exec("PRAGMA user_version = " + std::to_string(schema_version) + ";");
  });
  exec("PRAGMA foreign_keys=ON;");
}

std::map<std::string, double> numeric_parameters(const std::string& resolved_scene) {
  std::map<std::string, double> out;
  toml::table root;
  try {
    root = toml::parse(resolved_scene);
  } catch (const toml::parse_error&) {
    return out;  // not a scene file (a test's placeholder text): no parameters
  }
  auto visit = [&](auto&& self, const toml::node& node, const std::string& key) -> void {
    if (const auto* t = node.as_table()) {
      for (const auto& [k, v] : *t) self(self, v, key.empty() ? std::string(k.str()) : key + "." + std::string(k.str()));
    } else if (const auto* a = node.as_array()) {
      for (std::size_t i = 0; i < a->size(); ++i) self(self, *a->get(i), key + "[" + std::to_string(i) + "]");
    } else if (const auto* i = node.as_integer()) {
      out[key] = double(i->get());
    } else if (const auto* f = node.as_floating_point()) {
      out[key] = f->get();
    } else if (const auto* b = node.as_boolean()) {
      out[key] = b->get() ? 1.0 : 0.0;
    }
  };
  visit(visit, root, "");
  return out;
}

std::map<std::string, std::string> text_parameters(const std::string& resolved_scene) {
  std::map<std::string, std::string> out;
  toml::table root;
  try {
    root = toml::parse(resolved_scene);
  } catch (const toml::parse_error&) {
    return out;
  }
  for (const auto& [table, node] : root) {
    const auto* t = node.as_table();
    if (!t || table.str() == "scene") continue;
    for (const auto& [key, value] : *t)
      if (const auto* text = value.as_string()) out[std::string(table.str()) + "." + std::string(key.str())] = text->get();
  }
  return out;
}

void ResultsStore::put_parameters(std::int64_t id, const std::string& resolved_scene, const ParameterUnits& units) {
  Statement p(db_, "INSERT OR REPLACE INTO run_params (run_id, key, value, unit) VALUES (?, ?, ?, ?)", path_);
  for (const auto& [k, v] : numeric_parameters(resolved_scene)) {
    if (!std::isfinite(v)) continue;  // SQLite stores no NaN; a scene's non-finite value is refused anyway
    p.integer(1, id).text(2, k).real(3, v);
    const auto unit = units.find(k.substr(0, k.find('[')));
    if (unit != units.end()) p.text(4, unit->second);
    if (p.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
    p.reset();
  }
}

ResultsStore::~ResultsStore() { sqlite3_close(db_); }

void ResultsStore::exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "unknown error";
    sqlite3_free(err);
    throw IoError(path_, "results store: " + why, "check the disk has room and the file is a suffosion store");
  }
}

std::int64_t ResultsStore::begin_run(const std::string& name, const std::string& kind, const std::string& scene,
                                     std::int64_t seed, const std::string& version, const std::string& out_dir,
                                     const ParameterUnits& units) {
  std::int64_t id = 0;
  transaction([&] {
    Statement s(db_,
                "INSERT INTO runs (name, kind, scene, scene_hash, code_version, seed, started, status, out_dir) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, 'running', ?)",
                path_);
    s.text(1, name).text(2, kind).text(3, scene).text(4, hash(scene)).text(5, version).integer(6, seed);
    s.text(7, now_utc()).text(8, out_dir);
    if (s.step() != SQLITE_DONE)
      throw IoError(path_, std::string("cannot record the run: ") + sqlite3_errmsg(db_), "free disk space");
    id = sqlite3_last_insert_rowid(db_);
    put_parameters(id, scene, units);
  });
  return id;
}

void ResultsStore::reopen_run(std::int64_t id) {
  Statement s(db_, "UPDATE runs SET status = 'running', ended = NULL WHERE id = ?", path_);
  s.integer(1, id);
  if (s.step() != SQLITE_DONE) throw IoError(path_, std::string("cannot reopen the run: ") + sqlite3_errmsg(db_), "free disk space");
}

std::size_t ResultsStore::retire_killed_runs(const std::string& out_dir, std::int64_t begun) {
  Statement s(db_,
              "UPDATE runs SET status = 'interrupted', ended = ?, reason = 'killed while running (no process held its "
              "folder); begun again as run ' || ? WHERE out_dir = ? AND status = 'running' AND id <> ?",
              path_);
  s.text(1, now_utc()).integer(2, begun).text(3, out_dir).integer(4, begun);
  if (s.step() != SQLITE_DONE)
    throw IoError(path_, std::string("cannot mark the killed runs: ") + sqlite3_errmsg(db_), "free disk space");
  return std::size_t(sqlite3_changes(db_));
}

template <class Fn>
void ResultsStore::transaction(Fn&& body) {
  exec("BEGIN IMMEDIATE;");
  try {
    body();
    exec("COMMIT;");
  } catch (...) {
    exec("ROLLBACK;");
    throw;
  }
}

void ResultsStore::put_results(std::int64_t id, const std::map<std::string, double>& results) {
  Statement r(db_, "INSERT OR REPLACE INTO results (run_id, key, value) VALUES (?, ?, ?)", path_);
  for (const auto& [k, v] : results) {
    r.integer(1, id).text(2, k).real(3, v);
    if (r.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
    r.reset();
  }
}

void ResultsStore::end_run(std::int64_t id, const std::string& status, const std::string& reason, double wall_s,
                           const std::map<std::string, double>& results) {
  transaction([&] {
    Statement s(db_, "UPDATE runs SET status = ?, reason = ?, wall_s = ?, ended = ? WHERE id = ?", path_);
    s.text(1, status).text(2, reason).real(3, wall_s).text(4, now_utc()).integer(5, id);
    if (s.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
    put_results(id, results);
  });
}

void ResultsStore::add_series(std::int64_t id, const std::vector<std::string>& quantities,
                              const std::vector<std::vector<double>>& rows) {
  transaction([&] {
    Statement clear(db_, "DELETE FROM timeseries WHERE run_id = ?", path_);
    clear.integer(1, id);
    if (clear.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
    Statement s(db_, "INSERT INTO timeseries (run_id, time_s, quantity, value) VALUES (?, ?, ?, ?)", path_);
    for (const auto& row : rows)
      for (std::size_t q = 1; q < row.size() && q < quantities.size(); ++q) {
        s.integer(1, id).real(2, row[0]).text(3, quantities[q]).real(4, row[q]);
        if (s.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
        s.reset();
      }
  });
}

void ResultsStore::append_series_row(std::int64_t id, const std::vector<std::string>& quantities,
                                     const std::vector<double>& row) {
  transaction([&] {
    Statement s(db_, "INSERT INTO timeseries (run_id, time_s, quantity, value) VALUES (?, ?, ?, ?)", path_);
    for (std::size_t q = 1; q < row.size() && q < quantities.size(); ++q) {
      s.integer(1, id).real(2, row[0]).text(3, quantities[q]).real(4, row[q]);
      if (s.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
      s.reset();
    }
  });
}

ResultsStore::Series ResultsStore::series(std::int64_t id) const {
  Statement s(db_, "SELECT time_s, quantity, value FROM timeseries WHERE run_id = ? ORDER BY time_s, rowid", path_);
  s.integer(1, id);
  Series out;
  std::vector<std::tuple<std::size_t, std::string, double>> cells;
  while (s.step() == SQLITE_ROW) {
    const double t = s.column_real(0);
    if (out.times.empty() || out.times.back() != t) out.times.push_back(t);
    cells.emplace_back(out.times.size() - 1, s.column_text(1), s.column_is_null(2) ? NAN : s.column_real(2));
  }
  for (const auto& [row, quantity, value] : cells) {
    std::vector<double>& v = out.values[quantity];
    v.resize(out.times.size(), NAN);
    v[row] = value;
  }
  return out;
}

void ResultsStore::set_analysis(std::int64_t id, const std::string& regime, double confidence,
                                const std::string& evidence, const std::string& decided_by,
                                const std::map<std::string, double>& numbers) {
  transaction([&] {
    Statement s(db_,
                "INSERT OR REPLACE INTO analyses (run_id, regime, confidence, evidence, analysed, decided_by) "
                "VALUES (?, ?, ?, ?, ?, ?)",
                path_);
    s.integer(1, id).text(2, regime).real(3, confidence).text(4, evidence).text(5, now_utc()).text(6, decided_by);
    if (s.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
    put_results(id, numbers);
  });
}

ResultsStore::ImportCount ResultsStore::import_runs(const std::vector<ImportedRun>& runs) {
  ImportCount count;
  transaction([&] {
    std::map<std::int64_t, std::int64_t> id_here;  // the export's id -> this store's
    const std::vector<RunRow> held = this->runs();
    for (const ImportedRun& in : runs) {
      const RunRow& r = in.row;
      const auto same = std::find_if(held.begin(), held.end(), [&](const RunRow& h) {
        return h.out_dir == r.out_dir && h.scene_hash == r.scene_hash && h.seed == r.seed && h.status == r.status;
      });
      if (same != held.end()) {
        id_here[r.id] = same->id;
        ++count.already_held;
        continue;
      }
      Statement s(db_,
                  "INSERT INTO runs (name, kind, scene, scene_hash, code_version, seed, started, status, wall_s, out_dir, "
                  "imported_from, imported_point) VALUES (?, ?, ?, ?, ?, ?, '', ?, ?, ?, ?, ?)",
                  path_);
      s.text(1, r.name).text(2, r.kind).text(3, in.scene).text(4, r.scene_hash).text(5, r.code_version);
      s.integer(6, r.seed).text(7, r.status).real(8, r.wall_s).text(9, r.out_dir).text(10, r.imported_from);
      s.text(11, r.point);
      if (s.step() != SQLITE_DONE)
        throw IoError(path_, std::string("cannot import run ") + std::to_string(r.id) + ": " + sqlite3_errmsg(db_),
                      "free disk space");
      const std::int64_t id = sqlite3_last_insert_rowid(db_);
      id_here[r.id] = id;
      put_parameters(id, in.scene, r.kind == "sinkhole" ? scene::sinkhole_key_units() : ParameterUnits{});
      std::map<std::string, double> results = in.results;
      if (const auto from = results.find("continues_run"); from != results.end()) {
        const auto it = id_here.find(std::llround(from->second));
        if (it == id_here.end())
          throw SceneError(r.imported_from, "the run continues run " + std::to_string(std::llround(from->second)) +
                                                ", which comes after it or is not in the export",
                           "import the whole export, as `suffosion export` wrote it");
        from->second = double(it->second);
      }
      put_results(id, results);
      if (!in.analysis.regime.empty()) {
        Statement a(db_,
                    "INSERT INTO analyses (run_id, regime, confidence, evidence, analysed, decided_by) VALUES (?, ?, ?, "
                    "?, '', ?)",
                    path_);
        a.integer(1, id).text(2, in.analysis.regime).real(3, in.analysis.confidence);
        a.text(4, "imported from " + r.imported_from).text(5, in.analysis.decided_by);
        if (a.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
      }
      ++count.imported;
    }
  });
  return count;
}

void ResultsStore::note_continuation(std::int64_t id, std::int64_t from) {
  transaction([&] { put_results(id, {{"continues_run", double(from)}}); });
}

std::string ResultsStore::scene(std::int64_t id) const {
  Statement s(db_, "SELECT scene FROM runs WHERE id = ?", path_);
  s.integer(1, id);
  if (s.step() != SQLITE_ROW)
    throw IoError(path_, "no run " + std::to_string(id), "suffosion runs lists the store's runs");
  return s.column_text(0);
}

AnalysisRow ResultsStore::analysis(std::int64_t id) const {
  Statement s(db_, "SELECT regime, COALESCE(confidence, 0), COALESCE(decided_by, '') FROM analyses WHERE run_id = ?",
              path_);
  s.integer(1, id);
  AnalysisRow a;
  if (s.step() == SQLITE_ROW) a = {s.column_text(0), s.column_real(1), s.column_text(2)};
  return a;
}

std::vector<RunRow> ResultsStore::runs() const {
  Statement s(db_,
              "SELECT id, name, kind, status, started, COALESCE(ended, ''), COALESCE(reason, ''), "
              "COALESCE(out_dir, ''), scene_hash, code_version, COALESCE(seed, 0), COALESCE(wall_s, 0), "
              "COALESCE((SELECT point FROM sweep_runs WHERE run_id = runs.id ORDER BY sweep_id DESC LIMIT 1), "
              "imported_point, ''), COALESCE(imported_from, '') FROM runs ORDER BY id",
              path_);
  std::vector<RunRow> out;
  while (s.step() == SQLITE_ROW) {
    RunRow r;
    r.id = s.column_int(0);
    r.name = s.column_text(1), r.kind = s.column_text(2), r.status = s.column_text(3);
    r.started = s.column_text(4), r.ended = s.column_text(5), r.reason = s.column_text(6);
    r.out_dir = s.column_text(7), r.scene_hash = s.column_text(8), r.code_version = s.column_text(9);
    r.seed = s.column_int(10);
    r.wall_s = s.column_real(11);
    r.point = s.column_text(12);
    r.imported_from = s.column_text(13);
    out.push_back(r);
  }
  return out;
}

std::map<std::string, double> ResultsStore::parameters(std::int64_t id) const {
  return key_values("SELECT key, value FROM run_params WHERE run_id = ?", id);
}

std::map<std::string, std::string> ResultsStore::parameter_units(std::int64_t id) const {
  std::map<std::string, std::string> out;
  Statement s(db_, "SELECT key, unit FROM run_params WHERE run_id = ? AND unit IS NOT NULL", path_);
  s.integer(1, id);
  while (s.step() == SQLITE_ROW) out[s.column_text(0)] = s.column_text(1);
  return out;
}

std::int64_t ResultsStore::sweep(const std::string& kind, const std::string& name, const std::string& vary,
                                 const std::string& out_dir) {
  std::int64_t id = 0;
  transaction([&] {
    Statement find(db_, "SELECT id FROM sweeps WHERE kind = ? AND out_dir = ?", path_);
    find.text(1, kind).text(2, out_dir);
    if (find.step() == SQLITE_ROW) {
      id = find.column_int(0);
      return;
    }
    Statement add(db_, "INSERT INTO sweeps (kind, name, vary, out_dir, created) VALUES (?, ?, ?, ?, ?)", path_);
    add.text(1, kind).text(2, name).text(3, vary).text(4, out_dir).text(5, now_utc());
    if (add.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
    id = sqlite3_last_insert_rowid(db_);
  });
  return id;
}

void ResultsStore::add_sweep_run(std::int64_t sweep, std::int64_t run, const std::string& point) {
  transaction([&] {
    Statement s(db_, "INSERT OR REPLACE INTO sweep_runs (sweep_id, run_id, point) VALUES (?, ?, ?)", path_);
    s.integer(1, sweep).integer(2, run).text(3, point);
    if (s.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
  });
}

void ResultsStore::put_files(std::int64_t id, const std::map<std::string, std::string>& files) {
  std::vector<std::pair<std::string, std::string>> packed;  // compressed before the transaction opens
  for (const auto& [name, text] : files) {
    uLongf size = compressBound(uLong(text.size()));
    std::string z(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(text.data()),
                  uLong(text.size()), 6) != Z_OK)
      throw IoError(path_, "cannot compress " + name + " of run " + std::to_string(id) + " (zlib)", "free memory");
    z.resize(size);
    packed.emplace_back(name, std::move(z));
  }
  transaction([&] {
    Statement clear(db_, "DELETE FROM run_files WHERE run_id = ?", path_);
    clear.integer(1, id);
    clear.step();
    Statement s(db_, "INSERT INTO run_files (run_id, name, size, hash, content) VALUES (?, ?, ?, ?, ?)", path_);
    for (const auto& [name, z] : packed) {
      const std::string& text = files.at(name);
      s.integer(1, id).text(2, name).integer(3, std::int64_t(text.size())).text(4, hash(text)).blob(5, z);
      if (s.step() != SQLITE_DONE) throw IoError(path_, sqlite3_errmsg(db_), "free disk space");
      s.reset();
    }
  });
}

std::map<std::string, std::string> ResultsStore::files(std::int64_t id) const {
  Statement s(db_, "SELECT name, size, hash, content FROM run_files WHERE run_id = ? ORDER BY name", path_);
  s.integer(1, id);
  std::map<std::string, std::string> out;
  while (s.step() == SQLITE_ROW) {
    const std::string name = s.column_text(0), hash_wanted = s.column_text(2), z = s.column_blob(3);
    const std::int64_t size = s.column_int(1);
    std::string text(std::size_t(std::max<std::int64_t>(size, 0)), '\0');
    uLongf got = uLongf(text.size());
    const int rc = size < 0 ? Z_DATA_ERROR
                            : uncompress(reinterpret_cast<Bytef*>(text.data()), &got,
                                         reinterpret_cast<const Bytef*>(z.data()), uLong(z.size()));
    if (rc != Z_OK || got != uLongf(size) || hash(text) != hash_wanted)
      throw IoError(path_ + ": run_files", "run " + std::to_string(id) + "'s stored " + name + " is damaged (" +
                        (rc != Z_OK ? "zlib: " + std::string(zError(rc)) : "its size or hash differs") + ")",
                    "restore the store from a copy, or analyse the run again from its folder (suffosion analyse " +
                        std::to_string(id) + ")");
    out[name] = std::move(text);
  }
  return out;
}

std::vector<SweepRow> ResultsStore::sweeps() const {
  Statement s(db_, "SELECT id, kind, name, vary, out_dir FROM sweeps ORDER BY id", path_);
  std::vector<SweepRow> out;
  while (s.step() == SQLITE_ROW)
    out.push_back({s.column_int(0), s.column_text(1), s.column_text(2), s.column_text(3), s.column_text(4)});
  return out;
}

std::vector<std::int64_t> ResultsStore::sweep_runs(std::int64_t sweep) const {
  Statement s(db_, "SELECT run_id FROM sweep_runs WHERE sweep_id = ? ORDER BY run_id", path_);
  s.integer(1, sweep);
  std::vector<std::int64_t> out;
  while (s.step() == SQLITE_ROW) out.push_back(s.column_int(0));
  return out;
}

std::map<std::string, double> ResultsStore::results(std::int64_t id) const {
  return key_values("SELECT key, value FROM results WHERE run_id = ?", id);
}

std::map<std::string, double> ResultsStore::key_values(const char* sql, std::int64_t id) const {
  Statement s(db_, sql, path_);
  s.integer(1, id);
  std::map<std::string, double> out;
  // SQLite keeps a NaN as NULL: read back as NaN ("not measured"), never as 0.
  while (s.step() == SQLITE_ROW) out[s.column_text(0)] = s.column_is_null(1) ? NAN : s.column_real(1);
  return out;
}

namespace {

// A CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_number(double x) {
  if (!std::isfinite(x)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

ExportGroups kappa_of_run(const ResultsStore& store, std::int64_t id) {
  const std::map<std::string, double> r = store.results(id);
  const auto it = r.find("kappa");
  if (it == r.end() || !(it->second > 0.0))
    throw SceneError("--kappa-run " + std::to_string(id), "run " + std::to_string(id) + " of " + store.path() +
                                                              " has no measured kappa",
                     "give a traction test or calibration run (suffosion runs lists them), or --kappa VALUE");
  return {it->second, id};
}

namespace {

// The groups of a sinkhole run from its parameters and results; false when it lacks one of them.
bool run_groups(const std::map<std::string, double>& p, const std::map<std::string, double>& r, double kappa,
                analysis::Groups& g) {
  const auto get = [](const std::map<std::string, double>& m, const char* key, double& v) {
    const auto it = m.find(key);
    if (it == m.end()) return false;
    v = it->second;
    return true;
  };
  analysis::CoverQuantities q;
  double inlet = 0, outlet = 0, radius = 0;
  if (!get(p, "sample.height", q.cover_thickness) || !get(r, "porosity", q.porosity) ||
      !get(p, "sample.solid_density", q.solid_density) || !get(p, "fluid.density", q.fluid_density) ||
      !get(p, "fluid.inlet_pressure", inlet) || !get(p, "fluid.outlet_pressure", outlet) ||
      !get(p, "geometry.orifice", q.conduit_width) || !get(p, "sample.mean_radius", radius) ||
      !get(r, "bond_strength_n_m", q.bond_strength))
    return false;
  q.excess_pressure = inlet - outlet;
  q.grain_diameter = 2.0 * radius;
  q.kappa = kappa;
  // the scenes' gravity (scene::SinkholeScene's bond strength from Coh, dem::DemSystem): 9.81 m/s^2
  try {
    g = analysis::groups(q);
  } catch (const std::invalid_argument&) {
    return false;  // a cohesionless cover (C = 0) has no Pi_c
  }
  return true;
}

}  // namespace

std::string export_runs_csv(const ResultsStore& store, const ExportGroups* groups) {
  const std::vector<RunRow> rows = store.runs();
  std::vector<std::map<std::string, double>> params, results;
  std::vector<std::map<std::string, std::string>> texts;  // the scenes' text values, from the resolved scene
  std::set<std::string> param_keys, text_keys, result_keys;  // ordered, every key any run has
  for (const RunRow& r : rows) {
    params.push_back(store.parameters(r.id));
    texts.push_back(text_parameters(store.scene(r.id)));
    results.push_back(store.results(r.id));
    for (const auto& kv : params.back()) param_keys.insert(kv.first);
    for (const auto& kv : texts.back()) text_keys.insert(kv.first);
    for (const auto& kv : results.back()) result_keys.insert(kv.first);
  }
  std::ostringstream out;
  out << "id,name,kind,status,seed,point,folder,wall_s,code_version,scene_hash,regime,confidence,decided_by";
  for (const std::string& key : param_keys) out << "," << csv_field("scene." + key);
  for (const std::string& key : text_keys) out << "," << csv_field("scene." + key);
  for (const std::string& key : result_keys) out << "," << csv_field("result." + key);
  if (groups)
    out << ",group.kappa,group.kappa_run,group.buoyant_unit_weight_n_m3,group.macro_cohesion_pa,group.pi_p,"
           "group.pi_delta,group.pi_c,group.pi_t,group.coh,group.h_over_d,group.p_h_pa_m,group.p_h_over_c";
  out << "\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const RunRow& r = rows[k];
    const AnalysisRow a = store.analysis(r.id);
    out << r.id << "," << csv_field(r.name) << "," << r.kind << "," << r.status << "," << r.seed << ","
        << csv_field(r.point) << "," << csv_field(r.out_dir) << "," << csv_number(r.wall_s) << ","
        << csv_field(r.code_version) << "," << r.scene_hash << "," << a.regime
        << "," << (a.regime.empty() ? "" : csv_number(a.confidence)) << "," << csv_field(a.decided_by);
    for (const std::string& key : param_keys) {
      const auto it = params[k].find(key);
      out << "," << (it == params[k].end() ? "" : csv_number(it->second));
    }
    for (const std::string& key : text_keys) {
      const auto it = texts[k].find(key);
      out << "," << (it == texts[k].end() ? "" : csv_field(it->second));
    }
    for (const std::string& key : result_keys) {
      const auto it = results[k].find(key);
      out << "," << (it == results[k].end() ? "" : csv_number(it->second));
    }
    analysis::Groups g;
    if (groups && r.kind == "sinkhole" && run_groups(params[k], results[k], groups->kappa, g)) {
      out << "," << csv_number(groups->kappa) << "," << (groups->kappa_run >= 0 ? std::to_string(groups->kappa_run) : "");
      for (double v : {g.buoyant_unit_weight, g.macro_cohesion, g.pressure, g.conduit, g.cohesion, g.trapdoor,
                       g.cohesion_number, g.thickness_in_grains, g.pressure_thickness, g.pressure_thickness_per_bond})
        out << "," << csv_number(v);
    } else if (groups) {
      out << std::string(12, ',');
    }
    out << "\n";
  }
  return out.str();
}

namespace {

// The records of a CSV text (RFC 4180 as csv_field writes it: a field with a comma, a quote or a line break
// is quoted, a quote in it doubled), each with the line it starts on. fast-cpp-csv-parser reads a fixed
// number of columns, known when compiled; an export's columns are the store's keys.
struct CsvRecord {
  std::size_t line = 0;
  std::vector<std::string> fields;
};
std::vector<CsvRecord> csv_records(const std::string& text, const std::string& source) {
  std::vector<CsvRecord> out;
  std::size_t line = 1, i = 0;
  while (i < text.size()) {
    CsvRecord rec{line, {""}};
    bool quoted = false, at_field_start = true;
    for (; i < text.size(); ++i) {
      const char c = text[i];
      if (quoted) {
        if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') rec.fields.back() += '"', ++i;
        else if (c == '"') quoted = false;
        else rec.fields.back() += c, line += c == '\n';
      } else if (c == '"' && at_field_start) {
        quoted = true;
      } else if (c == ',') {
        rec.fields.emplace_back();
        at_field_start = true;
        continue;
      } else if (c == '\n' || c == '\r') {
        if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
        ++i, ++line;
        break;
      } else {
        rec.fields.back() += c;
      }
      at_field_start = false;
    }
    if (quoted)
      throw SceneError(source + ":" + std::to_string(rec.line), "a quoted field is not closed",
                       "give the CSV `suffosion export` wrote, whole");
    if (!(rec.fields.size() == 1 && rec.fields[0].empty())) out.push_back(std::move(rec));  // a blank line
  }
  return out;
}

}  // namespace

ResultsStore::ImportCount import_export_csv(ResultsStore& store, const std::string& csv_text, const std::string& source) {
  const std::string fix = "give the CSV `suffosion export` wrote, unchanged";
  const std::vector<CsvRecord> records = csv_records(csv_text, source);
  if (records.empty()) throw SceneError(source, "the file is empty", fix);
  const std::vector<std::string>& header = records[0].fields;
  const std::vector<std::string> run_columns = {"id", "name", "kind", "status", "seed", "point", "folder", "wall_s",
                                                "code_version", "scene_hash", "regime", "confidence", "decided_by"};
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& name = header[c];
    const bool known = std::find(run_columns.begin(), run_columns.end(), name) != run_columns.end() ||
                       name.rfind("scene.", 0) == 0 || name.rfind("result.", 0) == 0 || name.rfind("group.", 0) == 0;
    if (!known)
      throw SceneError(source + ":1", "column " + std::to_string(c + 1) + " \"" + name + "\" is not one an export has",
                       fix + " (columns: the run's, then scene.*, result.*, group.*)");
    if (!column.emplace(name, c).second)
      throw SceneError(source + ":1", "column \"" + name + "\" appears twice", fix);
  }
  for (const std::string& name : run_columns)
    if (!column.count(name)) throw SceneError(source + ":1", "the column " + name + " is missing", fix);
  const auto number = [&](const std::string& cell, const std::string& at, const std::string& name) {
    const double v = suffosion::csv_number(cell, at + ": " + name, fix);
    if (!std::isfinite(v)) throw SceneError(at + ": " + name, "\"" + cell + "\" is not a number", fix);
    return v;
  };
  std::vector<ResultsStore::ImportedRun> runs;
  for (std::size_t k = 1; k < records.size(); ++k) {
    const CsvRecord& rec = records[k];
    const std::string at = source + ":" + std::to_string(rec.line);
    if (rec.fields.size() != header.size())
      throw SceneError(at, "the row has " + std::to_string(rec.fields.size()) + " fields, the header " +
                               std::to_string(header.size()),
                       fix);
    const auto cell = [&](const std::string& name) -> const std::string& { return rec.fields[column.at(name)]; };
    ResultsStore::ImportedRun in;
    RunRow& r = in.row;
    r.id = std::llround(number(cell("id"), at, "id"));
    r.name = cell("name"), r.kind = cell("kind"), r.status = cell("status"), r.point = cell("point");
    r.out_dir = cell("folder"), r.code_version = cell("code_version"), r.scene_hash = cell("scene_hash");
    r.seed = std::llround(number(cell("seed"), at, "seed"));
    r.wall_s = cell("wall_s").empty() ? 0.0 : number(cell("wall_s"), at, "wall_s");
    if (r.status != "running" && r.status != "finished" && r.status != "failed" && r.status != "interrupted")
      throw SceneError(at + ": status", "\"" + r.status + "\" is not a run's status", fix);
    r.imported_from = source + ", run " + std::to_string(r.id);
    if (r.name.empty() || r.kind.empty() || r.scene_hash.empty())
      throw SceneError(at, "the run has no name, kind or scene hash", fix);
    in.analysis.regime = cell("regime");
    in.analysis.decided_by = cell("decided_by");
    if (!in.analysis.regime.empty()) in.analysis.confidence = number(cell("confidence"), at, "confidence");
    // The scene's values as TOML ([table] key = value): a cell that reads as a number is one (a scene's
    // text values are choices such as "double"), the others text.
    toml::table scene;
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string& name = header[c];
      const std::string& v = rec.fields[c];
      if (v.empty()) continue;
      if (name.rfind("result.", 0) == 0) {
        in.results[name.substr(7)] = number(v, at, name);
      } else if (name.rfind("scene.", 0) == 0) {
        const std::string key = name.substr(6);
        const std::size_t dot = key.find('.');
        if (dot == std::string::npos || key.find_first_of("[]") != std::string::npos)
          throw SceneError(at + ": " + name, "not a scene key of the form table.key", fix);
        if (!scene.contains(key.substr(0, dot))) scene.insert(key.substr(0, dot), toml::table{});
        toml::table& table = *scene[key.substr(0, dot)].as_table();
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (end == v.c_str() + v.size() && std::isfinite(x)) table.insert_or_assign(key.substr(dot + 1), x);
        else table.insert_or_assign(key.substr(dot + 1), v);
      }
    }
    std::ostringstream toml_text;
    toml_text << "# The scene values " << r.imported_from << " carried (not the run's own scene text)\n" << scene << "\n";
    in.scene = toml_text.str();
    runs.push_back(std::move(in));
  }
  return store.import_runs(runs);
}

const std::vector<std::string>& sinkhole_series_columns() {
  static const std::vector<std::string> names = {"time_s", "eroded_mass_kg_m", "broken_bonds", "surface_level_m",
                                                 "damage_front_m", "orifice_flux_m2_s", "grain_kinetic_energy_j_m",
                                                 "grains", "wall_s", "ageing_bonds", "bond_failure_rate_per_s"};
  return names;
}

void read_series_csv(const std::string& path, std::vector<std::string>& quantities,
                     std::vector<std::vector<double>>& rows) {
  quantities = sinkhole_series_columns();
  rows.clear();
  const auto& n = quantities;
  constexpr std::size_t required = 9;  // the last two came later: NaN in the runs made before
  try {
    io::CSVReader<11, io::trim_chars<' '>, io::no_quote_escape<','>, io::throw_on_overflow> in(path);
    in.read_header(io::ignore_missing_column, n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7], n[8], n[9], n[10]);
    for (std::size_t c = 0; c < required; ++c)
      if (!in.has_column(n[c]))
        throw IoError(path + ":1", "column " + n[c] + " is missing", "this is not a sinkhole time series of this version");
    std::vector<double> r(11, NAN);
    while (in.read_row(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], r[9], r[10])) rows.push_back(r);
  } catch (const io::error::base& e) {
    // fast-cpp-csv-parser's message names the file, the line and the column.
    throw IoError(path, std::string("malformed time series: ") + e.what(), "fix or remove that line");
  }
}

}  // namespace suffosion::data
