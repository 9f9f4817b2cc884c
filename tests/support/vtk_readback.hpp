#pragma once
// Reads VTK files back with the VTK library itself (Debian's python3-vtk9, `import vtk`), the reader
// ParaView is built on, so that a test checks what a visualisation client sees, value by value.
// The interpreter is SUFFOSION_VTK_PYTHON (CMake finds a python3 that imports vtk). When there is none the
// test fails and says what to install: a read-back the README promises is never skipped.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace suffosion::testing {

// Runs `script` (Python, with `vtk` imported) in `dir` and returns what it printed; REQUIREs exit 0.
inline std::string vtk_python(const std::filesystem::path& dir, const std::string& script) {
  const std::string python = SUFFOSION_VTK_PYTHON;
  INFO("set-up: the VTK read-back needs a python3 with the vtk module: apt-get install python3-vtk9 "
       "(./setup.sh test installs it), then re-run cmake");
  REQUIRE_FALSE(python.empty());
  const std::filesystem::path file = dir / "vtk_readback.py", out = dir / "vtk_readback.txt";
  std::ofstream(file) << "import vtk\n" << script;
  const std::string cmd = python + " " + file.string() + " > " + out.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  INFO("python said:\n" << text);
  REQUIRE(status == 0);
  return text;
}

// The number printed after "<label> " on a line of `text`; fails the test when there is none.
inline double printed_number(const std::string& text, const std::string& label) {
  const std::string key = label + " ";
  std::size_t at = text.rfind("\n" + key);
  at = text.compare(0, key.size(), key) == 0 ? 0 : (at == std::string::npos ? at : at + 1);
  INFO("looking for '" << key << "<number>' in:\n" << text);
  REQUIRE(at != std::string::npos);
  return std::stod(text.substr(at + key.size()));
}

}  // namespace suffosion::testing
