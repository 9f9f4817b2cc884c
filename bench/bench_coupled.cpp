// Coupled LBM-DEM throughput on the paper's full scene: 40 cm x 25 cm at dx = 0.3 mm (1333 x 833 nodes),
// a bonded sample of about 6300 grains (40 cm x 13.5 cm, r = 1.2-1.8 mm) on a bottom wall with a 4.5 cm
// orifice above a 6 cm conduit, 1 kPa at the top and 0 at the conduit's bottom. Prints LBM steps per second,
// the split between mapping, fluid, forces and grains, the ratio to the pure-fluid step with the same
// (frozen) solid mask, and that mask's step as fixed solids (what the grains' moving links cost); beside
// them this machine's in-place bandwidth measured in the same run and the pure-fluid step's fraction of its
// roofline (bandwidth / bytes per swept node), so that a slow spell of the shared machine shows as such;
// last, the floor of the coupled step (the fluid at that roofline plus the grains' step as measured) with
// this layout and with a fluid-only one, in wall seconds per simulated second: how far a target can go.
// JSON with --json FILE (default bench_coupled.json).
//   --interpolated: Bouzidi bounce-back on the grains' links (lbm::LatticeConfig::interpolated_bounce_back).
//   --float: float storage of the populations (the scenes' lattice.precision = "float"; grains in double).
//   --scene FILE [--checkpoint FILE]: the run's own model instead of the built-in replica: the scene as
//     `suffosion run` makes it (its pressure ramp, erosion, precision and link scheme), from its start or from
//     a checkpoint a run of that scene wrote (out_dir/checkpoint.bin): the state of an eroding cover.
//   --set KEY=VALUE (with --scene, repeatable): a scene key set as `suffosion run --set` sets it, e.g. the
//     atlas's screening lattice (lattice.nodes_per_diameter=7 dem.substeps=3 ...) on the paper's scene.
//   --threads N: OpenMP threads (default: OMP_NUM_THREADS, else every core); the atlas runs one a run.
//   --steps N: the number of timed steps (default 100; more for a profile of the coupled step).
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "bench/bandwidth.hpp"
#include "solver/core/error.hpp"
#include "solver/core/timer.hpp"
#include "solver/coupling/coupler.hpp"
#include "solver/scene/packing.hpp"
#include "solver/sim/sinkhole_run.hpp"
#include "solver/units/unit_system.hpp"

using namespace suffosion;

