#pragma once
// The results store (architecture.md rule 12): one SQLite file, a row per run with its resolved scene,
// scene hash, code version, seed, start and end, status and wall time, its scalar results, and its time
// series. Written in WAL mode and in transactions, so that a killed run leaves a consistent store (its row
// stays 'running') and a failed run is marked failed with its reason. Schema: see README ("Results store").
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
};

class ResultsStore {
 public:
  // Opens or creates the store; throws IoError naming the file and the fix.
  explicit ResultsStore(const std::string& path);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  // A new run in status 'running'; returns its id.
  std::int64_t begin_run(const std::string& name, const std::string& kind, const std::string& resolved_scene,
                         std::int64_t seed, const std::string& code_version, const std::string& out_dir);
  // Ends a run: status 'finished', 'failed' or 'interrupted', with its reason, wall time and scalar results.
  void end_run(std::int64_t id, const std::string& status, const std::string& reason, double wall_s,
               const std::map<std::string, double>& results);
  // A resumed run: back to 'running' (its row, scene and start are kept).
  void reopen_run(std::int64_t id);
  // Time series rows: one (time, quantity, value) per entry, in one transaction; they replace any the
  // run had (an interrupted run stored what it had done).
  void add_series(std::int64_t id, const std::vector<std::string>& quantities,
                  const std::vector<std::vector<double>>& rows);  // rows[k][0] is the time

  // The erosion analysis of a run (issue 5): its regime, confidence, evidence and the line of the rule that
  // decided (analysis::RegimeCall::decided_by), and its numbers (t0_s, lambda_m, ...) among the run's
  // results; a second analysis replaces the first.
  void set_analysis(std::int64_t id, const std::string& regime, double confidence, const std::string& evidence,
                    const std::string& decided_by, const std::map<std::string, double>& numbers);
  std::string regime(std::int64_t id) const;  // "" when the run was not analysed
  // The line of the rule that made the call; "" when the run was not analysed, or not since session 21.
  std::string decided_by(std::int64_t id) const;

  // A run continued by another (a finished run taken on to a longer duration from its final state, in
  // the same folder): the continuation's results hold continues_run = `from`; the run `from` keeps its own
  // row, results, series and analysis.
  void note_continuation(std::int64_t id, std::int64_t from);

  std::vector<RunRow> runs() const;
  std::map<std::string, double> results(std::int64_t id) const;
  std::string scene(std::int64_t id) const;  // the resolved scene the run was begun with
  const std::string& path() const { return path_; }

  static std::string hash(const std::string& text);  // FNV-1a 64, hex

 private:
  void exec(const std::string& sql) const;
  // The tables, and the columns a store made before gains (decided_by, session 21).
  void create_schema();
  template <class Fn>
  void transaction(Fn&& body);  // body() inside BEGIN IMMEDIATE .. COMMIT, rolled back when it throws
  void put_results(std::int64_t id, const std::map<std::string, double>& results);
  std::string path_;
  sqlite3* db_ = nullptr;
};

// The columns of a sinkhole run's timeseries.csv (the first is the time).
const std::vector<std::string>& sinkhole_series_columns();

// Reads a sinkhole run's time series with fast-cpp-csv-parser; throws IoError with the file, line and
// column on a malformed file (missing column, text in a number, wrong count).
void read_series_csv(const std::string& path, std::vector<std::string>& quantities,
                     std::vector<std::vector<double>>& rows);

}  // namespace suffosion::data
