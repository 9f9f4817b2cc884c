// `suffosion assess`: a site file through the hazard module into a risk report, stored in the results store.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "data/store/results_store.hpp"
#include "hazard/assessment.hpp"
#include "reports/risk_report.hpp"
#include "solver/core/error.hpp"
#include "solver/scene/toml_reader.hpp"
#include "suffosion_version.hpp"  // build/generated: SUFFOSION_VERSION

namespace suffosion::app {

namespace {

// The cohesion of a site that names a calibration of the store: c = kappa C / d from the calibration's fitted
// C (N/m), its seed spread and the kappa its simulated traction tests measured, d its samples' grain diameter.
hazard::SiteInput calibrated_cohesion(const hazard::Site& site, const std::string& store_path) {
  const data::ResultsStore store(store_to_read(store_path), data::ResultsStore::ReadOnly{});
  const std::string where = site.file + ": cover.calibration_run";
  bool found = false;
  for (const data::RunRow& r : store.runs())
    if (r.id == site.calibration_run) {
      found = true;
      if (r.kind != "calibration" || r.status != "finished")
        throw SceneError(where, "run " + std::to_string(r.id) + " of " + store.path() + " is a " + r.status + " " + r.kind +
                                    " run, not a finished calibration",
                         "name a finished calibration (`suffosion runs` lists them)");
    }
  if (!found)
    throw SceneError(where, "no run " + std::to_string(site.calibration_run) + " in " + store.path(),
                     "name a calibration run of that store, or give --store");
  const auto results = store.results(site.calibration_run);
  const auto parameters = store.parameters(site.calibration_run);
  double radius = NAN;
  for (const auto& [key, value] : parameters)
    if (key.size() >= 11 && key.compare(key.size() - 11, 11, "mean_radius") == 0) radius = value;
  const auto value = [&](const char* key) {
    const auto it = results.find(key);
    return it == results.end() ? double(NAN) : it->second;
  };
  const double c = value("c_n_m"), sd = value("c_seed_sd_n_m"), kappa = value("kappa");
  if (!(c > 0.0) || !(kappa > 0.0) || !(radius > 0.0))
    throw SceneError(where, "the calibration stored no fitted C, kappa or grain radius",
                     "run the calibration again with this version (`suffosion calibrate`)");
  const double d = 2.0 * radius, mean = kappa * c / d, spread = kappa * (std::isfinite(sd) ? sd : 0.0) / d;
  hazard::SiteInput in;
  in.value = spread > 0.0 ? hazard::Distribution{hazard::DistributionKind::normal, mean, spread, 0.0}
                          : hazard::Distribution::fixed(mean);
  const std::string problem = hazard::describe_problem(in.value, 0.0, 1e7, true, false);
  if (!problem.empty())
    throw SceneError(where, "the calibration's cohesion " + in.value.describe() + " Pa: " + problem,
                     "give cohesion_kpa instead, or calibrate on more seeds");
  char source[200];
  std::snprintf(source, sizeof source, "calibration run %lld: C = %.4g +- %.2g N/m, kappa = %.3f, d = %.3g m: c = kappa C / d",
                static_cast<long long>(site.calibration_run), c, std::isfinite(sd) ? sd : 0.0, kappa, d);
  in.source = source;
  return in;
}

}  // namespace

int assess_site(const AssessOptions& o) {
  const std::string text = scene::read_text_file(o.site_path, "site file", "check the path (data/sites/ holds examples)");
  hazard::Site site = hazard::read_site(text, o.site_path);
  if (site.calibration_run >= 0) site.cohesion = calibrated_cohesion(site, o.store_path);
  const hazard::Atlas atlas = site.atlas.empty() ? hazard::shipped_atlas() : hazard::read_atlas_file(site.atlas);
  const std::string out_dir = o.out_dir.empty() ? "out/" + site.id : o.out_dir;
  std::filesystem::create_directories(out_dir);
  data::ResultsStore store(o.store_path.empty() ? default_store(out_dir) : o.store_path);
  // The stored "scene" is the site file, with the atlas it was assessed on in a closing comment.
  const std::string stored = text + "\n# assessed on " + atlas.source + ", hash " + atlas.hash + "\n";
  const std::int64_t id = store.begin_run(site.id, "assessment", stored, site.seed, SUFFOSION_VERSION, out_dir);
  std::cout << "site " << site.name << " (" << o.site_path << "): " << site.samples << " samples x "
            << site.floods.size() << " floods on " << atlas.source << " (" << atlas.runs.size() << " runs) -> "
            << out_dir << ", run " << id << " in " << store.path() << "\n";
  hazard::Assessment a;
  std::vector<std::string> files;
  try {
    a = hazard::assess(site, atlas);
    reports::RiskProvenance p;
    p.command = "suffosion assess " + o.site_path + " --out " + out_dir;
    p.code_version = SUFFOSION_VERSION;
    p.stored_run = id;
    files = reports::write_risk_report(out_dir, a, p);
  } catch (const std::exception& e) {
    store.end_run(id, "failed", e.what(), 0.0, {});
    throw;
  }
  std::map<std::string, double> results;
  for (std::size_t f = 0; f < a.scenarios.size(); ++f)
    for (const hazard::RouteResult& r : a.scenarios[f].routes) {
      const std::string k = std::string(hazard::route_key(r.route)) + ".flood_" + std::to_string(f + 1) + ".";
      results[k + "p_stable"] = r.probability[0], results[k + "p_dropout"] = r.probability[1];
      results[k + "p_subsidence"] = r.probability[2], results[k + "p_collapse"] = r.collapse;
      results[k + "p_collapse_lo"] = r.collapse_low, results[k + "p_collapse_hi"] = r.collapse_high;
      results[k + "d_collapse_p50_m"] = r.collapse_diameter.p50, results[k + "in_domain_share"] = r.in_domain;
    }
  for (auto it = results.begin(); it != results.end();) it = std::isfinite(it->second) ? std::next(it) : results.erase(it);
  store.end_run(id, "finished", "", a.seconds, results);
  std::cout << reports::risk_verdict(a) << "\n";
  if (!a.warnings.empty()) {
    std::cout << "flags:";
    for (const std::string& w : a.warnings) std::cout << " " << w;
    std::cout << "\n";
  }
  std::cout << "report: " << out_dir << "/risk.md (" << files.size() << " files, " << a.seconds << " s)\n";
  return 0;
}

}  // namespace suffosion::app
