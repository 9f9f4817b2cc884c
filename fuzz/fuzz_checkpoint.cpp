// libFuzzer target: checkpoints. The input's first byte chooses: a file as it is (the envelope: magic,
// version, size, checksum); the rest wrapped in a valid envelope so that it reaches a grain system's load;
// or a real checkpoint of a small bonded system (four grains, a wall) with the rest XORed into its payload,
// so that the records keep their lengths but not their meaning. The load must refuse records that disagree
// (sizes, indices) rather than read past them.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz/fuzz_support.hpp"
#include "solver/core/checkpoint.hpp"
#include "solver/dem/system.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, unsigned long size) {
  using namespace suffosion;
  if (size == 0) return 0;
  const char* body = reinterpret_cast<const char*>(data) + 1;
  const std::size_t length = size - 1;
  if (data[0] % 3 == 0)
    return fuzzing::read_or_refuse([&] { CheckpointReader in(fuzzing::as_file("raw.ckpt", body, length)); });
  dem::DemConfig config;
  config.bond.strength = 10.0;
  config.time_step = 1e-6;  // within the critical step of these 1 mm disks
  const auto small_system = [&] {
    dem::Grains g;
    for (int k = 0; k < 4; ++k) g.add(0.002 * k, 0.0015, 0.001, 2500.0);
    dem::Wall floor;
    floor.x1 = 0.01;
    return dem::DemSystem(g, {floor}, config);
  };
  if (data[0] % 3 == 2) {
    dem::DemSystem original = small_system();
    original.bond_contacts(0.01);
    CheckpointWriter w;
    original.save(w);
    const std::string path = fuzzing::as_file("xored.ckpt", "", 0);
    w.save(path);
    std::string file;
    {
      std::ifstream in(path, std::ios::binary);
      file.assign(std::istreambuf_iterator<char>(in), {});
    }
    constexpr std::size_t head = 8 + 4 + 8, tail = 8;
    const std::size_t payload = file.size() - head - tail;
    CheckpointWriter xored;  // the payload with the input XORed in, given a valid envelope again
    std::string bytes = file.substr(head, payload);
    for (std::size_t k = 0; k < length && payload > 0; ++k) bytes[k % payload] = char(bytes[k % payload] ^ body[k]);
    std::size_t k = 0;
    for (std::uint64_t word; k + 8 <= bytes.size(); k += 8) std::memcpy(&word, bytes.data() + k, 8), xored.put(word);
    for (; k < bytes.size(); ++k) xored.put(static_cast<std::uint8_t>(bytes[k]));
    return fuzzing::read_or_refuse([&] {
      xored.save(path);
      CheckpointReader in(path);
      dem::DemSystem system = small_system();
      system.load(in);
    });
  }
  // The payload exactly (put of a trivially copyable value appends its bytes), saved with its envelope.
  CheckpointWriter writer;
  std::size_t k = 0;
  for (std::uint64_t word; k + 8 <= length; k += 8) std::memcpy(&word, body + k, 8), writer.put(word);
  for (; k < length; ++k) writer.put(static_cast<std::uint8_t>(body[k]));
  const std::string wrapped = fuzzing::as_file("wrapped.ckpt", "", 0);
  return fuzzing::read_or_refuse([&] {
    writer.save(wrapped);
    CheckpointReader in(wrapped);
    dem::DemSystem system(dem::Grains{}, {}, dem::DemConfig{});
    system.load(in);
  });
}
