// The atlas farm over MPI ranks (`mpirun -np N suffosion atlas`): (a) the results store's write rate, a
// finished run's rows (its begin, its scene's parameters, its end with 120 results) per second, beside the
// rate at which this disk completes fdatasync, the limit of any SQLite commit; (b) the speed-up of one atlas
// of 8 coupled runs (data/scenes/demo_sinkhole.toml, 0.1 s each, one thread a rank) from 1 to 2 simulating
// ranks (mpirun -np 2 and -np 3: rank 0 only coordinates), beside the serial program, each measured twice,
// alternately, the best kept; the machine's limit is min(ranks, cores). Prints a table and JSON
// (--json FILE, default bench_farm.json); --binary PATH names the program (default: ../app/suffosion beside
// this bench).
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "data/store/results_store.hpp"
#include "solver/core/timer.hpp"

using namespace suffosion;
namespace fs = std::filesystem;

namespace {

// Finished runs written to a fresh store per second: begin_run (with a resolved scene of 60 keys), end_run
// (120 results), as the farm's rank 0 does for every seed.
double store_runs_per_s(const fs::path& dir, int runs) {
  const fs::path file = dir / "write_rate.sqlite";
  fs::remove(file);
  data::ResultsStore store(file.string());
  std::string scene;
  for (int k = 0; k < 60; ++k) scene += "[table" + std::to_string(k % 6) + "]\nkey" + std::to_string(k) + " = 1.5e-3\n";
  std::map<std::string, double> results;
  for (int k = 0; k < 120; ++k) results["result_" + std::to_string(k)] = 0.1 * k;
  Stopwatch t;
  for (int k = 0; k < runs; ++k) {
    const std::int64_t id = store.begin_run("bench", "sinkhole", scene, k + 1, "bench", (dir / "run").string());
    store.end_run(id, "finished", "", 1.0, results);
  }
  return runs / t.seconds();
}

// fdatasync calls completed per second on a 4 KiB write in `dir`: what a commit to this disk can reach.
double fdatasyncs_per_s(const fs::path& dir) {
  const fs::path file = dir / "fdatasync.bin";
  const int fd = ::open(file.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
  if (fd < 0) return 0.0;
  std::vector<char> block(4096, 'x');
  int syncs = 0;
  Stopwatch t;
  while (t.seconds() < 1.0) {
    if (::pwrite(fd, block.data(), block.size(), 0) != ssize_t(block.size()) || ::fdatasync(fd) != 0) break;
    ++syncs;
  }
  const double rate = syncs / t.seconds();
  ::close(fd);
  fs::remove(file);
  return rate;
}

// Wall seconds of one atlas run of `spec` into a fresh folder and store, under `launcher` ("" for none).
double atlas_seconds(const std::string& binary, const std::string& launcher, const fs::path& spec, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string command = "OMP_NUM_THREADS=1 " + launcher + binary + " atlas " + spec.string() + " --out " +
                              (dir / "out").string() + " --store " + (dir / "store.sqlite").string() + " > " +
                              (dir / "log.txt").string() + " 2>&1";
  Stopwatch t;
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "bench_farm: `%s` failed; its output: %s\n", command.c_str(), (dir / "log.txt").c_str());
    std::exit(1);
  }
  return t.seconds();
}

struct Figure {
  std::string launch;
  int simulating_ranks;
  double wall_s, runs_per_s, speed_up, limit;
};

}  // namespace

