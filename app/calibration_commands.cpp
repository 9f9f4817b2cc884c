// The calibration subcommands: `suffosion calibrate LAB.csv` and `suffosion verify calibration`.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cmath>
#include <map>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "app/commands.hpp"
#include "calibration/calibrate.hpp"
#include "calibration/lab_test_scene.hpp"
#include "data/lab/lab_results.hpp"
#include "data/store/results_store.hpp"
#include "data/study/calibration_fit.hpp"
#include "data/study/stored_reports.hpp"
#include "reports/calibration_report.hpp"
#include "reports/case_table.hpp"
#include "reports/lab_test_report.hpp"
#include "reports/plot.hpp"
#include "solver/core/error.hpp"
#include "solver/dem/system.hpp"
#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/scene/scene_keys.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "solver/scene/toml_reader.hpp"
#include "solver/units/cohesion_number.hpp"
#include "suffosion_version.hpp"  // build/generated: SUFFOSION_VERSION

namespace suffosion::app {

namespace {

// The cohesion number of C for the lab sample's grains in a sinkhole scene's default fluid (water) under the
// grains' gravity: the Coh a sinkhole scene of these grains takes for this C.
double cohesion_number(double c, const calibration::SampleSpec& sample) {
  const dem::DemConfig dem;
  return units::cohesion_number(c, sample.grain_density, scene::SinkholeScene{}.units.fluid_density_si,
                                std::hypot(dem.gravity[0], dem.gravity[1]), sample.mean_radius);
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

// Set by SIGINT / SIGTERM during a calibration: it stops after the evaluation that is running, and is stored
// as interrupted with the evaluations it had done.
std::atomic<bool> calibration_stop{false};
extern "C" void request_calibration_stop(int) {
  calibration_stop.store(true);
  static const char said[] = "\nstopping after the evaluation that is running\n";
  [[maybe_unused]] const auto written = write(2, said, sizeof said - 1);  // write(2) is async-signal-safe
}

// The stored result of the calibration's simulated peak of lab row k (0-based), mean over the seeds.
std::string simulated_row_key(std::size_t k) { return "simulated_row_" + std::to_string(k + 1) + "_pa"; }

// The files a calibration's report is made again from, beside its stored series (the evaluations) and
// results: the options the report names, the lab file and its curve files as read (under lab/), and the
// simulated curves at the fit.
std::map<std::string, std::string> calibration_report_inputs(const reports::CalibrationReport& rep,
                                                             const std::vector<data::LabResult>& lab) {
  const auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw IoError(p.string(), "cannot read the lab file again to store it", "check it is readable");
    return text.str();
  };
  std::map<std::string, std::string> files;
  const std::filesystem::path lab_path(rep.lab_file);
  files["calibration_report.txt"] = "lab_file = " + rep.lab_file + "\ntests = " + joined(rep.tests) +
                                    "\nobjective = " + rep.objective + "\nseeds = " + std::to_string(rep.seeds) + "\n";
  files["lab/" + lab_path.filename().string()] = read(lab_path);
  for (const data::LabResult& row : lab)
    if (!row.curve_file.empty()) files["lab/" + row.curve_file] = read(lab_path.parent_path() / row.curve_file);
  std::string curves = "row,displacement_m,stress_pa\n";
  char line[96];
  for (std::size_t i = 0; i < rep.simulated_curves.size(); ++i)
    for (std::size_t k = 0; k < rep.simulated_curves[i].displacement.size(); ++k) {
      std::snprintf(line, sizeof line, "%zu,%.17g,%.17g\n", i, rep.simulated_curves[i].displacement[k],
                    rep.simulated_curves[i].stress[k]);
      curves += line;
    }
  files["curves_at_fit.csv"] = curves;
  return files;
}

// "key = value" lines as a map.
std::map<std::string, std::string> key_lines(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (const auto eq = line.find(" = "); eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 3);
  return out;
}

}  // namespace

int report_calibration(const data::ResultsStore& store, const data::RunRow& row, const std::string& out_dir) {
  const std::string where = store.path() + ": run " + std::to_string(row.id);
  if (row.status != "finished")
    throw SceneError(where, "the calibration is " + row.status + ": it has no report", "calibrate again");
  const std::map<std::string, std::string> files = store.files(row.id);
  if (!files.count("calibration_report.txt") || !files.count("curves_at_fit.csv"))
    throw IoError(where, "the calibration was stored without the files its report is made from (by a version before "
                  "the store kept them)", "calibrate again with this version");
  const std::map<std::string, std::string> options = key_lines(files.at("calibration_report.txt"));
  const auto option = [&](const std::string& key) {
    const auto it = options.find(key);
    if (it == options.end())
      throw IoError(where + ": calibration_report.txt", "no " + key, "restore the store from a copy, or calibrate again");
    return it->second;
  };
  reports::CalibrationReport rep;
  rep.lab_file = option("lab_file");
  rep.objective = option("objective");
  rep.seeds = std::stoi(option("seeds"));
  for (std::stringstream list(option("tests")); list.good();) {
    std::string t;
    std::getline(list, t, ',');
    if (!t.empty()) rep.tests.push_back(t);
  }
  const data::StoredFolder folder(files, where);
  const std::string lab_file = folder.path() + "/lab/" + std::filesystem::path(rep.lab_file).filename().string();
  calibration::CalibrationResult r;
  for (const data::LabResult& lab_row : data::read_lab_results(lab_file))
    if (std::find(rep.tests.begin(), rep.tests.end(), lab_row.test) != rep.tests.end()) r.rows.push_back(lab_row);
  const std::map<std::string, double> results = store.results(row.id);
  const auto result = [&](const std::string& key) {
    const auto it = results.find(key);
    if (it == results.end()) throw IoError(where, "its result " + key + " is missing", "restore the store from a copy, or calibrate again");
    return it->second;
  };
  r.c = result("c_n_m"), r.c_seed_sd = result("c_seed_sd_n_m"), r.c_curvature_sd = result("c_curvature_sd_n_m");
  r.friction = result("friction"), r.friction_curvature_sd = result("friction_sd");
  r.stiffness = result("stiffness_n_m"), r.stiffness_curvature_sd = result("stiffness_sd_n_m");
  r.objective = result("objective"), r.kappa = result("kappa"), r.rms_misfit = result("rms_misfit");
  r.sensitivity = result("sensitivity");
  rep.cohesion_number = result("cohesion_number");
  r.wall_s = row.wall_s;
  for (std::size_t k = 0; k < r.rows.size(); ++k) r.simulated.push_back(result(simulated_row_key(k)));
  // The evaluations, from the series the calibration stored as each one ended.
  const data::ResultsStore::Series series = store.series(row.id);
  const auto column = [&](const std::string& q) -> const std::vector<double>& {
    const auto it = series.values.find(q);
    if (it == series.values.end()) throw IoError(where, "its series has no " + q, "restore the store from a copy, or calibrate again");
    return it->second;
  };
  const auto &c = column("c_n_m"), &mu = column("friction"), &k_n = column("stiffness_n_m"), &j = column("objective"),
             &feasible = column("feasible"), &wall = column("wall_s");
  for (std::size_t e = 0; e < series.times.size(); ++e) {
    calibration::Evaluation ev;
    ev.c = c[e], ev.friction = mu[e], ev.stiffness = k_n[e], ev.objective = j[e], ev.feasible = feasible[e] != 0.0;
    ev.wall_s = wall[e];
    r.evaluations.push_back(ev);
  }
  rep.simulated_curves.resize(r.rows.size());
  std::istringstream curves(files.at("curves_at_fit.csv"));
  std::string line;
  std::getline(curves, line);  // the header
  while (std::getline(curves, line)) {
    std::size_t i = 0;
    double d = 0.0, stress = 0.0;
    if (std::sscanf(line.c_str(), "%zu,%lf,%lf", &i, &d, &stress) != 3 || i >= rep.simulated_curves.size())
      throw IoError(where + ": curves_at_fit.csv", "a malformed line: " + line, "restore the store from a copy, or calibrate again");
    rep.simulated_curves[i].displacement.push_back(d), rep.simulated_curves[i].stress.push_back(stress);
  }
  rep.result = &r;
  std::filesystem::create_directories(out_dir);
  const auto written = reports::write_calibration_report(out_dir, rep);
  std::printf("C = %.4g N/m, kappa = %.3f; report of run %lld rebuilt from %s: %s/calibration.md (%zu files)\n", r.c,
              r.kappa, (long long)row.id, store.path().c_str(), out_dir.c_str(), written.size());
  return 0;
}

void take_calibrated_bond_strength(calibration::LabTestScene& s, const data::ResultsStore& store) {
  if (s.calibration_run < 0) return;
  const std::string where = s.source + ": sample.calibration_run";
  const data::CalibrationFit fit = data::calibration_fit(store, s.calibration_run, where);
  const double radius = s.sample().mean_radius;
  if (std::abs(fit.mean_radius - radius) > 1e-6 * radius)
    throw SceneError(where,
                     "calibration run " + std::to_string(fit.run) + " was fitted on grains of r = " +
                         scene::key_number(fit.mean_radius) + " m, the scene's are " + scene::key_number(radius) + " m",
                     "set sample.mean_radius to the calibration's, or calibrate on the scene's grains");
  s.take_bond_strength(fit.bond_strength, "calibration run " + std::to_string(fit.run));
}

int run_lab_test(const std::string& scene_path, const std::string& text, const std::string& out_dir,
                 const std::string& store_path, const scene::Settings& settings) {
  calibration::LabTestScene s = calibration::read_lab_test_scene(text, scene_path, settings);
  const std::string dir = out_dir.empty() ? "out/" + s.name : out_dir;
  std::filesystem::create_directories(dir);
  data::ResultsStore store(store_path.empty() ? default_store(dir) : store_path);
  take_calibrated_bond_strength(s, store);
  io::write_file_atomic(dir + "/scene.resolved.toml", s.resolved_toml());
  const std::int64_t id = store.begin_run(s.name, s.kind, s.resolved_toml(), std::int64_t(s.sample().seed),
                                          SUFFOSION_VERSION, dir, calibration::lab_key_units(s.kind));
  std::printf("%s test %s (%s) -> %s (run %lld in %s)\n", s.kind.c_str(), s.name.c_str(), scene_path.c_str(), dir.c_str(),
              (long long)id, store.path().c_str());
  try {
    const calibration::LabSceneResult r = calibration::run_lab_scene(s);
    if (s.kind == "traction") {
      const calibration::TractionResult& t = r.traction;
      std::printf("sigma_t = %.5g Pa at %.4g mm, kappa = %.4f, %zu grains, %zu bonds, %.2f s\n", t.peak_stress,
                  1e3 * t.peak_displacement, t.kappa, t.grains, t.bonds, t.wall_s);
    }
    for (const auto& [sn, t] : r.shear)
      std::printf("sigma_n = %.5g Pa (held %.5g +- %.3g): tau_p = %.5g Pa at %.4g mm, %zu of %zu bonds intact, %.2f s\n", sn,
                  t.normal_stress_held, t.normal_stress_spread, t.peak_shear_stress, 1e3 * t.peak_displacement,
                  t.bonds_intact_at_shear, t.bonds, t.wall_s);
    if (r.has_mohr_coulomb)
      std::printf("Mohr-Coulomb: c = %.4g +- %.3g Pa, phi = %.3g +- %.2g deg\n", r.mohr_coulomb.cohesion,
                  r.mohr_coulomb.cohesion_se, r.mohr_coulomb.friction_angle, r.mohr_coulomb.friction_angle_se);
    reports::write_lab_test_report(s, r, dir);
    store.end_run(id, "finished", "", r.wall_s, r.numbers(s.kind));
    std::printf("wrote %s/summary.md, curves.png and the curve CSV files\n", dir.c_str());
  } catch (const std::exception& e) {
    store.end_run(id, "failed", e.what(), 0.0, {});
    throw;
  }
  return 0;
}

int calibrate(const CalibrateOptions& o) {
  const std::vector<data::LabResult> lab = data::read_lab_results(o.lab_file);
  calibration::CalibrationSpec spec;
  spec.tests = o.tests;
  spec.seeds.clear();
  for (int k = 1; k <= o.seeds; ++k) spec.seeds.push_back(std::uint64_t(k));
  spec.c_min = o.c_min;
  spec.c_max = o.c_max;
  spec.global_evaluations = o.global_evaluations;
  spec.fit_curves = o.objective == "curves";
  if (!o.bond_law_scene.empty()) {
    const scene::SinkholeScene law = scene::read_sinkhole_scene(scene::read_text_file(o.bond_law_scene, "scene"), o.bond_law_scene);
    for (calibration::SampleSpec* sample : {&spec.traction.sample, &spec.shear.sample}) {
      // the arm in metres: a scene's 0 (its own mean radius) stays its grains' arm, whatever the lab's grains
      sample->moment_arm = law.moment_arm > 0.0 ? law.moment_arm : law.mean_radius;
      sample->damage_rate = law.damage_rate;
      sample->damage_threshold = law.damage_threshold;
      sample->damage_exponent = law.damage_exponent;
    }
  }
  for (const auto& p : o.fit) {
    if (p == "friction") spec.fit_friction = true;
    else if (p == "stiffness") spec.fit_stiffness = true;
    else throw SceneError("--fit", "unknown parameter '" + p + "'", "use friction, stiffness or friction,stiffness (C is always fitted)");
  }
  std::filesystem::create_directories(o.out_dir);
  std::ifstream lab_in(o.lab_file);
  std::stringstream record;  // what the run was: the options, then the lab file as read
  record << "# suffosion calibrate: tests " << joined(o.tests) << "; fit C" << (o.fit.empty() ? "" : "," + joined(o.fit))
         << "; objective " << o.objective
         << "; seeds 1.." << o.seeds << "; C in [" << o.c_min << ", " << o.c_max << "] N/m"
         << (o.bond_law_scene.empty() ? std::string() : "; bond law of " + o.bond_law_scene) << "\n"
         << lab_in.rdbuf();
  data::ResultsStore store(o.store_path.empty() ? default_store(o.out_dir) : o.store_path);
  const std::int64_t id = store.begin_run("calibration", "calibration", record.str(), std::int64_t(o.seeds),
                                          SUFFOSION_VERSION, o.out_dir);
  std::printf("calibrating C%s on the %s results of %s, %d seeds, C in [%g, %g] N/m (run %lld in %s)\n",
              o.fit.empty() ? "" : (" and " + joined(o.fit)).c_str(), joined(o.tests).c_str(), o.lab_file.c_str(),
              o.seeds, o.c_min, o.c_max, (long long)id, store.path().c_str());
  // Every evaluation goes to the store as it ends: a killed calibration keeps what it had done.
  std::vector<std::string> columns = {"evaluation", "c_n_m", "friction", "stiffness_n_m", "objective", "feasible", "wall_s"};
  std::size_t evaluations = 0;
  calibration::CalibrationResult r;
  bool interrupted = false;
  calibration_stop.store(false);
  std::signal(SIGINT, request_calibration_stop);
  std::signal(SIGTERM, request_calibration_stop);
  try {
    r = calibration::calibrate(lab, spec, [&](const calibration::Evaluation& e) {
      std::vector<double> row = {double(evaluations + 1), e.c, e.friction, e.stiffness, e.objective, e.feasible ? 1.0 : 0.0, e.wall_s};
      if (evaluations == 0)
        for (std::size_t k = 0; k < e.peaks.size(); ++k) columns.push_back("peak_" + std::to_string(k + 1) + "_pa");
      for (std::size_t k = 0; k + 7 < columns.size(); ++k) row.push_back(k < e.peaks.size() ? e.peaks[k] : NAN);
      ++evaluations;
      store.append_series_row(id, columns, row);
      std::printf("  %3zu  C = %10.5g N/m  mu = %6.4f  k_n = %9.4g   J = %10.4e   %s %.2f s\n", evaluations, e.c,
                  e.friction, e.stiffness, e.objective, e.feasible ? "" : ("infeasible: " + e.note.substr(0, 60)).c_str(),
                  e.wall_s);
      std::fflush(stdout);  // a log file sees each evaluation as it ends
      // Stored as interrupted at once, then out of the optimiser by an exception that is not a suffosion::Error
      // (the loop takes those for an infeasible test).
      if (calibration_stop.load() && !interrupted) {
        interrupted = true;
        store.end_run(id, "interrupted", "stopped by a signal after " + std::to_string(evaluations) + " evaluations", 0.0, {});
      }
      if (interrupted) throw std::runtime_error("interrupted");
    });
  } catch (const std::exception& e) {
    std::signal(SIGINT, SIG_DFL), std::signal(SIGTERM, SIG_DFL);
    if (interrupted) {
      std::printf("interrupted after %zu evaluations: run %lld is stored as interrupted, with its evaluations; "
                  "calibrate again to fit\n", evaluations, (long long)id);
      return 5;
    }
    store.end_run(id, "failed", e.what(), 0.0, {});
    throw;
  }
  std::signal(SIGINT, SIG_DFL), std::signal(SIGTERM, SIG_DFL);
  const double coh = cohesion_number(r.c, spec.traction.sample);
  reports::CalibrationReport rep;
  rep.lab_file = o.lab_file;
  rep.tests = o.tests;
  rep.objective = o.objective;
  rep.seeds = o.seeds;
  rep.result = &r;
  rep.cohesion_number = coh;
  try {
    rep.simulated_curves = calibration::curves_at_fit(spec, r);
    store.put_files(id, calibration_report_inputs(rep, lab));
  } catch (const std::exception& e) {
    store.end_run(id, "failed", e.what(), 0.0, {});
    throw;
  }
  // the tests' grains: the lab rows' diameter where they give one (calibration::test_for), else the spec's
  calibration::SampleSpec tested = spec.traction.sample;
  for (const data::LabResult& row : lab)
    if (row.grain_diameter > 0) tested.mean_radius = 0.5 * row.grain_diameter;
  const dem::DemConfig laws = calibration::test_laws(tested);
  std::map<std::string, double> results = {
      {"c_n_m", r.c}, {"c_seed_sd_n_m", r.c_seed_sd}, {"c_curvature_sd_n_m", r.c_curvature_sd},
      {"friction", r.friction}, {"friction_sd", r.friction_curvature_sd}, {"stiffness_n_m", r.stiffness},
      {"stiffness_sd_n_m", r.stiffness_curvature_sd}, {"objective", r.objective}, {"kappa", r.kappa},
      {"cohesion_number", coh}, {"rms_misfit", r.rms_misfit}, {"sensitivity", r.sensitivity},
      // what a sinkhole scene that takes this C (sample.calibration_run) compares with its own grains and bonds
      {"mean_radius_m", tested.mean_radius}, {"moment_arm_m", laws.bond.moment_arm},
      {"damage_rate_per_s", laws.bond.damage_rate}};
  for (std::size_t k = 0; k < r.simulated.size(); ++k) results[simulated_row_key(k)] = r.simulated[k];
  store.end_run(id, "finished", "", r.wall_s, results);
  const auto files = reports::write_calibration_report(o.out_dir, rep);
  std::printf("C = %.4g N/m (seed spread %.3g, curvature %.3g), mu = %.4g, k_n = %.4g N/m, Coh = %.4g, kappa = %.3f, "
              "rms misfit %.3f\n",
              r.c, r.c_seed_sd, r.c_curvature_sd, r.friction, r.stiffness, coh, r.kappa, r.rms_misfit);
  std::printf("report in %s:", o.out_dir.c_str());
  for (const auto& f : files) std::printf(" %s", f.c_str());
  std::printf("\n");
  return 0;
}

int verify_calibration(bool long_form, reports::TableStyle style) {
  // Error against run time of the calibration: virtual labs made by the simulator at C = 10 N/m on three
  // samples (seeds 101-103) are fitted back on other samples (seeds 1..n): traction tests, and shear tests
  // at 1, 2 and 4 kPa, for sample sizes, seed counts and loading rates; and C with the friction from shear
  // at 1-16 kPa made at mu = 0.2 (the bonded friction angle of these disks follows mu only below about
  // 0.35: docs/model/calibration.md).
  using reports::cell;
  reports::CaseTable table(stdout, style, "Calibration against virtual labs at C = 10 N/m (lab samples: seeds 101-103)",
                       {{"test", 9}, {"sample", 10}, {"grains", 7}, {"seeds", 6}, {"rate", 9}, {"sigma_n kPa", 11},
                        {"fit", 5}, {"C N/m", 9}, {"error %", 8}, {"seed sd", 8}, {"lab mu", 6}, {"mu", 8},
                        {"error %", 8}, {"evals", 6}, {"wall s", 8}});
  struct Case {
    const char* test;
    double length;
    int seeds;
    double rate;  // wave passes (traction) or inertial number (shear)
    bool fit_friction;
    double lab_friction = 0.5;
    std::vector<double> stresses = {1000, 2000, 4000};  // Pa, shear only
  };
  std::vector<Case> cases = {{"traction", 0.04, 1, 40, false}, {"traction", 0.04, 3, 40, false}, {"shear", 0.04, 1, 5e-4, false}};
  if (long_form)
    cases.insert(cases.end(), {{"traction", 0.04, 3, 80, false}, {"traction", 0.08, 3, 40, false}, {"traction", 0.16, 3, 40, false},
                               {"shear", 0.08, 1, 5e-4, false}, {"shear", 0.08, 3, 5e-4, false}, {"shear", 0.08, 3, 2.5e-4, false},
                               {"shear", 0.08, 3, 5e-4, true, 0.2, {1000, 4000, 8000, 16000}}});
  for (const Case& c : cases) {
    const bool shear = c.test[0] == 's';
    calibration::CalibrationSpec spec;
    spec.tests = {c.test};
    spec.fit_friction = c.fit_friction;
    spec.traction.sample.length = spec.shear.sample.length = c.length;
    spec.traction.sample.height = spec.shear.sample.height = 0.5 * c.length;
    spec.traction.wave_passes = shear ? spec.traction.wave_passes : c.rate;
    spec.shear.inertial_number = shear ? c.rate : spec.shear.inertial_number;
    if (!c.fit_friction) spec.traction.sample.friction = spec.shear.sample.friction = c.lab_friction;
    if (c.fit_friction) spec.global_evaluations = calibration::global_evaluations_with_friction;
    std::vector<data::LabResult> lab;
    std::size_t grains = 0;
    for (std::uint64_t seed = 101; seed <= 103; ++seed)
      for (double sigma : shear ? c.stresses : std::vector<double>{0}) {
        data::LabResult row;
        row.test = c.test;
        row.sample_id = "virtual-" + std::to_string(seed);
        row.normal_stress = sigma;
        const calibration::LabTest t =
            calibration::test_for(spec, row, seed, 10.0, c.lab_friction, spec.traction.sample.normal_stiffness);
        const dem::Grains sample = calibration::make_test_sample(t.sample());
        grains = sample.size();
        row.peak_stress = calibration::run_test(t, sample).peak;
        lab.push_back(row);
      }
    spec.seeds.clear();
    for (int k = 1; k <= c.seeds; ++k) spec.seeds.push_back(std::uint64_t(k));
    const auto fit = calibration::calibrate(lab, spec);
    char size[32], rate[32], stresses[32] = "-";
    std::snprintf(size, sizeof size, "%.0fx%.0f cm", 100 * c.length, 50 * c.length);
    std::snprintf(rate, sizeof rate, shear ? "I=%.2g" : "%.0f pass", c.rate);
    if (shear) std::snprintf(stresses, sizeof stresses, "%.0f-%.0f", c.stresses.front() / 1e3, c.stresses.back() / 1e3);
    table.row({c.test, size, cell("%zu", grains), cell("%d", c.seeds), rate, stresses, c.fit_friction ? "C,mu" : "C",
           cell("%.5g", fit.c), cell("%.2f", 100 * (fit.c - 10.0) / 10.0), cell("%.3g", fit.c_seed_sd),
           cell("%.2f", c.lab_friction), cell("%.4g", fit.friction),
           cell("%.2f", c.fit_friction ? 100 * (fit.friction - c.lab_friction) / c.lab_friction : 0.0),
           cell("%zu", fit.evaluations.size()), cell("%.1f", fit.wall_s)});
  }
  return 0;
}

}  // namespace suffosion::app
