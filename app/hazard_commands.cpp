// `suffosion assess`: a site file through the hazard module into a risk report, stored in the results store.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>

#include "app/commands.hpp"
#include "data/store/results_store.hpp"
#include "data/study/calibration_fit.hpp"
#include "hazard/assessment.hpp"
#include "hazard/atlas_summary.hpp"
#include "hazard/district.hpp"
#include "reports/atlas_report.hpp"
#include "reports/case_table.hpp"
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
  const data::CalibrationFit fit = data::calibration_fit(store, site.calibration_run, where);
  const double c = fit.bond_strength, sd = fit.seed_sd, kappa = fit.kappa;
  if (!(kappa > 0.0))
    throw SceneError(where, "the calibration stored no kappa", "run the calibration again with this version (`suffosion calibrate`)");
  const double d = 2.0 * fit.mean_radius, mean = kappa * c / d, spread = kappa * (std::isfinite(sd) ? sd : 0.0) / d;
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

// What a rebuild of the report needs beside the site's text, kept with it in the store as closing comment
// lines (the site reader ignores them): "# suffosion assess: key = value".
constexpr const char* provenance_prefix = "# suffosion assess: ";

std::string provenance_value(const std::string& stored, const std::string& key) {
  const std::string start = std::string(provenance_prefix) + key + " = ";
  const std::size_t at = stored.find(start);
  if (at == std::string::npos) return "";
  const std::size_t from = at + start.size();
  return stored.substr(from, stored.find('\n', from) - from);
}

// The hash of an input file the assessment read (a survey, a district), "none" without one.
std::string file_hash(const std::string& path) {
  return path.empty() ? "none" : data::ResultsStore::hash(scene::read_text_file(path, "input file"));
}

// The site's atlas, named in the report as the site file names it.
hazard::Atlas atlas_of(const hazard::Site& site) {
  if (site.atlas.empty()) return hazard::shipped_atlas();
  hazard::Atlas atlas = hazard::read_atlas_file(site.atlas);
  atlas.source = site.atlas_as_written;
  return atlas;
}

// Writes the report, returns its files.
std::vector<std::string> write_report(const std::string& out_dir, const hazard::Assessment& a, const std::string& command,
                                      std::int64_t id) {
  reports::RiskProvenance p;
  p.command = command;
  p.code_version = SUFFOSION_VERSION;
  p.stored_run = id;
  return reports::write_risk_report(out_dir, a, p);
}

}  // namespace

