#pragma once
// VTK XML ImageData (.vti) frames and a ParaView collection (.pvd) that indexes them.
// Format: VTK File Formats, "XML File Formats / ImageData", raw appended binary, UInt64 headers.
#include <cstdint>
#include <string>
#include <vector>

#include "solver/core/checkpoint.hpp"

namespace suffosion::io {

struct ImageField {
  std::string name;
  int components = 1;            // 1 (scalar) or 3 (vector)
  std::vector<float> values;     // node-major: (y * nx + x) * components + c
};

struct ImageGrid {
  int nx = 0, ny = 0;
  double origin_x = 0.0, origin_y = 0.0;  // SI, centre of node (0, 0)
  double spacing = 1.0;                   // SI, dx
};

// Writes one frame; throws IoError when the file cannot be written completely (full disk included).
void write_vti(const std::string& path, const ImageGrid& grid, const std::vector<ImageField>& fields,
               const std::vector<std::uint8_t>* solid = nullptr);

// A .pvd index of frames (time in seconds, file relative to the index).
class PvdIndex {
 public:
  // A frame; frames of one time with different parts (a fluid field and its grains) open in ParaView as
  // one multi-block data set.
  void add(double time_si, const std::string& relative_file, int part = 0) {
    frames_.push_back({time_si, relative_file, part});
  }
  void write(const std::string& path) const;  // atomic: written beside, then renamed
  std::size_t size() const { return frames_.size(); }
  void save(CheckpointWriter& out) const;  // the frames listed so far, for a resumed run
  void load(CheckpointReader& in);

 private:
  struct Frame {
    double time;
    std::string file;
    int part = 0;
  };
  std::vector<Frame> frames_;
};

// Write `text` to `path` through a temporary file and a rename, so that a reader never sees half a file.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace suffosion::io
