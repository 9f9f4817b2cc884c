#pragma once
// A regime atlas from a spec file (`suffosion atlas SPEC.toml`, docs/user/atlas.md): a coarse grid over one or
// two scene keys, each point an ensemble of packings, then rounds of refinement that add the midpoint of
// every two neighbouring points whose majority regimes differ, until no neighbours disagree, the intervals
// are as fine as the spec allows, or the run budget is spent. Resumable as a map is (every run keeps its
// folder); every round is a sweep of the store, every run one of its runs at its point.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "data/analysis/regime_map.hpp"
#include "data/study/sinkhole_study.hpp"
#include "solver/scene/settings.hpp"

namespace suffosion::data {

struct AtlasAxis {
  std::string key;             // a scene key, "fluid.inlet_pressure"
  std::vector<double> values;  // the coarse grid's, increasing
  bool log = true;             // midpoints are geometric (a pressure, a cohesion number) or arithmetic
};

struct AtlasSpec {
  std::string source;         // the spec file, for messages
  std::string name = "atlas";
  std::string scene;          // the sinkhole scene file, relative to the spec's folder or absolute
  scene::Settings settings;   // over the scene, for every run (the screening resolution, ...)
  std::vector<AtlasAxis> axes;  // one or two
  int seeds = 2;              // packings per point
  std::uint64_t first_seed = 1;
  std::int64_t budget = 0;    // runs, the coarse grid's included
  int rounds = 4;             // refinement rounds, at most
  double min_step = 0.1;      // an interval is split while (hi - lo) / lo (log: hi / lo - 1) exceeds this
};

// Reads and checks a spec (schema "suffosion.atlas/1"): every problem at once, with its key and line; a
// budget smaller than the coarse grid's runs is refused.
AtlasSpec read_atlas_spec(const std::string& text, const std::string& source);

// A point's outcome for the refinement: its majority regime (Regime::undecided when no regime has more than
// half of its runs), or -1 when none of its runs finished.
int atlas_outcome(const EnsembleSummary& summary);

// The midpoints to add: for each axis, the points that share every other coordinate, in order along it;
// between two neighbours whose outcomes differ (neither -1) and whose interval exceeds min_step, the
// midpoint rounded to 3 significant digits (unless that meets an end). Deterministic, in axis and then
// coordinate order, without duplicates or points already present.
std::vector<std::vector<double>> atlas_midpoints(const std::vector<AtlasAxis>& axes,
                                                 const std::vector<std::vector<double>>& points,
                                                 const std::vector<int>& outcomes, double min_step);

struct AtlasRuns {
  std::vector<MapPoint> done;
  std::vector<int> point_round;  // the round each point of `done` was added in (0: the coarse grid)
  int rounds = 0;                // refinement rounds run
  std::int64_t runs = 0;         // runs asked for (finished, failed, kept from before)
  std::size_t failed = 0;
  std::size_t left_out = 0;      // midpoints the budget or the rounds left out
  bool interrupted = false;
};

// Where an atlas's simulations run when not here one after another: the ranks of an MPI job
// (app/mpi_farm.hpp). run() takes tasks from `next` (null: none left) while it has an idle worker and no
// stop was asked for, simulates each elsewhere and hands its result to `done` on this process, the store's
// only writer; it returns when every task it took is done.
class SimulationFarm {
 public:
  virtual ~SimulationFarm() = default;
  virtual void run(const std::function<SeedTask*()>& next,
                   const std::function<void(SeedTask&, const sim::SinkholeRunResult&)>& done) = 0;
};

// Runs the atlas into `root` (root/<point folder>/seed_N), recording each round as a sweep of kind "atlas";
// every point's scene is read and checked (units, limits) before its round's first run. Without a farm the
// runs go one after another and the map report (map.md, map.csv, map.png) is written in `root` after every
// point; with one, a round's runs go to the farm and the reports follow each round.
AtlasRuns run_atlas(const Study& study, const AtlasSpec& spec, const std::string& scene_text, const std::string& root,
                    SimulationFarm* farm = nullptr);

}  // namespace suffosion::data
