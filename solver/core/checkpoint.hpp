#pragma once
// Binary checkpoints of a run, for `suffosion run --resume`. Layout: the magic "SUFFCKPT", the format
// version (uint32), the payload size (uint64), the payload, and its FNV-1a 64 checksum. Values are the raw
// bytes of trivially copyable types, vectors and strings prefixed by their length: a checkpoint resumes a
// run on the machine and build that wrote it (it is not an exchange format; the VTK and CSV outputs are).
// Written to a temporary file beside the target and renamed, so that a run killed while writing leaves
// the previous checkpoint intact.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace suffosion {

class CheckpointWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(std::uint64_t(v.size()));
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put(const std::string& s) {
    put(std::uint64_t(s.size()));
    bytes_.append(s);
  }
  void put_raw(const void* data, std::size_t bytes) {
    put(std::uint64_t(bytes));
    bytes_.append(static_cast<const char*>(data), bytes);
  }
  // Throws IoError naming the file when it cannot be written completely (a full disk included).
  void save(const std::string& path) const;

 private:
  std::string bytes_;
};

class CheckpointReader {
 public:
  // Throws IoError (file, what is wrong, what to do) for a missing, truncated or corrupt checkpoint, or
  // one of another format version.
  explicit CheckpointReader(const std::string& path);

  template <class T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    take(&v, sizeof(T));
  }
  template <class T>
  void get(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::uint64_t n = 0;
    get(n);
    if (n > (bytes_.size() - pos_) / (sizeof(T) ? sizeof(T) : 1)) corrupt();
    v.resize(std::size_t(n));
    take(v.data(), std::size_t(n) * sizeof(T));
  }
  void get(std::string& s) {
    std::uint64_t n = 0;
    get(n);
    if (n > bytes_.size() - pos_) corrupt();
    s.assign(bytes_, pos_, std::size_t(n));
    pos_ += std::size_t(n);
  }
  // Reads a block written by put_raw into `data`, which must hold exactly `bytes`.
  void get_raw(void* data, std::size_t bytes);
  bool done() const { return pos_ == bytes_.size(); }
  const std::string& path() const { return path_; }

 private:
  void take(void* out, std::size_t n) {
    if (n > bytes_.size() - pos_) corrupt();
    if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not see
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  [[noreturn]] void corrupt() const;
  std::string path_, bytes_;
  std::size_t pos_ = 0;
};

}  // namespace suffosion
