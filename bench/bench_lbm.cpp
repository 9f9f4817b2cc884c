// LBM throughput on the paper's full domain (40 cm x 25 cm at dx = 0.3 mm: 1333 x 833 nodes), at 1 and 2
// threads, float and double, (a) without solid and (b) with the solid mask of a grain packing over the
// sample's height; each figure against its roofline = in-place bandwidth / bytes per fluid-node update.
// MFLUPS counts fluid nodes, the work the physics needs; "domain MLUPS" counts every node of the domain
// (the step rate times its size), the figure plain kernels that sweep solid nodes too are quoted in.
// --smagorinsky C adds the packing cases with the Smagorinsky subgrid viscosity (its cost: a square root
// and two divisions per node). Prints a table and writes the figures as JSON (--json FILE, default
// bench_lbm.json).
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "bench/bandwidth.hpp"
#include "solver/core/timer.hpp"
#include "solver/lbm/lattice.hpp"

using namespace suffosion;

namespace {

constexpr int nx = 1333, ny = 833;

// Grains of 10 nodes mean diameter (radii uniform in [0.8, 1.2] x 5 nodes) on a jittered triangular
// lattice of spacing 1.05 d filling the sample's 13.5 cm (450 rows) above the bottom, drawn solid at 0.8
// of their radius, as the coupling draws them. Returns the solid fraction within the sample's rows.
std::vector<std::uint8_t> packing_mask(double& sample_solid_fraction) {
  std::vector<std::uint8_t> solid(std::size_t(nx) * ny, 0);
  std::mt19937_64 rng(42);
  auto uniform = [&] { return double(rng() >> 11) * 0x1.0p-53; };
  const double d = 10.0, spacing = 1.05 * d, sample_rows = 450.0;
  const double row_height = spacing * std::sqrt(3.0) / 2.0;
  for (int row = 0; (row + 0.5) * row_height < sample_rows; ++row)
    for (int col = 0; col * spacing < nx; ++col) {
      const double cx = col * spacing + (row % 2 ? 0.5 * spacing : 0.0) + 0.1 * d * (2 * uniform() - 1);
      const double cy = (row + 0.5) * row_height + 0.1 * d * (2 * uniform() - 1);
      const double r = 0.8 * 0.5 * d * (0.8 + 0.4 * uniform());
      for (int y = std::max(0, int(cy - r) - 1); y <= std::min(ny - 1, int(cy + r) + 1); ++y)
        for (int x = std::max(0, int(cx - r) - 1); x <= std::min(nx - 1, int(cx + r) + 1); ++x)
          if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= r * r)
            solid[std::size_t(y) * nx + std::size_t(x)] = 1;
    }
  std::size_t count = 0;
  for (int y = 0; y < int(sample_rows); ++y)
    for (int x = 0; x < nx; ++x) count += solid[std::size_t(y) * nx + std::size_t(x)];
  sample_solid_fraction = double(count) / (sample_rows * nx);
  return solid;
}

struct Figure {
  std::string precision, mask;
  double smagorinsky;
  int threads;
  double mflups;        // fluid-node updates per second / 1e6
  double mlups_domain;  // all nodes of the domain per second / 1e6 (the step rate x domain size)
  double roofline_mflups;
  double fraction;          // fluid-node updates against the roofline (the honest measure)
  double domain_fraction;   // all domain nodes per second against the roofline
  std::size_t links;  // bounce-back links handled apart from the sweep
  // Nodes the sweep reads and writes (Lattice::swept_nodes), as a fraction of the domain. Each moves
  // bytes_per_update(), so this sweep reaches at most roofline x fluid / swept fluid-node updates per second:
  // with swept near 1, the domain fraction is the fraction of that bound.
  double swept;
};

