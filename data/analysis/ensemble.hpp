#pragma once
// An ensemble: one sinkhole scene run on several packings (sample.seed = first .. first + n - 1, everything
// else the same). The packing alone decides which side of a regime frontier a cover falls on (docs/results/
// paper_cases.md: the paper's dropout scene drops out on four packings of nine), so a
// regime at a point of the parameter space is a distribution over packings, not one run's call. This
// summarises the runs' own analyses (data/analysis/sinkhole_analysis.hpp): how many runs fell in each
// regime, the regime of a strict majority, and t0 and lambda over the runs that have them.
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "solver/analysis/erosion.hpp"

namespace suffosion::data {

// One run of an ensemble, as its analysis left it.
struct EnsembleMember {
  std::uint64_t seed = 0;
  std::size_t grains = 0;  // of the packing, before any erosion
  analysis::Regime regime = analysis::Regime::undecided;
  double confidence = 0.0;
  std::string decided_by;  // the line of the rule that made the call (analysis::RegimeCall::decided_by)
  double t0 = NAN;      // s; NaN: the surface did not cave in
  double lambda = NAN;  // m, at t0; NaN: no t0, or no zone over the threshold
  double eroded_mass = 0.0;  // kg/m at the end
  double wall_s = 0.0;
  // Of the calls with one of the rule's numbers moved (SinkholeAnalysis::rule_sensitivity), how many give
  // `regime`; 0 of 0 for a run not analysed.
  std::size_t variants_agreeing = 0, variants = 0;
  // Empty, or why the member is a shorter run than asked: its continuation to the asked run.duration failed,
  // which gives the folder back as the finished run left it, and that run's result counts (a collapse
  // already seen stays a collapse). The report lists these beside the table.
  std::string shorter_run;
};

// Mean, sample standard deviation (0 for one value) and range of the values that are not NaN.
struct SpreadOf {
  std::size_t count = 0;
  double mean = NAN, sd = NAN, min = NAN, max = NAN;
};
SpreadOf spread_of(const std::vector<double>& values);

// A number as the reports print it: `digits` significant digits, "-" for NaN (a quantity a run lacks).
std::string report_number(double x, int digits = 4);

struct EnsembleSummary {
  std::size_t runs = 0;
  std::size_t count[4] = {0, 0, 0, 0};  // runs per analysis::Regime, in its order
  // The regime of more than half of the runs; undecided when no regime has that (a split ensemble) or when
  // undecided runs are the majority.
  analysis::Regime majority = analysis::Regime::undecided;
  double majority_share = 0.0;  // fraction of the runs in the majority regime (0 when split)
  std::map<std::string, std::size_t> lines;  // runs per line of the rule that made the call (decided_by)
  SpreadOf t0, lambda, eroded_mass;
};

EnsembleSummary summarise_ensemble(const std::vector<EnsembleMember>& members);

// The summary's runs per line of the rule, "progressive climb 4, roof fell 1" (in the lines' order).
std::string lines_text(const EnsembleSummary& summary);

// The summary's majority as a word: its regime, "undecided" when more than half of the runs are,
// "split" when no regime has more than half, "no run" for an empty ensemble.
const char* majority_label(const EnsembleSummary& summary);

}  // namespace suffosion::data
