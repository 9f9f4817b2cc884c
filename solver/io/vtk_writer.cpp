#include "solver/io/vtk_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "solver/core/error.hpp"

namespace suffosion::io {

namespace {

// Removes a partly written file (never a device or anything but a regular file).
void remove_partial(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) std::filesystem::remove(path, ec);
}

class File {
 public:
  explicit File(const std::string& path) : path_(path), f_(std::fopen(path.c_str(), "wb")) {
    if (!f_) throw IoError(path, std::string("cannot open for writing: ") + std::strerror(errno),
                           "check that the output folder exists, is writable and the disk has room");
  }
  ~File() {
    if (f_) std::fclose(f_);
  }
  void write(const void* data, std::size_t bytes) {
    if (bytes && std::fwrite(data, 1, bytes, f_) != bytes) fail();
  }
  void write(const std::string& s) { write(s.data(), s.size()); }
  void close() {
    std::FILE* f = f_;
    f_ = nullptr;
    if (std::fflush(f) != 0 || std::fclose(f) != 0) {
      const int err = errno;
      remove_partial(path_);
      throw IoError(path_, std::string("write failed: ") + std::strerror(err),
                    "free disk space or choose another output folder (--out)");
    }
  }

 private:
  [[noreturn]] void fail() {
    const int err = errno;
    std::fclose(f_);
    f_ = nullptr;
    remove_partial(path_);
    throw IoError(path_, std::string("write failed: ") + std::strerror(err),
                  "free disk space or choose another output folder (--out)");
  }
  std::string path_;
  std::FILE* f_;
};

}  // namespace

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    File f(tmp);
    f.write(text);
    f.close();
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw IoError(path, "cannot replace the file: " + ec.message(), "check the folder's permissions");
}

void write_vti(const std::string& path, const ImageGrid& g, const std::vector<ImageField>& fields,
               const std::vector<std::uint8_t>* solid) {
  std::ostringstream head;
  head.precision(10);
  head << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
       << "  <ImageData WholeExtent=\"0 " << g.nx - 1 << " 0 " << g.ny - 1 << " 0 0\" Origin=\"" << g.origin_x
       << " " << g.origin_y << " 0\" Spacing=\"" << g.spacing << " " << g.spacing << " " << g.spacing << "\">\n"
       << "    <Piece Extent=\"0 " << g.nx - 1 << " 0 " << g.ny - 1 << " 0 0\">\n"
       << "      <PointData>\n";
  std::uint64_t offset = 0;
  const std::size_t nodes = std::size_t(g.nx) * std::size_t(g.ny);
  for (const auto& f : fields) {
    if (f.values.size() != nodes * std::size_t(f.components))
      throw IoError(path, "field " + f.name + " has " + std::to_string(f.values.size()) + " values, expected " +
                              std::to_string(nodes * std::size_t(f.components)),
                    "this is a bug in suffosion; please report it");
    head << "        <DataArray type=\"Float32\" Name=\"" << f.name << "\" NumberOfComponents=\"" << f.components
         << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += sizeof(std::uint64_t) + f.values.size() * sizeof(float);
  }
  if (solid)
    head << "        <DataArray type=\"UInt8\" Name=\"solid\" NumberOfComponents=\"1\" format=\"appended\" offset=\""
         << offset << "\"/>\n";
  head << "      </PointData>\n    </Piece>\n  </ImageData>\n  <AppendedData encoding=\"raw\">\n   _";
  static_assert(sizeof(float) == 4);
  File out(path);
  out.write(head.str());
  for (const auto& f : fields) {
    const std::uint64_t bytes = f.values.size() * sizeof(float);
    out.write(&bytes, sizeof bytes);
    out.write(f.values.data(), bytes);
  }
  if (solid) {
    const std::uint64_t bytes = solid->size();
    out.write(&bytes, sizeof bytes);
    out.write(solid->data(), bytes);
  }
  out.write(std::string("\n  </AppendedData>\n</VTKFile>\n"));
  out.close();
}

void PvdIndex::save(CheckpointWriter& out) const {
  out.put(std::uint64_t(frames_.size()));
  for (const Frame& f : frames_) out.put(f.time), out.put(f.file), out.put(std::int32_t(f.part));
}

void PvdIndex::load(CheckpointReader& in) {
  std::uint64_t n = 0;
  in.get(n);
  frames_.clear();
  for (std::uint64_t k = 0; k < n && !in.done(); ++k) {
    Frame f;
    std::int32_t part = 0;
    in.get(f.time), in.get(f.file), in.get(part);
    f.part = part;
    frames_.push_back(f);
  }
}

void PvdIndex::write(const std::string& path) const {
  std::ostringstream s;
  s.precision(10);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <Collection>\n";
  for (const auto& f : frames_)
    s << "    <DataSet timestep=\"" << f.time << "\" group=\"\" part=\"" << f.part << "\" file=\"" << f.file << "\"/>\n";
  s << "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path, s.str());
}

}  // namespace suffosion::io
