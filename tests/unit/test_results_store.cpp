// The SQLite results store and the time-series reader.
// fast-cpp-csv-parser copies file names with strncpy, which GCC 12 reports as a possible truncation.
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#include <sqlite3.h>

#include <atomic>
#include <cmath>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <thread>
#include <vector>

#include "data/store/results_store.hpp"
#include "data/study/sinkhole_study.hpp"
#include "data/study/stored_reports.hpp"
#include "solver/analysis/groups.hpp"
#include "solver/core/error.hpp"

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

TEST_CASE("a run killed while running is marked interrupted when its folder's run is begun again",
          "[unit][store]") {
  const fs::path db = fresh("suffosion_test_store_killed.sqlite");
  data::ResultsStore store(db.string());
  const std::int64_t killed = store.begin_run("demo", "sinkhole", "x", 1, "test", "/tmp/run_a");
  const std::int64_t finished = store.begin_run("demo", "sinkhole", "x", 1, "test", "/tmp/run_a");
  store.end_run(finished, "finished", "", 1.0, {});
  const std::int64_t elsewhere = store.begin_run("demo", "sinkhole", "x", 1, "test", "/tmp/run_b");
  const std::int64_t again = store.begin_run("demo", "sinkhole", "x", 1, "test", "/tmp/run_a");
  CHECK(store.retire_killed_runs("/tmp/run_a", again) == 1);
  std::map<std::int64_t, data::RunRow> rows;
  for (const data::RunRow& r : store.runs()) rows[r.id] = r;
  CHECK(rows.at(killed).status == "interrupted");
  CHECK(rows.at(killed).reason.find("begun again as run " + std::to_string(again)) != std::string::npos);
  CHECK(!rows.at(killed).ended.empty());
  CHECK(rows.at(finished).status == "finished");
  CHECK(rows.at(elsewhere).status == "running");  // another folder: maybe a live run
  CHECK(rows.at(again).status == "running");
  CHECK(store.retire_killed_runs("/tmp/run_a", again) == 0);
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
// A store with the older schema of the analyses (no decided_by), with one analysis in it; in WAL mode,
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
  CHECK(store.analysis(1).regime == "dropout");
  CHECK(store.analysis(1).decided_by.empty());  // analysed before the column: not known until analysed again
  store.set_analysis(1, "dropout", 0.4, "the roof fell", "roof fell", {});
  CHECK(store.analysis(1).decided_by == "roof fell");
  data::ResultsStore again(db.string());  // opened again: the column is there, nothing added twice
  CHECK(again.analysis(1).decided_by == "roof fell");
  CHECK(again.runs().size() == 1);
}

TEST_CASE("runs opening one old store at once add the rule's line once", "[unit][store]") {
  // Two ensembles' runs started together on an older store: the second used to fail with
  // "duplicate column name".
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
          opened += store.analysis(1).regime == "dropout";
        } catch (const std::exception& e) {
          errors[k] = e.what();
        }
      });
    for (auto& t : openers) t.join();
    for (const std::string& e : errors) CHECK(e == "");  // the message, when there is one
    CHECK(opened == 4);
  }
}

