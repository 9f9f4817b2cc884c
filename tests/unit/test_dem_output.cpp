// Per-grain stress (Love-Weber) and the grain outputs (.vtp read back by ParaView, pictures).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "solver/dem/stress.hpp"
#include "solver/io/grain_output.hpp"
#include "tests/support/vtk_readback.hpp"

using namespace suffosion;
namespace fs = std::filesystem;

namespace {
constexpr double r0 = 1.5e-3;

// A bonded hexagonal patch stretched by the uniform uniaxial strain (e, -e/3): the row bonds carry
// T = k 2 r e, the diagonal ones nothing.
dem::DemSystem stretched_patch(double strain) {
  dem::DemConfig c;
  c.gravity = {0.0, 0.0};
  c.time_step = 1e-6;
  c.bond.kn = 4e6;
  c.bond.kt = 0.0;
  c.bond.kr = 1e-12;
  c.bond.strength = 1e9;
  dem::Grains g;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 8; ++i) g.add((2 * i + (j % 2)) * r0, j * std::sqrt(3.0) * r0, r0, 2500.0);
  dem::DemSystem s(g, {}, c);
  s.bond_contacts(0.01);
  for (std::size_t k = 0; k < s.grains().size(); ++k) {
    s.grains().x[k] *= 1 + strain;
    s.grains().y[k] *= 1 - strain / 3;
  }
  s.moved();
  return s;
}
}  // namespace

TEST_CASE("Love-Weber stress of a uniformly stretched lattice matches the bond forces", "[unit][dem]") {
  // Interior grain: two row bonds of tension T at lever arm r: sigma_xx = 2 r T / (pi r^2); sigma_yy and
  // sigma_xy vanish (diagonal bonds unstrained to first order).
  const double e = 1e-4, T = 4e6 * 2 * r0 * e;
  const dem::DemSystem s = stretched_patch(e);
  const dem::GrainStress st = dem::grain_stress(s);
  const std::size_t interior = 2 * 8 + 3;  // row 2, column 3
  CHECK(st.xx[interior] == Approx(2 * T / (M_PI * r0)).epsilon(1e-3));
  CHECK(std::abs(st.yy[interior]) < 1e-3 * st.xx[interior]);
  CHECK(std::abs(st.xy[interior]) < 1e-3 * st.xx[interior]);
  CHECK(st.determinant(interior) == Approx(st.xx[interior] * st.yy[interior]).margin(1e-6 * st.xx[interior] * st.xx[interior]));
}

TEST_CASE("grain outputs: a .vtp VTK reads with its values, and the two pictures", "[unit][dem][io]") {
  const fs::path dir = fs::temp_directory_path() / "suffosion_test_vtp";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const dem::DemSystem s = stretched_patch(1e-4);
  const dem::GrainStress st = dem::grain_stress(s);
  io::write_vtp((dir / "g.vtp").string(), s, st);
  const io::View v = io::view_of(s, 20000);
  io::write_force_network_png((dir / "f.png").string(), s, v);
  io::write_stress_png((dir / "s.png").string(), s, st, v);
  CHECK(fs::file_size(dir / "f.png") > 100);
  CHECK(fs::file_size(dir / "s.png") > 100);
  const std::string text = suffosion::testing::vtk_python(
      dir, "r = vtk.vtkXMLPolyDataReader()\n"
           "r.SetFileName(r'" + (dir / "g.vtp").string() + "')\n"
           "r.Update()\n"
           "d = r.GetOutput()\n"
           "print('points', d.GetNumberOfPoints(), 'lines', d.GetNumberOfLines())\n"
           "print('radius', d.GetPointData().GetArray('radius_m').GetValue(0))\n"
           "print('x1', d.GetPoint(1)[0])\n"
           "f = d.GetCellData().GetArray('normal_force_n_m')\n"
           "print('has_force', f is not None)\n"
           "print('max_force', max(abs(f.GetValue(k)) for k in range(f.GetNumberOfTuples())))\n");
  CHECK_THAT(text, Catch::Contains("points 48 lines " + std::to_string(s.interactions().size())));
  CHECK_THAT(text, Catch::Contains("radius 0.0015"));
  CHECK_THAT(text, Catch::Contains("has_force True"));
  // The values, not only the arrays: the second grain's stretched position, and the row bonds' tension
  // T = k_n 2 r e, the largest normal force of the patch.
  CHECK(suffosion::testing::printed_number(text, "x1") == Approx(s.grains().x[1]).epsilon(1e-12));
  CHECK(suffosion::testing::printed_number(text, "max_force") == Approx(4e6 * 2 * r0 * 1e-4).epsilon(1e-3));
}
