#include "reports/sample_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/dem/stress.hpp"
#include "solver/io/grain_output.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/units/cohesion_number.hpp"

namespace suffosion::reports {

void write_sample_report(const std::string& dir, const scene::PackingSpec& spec, double bond_strength,
                         const scene::PackingReport& r, const dem::DemSystem& s) {
  const dem::GrainStress stress = dem::grain_stress(s);
  io::write_vtp(dir + "/grains.vtp", s, stress);
  const io::View view = io::view_of(s, std::min(4000.0, 1600.0 / spec.length));
  io::write_force_network_png(dir + "/force_network.png", s, view);
  io::write_stress_png(dir + "/stress_determinant.png", s, stress, view);
  // The cohesion number of C for these grains under water (the sinkhole scenes' fluid) and the grains' gravity.
  const double coh = units::cohesion_number(bond_strength, spec.dem.solid_density, 1000.0,
                                            std::hypot(spec.dem.gravity[0], spec.dem.gravity[1]), spec.mean_radius);
  std::ostringstream md;
  md.precision(5);
  md << "# Sample\n\n| quantity | value |\n|---|---|\n"
     << "| size | " << spec.length << " m x " << spec.height << " m |\n"
     << "| grains | " << r.grains << " |\n| bonds | " << r.bonds << " (" << 2.0 * double(r.bonds) / double(r.grains)
     << " per grain) |\n| solid fraction | " << r.solid_fraction << " |\n"
     << "| bond strength C | " << bond_strength << " N/m (cohesion number Coh = C / ((rho_s - rho_f) g pi r^2) = " << coh
     << " under water) |\n"
     << "| deposition | " << r.settle_time << " s simulated, " << r.steps << " steps, " << r.wall_s << " s wall |\n"
     << "\nFiles: `grains.vtp` (ParaView: Glyph filter, scale by radius_m), `force_network.png` (compression "
        "blue, tension red), `stress_determinant.png`.\n";
  io::write_file_atomic(dir + "/sample.md", md.str());
}

}  // namespace suffosion::reports