namespace {

// One site assessed, reported into out_dir and stored; `stored` is the text the store keeps for it. `models`:
// the regime models fitted for the site's atlas and seed (fitted here when null).
hazard::Assessment assess_and_store(const hazard::Site& site, const hazard::Atlas& atlas, std::string stored,
                                    const std::string& command, const std::string& out_dir, data::ResultsStore& store,
                                    const hazard::RegimeModels* models = nullptr) {
  const auto note = [&](const std::string& key, const std::string& value) {
    stored += provenance_prefix;
    stored += key + " = " + value + "\n";
  };
  note("command", command);
  note("atlas", site.atlas.empty() ? "shipped" : std::filesystem::absolute(site.atlas).string());
  note("atlas_hash", atlas.hash);
  note("survey_hash", file_hash(site.observed));
  std::filesystem::create_directories(out_dir);
  const std::int64_t id = store.begin_run(site.id, "assessment", stored, site.seed, SUFFOSION_VERSION, out_dir);
  std::cout << "site " << site.name << ": " << site.samples << " samples x " << site.floods.size() << " floods on "
            << atlas.source << " (" << atlas.runs.size() << " runs) -> " << out_dir << ", run " << id << " in "
            << store.path() << "\n";
  hazard::Assessment a;
  std::vector<std::string> files;
  try {
    a = models ? hazard::assess(site, atlas, *models) : hazard::assess(site, atlas);
    files = write_report(out_dir, a, command, id);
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
  for (std::size_t k = 0; k < a.convergence.size(); ++k)  // the report's wall times, for its rebuild
    results["convergence_" + std::to_string(k + 1) + "_seconds"] = a.convergence[k].seconds;
  results["model_seconds"] = a.model_seconds;
  for (auto it = results.begin(); it != results.end();) it = std::isfinite(it->second) ? std::next(it) : results.erase(it);
  store.end_run(id, "finished", "", a.seconds, results);
  std::cout << reports::risk_verdict(a) << "\n";
  if (!a.warnings.empty()) {
    std::cout << "flags:";
    for (const std::string& w : a.warnings) std::cout << " " << w;
    std::cout << "\n";
  }
  std::cout << "report: " << out_dir << "/risk.md (" << files.size() << " files, " << a.seconds << " s)\n";
  return a;
}

}  // namespace

int assess_site(const AssessOptions& o) {
  const std::string text = scene::read_text_file(o.site_path, "site file", "check the path (data/sites/ holds examples)");
  hazard::Site site = hazard::read_site(text, o.site_path);
  if (site.calibration_run >= 0) site.cohesion = calibrated_cohesion(site, o.store_path);
  const hazard::Atlas atlas = atlas_of(site);
  // The stored "scene" is the site file, and what `suffosion report` needs to make its report again.
  std::string stored = text;
  stored += "\n";
  stored += provenance_prefix;
  stored += "site_file = " + std::filesystem::absolute(o.site_path).lexically_normal().string() + "\n";
  if (o.district.empty()) {
    const std::string out_dir = o.out_dir.empty() ? "out/" + site.id : o.out_dir;
    std::filesystem::create_directories(out_dir);  // before the store beside it
    data::ResultsStore store(o.store_path.empty() ? default_store(out_dir) : o.store_path);
    assess_and_store(site, atlas, stored, "suffosion assess " + o.site_path + " --out " + out_dir, out_dir, store);
    return 0;
  }
  // A district: the site once per row, each into a folder of its own, and the district's summary.
  const std::vector<hazard::Site> sites = hazard::read_district(site, o.district);
  const std::string out_dir = o.out_dir.empty() ? "out/" + site.id + "_district" : o.out_dir;
  std::filesystem::create_directories(out_dir);
  data::ResultsStore store(o.store_path.empty() ? default_store(out_dir) : o.store_path);
  const std::string command = "suffosion assess " + o.site_path + " --district " + o.district + " --out " + out_dir;
  stored += provenance_prefix;
  stored += "district = " + std::filesystem::absolute(o.district).lexically_normal().string() + "\n";
  stored += provenance_prefix;
  stored += "district_hash = " + file_hash(o.district) + "\n";
  std::vector<hazard::Assessment> assessments;
  std::unique_ptr<hazard::RegimeModels> models;  // fitted once for the rows' seed (a row's own seed: refitted)
  for (const hazard::Site& s : sites) {
    std::string row = stored;
    row += provenance_prefix;
    row += "district_row = " + s.id + "\n";
    if (!models || models->seed != std::uint64_t(s.seed))
      models = std::make_unique<hazard::RegimeModels>(hazard::fit_regime_models(atlas, hazard::default_bootstrap, std::uint64_t(s.seed)));
    assessments.push_back(assess_and_store(s, atlas, row, command, out_dir + "/" + s.id, store, models.get()));
  }
  const auto files = reports::write_district_summary(out_dir, assessments, SUFFOSION_VERSION, command);
  std::cout << "district: " << assessments.size() << " sites -> " << files.front() << "\n";
  return 0;
}

int report_assessment(const data::ResultsStore& store, const data::RunRow& row, const std::string& out_dir) {
  const std::int64_t id = row.id;
  const std::string where = store.path() + ": run " + std::to_string(id);
  if (row.status != "finished")
    throw SceneError(where, "the assessment is " + row.status + ": it has no report", "assess the site again");
  const std::string stored = store.scene(id);
  const std::string site_file = provenance_value(stored, "site_file"), command = provenance_value(stored, "command");
  if (site_file.empty() || command.empty())
    throw SceneError(where, "the assessment was stored without what a rebuild needs", "assess the site again with this version");
  hazard::Site site = hazard::read_site(stored, site_file);
  if (const std::string district = provenance_value(stored, "district"); !district.empty()) {
    if (file_hash(district) != provenance_value(stored, "district_hash"))
      throw SceneError(where, "the district " + district + " changed since the assessment", "assess the district again");
    const std::string district_row = provenance_value(stored, "district_row");
    for (const hazard::Site& s : hazard::read_district(site, district))
      if (s.id == district_row) site = s;
  }
  if (site.calibration_run >= 0) site.cohesion = calibrated_cohesion(site, store.path());
  const hazard::Atlas atlas = atlas_of(site);
  if (atlas.hash != provenance_value(stored, "atlas_hash"))
    throw SceneError(where, "the atlas " + atlas.source + " is not the one assessed on (hash " + atlas.hash + ", then " +
                                provenance_value(stored, "atlas_hash") + ")",
                     "rebuild with the program that made the assessment (code version " + row.code_version + ")");
  if (file_hash(site.observed) != provenance_value(stored, "survey_hash"))
    throw SceneError(where, "the survey " + site.observed + " changed since the assessment", "assess the site again");
  if (row.code_version != SUFFOSION_VERSION)
    std::cerr << "warning: run " << id << " was assessed by " << row.code_version << ", this is " << SUFFOSION_VERSION
              << ": the numbers may differ\n";
  hazard::Assessment a = hazard::assess(site, atlas);
  // The wall times are the assessment's own, as it stored them.
  const auto results = store.results(id);
  for (std::size_t k = 0; k < a.convergence.size(); ++k) {
    const auto it = results.find("convergence_" + std::to_string(k + 1) + "_seconds");
    if (it != results.end()) a.convergence[k].seconds = it->second;
  }
  a.seconds = row.wall_s;
  if (const auto it = results.find("model_seconds"); it != results.end()) a.model_seconds = it->second;
  const std::vector<std::string> files = write_report(out_dir, a, command, id);
  std::cout << reports::risk_verdict(a) << "\nreport of run " << id << " rebuilt from " << store.path() << ": " << out_dir
            << "/risk.md (" << files.size() << " files)\n";
  return 0;
}

int atlas_report(const AtlasReportOptions& o) {
  std::string command = "suffosion atlas";
  hazard::Atlas atlas;
  if (!o.store_path.empty()) {
    if (!o.atlas_path.empty())
      throw SceneError("--store", "an atlas is read from an export or from a store, not both", "drop --atlas or --store");
    if (o.kappa_run < 0)
      throw SceneError("--store", "the atlas's groups need kappa", "give --kappa-run ID, the traction run that measured it");
    // The export `suffosion export --kappa-run` writes, made in memory: the same text, the same hash.
    const data::ResultsStore store(store_to_read(o.store_path), data::ResultsStore::ReadOnly{});
    const data::ExportGroups groups = data::kappa_of_run(store, o.kappa_run);
    atlas = hazard::read_atlas(data::export_runs_csv(store, &groups),
                               "the export of " + store.path() + " (kappa of run " + std::to_string(o.kappa_run) + ")");
    command += " --store " + store.path() + " --kappa-run " + std::to_string(o.kappa_run);
  } else {
    atlas = o.atlas_path.empty() ? hazard::shipped_atlas() : hazard::read_atlas_file(o.atlas_path);
    if (!o.atlas_path.empty()) command += " --atlas " + o.atlas_path;
  }
  const std::string out_dir = o.out_dir.empty() ? "out/atlas" : o.out_dir;
  const hazard::AtlasSummary summary = hazard::summarise_atlas(atlas);
  command += " --out " + out_dir;
  const auto files = reports::write_atlas_report(out_dir, atlas, summary, command);
  std::printf("%zu runs: %zu stable cavities, %zu dropouts, %zu subsidences, %zu undecided, at %zu points; %zu more "
              "on a coarser lattice, for the resolution check\n",
              atlas.runs.size(), summary.regimes[0], summary.regimes[1], summary.regimes[2], summary.regimes[3],
              summary.points.size(), atlas.coarse_runs.size());
  if (summary.collapse_width.fitted)
    std::printf("lambda = %.3g H (+- %.2g, %zu dropouts)\n", summary.collapse_width.slope,
                summary.collapse_width.slope_error, summary.collapse_width.runs);
  std::printf("report: %s/atlas.md (%zu files; atlas hash %s)\n", out_dir.c_str(), files.size(), atlas.hash.c_str());
  return 0;
}

int verify_hazard(const std::string& site_path, reports::TableStyle style) {
  using reports::cell;
  hazard::Site site = hazard::read_site_file(site_path);
  if (site.calibration_run >= 0)
    throw SceneError(site_path + ": cover.calibration_run", "verify hazard reads no store",
                     "give the site a cohesion_kpa, or assess it with `suffosion assess --store`");
  const hazard::Atlas atlas = atlas_of(site);
  std::printf("%s on %s (%zu runs, hash %s)\n\n", site.name.c_str(), atlas.source.c_str(), atlas.runs.size(),
              atlas.hash.c_str());
  const std::string flood = site.floods.front().name;
  hazard::Assessment a;
  {
    // Error against run time: the first flood's P(collapse) and median diameter as the samples double.
    reports::CaseTable t(stdout, style, "Monte Carlo error against samples [" + flood + ", similarity route]",
                         {{"samples", 7}, {"P(collapse)", 11}, {"Monte Carlo error", 17}, {"D50 given collapse (m)", 22},
                          {"wall (s)", 8}},
                         "   ");
    const std::int64_t samples = site.samples;
    for (std::int64_t n = 512; n <= 16384; n *= 2) {
      site.samples = n;
      a = hazard::assess(site, atlas);
      const hazard::RouteResult& r = a.scenarios.front().routes.front();
      t.row({cell("%lld", static_cast<long long>(n)), cell("%.4f", r.collapse), cell("%.2e", r.collapse_error),
             cell("%.4g", r.collapse_diameter.p50), cell("%.3f", a.seconds)});
    }
    site.samples = samples;
  }
  {
    // Error against the atlas's cost: the same site on random shares of the atlas's runs (seed 1), with the
    // wall time those runs took and the regime model's leave-one-point-out Brier score on them (similarity
    // route).
    reports::CaseTable t(stdout, style,
                         cell("Error against the atlas's cost [%s, similarity route, %lld samples]", flood.c_str(),
                              static_cast<long long>(site.samples)),
                         {{"atlas runs used", 15}, {"their wall time (h)", 19}, {"P(collapse) [5-95 % band]", 26, true},
                          {"D50 given collapse (m)", 22}, {"its points: CV Brier", 20}, {"knots, ridge", 12}},
                         "   ");
    std::vector<std::size_t> order(atlas.runs.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::mt19937_64 shuffle(1);
    std::shuffle(order.begin(), order.end(), shuffle);
    for (double share : {0.25, 0.5, 0.75, 1.0}) {
      hazard::Atlas part = atlas;
      part.runs.clear();
      double hours = 0.0;
      for (std::size_t k = 0; k < std::size_t(std::lround(share * double(order.size()))); ++k) {
        part.runs.push_back(atlas.runs[order[k]]);
        hours += atlas.runs[order[k]].wall_s / 3600.0;
      }
      try {
        const hazard::Assessment share_assessment = hazard::assess(site, part);
        const hazard::RouteResult& r = share_assessment.scenarios.front().routes.front();
        const hazard::ModelFit& fit = share_assessment.fits.front();
        double chosen = INFINITY;  // the chosen form and ridge's leave-one-point-out score: the lowest
        for (const auto& form : fit.cross_validated_brier)
          for (double score : form) chosen = std::min(chosen, score);
        t.row({cell("%zu", part.runs.size()), cell("%.2f", hours),
               cell("%.3f [%.3f-%.3f]", r.collapse, r.collapse_low, r.collapse_high), cell("%.4g", r.collapse_diameter.p50),
               cell("%.4f", chosen), cell("%d, %g", fit.knots, fit.ridge)});
      } catch (const SceneError& e) {
        t.row({cell("%zu", part.runs.size()), cell("%.2f", hours), e.problem(), "", "", ""});
      }
    }
  }
  {
    reports::CaseTable t(stdout, style,
                         "held-out cover thickness (trained without it), Brier score of the model against the class "
                         "frequencies:",
                         {{"route", 22, true}, {"held-out H (m)", 14}, {"runs", 5}, {"Brier", 8}, {"baseline", 8}}, " ",
                         "  ");
    for (const hazard::ModelFit& f : a.fits)
      t.row({hazard::route_name(f.route), cell("%.3f", f.held_out_thickness), cell("%zu", f.held_out_runs),
             cell("%.4g", f.held_out_brier), cell("%.4g", f.baseline_brier)});
  }
  {
    std::vector<reports::TableColumn> columns = {{"route", 22, true}, {"knots", 5}};
    for (double ridge : hazard::ridge_candidates) columns.push_back({cell("%g", ridge), 8});
    columns.push_back({"chosen", 12});
    columns.push_back({"points", 6});
    reports::CaseTable t(stdout, style,
                         "form (knots per group) and ridge weight of the regime model, leave-one-point-out Brier score "
                         "(lower is better):",
                         columns, " ", "  ");
    for (const hazard::ModelFit& f : a.fits)
      for (std::size_t form = 0; form < f.cross_validated_brier.size(); ++form) {
        const int knots = hazard::knot_candidates[form];
        std::vector<std::string> cells = {hazard::route_name(f.route), cell("%d", knots)};
        for (double score : f.cross_validated_brier[form]) cells.push_back(cell("%.4f", score));
        cells.push_back(knots == f.knots ? cell("ridge %g", f.ridge) : "");
        cells.push_back(cell("%zu", f.points));
        t.row(cells);
      }
  }
  // The paper's three cases as sites in model units (data/sites/paper_*.toml beside the site file): the
  // regime the model finds most likely against the paper's.
  const std::filesystem::path sites = std::filesystem::path(site_path).parent_path();
  const std::pair<const char*, analysis::Regime> paper[] = {{"paper_cavity", analysis::Regime::stable_cavity},
                                                            {"paper_dropout", analysis::Regime::dropout},
                                                            {"paper_subsidence", analysis::Regime::subsidence}};
  std::unique_ptr<reports::CaseTable> cases;
  for (const auto& [name, regime] : paper) {
    const std::filesystem::path file = sites / (std::string(name) + ".toml");
    if (!std::filesystem::exists(file)) continue;
    if (!cases)
      cases = std::make_unique<reports::CaseTable>(
          stdout, style, "the paper's three cases as sites (model units), P(stable / dropout / subsidence):",
          std::vector<reports::TableColumn>{{"case", 17, true}, {"route", 22, true}, {"P", 21, true},
                                            {"most likely", 14, true}, {"against the paper", 0, true}},
          " ", "  ");
    const hazard::Assessment paper_case = hazard::assess(hazard::read_site_file(file.string()), atlas);
    for (const hazard::RouteResult& r : paper_case.scenarios.front().routes) {
      const hazard::RegimeProbabilities& p = r.probability;
      const auto most = analysis::Regime(std::max_element(p.begin(), p.end()) - p.begin());
      cases->row({name, hazard::route_name(r.route), cell("%.3f / %.3f / %.3f", p[0], p[1], p[2]),
                  analysis::regime_name(most), most == regime ? "the paper's" : "NOT the paper's"});
    }
  }
  cases.reset();
  if (a.field_checks.empty()) {
    std::printf("no field check: the site names no observed.field survey\n");
    return 0;
  }
  reports::CaseTable t(stdout, style, "field check against " + site.observed + ":",
                       {{"check", 7, true}, {"outcome", 13, true}, {"route", 50, true}, {"why", 0, true}}, " ", "  ");
  for (const hazard::FieldCheck& c : a.field_checks) t.row({c.check, c.outcome, c.route, c.explanation});
  return 0;
}

}  // namespace suffosion::app
