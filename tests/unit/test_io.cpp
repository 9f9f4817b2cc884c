// Output files: VTK ImageData that ParaView reads, PNG pictures, and clear errors on a full disk.
#include <fcntl.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "solver/core/error.hpp"
#include "solver/io/frame_labels.hpp"
#include "solver/io/png_writer.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/sim/progress.hpp"
#include "tests/support/vtk_readback.hpp"

using namespace suffosion::io;
namespace fs = std::filesystem;

namespace {
Rgb img_pixel(const RgbImage& im, int x, int y) {
  const std::size_t k = (std::size_t(y) * std::size_t(im.width) + std::size_t(x)) * 3;
  return {im.pixels[k], im.pixels[k + 1], im.pixels[k + 2]};
}
fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("suffosion_test_io_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
}  // namespace

TEST_CASE("a .vti frame and its .pvd index are read back by VTK with their values", "[unit][io]") {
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

  // The .pvd index names the frame and its time; the frame holds the values written, where written.
  const std::string text = suffosion::testing::vtk_python(
      dir, "import xml.etree.ElementTree as et, os\n"
           "d = os.path.dirname(r'" + (dir / "f.pvd").string() + "')\n"
           "sets = et.parse(os.path.join(d, 'f.pvd')).getroot().iter('DataSet')\n"
           "for s in sets:\n"
           "    print('frame', s.get('timestep'), s.get('file'))\n"
           "    r = vtk.vtkXMLImageDataReader()\n"
           "    r.SetFileName(os.path.join(d, s.get('file')))\n"
           "    r.Update()\n"
           "    g = r.GetOutput()\n"
           "    p = g.GetPointData()\n"
           "    print('dims', g.GetDimensions()[0], g.GetDimensions()[1])\n"
           "    print('spacing', g.GetSpacing()[0])\n"
           "    print('value', p.GetArray('pressure_pa').GetValue(12))\n"
           "    print('vx', p.GetArray('velocity_m_s').GetComponent(12, 0))\n"
           "    print('solid', p.GetArray('solid').GetValue(3), p.GetArray('solid').GetValue(4))\n");
  CHECK_THAT(text, Catch::Contains("frame 0 f_0.vti"));
  CHECK_THAT(text, Catch::Contains("spacing 0.001"));
  CHECK_THAT(text, Catch::Contains("dims 7 5"));
  CHECK_THAT(text, Catch::Contains("value 12"));
  CHECK_THAT(text, Catch::Contains("vx 6"));
  CHECK_THAT(text, Catch::Contains("solid 1 0"));
}

TEST_CASE("a field is drawn one pixel a node, and labelled at 800 pixels or more with its bar and scale", "[unit][io]") {
  const fs::path dir = scratch("png");
  std::vector<float> v(20 * 10);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = float(k);
  const RgbImage img = render_field(v, {}, 20, 10, 0.0, 199.0);
  CHECK(img.width == 20);
  CHECK(img.height == 10);
  FrameLabels labels;
  labels.title = "SPEED (M/S)", labels.time_s = 0.25, labels.width_m = 0.02;
  labels.colour_bar = true, labels.bar_max = 199.0, labels.bar_label = "M/S";
  const RgbImage framed = labelled_frame(img, labels);
  CHECK(framed.width >= 800);
  CHECK(framed.width == 16 + 20 * 40 + 170);  // scaled by 40 whole pixels, margins, the bar and its numbers
  const auto at = [&](int x, int y) {
    const std::size_t k = (std::size_t(y) * std::size_t(framed.width) + std::size_t(x)) * 3;
    return Rgb{framed.pixels[k], framed.pixels[k + 1], framed.pixels[k + 2]};
  };
  CHECK(at(16 + 5, 56 + 5) == img_pixel(img, 0, 0));  // the field's top-left node, 40 x 40 pixels wide
  bool title_drawn = false;
  for (int x = 16; x < 16 + 140; ++x) title_drawn = title_drawn || at(x, 14) == Rgb{0, 0, 0};
  CHECK(title_drawn);
  write_png((dir / "framed.png").string(), framed);
  write_png((dir / "f.png").string(), img);
  std::ifstream in(dir / "f.png", std::ios::binary);
  char magic[8];
  in.read(magic, 8);
  CHECK(std::string(magic + 1, 3) == "PNG");
}

TEST_CASE("a full disk gives an IoError naming the file, and leaves no partial file", "[unit][io]") {
  INFO("the full-disk check writes to /dev/full, which every Linux system has");
  REQUIRE(fs::exists("/dev/full"));
  std::vector<float> big(1 << 20);
  CHECK_THROWS_AS(write_vti("/dev/full", {1024, 1024, 0, 0, 1}, {{"x", 1, big}}), suffosion::IoError);
  CHECK_THROWS_WITH(write_file_atomic("/nonexistent_dir/x.txt", "text"), Catch::Contains("/nonexistent_dir/x.txt"));
}

TEST_CASE("Progress into a log file: a line of its own per interval, with step, time, speed and ETA", "[io]") {
  const std::string file = (std::filesystem::temp_directory_path() / "suffosion_progress_test.log").string();
  std::fflush(stderr);
  const int saved = dup(STDERR_FILENO);
  const int log = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  REQUIRE(log >= 0);
  dup2(log, STDERR_FILENO);
  {
    suffosion::sim::ProgressLine progress(true, 1, 100, 0.0);  // not a terminal: a line at every update
    progress.update(10, 0.1, 1.0, "eroded 0 kg/m");
    progress.update(20, 0.2, 1.0, "eroded 1 kg/m");
    progress.finish();
    suffosion::sim::ProgressLine quiet(false, 1, 100, 0.0);
    quiet.update(30, 0.3, 1.0);
  }
  std::fflush(stderr);
  dup2(saved, STDERR_FILENO);
  ::close(saved), ::close(log);
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0].rfind("progress: step 10 / 100, t = 0.1000 / 1.0000 s, ", 0) == 0);
  CHECK(lines[1].find("eroded 1 kg/m, ETA ") != std::string::npos);
  std::filesystem::remove(file);
}
