#pragma once
// The results store (architecture.md rule 12): one SQLite file, a row per run with its resolved scene,
// scene hash, code version, seed, start and end, status and wall time, its scalar results, and its time
// series. Written in WAL mode and in transactions, so that a killed run leaves a consistent store (its row
// stays 'running') and a failed run is marked failed with its reason. Schema (docs/user/store.md):
//   runs, results, timeseries, analyses   a row per run, its scalar results, its series, its analysis
//   run_params                            every numeric value of the run's resolved scene, key "table.key"
//   sweeps, sweep_runs                    ensembles and maps, and which runs are theirs at which point
//   run_files                             the files a run's report is made from (zlib-compressed, hashed)
// The schema's version is SQLite's user_version (schema_version); an older store is migrated when opened,
// a newer one is refused.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

struct sqlite3;

namespace suffosion::data {

struct RunRow {
  std::int64_t id = 0;
  std::string name, kind, status, started, ended, reason, out_dir, scene_hash, code_version;
  std::int64_t seed = 0;
  double wall_s = 0.0;
  std::string point;  // the varied values of the map point the run belongs to ("" outside a map)
  // For a run imported from an export (`suffosion import`): the file and the run's id there; "" for a run
  // of this store. An imported run has its results and analysis, not its folder's files.
  std::string imported_from;
};

// The schema this code writes; a store of version 0 (made before the version was kept) is migrated.
constexpr int schema_version = 6;

// The unit of each scene key of a kind ("sample.height" -> "m", "1" for a dimensionless one), from the
// kind's key list (scene::sinkhole_key_units, calibration::lab_key_units); run_params keeps it per row.
using ParameterUnits = std::map<std::string, std::string>;

// The numeric values of a resolved scene (TOML), one per key "table.key" ("table.key[i]" for the items of
// an array, "obstacle[k].key" for arrays of tables); booleans as 0 and 1; text is left out.
std::map<std::string, double> numeric_parameters(const std::string& resolved_scene);
// Its text values (a choice such as lattice.precision), one per key "table.key", but for the [scene] table's
// kind and name, which are the run's own.
std::map<std::string, std::string> text_parameters(const std::string& resolved_scene);

// A run's stored analysis; regime "" when it was not analysed.
struct AnalysisRow {
  std::string regime;
  double confidence = 0.0;
  std::string decided_by;
};

// An ensemble or a map as the store records it.
struct SweepRow {
  std::int64_t id = 0;
  std::string kind, name, vary, out_dir;  // kind: "ensemble", "map" or "atlas"; vary: the --vary arguments, "; "-joined (an atlas round: its points)
};

class ResultsStore {
 public:
  // Opens or creates the store; throws IoError naming the file and the fix.
  explicit ResultsStore(const std::string& path);
  // Opens an existing store read-only (`runs`, `export`): nothing is created or migrated, a read-only file
  // reads, and a file that is not a suffosion store of this schema is refused unchanged.
  struct ReadOnly {};
  ResultsStore(const std::string& path, ReadOnly);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  // Runs of another store, as its export gave them (`import_export_csv`), added in one transaction: each
  // with its own scene hash, status and wall time, its results and analysis and `row.imported_from`; ids
  // of this store (a continuation's continues_run, an id of the export, follows its run). A run the store
  // already holds (the same folder, scene hash, seed and status) is left as it is.
  struct ImportedRun {
    RunRow row;             // row.id: its id in the export
    std::string scene;      // the TOML its exported scene values make
    std::map<std::string, double> results;
    AnalysisRow analysis;
  };
  struct ImportCount {
    std::size_t imported = 0, already_held = 0;
  };
  ImportCount import_runs(const std::vector<ImportedRun>& runs);

  // A new run in status 'running'; returns its id.
  // `units`: of the scene's keys (run_params.unit; NULL for a key it does not name).
  std::int64_t begin_run(const std::string& name, const std::string& kind, const std::string& resolved_scene,
                         std::int64_t seed, const std::string& code_version, const std::string& out_dir,
                         const ParameterUnits& units = {});
  // Ends a run: status 'finished', 'failed' or 'interrupted', with its reason, wall time and scalar results.
  void end_run(std::int64_t id, const std::string& status, const std::string& reason, double wall_s,
               const std::map<std::string, double>& results);
  // A resumed run: back to 'running' (its row, scene and start are kept).
  void reopen_run(std::int64_t id);
  // The runs of folder `out_dir` other than `begun` still marked 'running': killed (the caller holds the
  // folder's lock, so no live process runs them) and begun again as run `begun`. They become 'interrupted',
  // with that reason, instead of staying 'running' for ever. Returns how many.
  std::size_t retire_killed_runs(const std::string& out_dir, std::int64_t begun);
  // Time series rows: one (time, quantity, value) per entry, in one transaction; they replace any the
  // run had (an interrupted run stored what it had done).
  void add_series(std::int64_t id, const std::vector<std::string>& quantities,
                  const std::vector<std::vector<double>>& rows);  // rows[k][0] is the time

  // One more row of a run's series (row[0] the time), kept beside the rows before it: a series that grows
  // row by row (a calibration's evaluations) costs one insert per row, not the whole series again.
  void append_series_row(std::int64_t id, const std::vector<std::string>& quantities, const std::vector<double>& row);
  // A run's stored series: its times in order, and per quantity the values at those times (NaN where a
  // quantity has none).
  struct Series {
    std::vector<double> times;
    std::map<std::string, std::vector<double>> values;
  };
  Series series(std::int64_t id) const;