namespace {

struct Options {
  std::string json_path = "bench_coupled.json", scene, checkpoint;
  scene::Settings settings;  // --set KEY=VALUE over the --scene file
  bool interpolated = false, single = false;
  int steps = 100;
  int threads = 0;  // 0: OpenMP's default
};

// Times `step` (one coupled step of `coupler` on `lattice`) over opt.steps steps after 20 of warm-up, then the
// lattice alone with the mask it was left with, then that mask as fixed solids; prints and writes the figures.
template <class T, class Step>
void measure(const char* what, Step&& step, const coupling::Coupler<T>& coupler, lbm::Lattice<T>& lattice,
             const dem::DemSystem& dem, double dt_si, bool interpolated, const Options& opt) {
  const char* precision = sizeof(T) == sizeof(float) ? "float" : "double";
  const int threads = omp_get_max_threads();
  for (int s = 0; s < 20; ++s) step();  // warm-up
  const coupling::CouplingTiming before = coupler.timing();
  const std::size_t rebuilds_before = dem.neighbour_rebuilds();
  const std::int64_t dem_steps_before = dem.steps();
  const int steps = opt.steps;
  Stopwatch clock;
  for (int s = 0; s < steps; ++s) step();
  const double coupled = clock.seconds() / steps;
  coupling::CouplingTiming t = coupler.timing();
  t.mapping -= before.mapping, t.topology -= before.topology, t.fluid -= before.fluid;
  t.forces -= before.forces, t.grains -= before.grains, t.repainted -= before.repainted;
  t.removal -= before.removal, t.removals -= before.removals;
  const std::size_t grains = dem.grains().size(), bonds = dem.intact_bonds();
  // DEM steps per neighbour-list rebuild during the timed steps; 0 when the lists were not rebuilt.
  const std::size_t rebuilds = dem.neighbour_rebuilds() - rebuilds_before;
  const double dem_steps_per_rebuild = rebuilds ? double(dem.steps() - dem_steps_before) / double(rebuilds) : 0.0;
  // The pure-fluid step with the same mask, frozen, its bodies held at rest: the same links and the same
  // work, without the grains' last velocities driving the fluid at walls that no longer move (over a
  // thousand steps of the collapse that drove a jet past the lattice's velocity limit).
  for (lbm::Body& b : lattice.bodies()) b.ux = b.uy = b.omega = 0.0;
  clock.restart();
  for (int s = 0; s < steps; ++s) lattice.step();
  const double fluid_only = clock.seconds() / steps;
  const std::size_t links = lattice.boundary_links(), swept = lattice.swept_nodes();
  // The same mask as fixed solids (no body owns a node): what the moving links cost over plain bounce-back.
  for (int y = 0; y < lattice.ny(); ++y)
    for (int x = 0; x < lattice.nx(); ++x) lattice.set_owner(x, y, -1);
  lattice.update_topology();
  clock.restart();
  for (int s = 0; s < steps; ++s) lattice.step();
  const double fixed_mask = clock.seconds() / steps;
  // The machine's limit in this run: the sweep moves 2 x 9 values per swept node (AA pattern, in place).
  const bench::Bandwidth bw = bench::measure_bandwidth(threads);
  const bench::Latency lat = bench::measure_latency(threads);
  const double bytes_per_node = 18.0 * sizeof(T);
  const double roofline_step = double(swept) * bytes_per_node / (bw.in_place_gb_s * 1e9);
  const double per_second = 1.0 / dt_si;
  // Floors of the coupled step on this machine now: the fluid at its roofline plus the grains as measured
  // (the DEM is bound by arithmetic, not by memory), with no mapping, topology or moving-link work. The
  // dense layout moves 2 x 9 values per swept node; a fluid-only layout (the populations of the fluid nodes
  // alone) would move them per fluid node, and its floor is counted without the neighbour indices it would
  // read (AA pattern with indirect addressing: eight 4-byte indices on every other step). Both are lower
  // bounds: no layout does its links for free.
  const double grains_step = t.grains / steps;
  const double dense_floor = roofline_step + grains_step;
  const double fluid_only_floor =
      double(lattice.fluid_nodes()) * bytes_per_node / (bw.in_place_gb_s * 1e9) + grains_step;
  std::printf("scene: %s; %d x %d nodes, %zu grains, %zu intact bonds, %zu fluid nodes (%zu swept), threads: %d, "
              "%s bounce-back, %s\n",
              what, lattice.nx(), lattice.ny(), grains, bonds, lattice.fluid_nodes(), swept, threads,
              interpolated ? "interpolated" : "half-way", precision);
  std::printf(
      "coupled step %.3f ms (%.1f steps/s): mapping %.3f, topology %.3f, fluid %.3f, forces %.3f, "
      "grains %.3f, eroded grains' removal %.3f ms (%.0f removals)\n",
      1e3 * coupled, 1.0 / coupled, 1e3 * t.mapping / steps, 1e3 * t.topology / steps, 1e3 * t.fluid / steps,
      1e3 * t.forces / steps, 1e3 * t.grains / steps, 1e3 * t.removal / steps, t.removals);
  std::printf("grains repainted per step: %.0f of %zu (the others stayed within their margin)\n", t.repainted / steps,
              grains);
  if (rebuilds)
    std::printf("the grains' neighbour lists rebuilt every %.1f DEM steps\n", dem_steps_per_rebuild);
  else
    std::printf("the grains' neighbour lists were not rebuilt during the timed steps\n");
  std::printf("pure-fluid step with the same mask %.3f ms: ratio %.2f (target <= 1.25)\n", 1e3 * fluid_only,
              coupled / fluid_only);
  std::printf("the same mask as fixed solids %.3f ms (%zu boundary links)\n", 1e3 * fixed_mask, links);
  std::printf("this machine now: in-place bandwidth %.1f GB/s (triad %.1f) at %d threads: the pure-fluid step's "
              "roofline %.3f ms (%.0f B per swept node), the step at %.0f %% of it\n",
              bw.in_place_gb_s, bw.triad_gb_s, threads, 1e3 * roofline_step, bytes_per_node,
              100.0 * roofline_step / fluid_only);
  std::printf(
      "and its memory latency %.0f ns a dependent load (%.0f ns with %d threads each on its own chain): what "
      "bounds the mapping's and the topology's cold loads\n",
      lat.one_thread_ns, lat.loaded_ns, threads);
  std::printf("one simulated second = %.0f steps: %.0f s of wall time (the paper's dropout scene's target at 2 "
              "threads: <= 100 s in double, <= 65 s in float)\n",
              per_second, per_second * coupled);
  std::printf("its floor, the fluid at its roofline plus the grains as measured: %.0f s with this layout, %.0f s "
              "with a fluid-only layout (%zu fluid nodes, its neighbour indices not counted)\n",
              per_second * dense_floor, per_second * fluid_only_floor, lattice.fluid_nodes());
  std::ofstream js(opt.json_path);
  std::string quoted;  // the scene as a JSON string: its --set values may hold quotes
  for (const char* c = what; *c; ++c) {
    if (*c == '"' || *c == '\\') quoted += '\\';
    quoted += *c;
  }
  js << "{\n  \"scene\": \"" << quoted << "\", \"precision\": \"" << precision
     << "\", \"interpolated\": " << (interpolated ? "true" : "false") << ", \"grains\": " << grains
     << ", \"bonds\": " << bonds << ", \"threads\": " << threads << ",\n  \"coupled_step_s\": " << coupled
     << ", \"fluid_only_step_s\": " << fluid_only << ", \"fixed_mask_step_s\": " << fixed_mask
     << ", \"boundary_links\": " << links << ",\n  \"mapping_s\": " << t.mapping / steps
     << ", \"topology_s\": " << t.topology / steps << ", \"fluid_s\": " << t.fluid / steps
     << ", \"forces_s\": " << t.forces / steps << ", \"grains_s\": " << t.grains / steps
     << ", \"removal_s\": " << t.removal / steps << ", \"removals\": " << t.removals
     << ", \"repainted_per_step\": " << t.repainted / steps
     << ", \"dem_steps_per_neighbour_rebuild\": " << dem_steps_per_rebuild
     << ",\n  \"in_place_gb_s\": " << bw.in_place_gb_s << ", \"triad_gb_s\": " << bw.triad_gb_s
     << ", \"latency_ns\": " << lat.one_thread_ns << ", \"latency_loaded_ns\": " << lat.loaded_ns
     << ", \"swept_nodes\": " << swept << ", \"fluid_only_roofline_fraction\": " << roofline_step / fluid_only
     << ",\n  \"ratio\": " << coupled / fluid_only << ", \"wall_s_per_simulated_s\": " << per_second * coupled
     << ", \"floor_s_per_simulated_s\": " << per_second * dense_floor
     << ", \"fluid_only_layout_floor_s_per_simulated_s\": " << per_second * fluid_only_floor << "\n}\n";
  std::printf("JSON: %s\n", opt.json_path.c_str());
}

// The built-in replica of the paper's dropout scene: its sample, walls and pressures, held at 1 kPa from
// the first step (no ramp), so the timed steps fall in the start's pressure transient.
template <class T>
void bench_replica(const Options& opt) {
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
  dem.bond_contacts(0.05);

  lbm::LatticeConfig lc;
  lc.nx = 1333;
  lc.ny = 833;
  lc.omega_plus = u.omega_plus();
  lc.omega_minus = u.omega_minus();
  lc.interpolated_bounce_back = opt.interpolated;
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
  measure(
      "built-in replica, from its start", [&] { coupler.step(); }, coupler, lattice, dem, u.dt_si(), opt.interpolated,
      opt);
}

// The scene's own model, as `suffosion run` steps it, from its start or from a run's checkpoint.
template <class T>
void bench_scene(const scene::SinkholeScene& scene, const Options& opt) {
  std::ostringstream log;
  std::unique_ptr<sim::SinkholeModel<T>> model =
      opt.checkpoint.empty() ? std::make_unique<sim::SinkholeModel<T>>(scene, log)
                             : sim::model_from_checkpoint<T>(scene, opt.checkpoint, log);
  if (!model->coupler())
    throw SceneError(opt.scene, "a dry scene has no fluid to couple", "give a scene with physics.fluid = true");
  std::string sets;
  for (const std::string& kv : opt.settings) sets += " " + kv;
  char when[128];
  std::snprintf(when, sizeof when, " at t = %.4f s (step %lld)%s", model->time(),
                static_cast<long long>(model->steps()), opt.checkpoint.empty() ? ", fresh" : ", from its checkpoint");
  const std::string what = opt.scene + (sets.empty() ? "" : " with" + sets) + when;
  measure(
      what.c_str(), [&] { model->step(); }, *model->coupler(), *model->mutable_lattice(), model->dem(), model->dt(),
      model->scene().interpolated_bounce_back, opt);
}

void run(const Options& opt) {
  if (opt.scene.empty()) {
    if (opt.single)
      bench_replica<float>(opt);
    else
      bench_replica<double>(opt);
    return;
  }
  std::ifstream file(opt.scene);
  if (!file) throw IoError(opt.scene, "cannot read the scene file", "give the path of a sinkhole scene (.toml)");
  std::stringstream text;
  text << file.rdbuf();
  const scene::SinkholeScene scene = scene::read_sinkhole_scene(text.str(), opt.scene, opt.settings);
  if (scene.precision == "float")
    bench_scene<float>(scene, opt);
  else
    bench_scene<double>(scene, opt);
}

// A whole number above 0 written as such ("12"), else -1.
int whole_number(const char* text) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && v > 0 && v < 1000000000 ? int(v) : -1;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--json") == 0 && has_value) opt.json_path = argv[++i];
    else if (std::strcmp(argv[i], "--scene") == 0 && has_value) opt.scene = argv[++i];
    else if (std::strcmp(argv[i], "--checkpoint") == 0 && has_value) opt.checkpoint = argv[++i];
    else if (std::strcmp(argv[i], "--set") == 0 && has_value) opt.settings.push_back(argv[++i]);
    else if (std::strcmp(argv[i], "--threads") == 0 && has_value) opt.threads = whole_number(argv[++i]);
    else if (std::strcmp(argv[i], "--steps") == 0 && has_value)
      opt.steps = whole_number(argv[++i]);
    else if (std::strcmp(argv[i], "--interpolated") == 0) opt.interpolated = true;
    else if (std::strcmp(argv[i], "--float") == 0) opt.single = true;
    else {
      std::fprintf(stderr,
                   "bench_coupled: unknown option %s (options: --json FILE, --interpolated, --float, "
                   "--scene FILE, --set KEY=VALUE, --checkpoint FILE, --threads N, --steps N)\n",
                   argv[i]);
      return 2;
    }
  }
  if (opt.steps <= 0) {
    std::fprintf(stderr, "bench_coupled: --steps needs a whole number above 0\n");
    return 2;
  }
  if (opt.threads < 0) {
    std::fprintf(stderr, "bench_coupled: --threads needs a whole number above 0\n");
    return 2;
  }
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  if (!opt.settings.empty() && opt.scene.empty()) {
    std::fprintf(stderr, "bench_coupled: --set needs --scene, the scene file whose keys it sets\n");
    return 2;
  }
  if (!opt.checkpoint.empty() && opt.scene.empty()) {
    std::fprintf(stderr, "bench_coupled: --checkpoint needs --scene, the scene file the run was made from\n");
    return 2;
  }
  if (!opt.scene.empty() && (opt.interpolated || opt.single)) {
    std::fprintf(stderr, "bench_coupled: with --scene, the scene's lattice.precision and "
                         "lattice.interpolated_bounce_back apply; drop --float / --interpolated\n");
    return 2;
  }
  try {
    run(opt);
  } catch (const std::exception& e) {  // suffosion::Error says where, what and the fix
    std::fprintf(stderr, "bench_coupled: %s\n", e.what());
    return 1;
  }
  return 0;
}
