#pragma once
// A run's progress on standard error: on a terminal, one line rewritten every second (\r); otherwise (a log
// file, a pipe) a line of its own every `log_interval` seconds, flushed, so that `tail -f` follows a run
// started with nohup: step, simulated time, speed and the estimated time left.
#include <cstdint>
#include <string>

#include "solver/core/timer.hpp"

namespace suffosion::sim {

class ProgressLine {
 public:
  // enabled = false: nothing is ever printed. first_step: the step this leg starts from (a resumed run's).
  ProgressLine(bool enabled, std::int64_t first_step, std::int64_t total_steps, double log_interval = 10.0);
  // Whether update() would print now (so that a caller builds its text only then).
  bool due() const { return enabled_ && since_print_.seconds() >= interval_; }
  // After step `step`, at simulated time `time` of `duration` s; `extra`: what else the line shows.
  void update(std::int64_t step, double time, double duration, const std::string& extra = "");
  // Ends the terminal's line (before any other output, at the end or on a failure).
  void finish();

 private:
  bool enabled_ = false, terminal_ = false, open_ = false;
  std::int64_t first_ = 0, total_ = 0;
  double interval_ = 1.0;
  Stopwatch clock_, since_print_;
};

}  // namespace suffosion::sim
