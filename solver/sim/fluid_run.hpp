#pragma once
// The run loop of a fluid-only scene: build the lattice from the scene, step it, write the outputs the scene
// asks for (VTK series, PNG of the speed, probe CSV), and a summary. A run that goes unstable writes
// FAILED.txt with the step, place and reason, and moves its partial frames to failed_partial/, so that
// nothing of it looks like a valid result.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "solver/scene/fluid_scene.hpp"

namespace suffosion::sim {

struct FluidRunOptions {
  std::string out_dir = "out";
  bool progress = false;  // a progress line on stderr (only on a terminal)
};

struct SideFlux {
  std::string side;
  double flux_si = 0.0;  // m^2/s per unit thickness, positive into the domain
};

struct FluidRunResult {
  std::string status;   // "finished" or "failed"
  std::string message;  // the reason of a failure
  std::int64_t steps = 0;
  double simulated_si = 0.0;
  double wall_s = 0.0;
  double mflups = 0.0;          // million fluid-node updates per second
  double max_speed_si = 0.0;    // m/s
  double reynolds = 0.0;        // max speed x grain diameter / viscosity
  double mass_drift = 0.0;      // relative change of the fluid mass over the run
  std::vector<SideFlux> fluxes;
  std::string unit_note;        // what the lattice-speed raise chose, if it happened
};

FluidRunResult run_fluid_scene(scene::FluidScene scene, const FluidRunOptions& options, std::ostream& log);

}  // namespace suffosion::sim
