#include "data/study/atlas_study.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "data/study/calibration_fit.hpp"
#include "solver/core/error.hpp"
#include "solver/scene/scene_keys.hpp"
#include "solver/scene/sinkhole_scene.hpp"
#include "solver/scene/toml_reader.hpp"
#include "solver/sim/sinkhole_model.hpp"
#include "solver/sim/resources.hpp"

namespace suffosion::data {

namespace fs = std::filesystem;

AtlasSpec read_atlas_spec(const std::string& text, const std::string& source) {
  scene::Document doc = scene::Document::from_text(text, source);
  doc.set_key_reference("docs/user/atlas.md");
  scene::DocumentReader r(doc.root());
  AtlasSpec s;
  s.source = source;
  r.attempt([&] {
    if (r.root().text("schema", "", {"suffosion.atlas/1"}).empty())
      throw SceneError(source + ": schema", "the atlas spec names no schema", "add schema = \"suffosion.atlas/1\" at its top");
  });
  scene::TableReader& atlas = r.table("atlas");
  r.attempt([&] { s.name = atlas.folder_name("name", s.name); });
  r.attempt([&] {
    s.scene = atlas.text("scene", "", {});
    if (s.scene.empty())
      throw SceneError(atlas.place("scene"), "the atlas names no sinkhole scene",
                       "write scene = \"data/scenes/paper_dropout.toml\" (relative to the spec's folder)");
  });
  r.attempt([&] { s.settings = atlas.texts("set", {}); });
  r.attempt([&] { s.seeds = int(atlas.integer("seeds", s.seeds, 1, 100)); });
  r.attempt([&] { s.first_seed = std::uint64_t(atlas.integer("first_seed", 1, 0, INT64_MAX)); });
  r.attempt([&] {
    if (!atlas.has("budget"))
      throw SceneError(atlas.place("budget"), "the atlas has no run budget",
                       "write budget = 40 (runs, the coarse grid's included: points x seeds)");
    s.budget = atlas.integer("budget", 0, 1, 1000000);
  });
  r.attempt([&] { s.rounds = int(atlas.integer("rounds", s.rounds, 0, 100)); });
  r.attempt([&] { s.min_step = atlas.number("min_step", s.min_step, 1e-3, 100.0); });
  std::vector<scene::TableReader> axes;
  r.attempt([&] { axes = r.root().array_of_tables("axis"); });
  if (axes.empty() || axes.size() > 2)
    r.attempt([&] {
      throw SceneError(source + ": axis", "an atlas has one or two axes, this one " + std::to_string(axes.size()),
                       "give one or two [[axis]] tables, each with key = \"table.key\" and values = [...]");
    });
  for (scene::TableReader& a : axes) {
    AtlasAxis axis;
    r.attempt([&] {
      axis.key = a.text("key", "", {});
      if (axis.key.find('.') == std::string::npos || axis.key == "sample.seed")
        throw SceneError(a.place("key"), "\"" + axis.key + "\" is not a scene key an atlas can vary",
                         "give a sinkhole scene key such as \"fluid.inlet_pressure\" (the seeds are the spec's seeds)");
    });
    r.attempt([&] {
      axis.values = a.numbers("values", {}, -1e12, 1e12);
      if (axis.values.empty())
        throw SceneError(a.place("values"), "the axis has no values", "write values = [250, 1000, 4000]");
      for (std::size_t k = 1; k < axis.values.size(); ++k)
        if (!(axis.values[k] > axis.values[k - 1]))
          throw SceneError(a.place("values"), "the values do not increase", "list them from the smallest, each once");
    });
    r.attempt([&] {
      axis.log = a.text("scale", "log", {"log", "linear"}) == "log";
      if (axis.log && !axis.values.empty() && !(axis.values.front() > 0.0))
        throw SceneError(a.place("scale"), "a log axis needs positive values", "write scale = \"linear\"");
    });
    s.axes.push_back(axis);
  }
  if (s.axes.size() == 2 && s.axes[0].key == s.axes[1].key)
    r.attempt([&] { throw SceneError(source + ": axis", "the two axes vary one key", "give two different keys"); });
  for (const AtlasAxis& axis : s.axes)
    for (const std::string& setting : s.settings)
      if (setting.rfind(axis.key + "=", 0) == 0)
        r.attempt([&] {
          throw SceneError(atlas.place("set"), "\"" + axis.key + "\" is both an axis and set",
                           "remove it from set: the axis gives its values");
        });
  r.finish();
  std::int64_t grid = s.seeds;
  for (const AtlasAxis& axis : s.axes) grid *= std::int64_t(axis.values.size());
  if (grid > s.budget)
    throw SceneError(source + ": atlas.budget",
                     "the budget of " + std::to_string(s.budget) + " runs is less than the coarse grid's " +
                         std::to_string(grid),
                     "raise budget to " + std::to_string(grid) + " or more, or give fewer values or seeds");
  return s;
}

int atlas_outcome(const EnsembleSummary& summary) { return summary.runs == 0 ? -1 : int(summary.majority); }

namespace {

// x rounded to 3 significant digits.
double three_digits(double x) {
  if (x == 0.0) return 0.0;
  const double scale = std::pow(10.0, 2.0 - std::floor(std::log10(std::abs(x))));
  return std::round(x * scale) / scale;
}

bool finer_than(const AtlasAxis& axis, double lo, double hi, double min_step) {
  return axis.log ? hi / lo - 1.0 <= min_step : (hi - lo) / std::max(std::abs(lo), std::abs(hi)) <= min_step;
}

}  // namespace

std::vector<std::vector<double>> atlas_midpoints(const std::vector<AtlasAxis>& axes,
                                                 const std::vector<std::vector<double>>& points,
                                                 const std::vector<int>& outcomes, double min_step) {
  std::vector<std::vector<double>> out;
  const auto known = [&](const std::vector<double>& p) {
    return std::find(points.begin(), points.end(), p) != points.end() || std::find(out.begin(), out.end(), p) != out.end();
  };
  for (std::size_t a = 0; a < axes.size(); ++a) {
    // the lines along axis a: the points that share every other coordinate, sorted along a
    std::map<std::vector<double>, std::vector<std::size_t>> lines;
    for (std::size_t k = 0; k < points.size(); ++k) {
      std::vector<double> others = points[k];
      others.erase(others.begin() + std::ptrdiff_t(a));
      lines[others].push_back(k);
    }
    for (auto& [others, members] : lines) {
      std::sort(members.begin(), members.end(), [&](std::size_t i, std::size_t j) { return points[i][a] < points[j][a]; });
      for (std::size_t k = 1; k < members.size(); ++k) {
        const std::size_t i = members[k - 1], j = members[k];
        if (outcomes[i] < 0 || outcomes[j] < 0 || outcomes[i] == outcomes[j]) continue;
        const double lo = points[i][a], hi = points[j][a];
        if (finer_than(axes[a], lo, hi, min_step)) continue;
        const double mid = three_digits(axes[a].log ? std::sqrt(lo * hi) : 0.5 * (lo + hi));
        if (!(mid > lo && mid < hi)) continue;
        std::vector<double> p = points[i];
        p[a] = mid;
        if (!known(p)) out.push_back(p);
      }
    }
  }
  return out;
}

namespace {

// The texts of a point's values, as its folder and its sweep label name them.
std::vector<std::string> value_texts(const std::vector<double>& values) {
  std::vector<std::string> texts;
  for (double v : values) texts.push_back(scene::key_number(v));
  return texts;
}

// A point's scene, read and checked (units, limits, the machine's memory) before any run of its round, its
// C taken from the store's calibration when it names one.
MapGridPoint atlas_point(const AtlasSpec& spec, const std::string& scene_text, const std::vector<double>& values,
                         const ResultsStore& store) {
  MapGridPoint p;
  p.values = values;
  p.texts = value_texts(values);
  scene::Settings settings = spec.settings;
  std::vector<std::string> keys;
  for (std::size_t k = 0; k < spec.axes.size(); ++k) {
    settings.push_back(spec.axes[k].key + "=" + p.texts[k]);
    keys.push_back(spec.axes[k].key);
    p.label += (k ? ", " : "") + spec.axes[k].key + "=" + p.texts[k];
  }
  p.scene = scene::read_sinkhole_scene(scene_text, spec.scene, settings);
  resolve_bond_strength(p.scene, store);  // a sample.calibration_run's C
  std::ostringstream quiet;
  scene::SinkholeScene checked = p.scene;
  const auto units = sim::check_sinkhole_scene(checked, quiet);
  const sim::RunResources need = sim::estimate_resources(checked, units.get(), 1);
  if (need.memory_bytes > 0.8 * sim::machine_memory_bytes())
    throw SceneError(spec.source + ": " + p.label,
                     "the point needs about " + sim::bytes_text(need.memory_bytes) + " of memory, this machine has " +
                         sim::bytes_text(sim::machine_memory_bytes()),
                     "lower lattice.nodes_per_diameter in set, or narrow the axis");
  p.folder = map_point_folder(keys, p.texts);
  return p;
}

// A round's points on the farm: each seed begun when a worker is free (so that a stopped atlas leaves no run
// begun and never sent), its result stored as it comes, then the points' ensembles in seed order.
std::vector<EnsembleRuns> farm_round(const Study& study, const AtlasSpec& spec, const std::vector<MapGridPoint>& points,
                                     const std::string& root, std::int64_t sweep, SimulationFarm& farm) {
  struct Slot {
    std::size_t point;
    scene::SinkholeScene scene;
    std::string dir;
    SeedTask task;
    Seeded seeded;
    bool done = false;
  };
  std::vector<Slot> slots;
  for (std::size_t k = 0; k < points.size(); ++k)
    for (int n = 0; n < spec.seeds; ++n) {
      Slot slot{k, points[k].scene, "", {}, {}, false};
      slot.scene.seed = spec.first_seed + std::uint64_t(n);
      slot.dir = (fs::path(root) / points[k].folder / ("seed_" + std::to_string(slot.scene.seed))).string();
      slots.push_back(std::move(slot));
    }
  std::size_t taken = 0;
  const auto next = [&]() -> SeedTask* {
    while (taken < slots.size()) {
      Slot& slot = slots[taken++];
      slot.task = begin_seed(study, slot.scene, slot.dir);
      if (!slot.task.keep) return &slot.task;
      slot.seeded = end_seed(study, slot.task, nullptr);
      slot.done = true;
    }
    return nullptr;
  };
  const auto done = [&](SeedTask& task, const sim::SinkholeRunResult& r) {
    for (Slot& slot : slots)
      if (&slot.task == &task) {
        slot.seeded = end_seed(study, task, &r);
        slot.done = true;
      }
  };
  farm.run(next, done);
  std::vector<EnsembleRuns> out(points.size());
  for (Slot& slot : slots) {
    EnsembleRuns& e = out[slot.point];
    if (!slot.done) {  // never begun: the atlas was stopped first
      e.interrupted = true;
      continue;
    }
    if (slot.seeded.run_id >= 0) study.store.add_sweep_run(sweep, slot.seeded.run_id, points[slot.point].label);
    if (slot.seeded.status == "interrupted") e.interrupted = true;
    else if (slot.seeded.status == "failed")
      e.failed.push_back(seed_failure_note(study, slot.seeded, slot.scene.seed, slot.dir));
    else e.members.push_back(slot.seeded.member);
  }
  return out;
}

}  // namespace

AtlasRuns run_atlas(const Study& study, const AtlasSpec& spec, const std::string& scene_text, const std::string& root,
                    SimulationFarm* farm) {
  AtlasRuns out;
  std::vector<std::string> keys;
  for (const AtlasAxis& a : spec.axes) keys.push_back(a.key);
  // the coarse grid
  std::vector<std::vector<double>> round_points;
  for (double x : spec.axes[0].values)
    if (spec.axes.size() == 1) round_points.push_back({x});
    else
      for (double y : spec.axes[1].values) round_points.push_back({x, y});
  std::vector<std::vector<double>> all;
  std::vector<int> outcomes;
  for (int round = 0; round <= spec.rounds && !round_points.empty(); ++round) {
    // what the budget allows, in the midpoints' order; those it leaves out come back as the next round's
    // midpoints, and are counted when the atlas stops
    const std::int64_t affordable = (spec.budget - out.runs) / spec.seeds;
    if (affordable <= 0) break;
    std::vector<MapGridPoint> points;
    for (std::size_t k = 0; k < round_points.size() && std::int64_t(k) < affordable; ++k)
      points.push_back(atlas_point(spec, scene_text, round_points[k], study.store));
    std::string vary = "round " + std::to_string(round) + ":";
    for (const MapGridPoint& p : points) vary += " (" + p.label + ")";
    const std::int64_t sweep = study.store.sweep("atlas", spec.name, vary, root + "#round" + std::to_string(round));
    study.log << "atlas " << spec.name << ", round " << round << ": " << points.size() << " points x " << spec.seeds
              << " seeds" << std::endl;
    std::vector<EnsembleRuns> farmed;
    if (farm) farmed = farm_round(study, spec, points, root, sweep, *farm);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const MapGridPoint& p = points[k];
      const std::string dir = (fs::path(root) / p.folder).string();
      study.log << "point " << k + 1 << " of " << points.size() << ": " << p.folder << std::endl;
      const EnsembleRuns runs =
          farm ? farmed[k] : run_ensemble_seeds(study, p.scene, spec.seeds, spec.first_seed, dir, sweep, p.label);
      out.runs += spec.seeds;
      if (runs.interrupted) {
        out.interrupted = true;
        return out;
      }
      MapPoint m = reported_point(study, p, runs, dir);
      out.failed += m.failed;
      all.push_back(m.values);
      outcomes.push_back(atlas_outcome(m.summary));
      out.done.push_back(std::move(m));
      out.point_round.push_back(round);
      if (study.reports.map) study.reports.map(root, spec.name, keys, out.done);
    }
    out.rounds = round;
    round_points = atlas_midpoints(spec.axes, all, outcomes, spec.min_step);
  }
  out.left_out = round_points.size();  // the midpoints the rounds or the budget left out
  return out;
}

}  // namespace suffosion::data
