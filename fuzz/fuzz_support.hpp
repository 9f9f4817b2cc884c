#pragma once
// What every fuzz target shares: an input is read or refused with suffosion's own error; any other
// exception is a finding (abort, so that libFuzzer keeps the input), as a crash or a sanitizer report is.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "solver/core/error.hpp"

namespace suffosion::fuzzing {

template <class Read>
int read_or_refuse(Read&& read) {
  try {
    read();
  } catch (const Error& e) {
    if (e.where().empty() || e.fix().empty()) {
      std::fprintf(stderr, "an error without its place or fix: %s\n", e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not suffosion's error: %s\n", e.what());
    std::abort();
  }
  return 0;
}

// The input as a file, for the readers that take a path (one per process: parallel jobs do not share it).
inline std::string as_file(const std::string& name, const char* data, std::size_t size) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("suffosion_fuzz_" + std::to_string(getpid()) + "_" + name)).string();
  std::ofstream(path, std::ios::binary).write(data, std::streamsize(size));
  return path;
}

}  // namespace suffosion::fuzzing
