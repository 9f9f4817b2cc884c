// Coupled LBM-DEM throughput on the paper's full scene: 40 cm x 25 cm at dx = 0.3 mm (1333 x 833 nodes),
// a bonded sample of about 6300 grains (40 cm x 13.5 cm, r = 1.2-1.8 mm) on a bottom wall with a 4.5 cm
// orifice above a 6 cm conduit, 1 kPa at the top and 0 at the conduit's bottom. Prints LBM steps per second,
// the split between mapping, fluid, forces and grains, the ratio to the pure-fluid step with the same
// (frozen) solid mask, and that mask's step as fixed solids (what the grains' moving links cost); JSON with
// --json FILE (default bench_coupled.json). --interpolated: Bouzidi
// bounce-back on the grains' links (lbm::LatticeConfig::interpolated_bounce_back). --float: float storage
// of the populations (the scenes' lattice.precision = "float"; the grains stay in double).
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "core/timer.hpp"
#include "coupling/coupler.hpp"
#include "scene/packing.hpp"
#include "units/unit_system.hpp"

using namespace suffosion;

namespace {

template <class T>
void bench(bool interpolated, const std::string& json_path) {
  const char* precision = sizeof(T) == sizeof(float) ? "float" : "double";
  units::UnitInputs in;  // the paper's: d = 3 mm at 10 nodes, c = 10 m/s, nu = 4e-5 m^2/s
  in.pressure_scale_si = 1000.0;
  in.velocity_scale_si = 0.5;
  const units::UnitSystem u(in);
  u.check();
  const double L = 0.40, conduit = 0.06, wall = 0.003, H = 0.135, orifice = 0.045;
  const double floor_y = conduit + wall;
  scene::PackingSpec spec;
  spec.length = L;
  spec.height = H;
  spec.dem = scene::cover_soil_laws(u.dt_si() / 2, 10.0);
  scene::PackingReport report;
  const dem::DemSystem sample = scene::make_packing(spec, &report);
  dem::Grains g = sample.grains();
  for (double& y : g.y) y += floor_y;
  dem::DemConfig cfg = spec.dem;
  cfg.fluid_density = 1000.0;
  std::vector<dem::Wall> walls = {{0.0, floor_y, 0.5 * (L - orifice), floor_y},
                                  {0.5 * (L + orifice), floor_y, L, floor_y},
                                  {0.0, floor_y, 0.0, 0.25},
                                  {L, floor_y, L, 0.25}};
  dem::DemSystem dem(g, walls, cfg);
  const std::size_t bonds = dem.bond_contacts(0.05);

  lbm::LatticeConfig lc;
  lc.nx = 1333;
  lc.ny = 833;
  lc.omega_plus = u.omega_plus();
  lc.omega_minus = u.omega_minus();
  lc.interpolated_bounce_back = interpolated;
  lc.sides[3].type = lbm::SideType::pressure;
  lc.sides[3].density = 1.0 + u.pressure_to_density(1000.0);
  lc.sides[2].type = lbm::SideType::pressure;
  lc.sides[2].density = 1.0;
  lbm::Lattice<T> lattice(lc);
  const int wall_row0 = int(conduit / u.dx_si()), wall_row1 = int(floor_y / u.dx_si());
  for (int y = wall_row0; y < wall_row1; ++y)
    for (int x = 0; x < lc.nx; ++x) {
      const double px = (x + 0.5) * u.dx_si();
      if (std::abs(px - 0.5 * L) > 0.5 * orifice) lattice.set_solid(x, y, true);
    }
  lattice.initialise(1.0, 0.0, 0.0);
  coupling::CouplingConfig cc;
  cc.dx_si = u.dx_si();
  cc.dt_si = u.dt_si();
  cc.origin_x_si = cc.origin_y_si = 0.5 * u.dx_si();
  coupling::Coupler<T> coupler(lattice, dem, cc);
  for (int s = 0; s < 20; ++s) coupler.step();  // warm-up
  const coupling::CouplingTiming before = coupler.timing();
  const int steps = 100;
  Stopwatch clock;
  for (int s = 0; s < steps; ++s) coupler.step();
  const double coupled = clock.seconds() / steps;
  coupling::CouplingTiming t = coupler.timing();
  t.mapping -= before.mapping, t.topology -= before.topology, t.fluid -= before.fluid;
  t.forces -= before.forces, t.grains -= before.grains, t.repainted -= before.repainted;
  // The pure-fluid step with the same mask, frozen.
  clock.restart();
  for (int s = 0; s < steps; ++s) lattice.step();
  const double fluid_only = clock.seconds() / steps;
  const std::size_t links = lattice.boundary_links();
  // The same mask as fixed solids (no body owns a node): what the moving links cost over plain bounce-back.
  for (int y = 0; y < lc.ny; ++y)
    for (int x = 0; x < lc.nx; ++x) lattice.set_owner(x, y, -1);
  lattice.update_topology();
  clock.restart();
  for (int s = 0; s < steps; ++s) lattice.step();
  const double fixed_mask = clock.seconds() / steps;
  const double per_second = 1.0 / u.dt_si();
  std::printf("scene: %d x %d nodes, %zu grains, %zu bonds, %zu fluid nodes, %d threads, %s bounce-back, %s\n",
              lc.nx, lc.ny, dem.grains().size(), bonds, lattice.fluid_nodes(), omp_get_max_threads(),
              interpolated ? "interpolated" : "half-way", precision);
  std::printf("coupled step %.3f ms (%.1f steps/s): mapping %.3f, topology %.3f, fluid %.3f, forces %.3f, "
              "grains %.3f ms\n",
              1e3 * coupled, 1.0 / coupled, 1e3 * t.mapping / steps, 1e3 * t.topology / steps, 1e3 * t.fluid / steps,
              1e3 * t.forces / steps, 1e3 * t.grains / steps);
  std::printf("grains repainted per step: %.0f of %zu (the others stayed within their margin)\n", t.repainted / steps,
              dem.grains().size());
  std::printf("pure-fluid step with the same mask %.3f ms: ratio %.2f (target <= 1.5)\n", 1e3 * fluid_only,
              coupled / fluid_only);
  std::printf("the same mask as fixed solids %.3f ms (%zu boundary links)\n", 1e3 * fixed_mask, links);
  std::printf("one simulated second = %.0f steps: %.0f s of wall time (target <= 180 s)\n", per_second,
              per_second * coupled);
  std::ofstream js(json_path);
  js << "{\n  \"precision\": \"" << precision << "\", \"interpolated\": " << (interpolated ? "true" : "false") << ", \"grains\": " << dem.grains().size() << ", \"bonds\": " << bonds << ", \"threads\": " << omp_get_max_threads()
     << ",\n  \"coupled_step_s\": " << coupled << ", \"fluid_only_step_s\": " << fluid_only << ", \"fixed_mask_step_s\": " << fixed_mask << ", \"boundary_links\": " << links
     << ",\n  \"mapping_s\": " << t.mapping / steps << ", \"topology_s\": " << t.topology / steps
     << ", \"fluid_s\": " << t.fluid / steps
     << ", \"forces_s\": " << t.forces / steps << ", \"grains_s\": " << t.grains / steps
     << ", \"repainted_per_step\": " << t.repainted / steps
     << ",\n  \"ratio\": " << coupled / fluid_only << ", \"wall_s_per_simulated_s\": " << per_second * coupled << "\n}\n";
  std::printf("JSON: %s\n", json_path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path = "bench_coupled.json";
  bool interpolated = false, single = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0 && i + 1 < argc) json_path = argv[i + 1];
    if (std::strcmp(argv[i], "--interpolated") == 0) interpolated = true;
    if (std::strcmp(argv[i], "--float") == 0) single = true;
  }
  if (single)
    bench<float>(interpolated, json_path);
  else
    bench<double>(interpolated, json_path);
  return 0;
}
