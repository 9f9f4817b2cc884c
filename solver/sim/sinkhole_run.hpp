#pragma once
// The run loop of a sinkhole scene: make the sample (dry deposition, trimmed, bonded), place it on the
// bottom wall, immerse it, couple it to the fluid, step, remove the grains that reach the conduit's bottom,
// and write the time series, pictures and VTK series the scene asks for. A run that goes unstable writes
// FAILED.txt and moves its partial outputs to failed_partial/; a continuation of a finished run that fails
// gives the folder back as that run left it (before_continuation/ in sinkhole_run.cpp).
#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include "solver/coupling/coupler.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "solver/sim/sinkhole_model.hpp"

namespace suffosion::sim {

struct SinkholeRunOptions {
  std::string out_dir = "out/sinkhole";
  bool progress = false;
  // Set from outside (a SIGINT/SIGTERM handler) to stop the run after the current step; the run then
  // writes what it has and reports status "interrupted".
  const std::atomic<bool>* stop = nullptr;
  std::int64_t stop_at_step = -1;  // > 0: stop there as if interrupted (a run done in pieces)
  // Continue from out_dir/checkpoint.bin (written at output.checkpoint_interval and when interrupted); the
  // scene must be the one the checkpoint was written with.
  bool resume = false;
};

// Wall time (s) a run spent writing its outputs, beside the coupled step's own split (coupling::CouplingTiming):
// the time series and profiles, the frames (pictures and VTK files), the checkpoints.
struct OutputTiming {
  double series = 0.0, frames = 0.0, checkpoints = 0.0;
};

struct SinkholeRunResult {
  std::string status, message;  // finished, failed or interrupted
  std::int64_t steps = 0;
  double simulated = 0.0, wall_s = 0.0;  // s; a failed run: the time it failed at
  std::size_t grains_initial = 0, grains_final = 0, bonds_initial = 0, bonds_broken = 0;
  double eroded_mass = 0.0;       // kg/m
  double surface_initial = 0.0, surface_final = 0.0;  // m above the floor, over the orifice zone
  double front_height = 0.0;      // m above the floor: highest broken bond over the orifice zone
  double bond_strength = 0.0;     // N/m
  std::size_t lattice_nodes = 0;  // 0: a dry scene, no lattice allocated
  coupling::CouplingTiming timing;
  OutputTiming output_timing;
};

SinkholeRunResult run_sinkhole_scene(scene::SinkholeScene scene, const SinkholeRunOptions& options, std::ostream& log);

// Removes from `dir` every file and folder a sinkhole run and its analysis write there (series, profiles,
// frames and their indices, the final state, the reports, failed_partial/ and before_continuation/), and
// nothing else: a run that replaces a finished one starts from an empty folder, with no old frame left
// beside its own. Returns how many entries went.
std::size_t remove_run_outputs(const std::string& dir);

// The model held in a run's checkpoint `file` (out_dir/checkpoint.bin), for a program that steps it on its
// own (the coupled benchmark on a run's state); the run's own records at the file's head are read past.
// SceneError when the checkpoint was written for another scene; T must be the scene's lattice precision.
template <class T>
std::unique_ptr<SinkholeModel<T>> model_from_checkpoint(const scene::SinkholeScene& scene, const std::string& file,
                                                        std::ostream& log);

}  // namespace suffosion::sim
