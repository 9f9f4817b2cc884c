// DEM throughput: grain-steps per second at 1 and 2 threads on a settled packing of about 7000
// polydisperse disks (40 cm x 15 cm, r = 1.2-1.8 mm) (a) without bonds, spring-dashpot contacts with
// tangential history (as LAMMPS hooke/history), (b) bonded with the yield surface and damage on, and (c) the
// unbonded packing tiled to 50 000 disks. Prints a table, the machine's bandwidth for context, and JSON
// (--json FILE, default bench_dem.json).
#include <omp.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "bench/bandwidth.hpp"
#include "solver/core/timer.hpp"
#include "solver/dem/system.hpp"
#include "solver/scene/packing.hpp"

using namespace suffosion;

namespace {

dem::DemConfig laws() { return scene::cover_soil_laws(1.5e-5, 10.0); }

struct Figure {
  std::string name;
  int threads;
  std::size_t grains;
  double grain_steps_per_s;
};

Figure measure(const std::string& name, const dem::DemSystem& prototype, int threads) {
  omp_set_num_threads(threads);
  dem::DemSystem s = prototype;
  s.run(200);  // warm-up
  double best = 1e30;
  const int steps = 500;
  for (int rep = 0; rep < 5; ++rep) {
    Stopwatch t;
    s.run(steps);
    best = std::min(best, t.seconds() / steps);
  }
  return {name, threads, s.grains().size(), double(s.grains().size()) / best};
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path = "bench_dem.json";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--json") == 0) json_path = argv[i + 1];
  scene::PackingSpec spec;
  spec.length = 0.40;
  spec.height = 0.15;
  spec.seed = 1;
  spec.dem = laws();
  spec.bond = false;
  scene::PackingReport report;
  const dem::DemSystem loose = scene::make_packing(spec, &report);
  std::printf("packing: %zu grains, solid fraction %.3f, deposited in %.2f s simulated, %.1f s wall\n", report.grains,
              report.solid_fraction, report.settle_time, report.wall_s);
  dem::DemConfig damaged = laws();
  damaged.bond.damage_rate = 1.0;
  dem::DemSystem bonded_damage(loose.grains(), scene::box_walls(spec.length, spec.height), damaged);
  const std::size_t bonds = bonded_damage.bond_contacts(spec.bond_gap);
  // 50 000 disks: the settled packing side by side.
  dem::Grains tiled;
  const int copies = int(50000 / loose.grains().size()) + 1;
  for (int c = 0; c < copies && tiled.size() < 50000; ++c)
    for (std::size_t k = 0; k < loose.grains().size() && tiled.size() < 50000; ++k)
      tiled.add(loose.grains().x[k] + c * spec.length, loose.grains().y[k], loose.grains().r[k], spec.dem.solid_density);
  const dem::DemSystem large(tiled, scene::box_walls(copies * spec.length, spec.height), laws());

  std::vector<Figure> figures;
  for (int threads : {1, 2}) {
    figures.push_back(measure("7000 unbonded, hooke/history", loose, threads));
    figures.push_back(measure("7000 bonded, damage on", bonded_damage, threads));
    figures.push_back(measure("50000 unbonded", large, threads));
  }
  const auto bw = suffosion::bench::measure_bandwidth(2);
  std::printf("bonds in (b): %zu; machine: triad %.1f GB/s, in-place %.1f GB/s (2 threads)\n\n", bonds, bw.triad_gb_s,
              bw.in_place_gb_s);
  std::printf("%-32s %8s %8s %22s\n", "case", "grains", "threads", "grain-steps per second");
  for (const auto& f : figures)
    std::printf("%-32s %8zu %8d %22.3e\n", f.name.c_str(), f.grains, f.threads, f.grain_steps_per_s);
  std::ofstream js(json_path);
  js << "{\n  \"packing_grains\": " << report.grains << ",\n  \"bonds\": " << bonds
     << ",\n  \"in_place_gb_s\": " << bw.in_place_gb_s << ",\n  \"figures\": [\n";
  for (std::size_t k = 0; k < figures.size(); ++k)
    js << "    {\"case\": \"" << figures[k].name << "\", \"grains\": " << figures[k].grains
       << ", \"threads\": " << figures[k].threads << ", \"grain_steps_per_s\": " << figures[k].grain_steps_per_s << "}"
       << (k + 1 < figures.size() ? ",\n" : "\n");
  js << "  ]\n}\n";
  std::printf("\nJSON: %s\n", json_path.c_str());
  return 0;
}
