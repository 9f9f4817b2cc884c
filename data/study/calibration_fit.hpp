#pragma once
// The bond strength a finished calibration of the store fitted (suffosion calibrate), and what turns it into
// a macroscopic cohesion: read by a sinkhole scene's sample.calibration_run and a site's cover.calibration_run.
#include <cmath>
#include <cstdint>
#include <string>

#include "data/store/results_store.hpp"
#include "solver/scene/sinkhole_scene.hpp"

namespace suffosion::data {

struct CalibrationFit {
  std::int64_t run = -1;
  double bond_strength = NAN;  // C, N/m: the fit
  double seed_sd = NAN;        // C's spread over the calibration's seeds, N/m (NaN: one seed)
  double kappa = NAN;          // c d / C of its simulated traction tests (NaN: not measured)
  double mean_radius = NAN;    // m, of its samples' grains
  double moment_arm = NAN;     // m, of its bonds' bending threshold C_m = arm C (NaN: not stored)
  double damage_rate = NAN;    // 1/s, of its bonds' subcritical damage (0: none; NaN: not stored)
  double friction = NAN;       // the contacts' friction it was fitted with (or fitted)
  std::string store;           // the store's path
};

// The fit of calibration `run`; SceneError at `where` (the key that named it) when the store has no such
// run, the run is not a finished calibration, or it stored no C or grain radius.
CalibrationFit calibration_fit(const ResultsStore& store, std::int64_t run, const std::string& where);

// A scene with sample.calibration_run: its C becomes the calibration's (given_bond_strength, with its source
// for the resolved scene, which also names a bond law that differs from the lab tests': another bending arm
// or damage), and calibration_run is cleared, so that the resolved scene reads back without the store. Refuses a calibration made on grains of another radius (C per metre of thickness is not transferable
// across grain sizes: c = kappa C / d). A scene without it is left as it is.
void resolve_bond_strength(scene::SinkholeScene& s, const ResultsStore& store);

}  // namespace suffosion::data
