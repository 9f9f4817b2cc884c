// The SQLite results store and the time-series reader.
#include <sqlite3.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "store/results_store.hpp"

using namespace suffosion;
namespace fs = std::filesystem;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / name;
  fs::remove(p);
  fs::remove(p.string() + "-wal");
  fs::remove(p.string() + "-shm");
  return p;
}
const char* header =
    "time_s,eroded_mass_kg_m,broken_bonds,surface_level_m,damage_front_m,orifice_flux_m2_s,"
    "grain_kinetic_energy_j_m,grains,wall_s\n";
}  // namespace

TEST_CASE("a run goes from running to finished with its results and series, and a second opening sees it",
          "[unit][store]") {
  const fs::path db = fresh("suffosion_test_store.sqlite");
  std::int64_t id = 0;
  {
    data::ResultsStore store(db.string());
    id = store.begin_run("demo", "sinkhole", "[scene]\nname = \"demo\"\n", 7, "test", "/tmp/x");
    REQUIRE(store.runs().size() == 1);
    CHECK(store.runs()[0].status == "running");  // a killed run stays visible as running
    store.add_series(id, {"time_s", "eroded_mass_kg_m"}, {{0.0, 0.0}, {0.1, 0.5}});
    store.end_run(id, "finished", "", 1.5, {{"eroded_mass_kg_m", 0.5}});
  }
  data::ResultsStore again(db.string());
  const auto runs = again.runs();
  REQUIRE(runs.size() == 1);
  CHECK(runs[0].status == "finished");
  CHECK(runs[0].seed == 7);
  CHECK(runs[0].wall_s == 1.5);
  CHECK(runs[0].scene_hash == data::ResultsStore::hash("[scene]\nname = \"demo\"\n"));
  CHECK(again.results(id).at("eroded_mass_kg_m") == 0.5);
  const std::int64_t failed = again.begin_run("bad", "sinkhole", "x", 1, "test", "/tmp/y");
  again.end_run(failed, "failed", "step 12: NaN", 0.1, {});
  CHECK(again.runs()[1].reason == "step 12: NaN");
}

TEST_CASE("malformed time series are errors with the file and the line", "[unit][store]") {
  const fs::path f = fs::temp_directory_path() / "suffosion_test_series.csv";
  std::vector<std::string> q;
  std::vector<std::vector<double>> rows;
  std::ofstream(f) << header << "0,0,0,0.03,0,0,0,204,0.1\n0.01,0,1,0.03,0,0,0,204,0.2\n";
  data::read_series_csv(f.string(), q, rows);
  CHECK(rows.size() == 2);
  CHECK(rows[1][2] == 1.0);
  std::ofstream(f) << header << "0,0,0,0.03,0,0,0,204,0.1\n0.01,zero,1,0.03,0,0,0,204,0.2\n";
  CHECK_THROWS_WITH(data::read_series_csv(f.string(), q, rows),
                    Catch::Contains("suffosion_test_series.csv") && Catch::Contains("line \"3\"") &&
                        Catch::Contains("eroded_mass_kg_m"));
  std::ofstream(f) << "time_s,eroded_mass_kg_m\n0,0\n";
  CHECK_THROWS_AS(data::read_series_csv(f.string(), q, rows), IoError);
  std::ofstream(f) << "";
  CHECK_THROWS_AS(data::read_series_csv(f.string(), q, rows), IoError);
  CHECK_THROWS_AS(data::ResultsStore("/nonexistent_dir/s.sqlite"), IoError);
}

namespace {
// A store with the session-20 schema of the analyses (no decided_by), with one analysis in it; in WAL mode,
// as every store the program made.
void write_old_store(const fs::path& db) {
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open(db.string().c_str(), &raw) == SQLITE_OK);
  const char* old_schema =
      "PRAGMA journal_mode=WAL;"
      "CREATE TABLE runs (id INTEGER PRIMARY KEY, name TEXT NOT NULL, kind TEXT NOT NULL, scene TEXT NOT NULL, "
      "scene_hash TEXT NOT NULL, code_version TEXT NOT NULL, seed INTEGER, started TEXT NOT NULL, ended TEXT, "
      "status TEXT NOT NULL, reason TEXT, wall_s REAL, out_dir TEXT);"
      "CREATE TABLE analyses (run_id INTEGER PRIMARY KEY REFERENCES runs(id), regime TEXT NOT NULL, "
      "confidence REAL, evidence TEXT, analysed TEXT NOT NULL);"
      "INSERT INTO runs (id, name, kind, scene, scene_hash, code_version, started, status) "
      "VALUES (1, 'old', 'sinkhole', 'x', 'h', 'v', 'then', 'finished');"
      "INSERT INTO analyses VALUES (1, 'dropout', 0.4, 'the roof fell', 'then');";
  REQUIRE(sqlite3_exec(raw, old_schema, nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(raw);
}
}  // namespace

TEST_CASE("a store made before the analyses had the rule's line gains the column and keeps its analyses",
          "[unit][store]") {
  const fs::path db = fresh("suffosion_test_store_old_schema.sqlite");
  write_old_store(db);
  data::ResultsStore store(db.string());
  CHECK(store.regime(1) == "dropout");
  CHECK(store.decided_by(1).empty());  // analysed before the column: not known until analysed again
  store.set_analysis(1, "dropout", 0.4, "the roof fell", "roof fell", {});
  CHECK(store.decided_by(1) == "roof fell");
  data::ResultsStore again(db.string());  // opened again: the column is there, nothing added twice
  CHECK(again.decided_by(1) == "roof fell");
  CHECK(again.runs().size() == 1);
}

TEST_CASE("runs opening one old store at once add the rule's line once", "[unit][store]") {
  // Two ensembles' runs started together on a store of session 20: the second used to fail with
  // "duplicate column name" (session 21).
  for (int attempt = 0; attempt < 25; ++attempt) {
    const fs::path db = fresh("suffosion_test_store_old_schema_shared.sqlite");
    write_old_store(db);
    std::atomic<int> opened{0};
    std::vector<std::string> errors(4);
    std::vector<std::thread> openers;
    for (std::size_t k = 0; k < errors.size(); ++k)
      openers.emplace_back([&, k] {
        try {
          data::ResultsStore store(db.string());
          opened += store.regime(1) == "dropout";
        } catch (const std::exception& e) {
          errors[k] = e.what();
        }
      });
    for (auto& t : openers) t.join();
    for (const std::string& e : errors) CHECK(e == "");  // the message, when there is one
    CHECK(opened == 4);
  }
}
