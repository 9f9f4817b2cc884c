#pragma once
// Independent jobs (a frame's pictures and VTK files) run on the threads, one job per thread at a time, in
// the order given (put the longest first). A job that throws does not stop the others; after all have run
// the exception of the first failed job in the list is rethrown, so that the caller sees the same error a
// serial loop would have stopped at.
#include <omp.h>

#include <cstddef>
#include <exception>
#include <functional>
#include <vector>

namespace suffosion {

inline void run_concurrently(const std::vector<std::function<void()>>& jobs) {
  std::vector<std::exception_ptr> failed(jobs.size());
  const auto n = std::ptrdiff_t(jobs.size());
#pragma omp parallel for schedule(dynamic, 1) if (n > 1)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    try {
      jobs[std::size_t(k)]();
    } catch (...) {
      failed[std::size_t(k)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
}

}  // namespace suffosion
