#pragma once
// What to do with a run folder: begin a run there, keep the finished run it holds, resume an interrupted
// one from its checkpoint, continue a finished one to a longer run.duration, or refuse. One pure function
// of what the store and the folder say, so that `run`, `run --resume`, ensembles and maps decide alike and
// the rule tests in a line per case (tests/unit/test_run_lifecycle.cpp).
#include <cstdint>
#include <string>

namespace suffosion::data {

// The last run of the store whose files the folder holds (a failed continuation passed over: it gave the
// folder back as the finished run left it), as the decision needs it.
struct FolderRun {
  bool exists = false;
  std::int64_t id = -1;
  std::string status;        // "running" (killed), "interrupted", "finished" or "failed"
  bool same_scene = false;   // its resolved scene is the one asked for, to the byte
  // The scenes differ only in run.duration (the first differing line otherwise, quoted from both).
  bool only_duration_differs = false;
  std::string difference;
  double duration = 0.0;     // s, the run's run.duration
  bool has_checkpoint = false;  // the folder holds checkpoint.bin (a stop's, or a finished run's final state)
  double wall_s = 0.0;          // the run's wall time, for the reports of a run that is kept
};

enum class RunRequest {
  run,     // `suffosion run`: a new run, refused over a finished one
  replace, // `suffosion run --force`: a new run, over a finished one too
  resume,  // `suffosion run --resume`: the folder's run goes on
  sweep    // a seed of an ensemble or a map: go on where the sweep stopped
};

enum class RunAction { begin, keep, resume, continue_finished, refuse };

struct RunDecision {
  RunAction action = RunAction::refuse;
  std::string problem, fix;  // for refuse: what is wrong and what to change
};

// `asked_duration`: run.duration of the scene asked for; `folder`: the folder, for the messages.
RunDecision decide_run(const FolderRun& last, RunRequest request, double asked_duration, const std::string& folder);

const char* run_action_name(RunAction a);

}  // namespace suffosion::data