  // The erosion analysis of a run: its regime, confidence, evidence and the line of the rule that
  // decided (analysis::RegimeCall::decided_by), and its numbers (t0_s, lambda_m, ...) among the run's
  // results; a second analysis replaces the first.
  void set_analysis(std::int64_t id, const std::string& regime, double confidence, const std::string& evidence,
                    const std::string& decided_by, const std::map<std::string, double>& numbers);
  // The run's analysis: regime "" when it was not analysed; decided_by "" also when a version that did not
  // record the rule's line analysed it.
  AnalysisRow analysis(std::int64_t id) const;

  // A run continued by another (a finished run taken on to a longer duration from its final state, in
  // the same folder): the continuation's results hold continues_run = `from`; the run `from` keeps its own
  // row, results, series and analysis.
  void note_continuation(std::int64_t id, std::int64_t from);

  // The ensemble or map of `kind` in `out_dir`, created on first use (an ensemble run again is the same one).
  std::int64_t sweep(const std::string& kind, const std::string& name, const std::string& vary,
                     const std::string& out_dir);
  // Run `run` belongs to sweep `sweep` at `point` ("" for an ensemble; "key=value, ..." for a map's point).
  void add_sweep_run(std::int64_t sweep, std::int64_t run, const std::string& point);
  std::vector<SweepRow> sweeps() const;
  std::vector<std::int64_t> sweep_runs(std::int64_t sweep) const;

  // The files a run's report is made from (for a sinkhole run the series, profiles and resolved scene its
  // analysis reads), by their names in the run's folder ("failed_partial/timeseries.csv"); they replace
  // any the run had. Kept compressed (zlib) with each file's size and hash.
  void put_files(std::int64_t id, const std::map<std::string, std::string>& files);
  // The run's stored files, decompressed; IoError naming the run and the file when one does not match its
  // size or hash. Empty for a run stored without them.
  std::map<std::string, std::string> files(std::int64_t id) const;

  std::vector<RunRow> runs() const;
  std::map<std::string, double> parameters(std::int64_t id) const;  // run_params of the run
  std::map<std::string, std::string> parameter_units(std::int64_t id) const;  // the units known of them
  std::map<std::string, double> results(std::int64_t id) const;
  std::string scene(std::int64_t id) const;  // the resolved scene the run was begun with
  const std::string& path() const { return path_; }

  static std::string hash(const std::string& text);  // FNV-1a 64, hex

 private:
  void exec(const std::string& sql) const;
  // The tables of schema_version, after migrating an older store to them; refuses a newer one.
  void create_schema();
  template <class Fn>
  void transaction(Fn&& body);  // body() inside BEGIN IMMEDIATE .. COMMIT, rolled back when it throws
  void put_results(std::int64_t id, const std::map<std::string, double>& results);
  // run_params from the scene, with the units known (a list's items "key[i]" take the key's unit)
  void put_parameters(std::int64_t id, const std::string& resolved_scene, const ParameterUnits& units);
  // The (key, value) rows `sql` selects for run `id` (its one parameter).
  std::map<std::string, double> key_values(const char* sql, std::int64_t id) const;
  std::string path_;
  sqlite3* db_ = nullptr;
};

// The groups of the export (analysis::groups) need kappa, the macroscopic cohesion per C / d that the
// calibration's simulated tests measure: given as a number, or read from a traction test or calibration run
// of the store (its result `kappa`).
struct ExportGroups {
  double kappa = 0.0;
  std::int64_t kappa_run = -1;  // the run kappa was read from, or -1
};
// kappa from run `id` of the store (a traction test or a calibration); SceneError when it has none.
ExportGroups kappa_of_run(const ResultsStore& store, std::int64_t id);

// Every run with its parameters and results as CSV, one row per run: the run's columns (id, name, kind,
// status, seed, point, folder, wall_s, code_version, scene_hash, regime, confidence, decided_by), then
// `scene.<table.key>` for every numeric parameter, then for every text one (lattice.precision, ...), and
// `result.<key>` for every result any run has (empty where a run has none). With `groups`: then `group.*`, the dimensionless groups of every sinkhole run whose
// analysis measured the cover's porosity (empty for the others), with kappa and the run it came from. For
// the atlas and the hazard module's data; read back with fast-cpp-csv-parser.
std::string export_runs_csv(const ResultsStore& store, const ExportGroups* groups = nullptr);

// Adds to `store` every run of an export (`export_runs_csv`'s CSV, `source` its name for the messages): a
// store made again from its export on another machine, or two stores joined. The runs get ids of this
// store (a continuation's continues_run follows its run); their groups are computed again at the next
// export. A malformed export (a missing column, a ragged row, text in a number) is refused with its line
// and column before anything is written.
ResultsStore::ImportCount import_export_csv(ResultsStore& store, const std::string& csv_text, const std::string& source);

// The columns of a sinkhole run's timeseries.csv (the first is the time).
const std::vector<std::string>& sinkhole_series_columns();

// Reads a sinkhole run's time series with fast-cpp-csv-parser; throws IoError with the file, line and
// column on a malformed file (missing column, text in a number, wrong count).
void read_series_csv(const std::string& path, std::vector<std::string>& quantities,
                     std::vector<std::vector<double>>& rows);

}  // namespace suffosion::data
