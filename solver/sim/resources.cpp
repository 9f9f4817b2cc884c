#include "solver/sim/resources.hpp"

#include <sys/statvfs.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "solver/core/error.hpp"

namespace suffosion::sim {

namespace {
// Measured on the paper's dropout scene at 10 nodes per diameter (see the header).
constexpr double resident_per_node_double = 283.0, population_bytes_saved_in_float = 36.0;
constexpr double vtk_per_node = 17.0, vtk_per_grain = 190.0, pictures_per_frame = 1.2e6;
constexpr double checkpoint_extra_per_node = 13.5, series_bytes = 1.0e6;
constexpr double node_step_low_s = 4.1e-9, node_step_high_s = 5.1e-9;  // 2 threads
constexpr double dem_grain_steps_per_s = 24.8e6;                           // a thread: LAMMPS-class DEM
}  // namespace

double expected_grains(double length, double height, double mean_radius, double radius_spread) {
  return 0.83 * length * height / (M_PI * mean_radius * mean_radius * (1.0 + radius_spread * radius_spread / 3.0));
}

RunResources estimate_resources(const scene::SinkholeScene& s, const units::UnitSystem* u, int threads) {
  RunResources r;
  r.threads = std::max(1, threads);
  r.grains = expected_grains(s.length, s.height, s.mean_radius, s.radius_spread);
  const double dt = u ? u->dt_si() : s.dem_time_step * s.dem_substeps;
  r.steps = std::ceil(s.duration / dt);
  r.frames = (s.output_interval > 0 ? std::floor(s.duration / s.output_interval) : 0.0) + 2.0;  // the first and the last
  const double sizeof_t = s.precision == "float" ? 4.0 : 8.0;
  if (u) {
    r.nodes = std::round(s.length / u->dx_si()) * std::round(s.total_height() / u->dx_si());
    r.memory_bytes = r.nodes * (resident_per_node_double - (sizeof_t < 8.0 ? population_bytes_saved_in_float : 0.0));
  }
  r.memory_bytes += r.grains * 2.0e3;  // grains, bonds, neighbour lists: a few kB a grain
  r.frame_bytes = (s.write_vtk ? r.nodes * vtk_per_node + r.grains * vtk_per_grain : 0.0) +
                  (s.write_png ? pictures_per_frame : 0.0);
  r.disk_bytes = r.frames * r.frame_bytes + series_bytes +
                 (s.keep_final_state ? r.nodes * (9.0 * sizeof_t + checkpoint_extra_per_node) + r.grains * 2.0e3 : 0.0);
  const double speedup = r.threads >= 2 ? 1.0 : 0.5;  // the figures are for 2 threads
  if (u) {
    r.wall_low_s = r.nodes * r.steps * node_step_low_s / speedup;
    r.wall_high_s = r.nodes * r.steps * node_step_high_s / speedup;
  } else {
    r.wall_low_s = r.wall_high_s = r.steps * s.dem_substeps * r.grains / (dem_grain_steps_per_s * std::min(r.threads, 2));
  }
  return r;
}

double machine_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? double(pages) * double(size) : INFINITY;
}

double free_disk_bytes(const std::string& folder) {
  std::filesystem::path p = std::filesystem::absolute(folder);
  while (!p.empty() && !std::filesystem::exists(p)) p = p.parent_path();  // the folder may not exist yet
  struct statvfs fs {};
  if (p.empty() || statvfs(p.c_str(), &fs) != 0) return INFINITY;
  return double(fs.f_bavail) * double(fs.f_frsize);
}

std::string bytes_text(double bytes) {
  char buffer[32];
  if (bytes >= 1e9) std::snprintf(buffer, sizeof buffer, "%.3g GB", bytes / 1e9);
  else std::snprintf(buffer, sizeof buffer, "%.3g MB", bytes / 1e6);
  return buffer;
}

void check_memory(const scene::SinkholeScene& s, const RunResources& r) {
  const double have = machine_memory_bytes();
  if (r.memory_bytes <= 0.8 * have) return;
  // Memory goes as the nodes, (L / dx) x (H / dx): the resolution that fits, and the sample's size.
  const double shrink = std::sqrt(0.8 * have / r.memory_bytes);
  char fix[300];
  std::snprintf(fix, sizeof fix,
                "lower lattice.nodes_per_diameter to %d or less (memory goes as its square), or shrink the sample "
                "(sample.length, sample.height); lattice.precision = \"float\" saves about 13 %%",
                int(std::floor(s.units.nodes_per_diameter * shrink)));
  throw SceneError(s.source + ": lattice.nodes_per_diameter",
                   "the run needs about " + bytes_text(r.memory_bytes) + " of memory (" +
                       std::to_string(std::llround(r.nodes)) + " lattice nodes) and this machine has " +
                       bytes_text(have),
                   fix);
}

void check_disk(const RunResources& r, const std::string& folder) {
  const double free = free_disk_bytes(folder);
  if (r.disk_bytes <= free) return;
  throw IoError(folder, "the run will write about " + bytes_text(r.disk_bytes) + " (" + bytes_text(r.frame_bytes) +
                            " a frame, " + std::to_string(std::llround(r.frames)) + " frames) and the disk has " +
                            bytes_text(free) + " free",
                "free disk space, or write fewer frames: output.vtk = false, a longer output.interval, or another --out");
}

}  // namespace suffosion::sim
