#include "solver/core/checkpoint.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "solver/core/error.hpp"

namespace suffosion {

namespace {
constexpr char magic[8] = {'S', 'U', 'F', 'F', 'C', 'K', 'P', 'T'};
// 2: bodies carry their hydraulic radius; 3: the coupler where it painted each grain; 4: the profile files
// of the run carry the intact-bond density (a resumed run appends rows of the new width); 5: the grains keep
// the walls of their last neighbour build (the walls near each grain are rebuilt from them); 6: the run's
// time series has the ageing bonds' columns; 7: the run's time spent on outputs follows its wall time, and the
// checksum is taken over 8-byte words; 8: the coupling's timing has the removals of eroded grains; 9: the
// grains keep the log of their bonds' breaks (the profile files have the broken-bond density)
constexpr std::uint32_t format_version = 9;

// FNV-1a (64 bit) over the payload's 8-byte words, then its last bytes: the byte-wise hash took a quarter of
// a second for the paper scene's 95 MB, at every checkpoint.
std::uint64_t fnv1a(const std::string& s) {
  constexpr std::uint64_t prime = 1099511628211ull;
  std::uint64_t h = 1469598103934665603ull;
  std::size_t k = 0;
  for (; k + 8 <= s.size(); k += 8) {
    std::uint64_t word;
    std::memcpy(&word, s.data() + k, sizeof word);
    h = (h ^ word) * prime;
  }
  for (; k < s.size(); ++k) h = (h ^ static_cast<unsigned char>(s[k])) * prime;
  return h;
}
}  // namespace

void CheckpointWriter::save(const std::string& path) const {
  const std::string tmp = path + ".writing";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    const std::uint64_t size = bytes_.size(), sum = fnv1a(bytes_);
    out.write(magic, sizeof magic);
    out.write(reinterpret_cast<const char*>(&format_version), sizeof format_version);
    out.write(reinterpret_cast<const char*>(&size), sizeof size);
    out.write(bytes_.data(), std::streamsize(bytes_.size()));
    out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw IoError(path, "the checkpoint could not be written completely (disk full?)",
                    "free disk space; the previous checkpoint, if any, is kept");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw IoError(path, "the checkpoint could not be renamed into place: " + ec.message(), "check the folder");
}

CheckpointReader::CheckpointReader(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, "no checkpoint to resume from", "run the scene without --resume first");
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  constexpr std::size_t head = sizeof magic + sizeof(std::uint32_t) + sizeof(std::uint64_t);
  if (all.size() < head + sizeof(std::uint64_t) || all.compare(0, sizeof magic, magic, sizeof magic) != 0)
    throw IoError(path, "this is not a suffosion checkpoint", "resume from the folder of the run that wrote it");
  std::uint32_t version = 0;
  std::uint64_t size = 0, sum = 0;
  std::memcpy(&version, all.data() + sizeof magic, sizeof version);
  std::memcpy(&size, all.data() + sizeof magic + sizeof version, sizeof size);
  if (version != format_version)
    throw IoError(path, "checkpoint format " + std::to_string(version) + ", this program reads " +
                            std::to_string(format_version),
                  "resume with the version of suffosion that wrote it, or run the scene again");
  if (size != all.size() - head - sizeof sum) corrupt();
  bytes_ = all.substr(head, std::size_t(size));
  std::memcpy(&sum, all.data() + head + size, sizeof sum);
  if (sum != fnv1a(bytes_)) corrupt();
}

void CheckpointReader::get_raw(void* data, std::size_t bytes) {
  std::uint64_t n = 0;
  get(n);
  if (n != bytes) corrupt();
  take(data, bytes);
}

void CheckpointReader::corrupt() const {
  throw IoError(path_, "the checkpoint is truncated or corrupt (size or checksum)",
                "run the scene again without --resume (the outputs up to the checkpoint are kept)");
}

}  // namespace suffosion