namespace {
// A store built from an SQL dump (tests/data), as `sqlite3 FILE < dump.sql` would.
fs::path store_from_dump(const std::string& dump, const std::string& name) {
  const fs::path db = fresh(name);
  std::ifstream in(std::string(SUFFOSION_SOURCE_DIR) + "/tests/data/" + dump);
  REQUIRE(in);
  const std::string sql((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open(db.string().c_str(), &raw) == SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, &err);
  INFO((err ? err : ""));
  sqlite3_free(err);
  sqlite3_close(raw);
  REQUIRE(rc == SQLITE_OK);
  return db;
}

// The integer a one-row query of the file gives, read with SQLite itself (-1: none).
int query_int(const fs::path& db, const char* sql) {
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open(db.string().c_str(), &raw) == SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(raw, sql, -1, &s, nullptr);
  const int v = sqlite3_step(s) == SQLITE_ROW ? sqlite3_column_int(s, 0) : -1;
  sqlite3_finalize(s);
  sqlite3_close(raw);
  return v;
}
int user_version(const fs::path& db) { return query_int(db, "PRAGMA user_version"); }
}  // namespace

TEST_CASE("a store made before the schema had a version is migrated, its runs and analyses kept",
          "[unit][store]") {
  const fs::path db = store_from_dump("store_schema0.sql", "suffosion_test_store_v0.sqlite");
  REQUIRE(user_version(db) == 0);
  std::map<std::string, double> migrated;
  {
    data::ResultsStore store(db.string());
    const auto runs = store.runs();
    REQUIRE(runs.size() == 2);
    CHECK(runs[0].kind == "sinkhole");
    CHECK(runs[0].status == "finished");
    CHECK(runs[1].kind == "traction");
    CHECK(store.analysis(runs[0].id).regime == "stable cavity");
    CHECK(store.results(runs[0].id).at("grains_initial") == 205);
    // The migration filled run_params from the stored scenes: the short run's duration and seed.
    const auto params = store.parameters(runs[0].id);
    CHECK(params.at("run.duration") == 0.01);
    CHECK(params.at("sample.seed") == 1);
    CHECK(store.parameters(runs[1].id).count("sample.length") == 1);
    migrated = store.parameters(runs[0].id);
  }
  CHECK(user_version(db) == data::schema_version);
  // Opened again, nothing changes: the migration ran once.
  data::ResultsStore again(db.string());
  CHECK(again.parameters(1) == migrated);
  CHECK(user_version(db) == data::schema_version);
}

TEST_CASE("a store of schema version 1 gains the parameters' units, the sinkhole keys' filled in", "[unit][store]") {
  const fs::path db = store_from_dump("store_schema1.sql", "suffosion_test_store_v1.sqlite");
  REQUIRE(user_version(db) == 1);
  std::map<std::string, double> before;
  {
    data::ResultsStore store(db.string());
    const auto units = store.parameter_units(1);
    CHECK(units.at("sample.height") == "m");
    CHECK(units.at("fluid.inlet_pressure") == "Pa");
    CHECK(units.at("sample.cohesion_number") == "1");
    CHECK(units.at("sample.seed") == "1");
    CHECK(units.at("output.vtk") == "bool");
    CHECK(units.size() == store.parameters(1).size());  // every number of a sinkhole scene has its unit
    before = store.parameters(1);
  }
  CHECK(user_version(db) == data::schema_version);
  data::ResultsStore again(db.string());
  CHECK(again.parameters(1) == before);
  // A new run stores the units it is given, a list's items taking their key's.
  const std::int64_t id = again.begin_run("s", "shear", "[shear]\nnormal_stresses = [1000.0, 2000.0]\n", 1, "test", "/tmp/s",
                                          {{"shear.normal_stresses", "Pa"}});
  CHECK(again.parameter_units(id).at("shear.normal_stresses[1]") == "Pa");
}

TEST_CASE("a store of schema version 2 keeps its runs, and no id is given twice after a row is deleted by hand",
          "[unit][store]") {
  const fs::path db = store_from_dump("store_schema2.sql", "suffosion_test_store_v2.sqlite");
  REQUIRE(user_version(db) == 2);
  std::map<std::string, double> results;
  {
    data::ResultsStore store(db.string());
    REQUIRE(store.runs().size() == 2);
    results = store.results(2);
    REQUIRE_FALSE(results.empty());
  }
  CHECK(user_version(db) == data::schema_version);
  // Run 2 deleted the way a user would (sqlite3, whose foreign keys are off): its results stay behind.
  REQUIRE(query_int(db, "SELECT COUNT(*) FROM results WHERE run_id = 2") > 0);
  {
    sqlite3* raw = nullptr;
    REQUIRE(sqlite3_open(db.string().c_str(), &raw) == SQLITE_OK);
    REQUIRE(sqlite3_exec(raw, "DELETE FROM runs WHERE id = 2;", nullptr, nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(raw);
  }
  data::ResultsStore store(db.string());
  CHECK(store.results(1).size() == results.size());  // the other run is whole
  const std::int64_t id = store.begin_run("new", "fluid", "[fluid]\nviscosity = 1e-6\n", 0, "test", "/tmp/new");
  CHECK(id == 3);
  CHECK(store.results(id).empty());  // not run 2's
  // A store made new does the same.
  const fs::path made = fresh("suffosion_test_store_ids.sqlite");
  {
    data::ResultsStore s(made.string());
    s.begin_run("a", "fluid", "[fluid]\nviscosity = 1e-6\n", 0, "test", "/tmp/a");
    const std::int64_t b = s.begin_run("b", "fluid", "[fluid]\nviscosity = 1e-6\n", 0, "test", "/tmp/b");
    s.end_run(b, "finished", "", 1.0, {{"x", 1.0}});
  }
  {
    sqlite3* raw = nullptr;
    REQUIRE(sqlite3_open(made.string().c_str(), &raw) == SQLITE_OK);
    REQUIRE(sqlite3_exec(raw, "DELETE FROM runs WHERE id = 2;", nullptr, nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(raw);
  }
  data::ResultsStore s(made.string());
  const std::int64_t c = s.begin_run("c", "fluid", "[fluid]\nviscosity = 1e-6\n", 0, "test", "/tmp/c");
  CHECK(c == 3);
  CHECK(s.results(c).empty());
}

TEST_CASE("a store of a newer schema is refused with what to do", "[unit][store]") {
  const fs::path db = fresh("suffosion_test_store_newer.sqlite");
  {
    sqlite3* raw = nullptr;
    REQUIRE(sqlite3_open(db.string().c_str(), &raw) == SQLITE_OK);
    sqlite3_exec(raw, "PRAGMA user_version = 99;", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
  }
  CHECK_THROWS_WITH(data::ResultsStore(db.string()),
                    Catch::Contains("schema version 99") && Catch::Contains("the suffosion that wrote it"));
}

TEST_CASE("a run's scene values are its parameters, and sweeps record their runs and points", "[unit][store]") {
  const fs::path db = fresh("suffosion_test_store_sweeps.sqlite");
  data::ResultsStore store(db.string());
  const std::string scene = "[fluid]\ninlet_pressure = 1000.0\nviscosity = 4e-5\n[output]\nvtk = true\n"
                            "probes = [[0.1, 0.2]]\n[scene]\nname = \"m\"\n";
  const std::int64_t a = store.begin_run("m", "sinkhole", scene, 1, "test", "/tmp/m/p=1/seed_1");
  const std::int64_t b = store.begin_run("m", "sinkhole", scene, 2, "test", "/tmp/m/p=1/seed_2");
  const auto p = store.parameters(a);
  CHECK(p.at("fluid.inlet_pressure") == 1000.0);
  CHECK(p.at("output.vtk") == 1.0);
  CHECK(p.at("output.probes[0][1]") == 0.2);
  CHECK(p.count("scene.name") == 0);  // text is not a parameter
  const std::int64_t map = store.sweep("map", "m", "fluid.inlet_pressure=1", "/tmp/m");
  CHECK(store.sweep("map", "m", "fluid.inlet_pressure=1", "/tmp/m") == map);  // run again: the same sweep
  store.add_sweep_run(map, a, "fluid.inlet_pressure=1");
  store.add_sweep_run(map, b, "fluid.inlet_pressure=1");
  store.add_sweep_run(map, b, "fluid.inlet_pressure=1");  // a resumed seed is recorded once
  CHECK(store.sweep_runs(map) == std::vector<std::int64_t>{a, b});
  CHECK(store.runs()[1].point == "fluid.inlet_pressure=1");
  REQUIRE(store.sweeps().size() == 1);
  CHECK(store.sweeps()[0].kind == "map");
}

TEST_CASE("the export of the runs reads back with fast-cpp-csv-parser, parameters and results in place",
          "[unit][store]") {
  const fs::path db = store_from_dump("store_schema0.sql", "suffosion_test_store_export.sqlite");
  data::ResultsStore store(db.string());
  const fs::path csv = fs::temp_directory_path() / "suffosion_test_export.csv";
  std::ofstream(csv) << data::export_runs_csv(store);
  io::CSVReader<7, io::trim_chars<' '>, io::double_quote_escape<',', '"'>> in(csv.string());
  in.read_header(io::ignore_extra_column, "id", "kind", "regime", "scene.run.duration", "result.grains_initial",
                 "scene.sample.seed", "scene.lattice.precision");
  std::int64_t id = 0;
  std::string kind, regime, duration, grains, seed, precision;
  REQUIRE(in.read_row(id, kind, regime, duration, grains, seed, precision));
  CHECK(id == 1);
  CHECK(kind == "sinkhole");
  CHECK(regime == "stable cavity");
  CHECK(std::stod(duration) == 0.01);
  CHECK(std::stod(grains) == 205);
  CHECK(precision == "double");  // a text value of the resolved scene
  REQUIRE(in.read_row(id, kind, regime, duration, grains, seed, precision));
  CHECK(kind == "traction");
  CHECK(regime.empty());  // not analysed
  CHECK(grains.empty());  // a result the lab test does not have
  CHECK_FALSE(in.read_row(id, kind, regime, duration, grains, seed, precision));
}

TEST_CASE("the export's groups are those of analysis::groups, with the kappa a traction run measured",
          "[unit][store]") {
  const fs::path db = store_from_dump("store_schema0.sql", "suffosion_test_store_groups.sqlite");
  data::ResultsStore store(db.string());
  // The sinkhole run analysed again with a measured porosity; run 2, the traction test, measured kappa.
  store.set_analysis(1, "stable cavity", 1.0, "test", "test", {{"porosity", 0.2}});
  const data::ExportGroups groups = data::kappa_of_run(store, 2);
  CHECK(groups.kappa == Approx(0.5387).epsilon(1e-3));
  CHECK_THROWS_WITH(data::kappa_of_run(store, 1), Catch::Contains("has no measured kappa"));
  const fs::path csv = fs::temp_directory_path() / "suffosion_test_export_groups.csv";
  std::ofstream(csv) << data::export_runs_csv(store, &groups);
  io::CSVReader<5, io::trim_chars<' '>, io::double_quote_escape<',', '"'>> in(csv.string());
  in.read_header(io::ignore_extra_column, "id", "group.pi_p", "group.coh", "group.kappa_run", "group.pi_c");
  std::int64_t id = 0;
  std::string pi_p, coh, kappa_run, pi_c;
  REQUIRE(in.read_row(id, pi_p, coh, kappa_run, pi_c));
  const auto p = store.parameters(1);
  analysis::CoverQuantities q;
  q.cover_thickness = p.at("sample.height");
  q.porosity = 0.2;
  q.solid_density = p.at("sample.solid_density");
  q.fluid_density = p.at("fluid.density");
  q.excess_pressure = p.at("fluid.inlet_pressure") - p.at("fluid.outlet_pressure");
  q.conduit_width = p.at("geometry.orifice");
  q.grain_diameter = 2.0 * p.at("sample.mean_radius");
  q.bond_strength = store.results(1).at("bond_strength_n_m");
  q.kappa = groups.kappa;
  const analysis::Groups g = analysis::groups(q);
  CHECK(std::stod(pi_p) == Approx(g.pressure).epsilon(1e-15));
  CHECK(std::stod(pi_c) == Approx(g.cohesion).epsilon(1e-15));
  CHECK(std::stod(coh) == Approx(p.at("sample.cohesion_number")).epsilon(1e-12));  // the scene's own Coh
  CHECK(kappa_run == "2");
  REQUIRE(in.read_row(id, pi_p, coh, kappa_run, pi_c));
  CHECK(pi_p.empty());  // a traction test has no groups
}

TEST_CASE("a damaged store is reported as damaged, never read as fewer runs", "[unit][store]") {
  const fs::path db = fresh("suffosion_test_store_corrupt.sqlite");
  {
    data::ResultsStore store(db.string());
    const std::string scene = "[run]\nduration = 1.0\n# " + std::string(3000, 'x') + "\n";
    for (int k = 0; k < 60; ++k) store.begin_run("r", "sinkhole", scene, k, "test", "/tmp/r" + std::to_string(k));
  }
  {
    // Pages 6 to 20 (of 4 kB) overwritten: the table's rows and their index.
    std::fstream f(db, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(5 * 4096);
    const std::string garbage(15 * 4096, '\xA5');
    f.write(garbage.data(), std::streamsize(garbage.size()));
  }
  try {
    data::ResultsStore store(db.string());
    const auto rows = store.runs();
    FAIL("read " << rows.size() << " runs of 60 from a damaged store without a word");
  } catch (const suffosion::IoError& e) {
    CHECK_THAT(e.what(), Catch::Contains("results store") && Catch::Contains("SQLite") || Catch::Contains("damaged"));
  }
}

TEST_CASE("a store opened for reading is not written: another program's SQLite file is refused unchanged",
          "[unit][store]") {
  const fs::path other = fresh("suffosion_test_store_other.sqlite");
  {
    sqlite3* raw = nullptr;
    REQUIRE(sqlite3_open(other.string().c_str(), &raw) == SQLITE_OK);
    REQUIRE(sqlite3_exec(raw, "CREATE TABLE birds (name TEXT);", nullptr, nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(raw);
  }
  const auto tables = [&] { return query_int(other, "SELECT count(*) FROM sqlite_master"); };
  REQUIRE(tables() == 1);
  CHECK_THROWS_WITH(data::ResultsStore(other.string(), data::ResultsStore::ReadOnly{}),
                    Catch::Contains("not a suffosion results store"));
  CHECK(tables() == 1);  // nothing was added to it
  // A store of an older version is not migrated by a reader: it says how.
  const fs::path v1 = store_from_dump("store_schema1.sql", "suffosion_test_store_v1_read.sqlite");
  CHECK_THROWS_WITH(data::ResultsStore(v1.string(), data::ResultsStore::ReadOnly{}),
                    Catch::Contains("schema version 1") && Catch::Contains("migrates it"));
  CHECK(user_version(v1) == 1);
  // A current store reads.
  const fs::path db = fresh("suffosion_test_store_read.sqlite");
  { data::ResultsStore(db.string()).begin_run("r", "sinkhole", "[run]\nduration = 1.0\n", 1, "test", "/tmp/r"); }
  CHECK(data::ResultsStore(db.string(), data::ResultsStore::ReadOnly{}).runs().size() == 1);
}

TEST_CASE("a run's stored files come back byte for byte, and a damaged one is refused with the run and the file",
          "[unit][store]") {
  const fs::path db = fresh("suffosion_test_store_files.sqlite");
  std::string binary(70000, '\0');
  for (std::size_t k = 0; k < binary.size(); ++k) binary[k] = char((k * 7919) % 251);
  const std::map<std::string, std::string> files = {
      {"timeseries.csv", "time_s,x\n0,1\n0.1,2\n"}, {"failed_partial/profiles_column.csv", binary}, {"empty.txt", ""}};
  std::int64_t id = 0;
  {
    data::ResultsStore store(db.string());
    id = store.begin_run("r", "sinkhole", "[run]\nduration = 1.0\n", 1, "test", "/tmp/r");
    CHECK(store.files(id).empty());
    store.put_files(id, {{"old.csv", "gone"}});
    store.put_files(id, files);  // replaces
    store.end_run(id, "finished", "", 1.0, {});
  }
  {
    const data::ResultsStore store(db.string(), data::ResultsStore::ReadOnly{});
    CHECK(store.files(id) == files);
  }
  CHECK(query_int(db, "SELECT SUM(LENGTH(content)) FROM run_files") < 70000);  // kept compressed
  {
    sqlite3* raw = nullptr;
    REQUIRE(sqlite3_open(db.string().c_str(), &raw) == SQLITE_OK);
    REQUIRE(sqlite3_exec(raw, "UPDATE run_files SET content = X'00112233' WHERE name = 'timeseries.csv';", nullptr,
                         nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(raw);
  }
  const data::ResultsStore store(db.string(), data::ResultsStore::ReadOnly{});
  CHECK_THROWS_WITH(store.files(id), Catch::Contains("run " + std::to_string(id) + "'s stored timeseries.csv is damaged") &&
                                         Catch::Contains("suffosion analyse"));
}

TEST_CASE("a store of schema version 3 gains the table of the runs' files and keeps its runs, and NaN results read back as NaN",
          "[unit][store]") {
  const fs::path db = store_from_dump("store_schema3.sql", "suffosion_test_store_v3.sqlite");
  REQUIRE(user_version(db) == 3);
  data::ResultsStore store(db.string());
  CHECK(user_version(db) == data::schema_version);
  REQUIRE(store.runs().size() == 2);
  CHECK(store.results(2).count("grains_initial") == 1);
  CHECK(store.files(2).empty());  // stored before the files were: a report says how to store them
  store.put_files(2, {{"timeseries.csv", "time_s\n0\n"}});
  CHECK(store.files(2).at("timeseries.csv") == "time_s\n0\n");
  const std::int64_t id = store.begin_run("r", "calibration", "x", 1, "test", "/tmp/r");
  store.end_run(id, "finished", "", 1.0, {{"c_curvature_sd_n_m", NAN}, {"c_n_m", 9.5}});
  CHECK(std::isnan(store.results(id).at("c_curvature_sd_n_m")));  // kept as SQL NULL, never read as 0
  CHECK(store.results(id).at("c_n_m") == 9.5);
}

TEST_CASE("a store of schema version 4 takes the atlas's sweeps and keeps its ensemble", "[unit][store]") {
  const fs::path db = store_from_dump("store_schema4.sql", "suffosion_test_store_v4.sqlite");
  REQUIRE(user_version(db) == 4);
  data::ResultsStore store(db.string());
  CHECK(user_version(db) == data::schema_version);
  REQUIRE(store.sweeps().size() == 1);
  const data::SweepRow kept = store.sweeps().front();
  CHECK(kept.kind == "ensemble");
  CHECK(store.sweep_runs(kept.id).size() == 1);
  const std::int64_t round = store.sweep("atlas", "a", "round 0: (sample.cohesion_number=0)", "/tmp/a#round0");
  CHECK(round != kept.id);
  CHECK(store.sweeps().size() == 2);
  CHECK(store.sweep("atlas", "a", "", "/tmp/a#round0") == round);  // found again, not added twice
}

TEST_CASE("a store of schema version 5 gains the imported runs' columns and keeps its traction test", "[unit][store]") {
  const fs::path db = store_from_dump("store_schema5.sql", "suffosion_test_store_v5.sqlite");
  REQUIRE(user_version(db) == 5);
  data::ResultsStore store(db.string());
  CHECK(user_version(db) == data::schema_version);
  REQUIRE(store.runs().size() == 1);
  CHECK(store.runs()[0].imported_from.empty());  // a run of this store
  CHECK(store.results(1).at("kappa") == Approx(0.5387).epsilon(1e-3));
}

namespace {

// The export's rows without the columns that name a store's ids (id, the kappa run, a continuation's run).
std::vector<std::string> rows_without_ids(const std::string& csv) {
  std::vector<std::string> lines;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::vector<std::string> columns;
  {
    std::istringstream h(lines.at(0));
    for (std::string cell; std::getline(h, cell, ',');) columns.push_back(cell);
  }
  std::vector<std::string> out;
  for (const std::string& line : lines) {  // no quoted commas in these rows
    std::istringstream l(line);
    std::string kept;
    std::size_t c = 0;
    for (std::string cell; std::getline(l, cell, ','); ++c)
      if (c < columns.size() && columns[c] != "id" && columns[c] != "group.kappa_run" && columns[c] != "result.continues_run")
        kept += cell + ",";
    out.push_back(kept);
  }
  return out;
}

}  // namespace

TEST_CASE("an export imported into another store exports the same runs again, with that store's ids",
          "[unit][store]") {
  const fs::path first_db = store_from_dump("store_schema0.sql", "suffosion_test_import_from.sqlite");
  data::ResultsStore first(first_db.string());
  first.set_analysis(1, "stable cavity", 1.0, "test", "the cavity's rule", {{"porosity", 0.2}});
  // A continuation of run 1 in its folder, run 3.
  const std::int64_t continued = first.begin_run("c", "sinkhole", first.scene(1), 1, "test", first.runs()[0].out_dir);
  first.end_run(continued, "finished", "", 2.0, {{"bond_strength_n_m", first.results(1).at("bond_strength_n_m")}});
  first.note_continuation(continued, 1);
  const data::ExportGroups groups = data::kappa_of_run(first, 2);
  const std::string exported = data::export_runs_csv(first, &groups);

  // The other store already holds a run of its own: the imported runs take ids 2, 3 and 4.
  const fs::path db = fresh("suffosion_test_import_to.sqlite");
  data::ResultsStore store(db.string());
  store.begin_run("own", "sinkhole", "[fluid]\ninlet_pressure = 1.0\n", 7, "test", "/tmp/own");
  const auto n = data::import_export_csv(store, exported, "first.csv");
  CHECK(n.imported == 3);
  CHECK(n.already_held == 0);
  const std::vector<data::RunRow> runs = store.runs();
  REQUIRE(runs.size() == 4);
  CHECK(runs[0].imported_from.empty());
  CHECK(runs[1].imported_from == "first.csv, run 1");
  CHECK(runs[1].scene_hash == first.runs()[0].scene_hash);  // the run's own hash, not its rebuilt text's
  CHECK(runs[3].wall_s == 2.0);
  CHECK(store.results(4).at("continues_run") == 2.0);  // run 1 of the export is run 2 here
  CHECK(store.analysis(2).decided_by == "the cavity's rule");
  CHECK(store.parameters(2) == first.parameters(1));
  // The same rows again, kappa from the traction test (run 2 there, run 3 here), the own run first.
  const data::ExportGroups here = data::kappa_of_run(store, 3);
  std::vector<std::string> again = rows_without_ids(data::export_runs_csv(store, &here));
  const std::vector<std::string> before = rows_without_ids(exported);
  REQUIRE(again.size() == before.size() + 1);
  again.erase(again.begin() + 1);  // the own run's row
  CHECK(again == before);
  CHECK_THROWS_WITH(data::analyse_stored_run(store, runs[1], runs[1].out_dir), Catch::Contains("was imported from first.csv"));
  CHECK(data::last_run_in(store, runs, runs[1].out_dir) == nullptr);  // its folder was another store's

  // Imported again: nothing added.
  const auto twice = data::import_export_csv(store, exported, "first.csv");
  CHECK(twice.imported == 0);
  CHECK(twice.already_held == 3);
  CHECK(store.runs().size() == 4);
}

TEST_CASE("a malformed export is refused with its line and column, and nothing is imported", "[unit][store]") {
  const fs::path first_db = store_from_dump("store_schema0.sql", "suffosion_test_import_bad.sqlite");
  const std::string good = data::export_runs_csv(data::ResultsStore(first_db.string()));
  const std::size_t header_end = good.find('\n');
  const std::string header = good.substr(0, header_end), rows = good.substr(header_end + 1);
  const auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "the file is empty"},
      {replaced(header, "scene_hash,", "") + "\n" + rows, "the column scene_hash is missing"},
      {replaced(header, ",name,", ",nom,") + "\n" + rows, "\"nom\" is not one an export has"},
      {header + ",scene.run.duration\n" + rows, "appears twice"},
      {header + "\n" + rows.substr(0, rows.find('\n')) + ",1\n", "fields, the header"},
      {header + "\n" + replaced(rows, ",finished,", ",done,"), "\"done\" is not a run's status"},
      {header + "\n" + replaced(rows, ",205,", ",many,"), "\"many\" is not a number"},
      {header + "\n" + replaced(rows, ",sinkhole,", ",\"sinkhole,"), "a quoted field is not closed"},
  };
  for (const auto& [csv, problem] : cases) {
    const fs::path db = fresh("suffosion_test_import_bad_to.sqlite");
    data::ResultsStore store(db.string());
    CHECK_THROWS_WITH(data::import_export_csv(store, csv, "bad.csv"), Catch::Contains(problem) && Catch::Contains("bad.csv"));
    CHECK(store.runs().empty());
  }
}