template <class T>
Figure measure(int threads, const std::vector<std::uint8_t>* mask, double in_place_gb_s, double smagorinsky = 0.0) {
  omp_set_num_threads(threads);
  lbm::LatticeConfig c;
  c.nx = nx;
  c.ny = ny;
  c.omega_plus = 1.0 / 0.54;
  c.omega_minus = lbm::omega_minus_from_magic(c.omega_plus, 3.0 / 16.0);
  c.smagorinsky = smagorinsky;
  for (auto& s : c.sides) s.type = lbm::SideType::periodic;
  lbm::Lattice<T> lat(c);
  if (mask)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        if ((*mask)[std::size_t(y) * nx + std::size_t(x)]) lat.set_solid(x, y, true);
  lat.initialise(1.0, 0.01, 0.0);
  for (int s = 0; s < 20; ++s) lat.step();  // warm-up
  double best = 1e30;
  const int steps = 50;
  for (int rep = 0; rep < 12; ++rep) {  // best of 12: this machine is shared, its timings move
    Stopwatch t;
    for (int s = 0; s < steps; ++s) lat.step();
    best = std::min(best, t.seconds() / steps);
  }
  Figure f;
  f.precision = sizeof(T) == 4 ? "float" : "double";
  f.mask = mask ? "packing" : "empty";
  f.smagorinsky = smagorinsky;
  f.threads = threads;
  f.mflups = double(lat.fluid_nodes()) / best / 1e6;
  f.mlups_domain = double(nx) * ny / best / 1e6;
  f.roofline_mflups = in_place_gb_s * 1e9 / double(lbm::Lattice<T>::bytes_per_update()) / 1e6;
  f.fraction = f.mflups / f.roofline_mflups;
  f.domain_fraction = f.mlups_domain / f.roofline_mflups;
  f.links = lat.boundary_links();
  f.swept = double(lat.swept_nodes()) / (double(nx) * ny);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path = "bench_lbm.json";
  double smagorinsky = 0.0;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) json_path = argv[i + 1];
    if (std::strcmp(argv[i], "--smagorinsky") == 0) smagorinsky = std::atof(argv[i + 1]);
  }
  double solid_fraction = 0;
  const std::vector<std::uint8_t> mask = packing_mask(solid_fraction);
  std::printf("LBM bench: %d x %d nodes; packing mask solid fraction %.3f over the sample's 450 rows, %.3f overall\n",
              nx, ny, solid_fraction, solid_fraction * 450.0 / ny);
  std::vector<Figure> figures;
  std::vector<suffosion::bench::Bandwidth> bandwidth;
  for (int threads : {1, 2}) {
    const auto bw = suffosion::bench::measure_bandwidth(threads);
    bandwidth.push_back(bw);
    std::printf("threads %d: triad %.1f GB/s, in-place %.1f GB/s\n", threads, bw.triad_gb_s, bw.in_place_gb_s);
    figures.push_back(measure<double>(threads, nullptr, bw.in_place_gb_s));
    figures.push_back(measure<double>(threads, &mask, bw.in_place_gb_s));
    figures.push_back(measure<float>(threads, nullptr, bw.in_place_gb_s));
    figures.push_back(measure<float>(threads, &mask, bw.in_place_gb_s));
    if (smagorinsky > 0.0) {
      figures.push_back(measure<double>(threads, &mask, bw.in_place_gb_s, smagorinsky));
      figures.push_back(measure<float>(threads, &mask, bw.in_place_gb_s, smagorinsky));
    }
  }
  std::printf("\n%8s %8s %6s %8s %10s %12s %10s %14s %10s %10s %8s\n", "storage", "mask", "C_s", "threads", "MFLUPS",
              "roofline", "fraction", "domain MLUPS", "fraction", "links", "swept");
  for (const auto& f : figures)
    std::printf("%8s %8s %6.2f %8d %10.1f %12.1f %9.1f%% %14.1f %9.1f%% %10zu %7.1f%%\n", f.precision.c_str(),
                f.mask.c_str(), f.smagorinsky, f.threads, f.mflups, f.roofline_mflups, 100 * f.fraction,
                f.mlups_domain, 100 * f.domain_fraction, f.links, 100 * f.swept);
  std::printf("\nswept: the nodes the sweep reads and writes (the fluid ones and the solid gaps its spans are joined "
              "across), of the domain; at most roofline x fluid / swept fluid-node updates per second are possible\n");
  std::ofstream js(json_path);
  js << "{\n  \"domain\": [" << nx << ", " << ny << "],\n  \"packing_solid_fraction\": " << solid_fraction
     << ",\n  \"bandwidth\": [";
  for (std::size_t k = 0; k < bandwidth.size(); ++k)
    js << (k ? ", " : "") << "{\"threads\": " << k + 1 << ", \"triad_gb_s\": " << bandwidth[k].triad_gb_s
       << ", \"in_place_gb_s\": " << bandwidth[k].in_place_gb_s << "}";
  js << "],\n  \"figures\": [\n";
  for (std::size_t k = 0; k < figures.size(); ++k) {
    const auto& f = figures[k];
    js << "    {\"precision\": \"" << f.precision << "\", \"mask\": \"" << f.mask << "\", \"smagorinsky\": " << f.smagorinsky
       << ", \"threads\": " << f.threads
       << ", \"mflups\": " << f.mflups << ", \"domain_mlups\": " << f.mlups_domain
       << ", \"roofline_mflups\": " << f.roofline_mflups << ", \"fraction\": " << f.fraction
       << ", \"domain_fraction\": " << f.domain_fraction
       << ", \"bounce_back_links\": " << f.links << ", \"swept_fraction\": " << f.swept << "}"
       << (k + 1 < figures.size() ? ",\n" : "\n");
  }
  js << "  ]\n}\n";
  std::printf("\nJSON: %s\n", json_path.c_str());
  return 0;
}
