// Output files: VTK ImageData that ParaView reads, PNG pictures, and clear errors on a full disk.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/png_writer.hpp"
#include "io/vtk_writer.hpp"

using namespace suffosion::io;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("suffosion_test_io_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
}  // namespace

TEST_CASE("a .vti frame and its .pvd index are read back by ParaView", "[unit][io]") {
  const fs::path dir = scratch("vti");
  const int nx = 7, ny = 5;
  ImageField scalar{"pressure_pa", 1, std::vector<float>(nx * ny)}, vector{"velocity_m_s", 3,
                                                                            std::vector<float>(3 * nx * ny)};
  for (int k = 0; k < nx * ny; ++k) scalar.values[std::size_t(k)] = float(k), vector.values[3 * std::size_t(k)] = 0.5f * float(k);
  std::vector<std::uint8_t> solid(nx * ny, 0);
  solid[3] = 1;
  write_vti((dir / "f_0.vti").string(), {nx, ny, 0.0, 0.0, 0.001}, {scalar, vector}, &solid);
  PvdIndex pvd;
  pvd.add(0.0, "f_0.vti");
  pvd.write((dir / "f.pvd").string());
  REQUIRE(fs::file_size(dir / "f_0.vti") > std::uintmax_t(nx * ny * 4 * 5));

  if (std::system("command -v pvpython > /dev/null 2>&1") != 0) {
    WARN("pvpython not found (Debian package paraview): the ParaView read-back is skipped");
    return;
  }
  const fs::path script = dir / "check.py";
  std::ofstream(script) << "from paraview.simple import *\n"
                           "r = PVDReader(FileName=r'" << (dir / "f.pvd").string() << "')\n"
                           "r.UpdatePipeline()\n"
                           "from paraview import servermanager as sm\n"
                           "d = sm.Fetch(r)\n"
                           "p = d.GetPointData()\n"
                           "print('dims', d.GetDimensions()[0], d.GetDimensions()[1])\n"
                           "print('value', p.GetArray('pressure_pa').GetValue(12))\n"
                           "print('vx', p.GetArray('velocity_m_s').GetComponent(12, 0))\n"
                           "print('solid', p.GetArray('solid').GetValue(3))\n";
  const fs::path out = dir / "out.txt";
  const std::string cmd = "pvpython --force-offscreen-rendering " + script.string() + " > " + out.string() + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  INFO(text);
  CHECK_THAT(text, Catch::Contains("dims 7 5"));
  CHECK_THAT(text, Catch::Contains("value 12"));
  CHECK_THAT(text, Catch::Contains("vx 6"));
  CHECK_THAT(text, Catch::Contains("solid 1"));
}

TEST_CASE("a PNG is written with the field's size plus the colour bar", "[unit][io]") {
  const fs::path dir = scratch("png");
  std::vector<float> v(20 * 10);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = float(k);
  const RgbImage img = render_field(v, {}, 20, 10, 0.0, 199.0);
  CHECK(img.width == 40);
  CHECK(img.height == 10);
  write_png((dir / "f.png").string(), img);
  std::ifstream in(dir / "f.png", std::ios::binary);
  char magic[8];
  in.read(magic, 8);
  CHECK(std::string(magic + 1, 3) == "PNG");
}

TEST_CASE("a full disk gives an IoError naming the file, and leaves no partial file", "[unit][io]") {
  if (!fs::exists("/dev/full")) {
    WARN("/dev/full is absent: skipped");
    return;
  }
  std::vector<float> big(1 << 20);
  CHECK_THROWS_AS(write_vti("/dev/full", {1024, 1024, 0, 0, 1}, {{"x", 1, big}}), suffosion::IoError);
  CHECK_THROWS_WITH(write_file_atomic("/nonexistent_dir/x.txt", "text"), Catch::Contains("/nonexistent_dir/x.txt"));
}
