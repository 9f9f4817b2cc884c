#pragma once
// `mpirun -np N suffosion atlas SPEC`: the atlas's runs farmed over the ranks of an MPI job (Open MPI,
// Debian's libopenmpi-dev; built when CMake finds MPI, SUFFOSION_WITH_MPI). Rank 0 reads the spec, decides
// the points, writes the store (the only process that opens it: no SQLite over a network file system) and
// sends one seed at a time to each idle rank; ranks 1..N-1 simulate into the run folders (a file system all
// ranks share) and send back the result. A job killed, or one whose rank died (Open MPI then ends them all),
// run again resumes: the runs it had finished are kept and its running ones resumed from their checkpoints.
#include <memory>
#include <string>

#include "data/study/atlas_study.hpp"

namespace suffosion::app {

// Whether this process is one rank of an MPI job of two or more (mpirun's environment), and so whether
// `atlas` must start MPI; false in a build without MPI.
bool launched_by_mpirun();

// MPI started for the program's life (MPI_Finalize when it ends): this rank and the job's size.
class MpiJob {
 public:
  MpiJob();
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Rank 0, when its atlas is done: every worker leaves its loop.
  void release_workers() const;

 private:
  int rank_ = 0, size_ = 1;
};

// Rank 0's farm: the other ranks of `job` as workers.
std::unique_ptr<data::SimulationFarm> rank_farm(const MpiJob& job);

// A worker's life on ranks 1..N-1: a seed received, simulated into its folder, its result sent back, until
// rank 0 releases it. Notes go to `log_dir`/rank_<r>.log.
int serve_as_worker(const MpiJob& job, const std::string& log_dir);

}  // namespace suffosion::app
