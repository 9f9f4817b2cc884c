#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "data/study/folder_lock.hpp"
#include "data/study/run_lifecycle.hpp"

using namespace suffosion::data;

namespace {
FolderRun run_in_folder(const std::string& status, bool same_scene, bool checkpoint, double duration = 1.0) {
  FolderRun f;
  f.exists = true;
  f.id = 7;
  f.status = status;
  f.same_scene = same_scene;
  f.only_duration_differs = !same_scene;
  f.difference = same_scene ? "" : "`duration = 2.0` here, `duration = 1.0` in the run's scene";
  f.duration = duration;
  f.has_checkpoint = checkpoint;
  return f;
}
RunAction action(const FolderRun& f, RunRequest r, double asked = 1.0) { return decide_run(f, r, asked, "out/x").action; }
}  // namespace

TEST_CASE("a sweep keeps a finished run, resumes a stopped one, continues a shorter one, runs a failed one again",
          "[unit][study]") {
  CHECK(action(FolderRun{}, RunRequest::sweep) == RunAction::begin);
  CHECK(action(run_in_folder("finished", true, true), RunRequest::sweep) == RunAction::keep);
  CHECK(action(run_in_folder("finished", true, false), RunRequest::sweep) == RunAction::keep);
  CHECK(action(run_in_folder("interrupted", true, true), RunRequest::sweep) == RunAction::resume);
  CHECK(action(run_in_folder("running", true, true), RunRequest::sweep) == RunAction::resume);  // killed
  CHECK(action(run_in_folder("running", true, false), RunRequest::sweep) == RunAction::begin);  // killed early
  CHECK(action(run_in_folder("failed", true, true), RunRequest::sweep) == RunAction::begin);
  CHECK(action(run_in_folder("finished", false, true), RunRequest::sweep, 2.0) == RunAction::continue_finished);
  // another scene's stopped run in the folder: run the asked scene from the start
  CHECK(action(run_in_folder("interrupted", false, true), RunRequest::sweep, 2.0) == RunAction::begin);
}

TEST_CASE("a finished run is continued only to a longer duration of the same scene with its final state",
          "[unit][study]") {
  const RunDecision shorter = decide_run(run_in_folder("finished", false, true, 2.0), RunRequest::sweep, 1.5, "out/x");
  CHECK(shorter.action == RunAction::refuse);
  CHECK_THAT(shorter.problem, Catch::Contains("finished at run.duration = 2 s"));
  CHECK_THAT(shorter.fix, Catch::Contains("longer run.duration"));
  const RunDecision no_state = decide_run(run_in_folder("finished", false, false), RunRequest::resume, 2.0, "out/x");
  CHECK(no_state.action == RunAction::refuse);
  CHECK_THAT(no_state.problem, Catch::Contains("kept no final state"));
  FolderRun other = run_in_folder("finished", false, true);
  other.only_duration_differs = false;
  other.difference = "`inlet_pressure = 500.0` here, `inlet_pressure = 1000.0` in the run's scene";
  const RunDecision refused = decide_run(other, RunRequest::sweep, 2.0, "out/x");
  CHECK(refused.action == RunAction::refuse);
  CHECK_THAT(refused.problem, Catch::Contains("of another scene: `inlet_pressure = 500.0`"));
  CHECK(action(run_in_folder("finished", false, true), RunRequest::resume, 2.0) == RunAction::continue_finished);
}

TEST_CASE("resuming needs a run of this scene with a checkpoint, and a plain run begins unless a finished one is there", "[unit][study]") {
  const RunDecision none = decide_run(FolderRun{}, RunRequest::resume, 1.0, "out/x");
  CHECK(none.action == RunAction::refuse);
  CHECK_THAT(none.problem, Catch::Contains("no run in out/x"));
  CHECK(action(run_in_folder("interrupted", true, true), RunRequest::resume) == RunAction::resume);
  CHECK(action(run_in_folder("failed", true, true), RunRequest::resume) == RunAction::resume);
  const RunDecision lost = decide_run(run_in_folder("running", true, false), RunRequest::resume, 1.0, "out/x");
  CHECK(lost.action == RunAction::refuse);
  CHECK_THAT(lost.problem, Catch::Contains("left no checkpoint"));
  const RunDecision other = decide_run(run_in_folder("interrupted", false, true), RunRequest::resume, 2.0, "out/x");
  CHECK(other.action == RunAction::refuse);
  CHECK_THAT(other.problem, Catch::Contains("begun with another scene"));
  for (const char* status : {"interrupted", "failed", "running"})
    CHECK(action(run_in_folder(status, true, true), RunRequest::run) == RunAction::begin);
  CHECK(action(FolderRun{}, RunRequest::run) == RunAction::begin);
  // A finished run is never overwritten by a plain run: only by --force.
  const RunDecision over = decide_run(run_in_folder("finished", true, true), RunRequest::run, 1.0, "out/x");
  CHECK(over.action == RunAction::refuse);
  CHECK_THAT(over.problem, Catch::Contains("holds run 7, finished"));
  CHECK_THAT(over.fix, Catch::Contains("--force"));
  CHECK(action(run_in_folder("finished", true, true), RunRequest::replace) == RunAction::begin);
}

TEST_CASE("a run folder is held by one process at a time, and a killed run's lock is taken over", "[unit][study]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "suffosion_test_folder_lock";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    const FolderLock held(dir.string());
    CHECK_THROWS_WITH(FolderLock(dir.string()), Catch::Contains("another run (process " + std::to_string(::getpid())) &&
                                                    Catch::Contains("is writing this folder"));
  }
  CHECK_FALSE(std::filesystem::exists(dir / ".suffosion.lock"));  // released with its run
  // The lock of a process that is gone (here a child that has exited) does not hold the folder.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  std::ofstream(dir / ".suffosion.lock") << child << "\n";
  CHECK_NOTHROW(FolderLock(dir.string()));
}
