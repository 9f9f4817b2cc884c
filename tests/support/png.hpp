#pragma once
// Every PNG a test's run wrote, with its width from the file's header (IHDR: bytes 16-19, big-endian).
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

namespace suffosion::testing {

inline unsigned png_width(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), 24);
  return (unsigned(header[16]) << 24) | (unsigned(header[17]) << 16) | (unsigned(header[18]) << 8) | unsigned(header[19]);
}

inline std::vector<std::pair<std::filesystem::path, unsigned>> png_widths(const std::filesystem::path& dir) {
  std::vector<std::pair<std::filesystem::path, unsigned>> out;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.path().extension() == ".png") out.emplace_back(entry.path(), png_width(entry.path()));
  return out;
}

}  // namespace suffosion::testing