int main(int argc, char** argv) {
  std::string json_path = "bench_farm.json";
  std::string binary = (fs::absolute(argv[0]).parent_path() / ".." / "app" / "suffosion").lexically_normal().string();
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) json_path = argv[i + 1];
    if (std::strcmp(argv[i], "--binary") == 0) binary = argv[i + 1];
  }
  if (!fs::exists(binary)) {
    std::fprintf(stderr, "bench_farm: no program at %s: build it, or give --binary PATH\n", binary.c_str());
    return 1;
  }
  if (std::system("mpirun --version > /dev/null 2>&1") != 0) {
    std::fprintf(stderr, "bench_farm: no mpirun on the PATH: install openmpi-bin (./setup.sh test does)\n");
    return 1;
  }
  const fs::path dir = fs::temp_directory_path() / "suffosion_bench_farm";
  fs::remove_all(dir);
  fs::create_directories(dir);

  // (a) The store.
  const int store_runs = 200;
  const double write_rate = store_runs_per_s(dir, store_runs);
  const double sync_rate = fdatasyncs_per_s(dir);

  // (b) The farm: 2 points x 4 seeds of the demo scene, coupled, 0.1 s each.
  const fs::path spec = dir / "farm.toml";
  std::ofstream(spec) << "schema = \"suffosion.atlas/1\"\n[atlas]\nname = \"bench_farm\"\nscene = \""
                      << SUFFOSION_SOURCE_DIR << "/data/scenes/demo_sinkhole.toml\"\n"
                      << "set = [\"run.duration=0.1\", \"output.png=false\", \"output.vtk=false\", \"output.interval=0\"]\n"
                      << "seeds = 4\nbudget = 8\nrounds = 0\n[[axis]]\nkey = \"sample.cohesion_number\"\nvalues = [5, 95]\n";
  const int runs = 8;
  const std::string mpirun = "mpirun --allow-run-as-root --oversubscribe -np ";
  const std::vector<std::pair<std::string, int>> launches = {{"", 1}, {mpirun + "2 ", 1}, {mpirun + "3 ", 2}};
  std::vector<double> best(launches.size(), 1e30);
  for (int rep = 0; rep < 2; ++rep)
    for (std::size_t k = 0; k < launches.size(); ++k)
      best[k] = std::min(best[k], atlas_seconds(binary, launches[k].first, spec, dir / ("farm_" + std::to_string(k))));
  const int cores = int(std::thread::hardware_concurrency());
  std::vector<Figure> figures;
  for (std::size_t k = 0; k < launches.size(); ++k) {
    const int ranks = launches[k].second;
    const std::string launch = launches[k].first.empty() ? "serial" : "mpirun -np " + std::to_string(ranks + 1);
    figures.push_back({launch, ranks, best[k], runs / best[k], best[1] / best[k], double(std::min(ranks, cores))});
  }

  std::printf("store: %d finished runs written at %.1f runs/s; this disk: %.0f fdatasync/s (4 KiB)\n", store_runs,
              write_rate, sync_rate);
  std::printf("farm: %d coupled runs of demo_sinkhole (0.1 s), one thread a rank, %d cores; best of 2, alternated\n\n",
              runs, cores);
  std::printf("%-14s %16s %10s %10s %10s %8s\n", "launch", "simulating ranks", "wall (s)", "runs/s", "speed-up", "limit");
  for (const Figure& f : figures)
    std::printf("%-14s %16d %10.2f %10.3f %10.2f %8.0f\n", f.launch.c_str(), f.simulating_ranks, f.wall_s, f.runs_per_s,
                f.speed_up, f.limit);
  std::ofstream js(json_path);
  js << "{\n  \"store_runs_per_s\": " << write_rate << ",\n  \"fdatasync_per_s\": " << sync_rate
     << ",\n  \"cores\": " << cores << ",\n  \"farm_runs\": " << runs << ",\n  \"figures\": [\n";
  for (std::size_t k = 0; k < figures.size(); ++k)
    js << "    {\"launch\": \"" << figures[k].launch << "\", \"simulating_ranks\": " << figures[k].simulating_ranks
       << ", \"wall_s\": " << figures[k].wall_s << ", \"runs_per_s\": " << figures[k].runs_per_s
       << ", \"speed_up\": " << figures[k].speed_up << ", \"limit\": " << figures[k].limit << "}"
       << (k + 1 < figures.size() ? ",\n" : "\n");
  js << "  ]\n}\n";
  std::printf("\nJSON: %s\n", json_path.c_str());
  fs::remove_all(dir);
  return 0;
}
