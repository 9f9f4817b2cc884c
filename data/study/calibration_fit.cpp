#include "data/study/calibration_fit.hpp"

#include <cstdio>
#include <cstring>

#include "solver/core/error.hpp"

namespace suffosion::data {

CalibrationFit calibration_fit(const ResultsStore& store, std::int64_t run, const std::string& where) {
  bool found = false;
  for (const RunRow& r : store.runs())
    if (r.id == run) {
      found = true;
      if (r.kind != "calibration" || r.status != "finished")
        throw SceneError(where, "run " + std::to_string(r.id) + " of " + store.path() + " is a " + r.status + " " +
                                    r.kind + " run, not a finished calibration",
                         "name a finished calibration (`suffosion runs` lists them)");
    }
  if (!found)
    throw SceneError(where, "no run " + std::to_string(run) + " in " + store.path(),
                     "name a calibration run of that store, or give --store");
  const auto results = store.results(run);
  const auto value = [&](const char* key) {
    const auto it = results.find(key);
    return it == results.end() ? double(NAN) : it->second;
  };
  CalibrationFit fit;
  fit.run = run;
  fit.store = store.path();
  fit.bond_strength = value("c_n_m");
  fit.seed_sd = value("c_seed_sd_n_m");
  fit.kappa = value("kappa");
  fit.mean_radius = value("mean_radius_m");
  fit.moment_arm = value("moment_arm_m");
  fit.damage_rate = value("damage_rate_per_s");
  fit.friction = value("friction");
  if (std::isnan(fit.mean_radius))  // a calibration row written by hand or by a test: its scene's sample.mean_radius
    for (const auto& [key, v] : store.parameters(run))
      if (key.size() >= 11 && key.compare(key.size() - 11, 11, "mean_radius") == 0) fit.mean_radius = v;
  if (!(fit.bond_strength > 0.0) || !(fit.mean_radius > 0.0))
    throw SceneError(where, "calibration run " + std::to_string(run) + " stored no fitted C or grain radius",
                     "run the calibration again with this version (`suffosion calibrate`)");
  return fit;
}

void resolve_bond_strength(scene::SinkholeScene& s, const ResultsStore& store) {
  if (s.calibration_run < 0) return;
  const std::string where = s.source + ": sample.calibration_run";
  const CalibrationFit fit = calibration_fit(store, s.calibration_run, where);
  if (std::abs(fit.mean_radius - s.mean_radius) > 1e-6 * s.mean_radius) {
    char problem[200];
    std::snprintf(problem, sizeof problem, "calibration run %lld was fitted on grains of r = %.4g m, the scene's are %.4g m",
                  static_cast<long long>(fit.run), fit.mean_radius, s.mean_radius);
    throw SceneError(where, problem, "set sample.mean_radius to the calibration's, or calibrate on the scene's grains");
  }
  char source[500];
  std::snprintf(source, sizeof source, "calibration run %lld: C = %.6g N/m%s", static_cast<long long>(fit.run),
                fit.bond_strength, std::isnan(fit.seed_sd) ? ", one seed" : "");
  if (!std::isnan(fit.seed_sd))
    std::snprintf(source + std::strlen(source), sizeof source - std::strlen(source), " +- %.2g over its seeds", fit.seed_sd);
  // C was fitted with the lab tests' bond law; a scene whose bonds bend or age otherwise uses it under another
  // law, which a reader of the run must see.
  const double arm = s.moment_arm > 0.0 ? s.moment_arm : s.mean_radius;
  const bool other_arm = !std::isnan(fit.moment_arm) && std::abs(fit.moment_arm - arm) > 1e-9 * arm;
  const bool other_damage = !std::isnan(fit.damage_rate) && fit.damage_rate != s.damage_rate;
  const bool other_friction = !std::isnan(fit.friction) && std::abs(fit.friction - s.friction) > 1e-9;
  if (other_arm || other_damage || other_friction)
    std::snprintf(source + std::strlen(source), sizeof source - std::strlen(source),
                  "; fitted with a bending arm of %.3g m, damage rate %.3g /s and friction %.3g, this scene has %.3g m, "
                  "%.3g /s and %.3g", fit.moment_arm, fit.damage_rate, fit.friction, arm, s.damage_rate, s.friction);
  s.given_bond_strength = fit.bond_strength;
  s.bond_strength_source = source;
  s.calibration_run = -1;
}

}  // namespace suffosion::data
