#include "app/mpi_farm.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "solver/core/error.hpp"
#include "solver/scene/sinkhole_scene.hpp"

#ifdef SUFFOSION_WITH_MPI
#include <mpi.h>
#endif

namespace suffosion::app {

bool launched_by_mpirun() {
#ifdef SUFFOSION_WITH_MPI
  for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(size); v && std::atoi(v) > 1) return true;
#endif
  return false;
}

#ifdef SUFFOSION_WITH_MPI

namespace {

constexpr int task_tag = 1, result_tag = 2, release_tag = 3;

// A message as bytes: texts with their length, numbers as they are in memory (every rank is this program
// on one kind of machine).
class Packer {
 public:
  void text(const std::string& s) {
    number(double(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void number(double x) {
    const auto* p = reinterpret_cast<const char*>(&x);
    bytes_.insert(bytes_.end(), p, p + sizeof x);
  }
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class Unpacker {
 public:
  explicit Unpacker(const std::vector<char>& bytes) : bytes_(bytes) {}
  double number() {
    double x = 0;
    if (at_ + sizeof x > bytes_.size()) throw IoError("MPI", "a message ended early", "run every rank with the same suffosion");
    std::memcpy(&x, bytes_.data() + at_, sizeof x);
    at_ += sizeof x;
    return x;
  }
  std::string text() {
    const auto n = std::size_t(number());
    if (at_ + n > bytes_.size()) throw IoError("MPI", "a message ended early", "run every rank with the same suffosion");
    std::string s(bytes_.data() + at_, n);
    at_ += n;
    return s;
  }

 private:
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

void send(const Packer& p, int to, int tag) {
  MPI_Send(p.bytes().data(), int(p.bytes().size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

// A message from `from` (MPI_ANY_SOURCE: any) into `bytes`; its status.
MPI_Status receive(std::vector<char>& bytes, int from) {
  MPI_Status status;
  MPI_Probe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  bytes.resize(std::size_t(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return status;
}

// The fields of a run's result that the store and the analysis take (data::end_seed).
void pack_result(Packer& p, const sim::SinkholeRunResult& r) {
  p.text(r.status), p.text(r.message);
  for (double x : {double(r.steps), r.simulated, r.wall_s, double(r.grains_initial), double(r.grains_final),
                   double(r.bonds_initial), double(r.bonds_broken), r.eroded_mass, r.surface_initial, r.surface_final,
                   r.front_height, r.bond_strength, double(r.lattice_nodes)})
    p.number(x);
}

sim::SinkholeRunResult unpack_result(Unpacker& u) {
  sim::SinkholeRunResult r;
  r.status = u.text(), r.message = u.text();
  r.steps = std::int64_t(u.number()), r.simulated = u.number(), r.wall_s = u.number();
  r.grains_initial = std::size_t(u.number()), r.grains_final = std::size_t(u.number());
  r.bonds_initial = std::size_t(u.number()), r.bonds_broken = std::size_t(u.number());
  r.eroded_mass = u.number(), r.surface_initial = u.number(), r.surface_final = u.number();
  r.front_height = u.number(), r.bond_strength = u.number(), r.lattice_nodes = std::size_t(u.number());
  return r;
}

class RankFarm : public data::SimulationFarm {
 public:
  explicit RankFarm(int size) : size_(size) {}
  void run(const std::function<data::SeedTask*()>& next,
           const std::function<void(data::SeedTask&, const sim::SinkholeRunResult&)>& done) override {
    std::vector<data::SeedTask*> running(std::size_t(size_), nullptr);
    std::size_t outstanding = 0;
    const auto give = [&](int rank) {
      if (data::stop_was_requested()) return;
      data::SeedTask* t = next();
      if (!t) return;
      // The scene as its resolved text (it reads back to the bit), with where its C came from.
      Packer p;
      p.text(t->scene.resolved_toml()), p.text(t->scene.source), p.text(t->scene.bond_strength_source);
      p.text(t->dir), p.number(t->resume ? 1.0 : 0.0);
      send(p, rank, task_tag);
      running[std::size_t(rank)] = t;
      ++outstanding;
    };
    for (int rank = 1; rank < size_; ++rank) give(rank);
    std::vector<char> bytes;
    while (outstanding > 0) {
      const MPI_Status status = receive(bytes, MPI_ANY_SOURCE);
      Unpacker u(bytes);
      const sim::SinkholeRunResult r = unpack_result(u);
      data::SeedTask* t = running[std::size_t(status.MPI_SOURCE)];
      running[std::size_t(status.MPI_SOURCE)] = nullptr;
      --outstanding;
      done(*t, r);
      give(status.MPI_SOURCE);
    }
  }

 private:
  int size_;
};

}  // namespace

MpiJob::MpiJob() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiJob::~MpiJob() { MPI_Finalize(); }

void MpiJob::release_workers() const {
  for (int rank = 1; rank < size_; ++rank) MPI_Send(nullptr, 0, MPI_BYTE, rank, release_tag, MPI_COMM_WORLD);
}

std::unique_ptr<data::SimulationFarm> rank_farm(const MpiJob& job) { return std::make_unique<RankFarm>(job.size()); }

int serve_as_worker(const MpiJob& job, const std::string& log_dir) {
  std::filesystem::create_directories(log_dir);
  std::ofstream log(log_dir + "/rank_" + std::to_string(job.rank()) + ".log", std::ios::app);
  data::stop_on_signals();
  std::vector<char> bytes;
  while (true) {
    const MPI_Status status = receive(bytes, 0);
    if (status.MPI_TAG == release_tag) return 0;
    Unpacker u(bytes);
    const std::string text = u.text(), source = u.text(), bond_source = u.text(), dir = u.text();
    const bool resume = u.number() != 0.0;
    sim::SinkholeRunResult r;
    try {
      scene::SinkholeScene s = scene::read_sinkhole_scene(text, source);
      s.bond_strength_source = bond_source;
      log << "run in " << dir << (resume ? " (resumed)" : "") << std::endl;
      r = data::simulate_seed(s, dir, resume, log);
    } catch (const std::exception& e) {  // recorded as the run's failure by rank 0
      r.status = "failed";
      r.message = e.what();
    }
    Packer p;
    pack_result(p, r);
    send(p, 0, result_tag);
  }
}

#else  // a build without MPI: launched_by_mpirun() is false and nothing below is called

MpiJob::MpiJob() { throw SceneError("mpirun", "this suffosion was built without MPI", "install libopenmpi-dev and build again"); }
MpiJob::~MpiJob() = default;
void MpiJob::release_workers() const {}
std::unique_ptr<data::SimulationFarm> rank_farm(const MpiJob&) { return nullptr; }
int serve_as_worker(const MpiJob&, const std::string&) { return 0; }

#endif

}  // namespace suffosion::app
