#include "solver/sim/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace suffosion::sim {

ProgressLine::ProgressLine(bool enabled, std::int64_t first_step, std::int64_t total_steps, double log_interval)
    : enabled_(enabled), terminal_(isatty(STDERR_FILENO) != 0), first_(first_step), total_(total_steps),
      interval_(terminal_ ? 1.0 : log_interval) {}

void ProgressLine::update(std::int64_t step, double time, double duration, const std::string& extra) {
  if (!due()) return;
  since_print_.restart();
  const double rate = double(step - first_ + 1) / clock_.seconds();
  const double left = double(total_ - step) / rate;
  if (terminal_) {
    std::fprintf(stderr, "\r  t = %.4f / %.4f s   %.0f steps/s   %s   ETA %.0f s   ", time, duration, rate,
                 extra.c_str(), left);
    open_ = true;
  } else {
    std::fprintf(stderr, "progress: step %lld / %lld, t = %.4f / %.4f s, %.0f steps/s, %s, ETA %.0f s\n",
                 static_cast<long long>(step), static_cast<long long>(total_), time, duration, rate, extra.c_str(), left);
  }
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (open_) std::fprintf(stderr, "\n");
  open_ = false;
}

}  // namespace suffosion::sim
