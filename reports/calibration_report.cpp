#include "reports/calibration_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "reports/plot.hpp"
#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"

namespace suffosion::reports {

namespace {

void objective_plot(const std::string& path, const calibration::CalibrationResult& r) {
  std::vector<double> k, j;
  Range y;
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    k.push_back(double(i + 1));
    j.push_back(std::log10(std::max(r.evaluations[i].objective, 1e-12)));
    y.add(j.back());
  }
  Plot plot(1000, 560, {0.0, double(k.size()) + 1, "EVALUATION"}, {y.lo - 0.2, y.hi + 0.2, "LOG10 OBJECTIVE"},
                "CALIBRATION: OBJECTIVE");
  plot.line(k, j, series_colour(0));
  plot.points(k, j, series_colour(1), "EVALUATIONS");
  io::write_png(path, plot.finish());
}

void peaks_plot(const std::string& path, const calibration::CalibrationResult& r) {
  Range v;
  for (std::size_t i = 0; i < r.rows.size(); ++i) v.add(r.rows[i].peak_stress), v.add(r.simulated[i]);
  const Axis axis = v.axis("", true);
  Plot plot(800, 700, {axis.min, axis.max, "MEASURED PEAK PA"}, {axis.min, axis.max, "SIMULATED PEAK PA"},
                "SIMULATED AGAINST MEASURED");
  plot.line({axis.min, axis.max}, {axis.min, axis.max}, {150, 150, 150}, "EQUALITY");
  for (const char* test : {"traction", "shear"}) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < r.rows.size(); ++i)
      if (r.rows[i].test == test) x.push_back(r.rows[i].peak_stress), y.push_back(r.simulated[i]);
    if (!x.empty()) plot.points(x, y, series_colour(test[0] == 't' ? 0 : 2), test[0] == 't' ? "TRACTION" : "SHEAR");
  }
  io::write_png(path, plot.finish());
}

void curves_plot(const std::string& path, const CalibrationReport& rep) {
  const auto& r = *rep.result;
  Range x, y;
  for (const auto& c : rep.simulated_curves)
    for (std::size_t k = 0; k < c.displacement.size(); ++k) x.add(1e3 * c.displacement[k]), y.add(c.stress[k]);
  for (const auto& row : r.rows)
    for (std::size_t k = 0; k < row.curve.displacement.size(); ++k) x.add(1e3 * row.curve.displacement[k]), y.add(row.curve.stress[k]);
  Plot plot(1100, 650, x.axis("DISPLACEMENT MM", true), y.axis("STRESS PA", true), "CURVES AT THE FIT");
  for (std::size_t i = 0; i < rep.simulated_curves.size(); ++i) {
    std::vector<double> u;
    for (double d : rep.simulated_curves[i].displacement) u.push_back(1e3 * d);
    std::ostringstream name;
    name << (r.rows[i].test == "shear" ? "SHEAR " : "TRACTION ");
    if (r.rows[i].test == "shear") name << r.rows[i].normal_stress << " PA";
    plot.line(u, rep.simulated_curves[i].stress, series_colour(int(i % 7)), i < 7 ? name.str() : "");
    if (!r.rows[i].curve.displacement.empty()) {
      std::vector<double> lu;
      for (double d : r.rows[i].curve.displacement) lu.push_back(1e3 * d);
      plot.points(lu, r.rows[i].curve.stress, series_colour(int(i % 7)), i < 7 ? "LAB" : "");
    }
  }
  io::write_png(path, plot.finish());
}

// The shear rows' (sigma_n, tau_p), measured and simulated; a Mohr-Coulomb line of each needs two or more
// normal stresses.
struct ShearPoints {
  std::vector<double> sigma, measured, simulated;
  bool fit_possible() const {
    return sigma.size() >= 2 && *std::max_element(sigma.begin(), sigma.end()) > *std::min_element(sigma.begin(), sigma.end());
  }
};
ShearPoints shear_points(const calibration::CalibrationResult& r) {
  ShearPoints p;
  for (std::size_t i = 0; i < r.rows.size(); ++i)
    if (r.rows[i].test == "shear")
      p.sigma.push_back(r.rows[i].normal_stress), p.measured.push_back(r.rows[i].peak_stress),
          p.simulated.push_back(r.simulated[i]);
  return p;
}

void mohr_coulomb_plot(const std::string& path, const ShearPoints& p, const calibration::MohrCoulomb& lab,
                       const calibration::MohrCoulomb& sim) {
  Range x, y;
  for (std::size_t i = 0; i < p.sigma.size(); ++i) x.add(p.sigma[i]), y.add(p.measured[i]), y.add(p.simulated[i]);
  y.add(lab.cohesion), y.add(sim.cohesion);
  const Axis ax = x.axis("NORMAL STRESS PA", true);
  Plot plot(900, 650, ax, y.axis("PEAK SHEAR STRESS PA", true), "MOHR-COULOMB");
  auto line = [&](const calibration::MohrCoulomb& m) {
    const double t = std::tan(m.friction_angle * M_PI / 180.0);
    return std::vector<double>{m.cohesion + t * ax.min, m.cohesion + t * ax.max};
  };
  plot.line({ax.min, ax.max}, line(lab), series_colour(0), "LAB FIT");
  plot.points(p.sigma, p.measured, series_colour(0), "LAB");
  plot.line({ax.min, ax.max}, line(sim), series_colour(2), "SIMULATED FIT");
  plot.points(p.sigma, p.simulated, series_colour(2), "SIMULATED");
  io::write_png(path, plot.finish());
}

}  // namespace

