#include "data/study/run_lifecycle.hpp"

#include "data/analysis/ensemble.hpp"

namespace suffosion::data {

namespace {

RunDecision refuse(std::string problem, std::string fix) { return {RunAction::refuse, std::move(problem), std::move(fix)}; }

// A finished run taken on to a longer run.duration from its final state: the same scene but for the duration,
// a longer one, and the final state kept.
RunDecision continue_or_refuse(const FolderRun& last, double asked_duration, const std::string& folder) {
  const std::string run = "run " + std::to_string(last.id);
  if (!last.same_scene && !last.only_duration_differs)
    return refuse(folder + " holds " + run + " of another scene: " + last.difference,
                  "only run.duration may differ to continue a finished run (see " + folder +
                      "/scene.resolved.toml); for another scene give another --out, or move that folder away");
  if (asked_duration <= last.duration)
    return refuse(run + " in " + folder + " finished at run.duration = " + report_number(last.duration) +
                      " s: nothing to continue to " + report_number(asked_duration) + " s",
                  "ask for a longer run.duration (--set run.duration=...), or give another --out");
  if (!last.has_checkpoint)
    return refuse(run + " in " + folder + " kept no final state (output.keep_final_state = false, or checkpoint.bin removed)",
                  "run the scene with the longer run.duration into another --out");
  return {RunAction::continue_finished, {}, {}};
}

}  // namespace

RunDecision decide_run(const FolderRun& last, RunRequest request, double asked_duration, const std::string& folder) {
  const bool stopped = last.status == "interrupted" || last.status == "running";
  switch (request) {
    case RunRequest::run:
      if (last.exists && last.status == "finished")
        return refuse(folder + " holds run " + std::to_string(last.id) +
                          ", finished: a new run there would overwrite its series, frames and final state",
                      "give another --out; or continue it (--resume --set run.duration=...); or replace it (--force)");
      return {RunAction::begin, {}, {}};
    case RunRequest::replace:
      return {RunAction::begin, {}, {}};
    case RunRequest::resume: {
      if (!last.exists)
        return refuse("the store has no run in " + folder, "give the --out and --store of the interrupted run");
      if (last.status == "finished") return continue_or_refuse(last, asked_duration, folder);
      const std::string run = "run " + std::to_string(last.id);
      if (!last.has_checkpoint)
        return refuse(run + " (" + last.status + ") left no checkpoint in " + folder, "run the scene again without --resume");
      // Its row keeps the scene it was begun with: a longer run.duration comes after, as a continuation.
      if (!last.same_scene)
        return refuse(run + " in " + folder + " was begun with another scene: " + last.difference,
                      "resume it with its own scene (" + folder +
                          "/scene.resolved.toml); continue it to a longer run.duration once it has finished");
      return {RunAction::resume, {}, {}};
    }
    case RunRequest::sweep:
      if (!last.exists) return {RunAction::begin, {}, {}};
      if (last.status == "finished")
        return last.same_scene ? RunDecision{RunAction::keep, {}, {}} : continue_or_refuse(last, asked_duration, folder);
      // Interrupted, or killed while running (its status never left "running"): on from its checkpoint.
      if (last.same_scene && stopped && last.has_checkpoint) return {RunAction::resume, {}, {}};
      return {RunAction::begin, {}, {}};  // failed, or stopped without a checkpoint: run again
  }
  return refuse("unknown request", "report this as a bug");
}

const char* run_action_name(RunAction a) {
  switch (a) {
    case RunAction::begin: return "begin";
    case RunAction::keep: return "keep";
    case RunAction::resume: return "resume";
    case RunAction::continue_finished: return "continue";
    case RunAction::refuse: return "refuse";
  }
  return "?";
}

}  // namespace suffosion::data
