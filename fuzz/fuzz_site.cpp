// libFuzzer target: a site file (hazard/site.hpp), read with every check the assessment relies on.
#include <string>

#include "fuzz/fuzz_support.hpp"
#include "hazard/site.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, unsigned long size) {
  using namespace suffosion;
  const std::string text(reinterpret_cast<const char*>(data), size);
  return fuzzing::read_or_refuse([&] { hazard::read_site(text, "fuzzed_site.toml"); });
}