std::vector<std::string> write_calibration_report(const std::string& dir_in, const CalibrationReport& rep) {
  const auto& r = *rep.result;
  const std::string dir = dir_in + "/";
  std::vector<std::string> files = {"calibration.md", "calibration.csv", "objective.png", "peaks.png"};
  objective_plot(dir + "objective.png", r);
  peaks_plot(dir + "peaks.png", r);
  if (!rep.simulated_curves.empty()) curves_plot(dir + "curves.png", rep), files.push_back("curves.png");

  std::string tests;
  for (const auto& t : rep.tests) tests += (tests.empty() ? "" : ", ") + t;
  std::ostringstream md;
  md.precision(5);
  md << "# Calibration of the bond strength\n\nLab file: `" << rep.lab_file << "` (" << r.rows.size()
     << " results used). Tests: " << tests << "; objective: "
     << (rep.objective == "curves" ? "peaks and the lab curves" : "peaks") << "; " << rep.seeds
     << " packing seeds, the same at every evaluation (common random numbers).\n\n"
     << "| quantity | value |\n|---|---|\n"
     << "| fitted C | " << r.c << " N/m |\n| seed-to-seed spread of C | "
     << (rep.seeds > 1 ? std::to_string(r.c_seed_sd) + " N/m" : std::string("n/a: one seed")) << " |\n"
     << "| standard error of C from the objective's curvature | "
     << (std::isnan(r.c_curvature_sd) ? std::string("n/a: the objective is not convex at +-2 % of the fit")
                                      : std::to_string(r.c_curvature_sd) + " N/m") << " |\n"
     << "| contact friction mu | " << r.friction;
  if (r.friction_curvature_sd != 0) md << " +- " << r.friction_curvature_sd << " (fitted)";
  md << " |\n| stiffness k_n | " << r.stiffness;
  if (r.stiffness_curvature_sd != 0) md << " +- " << r.stiffness_curvature_sd << " (fitted)";
  md << " N/m |\n| cohesion number Coh = C / ((rho_s - rho_f) g pi r^2) | " << rep.cohesion_number << " |\n";
  if (r.kappa > 0) md << "| kappa = sigma_t d / C (traction rows) | " << r.kappa << " |\n";
  md << "| d ln(peak) / d ln C at the fit | " << r.sensitivity << " |\n"
     << "| rms relative misfit of the peaks | " << r.rms_misfit << " |\n"
     << "| evaluations, wall time | " << r.evaluations.size() << ", " << r.wall_s << " s |\n\n"
     << "| test | lab sample | normal stress Pa | measured peak Pa | simulated (mean over seeds) Pa | misfit % |\n"
     << "|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const auto& row = r.rows[i];
    md << "| " << row.test << " | " << row.sample_id << " | " << (row.test == "shear" ? std::to_string(int(row.normal_stress)) : "")
       << " | " << row.peak_stress << " | " << r.simulated[i] << " | "
       << 100.0 * (r.simulated[i] - row.peak_stress) / row.peak_stress << " |\n";
  }
  const ShearPoints sp = shear_points(r);
  if (sp.fit_possible()) {
    const auto lab = calibration::fit_mohr_coulomb(sp.sigma, sp.measured);
    const auto sim = calibration::fit_mohr_coulomb(sp.sigma, sp.simulated);
    md << "\nMohr-Coulomb lines tau_p = c + sigma_n tan(phi) (least squares, GSL; standard errors from the "
          "residuals, with three or more points):\n\n| | c Pa | phi deg |\n|---|---|---|\n"
       << "| lab | " << lab.cohesion << " +- " << lab.cohesion_se << " | " << lab.friction_angle << " +- "
       << lab.friction_angle_se << " |\n| simulated at the fit | " << sim.cohesion << " +- " << sim.cohesion_se << " | "
       << sim.friction_angle << " +- " << sim.friction_angle_se << " |\n";
    mohr_coulomb_plot(dir + "mohr_coulomb.png", sp, lab, sim);
    files.push_back("mohr_coulomb.png");
    md << "\n![Mohr-Coulomb](mohr_coulomb.png)\n";
  }
  md << "\n![objective](objective.png)\n\n![peaks](peaks.png)\n";
  if (!rep.simulated_curves.empty())
    md << "\n![curves](curves.png)\n\nCurves: the first seed's sample at the fitted parameters; lab points where the "
          "lab file gave a curve_file.\n";

  std::ostringstream csv;
  csv.precision(8);
  csv << "evaluation,c_n_m,friction,stiffness_n_m,objective,feasible,wall_s\n";
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    const auto& e = r.evaluations[i];
    csv << i + 1 << "," << e.c << "," << e.friction << "," << e.stiffness << "," << e.objective << ","
        << (e.feasible ? 1 : 0) << "," << e.wall_s << "\n";
  }
  io::write_file_atomic(dir + "calibration.md", md.str());
  io::write_file_atomic(dir + "calibration.csv", csv.str());
  return files;
}

}  // namespace suffosion::reports
