#include "reports/lab_test_report.hpp"

#include <cstdio>
#include <sstream>
#include <vector>

#include "reports/plot.hpp"
#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"

namespace suffosion::reports {

namespace {
std::string curve_csv(const std::string& header, const std::vector<std::vector<double>>& columns) {
  std::ostringstream o;
  o.precision(8);
  o << header << "\n";
  for (std::size_t k = 0; k < columns.front().size(); ++k)
    for (std::size_t c = 0; c < columns.size(); ++c) o << columns[c][k] << (c + 1 < columns.size() ? "," : "\n");
  return o.str();
}
}  // namespace

void write_lab_test_report(const calibration::LabTestScene& s, const calibration::LabSceneResult& result,
                           const std::string& dir) {
  std::ostringstream md;
  md.precision(5);
  md << "# " << s.kind << " test " << s.name << "\n\nSample " << 100 * s.sample().length << " cm x " << 100 * s.sample().height
     << " cm, " << result.grains << " grains, seed " << s.sample().seed << ", C = " << s.sample().bond_strength
     << " N/m, mu = " << s.sample().friction << ", k_n = " << s.sample().normal_stiffness << " N/m.\n\n";
  std::vector<std::vector<double>> curves_u, curves_s;
  std::vector<std::string> names;
  if (s.kind == "traction") {
    const calibration::TractionResult& r = result.traction;
    io::write_file_atomic(dir + "/traction_curve.csv", curve_csv("displacement_m,stress_pa", {r.displacement, r.stress}));
    md << "| quantity | value |\n|---|---|\n| peak tensile stress sigma_t | " << r.peak_stress << " Pa |\n"
       << "| at a grip separation of | " << 1e3 * r.peak_displacement << " mm |\n| kappa = sigma_t d / C | " << r.kappa
       << " |\n| bonds | " << r.bonds << " |\n| steps, wall time | " << r.steps << ", " << r.wall_s << " s |\n";
    curves_u.push_back(r.displacement), curves_s.push_back(r.stress), names.push_back("TRACTION");
  } else {
    md << "| normal stress Pa | held Pa (sd) | peak tau Pa | at mm | bonds intact at shear | wall s |\n|---|---|---|---|---|---|\n";
    for (const auto& [sn, r] : result.shear) {
      char file[64];
      std::snprintf(file, sizeof file, "/shear_curve_%.0fpa.csv", sn);
      io::write_file_atomic(dir + file, curve_csv("displacement_m,shear_stress_pa,normal_stress_pa",
                                                  {r.displacement, r.shear_stress, r.normal_stress}));
      md << "| " << sn << " | " << r.normal_stress_held << " (" << r.normal_stress_spread << ") | " << r.peak_shear_stress
         << " | " << 1e3 * r.peak_displacement << " | " << r.bonds_intact_at_shear << " of " << r.bonds << " | " << r.wall_s
         << " |\n";
      curves_u.push_back(r.displacement), curves_s.push_back(r.shear_stress);
      names.push_back("SIGMA N " + std::to_string(int(sn)) + " PA");
    }
    if (result.has_mohr_coulomb) {
      const calibration::MohrCoulomb& m = result.mohr_coulomb;
      md << "\nMohr-Coulomb (GSL least squares): c = " << m.cohesion << " +- " << m.cohesion_se << " Pa, phi = "
         << m.friction_angle << " +- " << m.friction_angle_se << " deg.\n";
    }
  }
  Range x, y;
  for (std::size_t k = 0; k < curves_u.size(); ++k)
    for (std::size_t i = 0; i < curves_u[k].size(); ++i) x.add(1e3 * curves_u[k][i]), y.add(curves_s[k][i]);
  Plot plot(1100, 650, x.axis("DISPLACEMENT MM", true), y.axis("STRESS PA", true),
            s.kind == "traction" ? "TRACTION TEST" : "DIRECT SHEAR TEST");
  for (std::size_t k = 0; k < curves_u.size(); ++k) {
    std::vector<double> mm;
    for (double u : curves_u[k]) mm.push_back(1e3 * u);
    plot.line(mm, curves_s[k], series_colour(int(k % 7)), names[k]);
  }
  io::write_png(dir + "/curves.png", plot.finish());
  md << "\n![curves](curves.png)\n";
  io::write_file_atomic(dir + "/summary.md", md.str());
}

}  // namespace suffosion::reports
