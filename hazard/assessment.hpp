#pragma once
// A site's assessment: from its inputs (site.hpp) to regime probabilities and a sinkhole diameter with
// their uncertainty, on the regime atlas (atlas.hpp), beside the engineering rules (rules.hpp).
//   1. Latin-hypercube samples of every input (sampling.hpp), the same for every flood (paired floods).
//   2. Per sample, the groups of analysis::groups() (the same function the atlas's runs went through),
//      with dP = rho_w g (flood head + water-table depth): the karst's head stays at the water table.
//   3. Two routes from groups to regime: the similarity groups (log Pi_P, log Pi_c, log Pi_Delta) and the
//      paper's P H grouping (log P H / C, log Pi_Delta, log Coh). Each a regime model (regime_model.hpp)
//      fitted on the atlas, bootstrapped over its runs for a band; their spread is model-form uncertainty.
//   4. Diameters per regime: a dropout's lambda / H and a subsidence's trough width / H from the atlas
//      (lognormal; the trough's regressed on the similarity groups, clamped to the atlas's box), times H and
//      the 2D -> 3D shape factor; no surface hole for a stable cavity. Mixed by the regime probabilities.
//   5. The rules on the same samples; the classes; the field check when the site has a survey.
#include <cstdint>
#include <string>
#include <vector>

#include "hazard/atlas.hpp"
#include "hazard/regime_model.hpp"
#include "hazard/site.hpp"

namespace suffosion::hazard {

enum class Route { similarity, paper_ph };
constexpr Route routes[] = {Route::similarity, Route::paper_ph};
const char* route_name(Route r);           // "similarity groups", "paper's P H grouping"
const char* route_key(Route r);            // "similarity", "paper_ph" (CSV)
std::array<const char*, model_features> route_feature_names(Route r);  // "log10 Pi_P", ...

struct Quantiles {
  double p05 = NAN, p10 = NAN, p50 = NAN, p90 = NAN, p95 = NAN;
};

// A size law of the atlas: ln(size / H) = intercept + slope . features (features clamped to the runs' box),
// residual sd `spread`; or a prior when the atlas has too few runs of the regime.
struct SizeLaw {
  std::string name, source;
  bool from_atlas = false;
  std::size_t runs = 0, lower_bounds = 0;  // the runs fitted, and how many of their sizes are lower bounds
  double intercept = 0.0, spread = 0.0;
  Features slope{}, box_min{}, box_max{};
  double median_ratio(const Features& x) const;  // exp(intercept + slope . clamp(x))
};

struct RuleResult {
  std::string key, name, source;
  Quantiles diameter;          // over the samples with a critical size
  double share_without = 0.0;  // samples with no critical void (Drumm: stable at every size)
  double share_beyond = 0.0;   // samples outside the rule's chart (Drumm: h/D > 10)
};

struct GroupShare {
  std::string group;
  double below = 0.0, above = 0.0;  // share of the samples below / above the atlas's runs
};

struct RouteResult {
  Route route = Route::similarity;
  RegimeProbabilities probability{}, low{}, high{};  // the site's mean, and its 5-95 % bootstrap band
  double collapse = 0.0, collapse_low = 0.0, collapse_high = 0.0, collapse_error = 0.0;  // P(dropout + subsidence)
  double in_domain = 0.0;                  // share of the samples inside the atlas's domain
  std::vector<GroupShare> outside;         // by group, the samples outside the runs' range
  Quantiles diameter;                      // the mixture, a stable cavity counted as D = 0
  Quantiles collapse_diameter;             // given a collapse
  double exceed_3m = 0.0, exceed_10m = 0.0;  // P(D > 3 m), P(D > 10 m)
  std::string diameter_class, probability_class;
};

struct ScenarioResult {
  std::string flood;
  Quantiles peak_head, head_drop, thickness, conduit, cohesion, grain;  // m, m, m, m, Pa, m
  Quantiles pi_p, pi_c, pi_delta;
  std::vector<RouteResult> routes;  // in the order of `routes`
  std::vector<RuleResult> rules;
  Quantiles hidden_void;            // a stable cavity's width under the surface: Terzaghi's span, m
  double head_recession = 0.0, time_flooded = 0.0;  // of a head history: m/s, s
  std::vector<Features> cloud;      // up to 600 samples' similarity features, for the phase diagram
  std::vector<double> collapse_sizes, collapse_weights;  // the similarity route's sizes given collapse
};

// The ridge weights the regime model chooses from (a normal prior of sd 1/sqrt(ridge) on each weight of
// the standardised groups: from 0.3 to 32).
inline constexpr std::array<double, 9> ridge_candidates = {10.0, 3.0, 1.0, 0.3, 0.1, 0.03, 0.01, 0.003, 0.001};
// The forms it chooses from: knots per group (0: linear in the log groups; more: a monotone linear spline).
inline constexpr std::array<int, 4> knot_candidates = {0, 1, 2, 3};

// An orifice a few grains wide can clog: an arch of a handful of grains spans it whatever the cover does
// above (2D hoppers of disks jam with a probability that falls steeply from openings of 3 to about 5
// disk diameters: To, Lai & Pak 2001; and it never quite vanishes: Thomas & Durian 2015). A field conduit
// spans 10^3-10^5 grains, so runs whose orifice spans fewer than this many grain diameters test a
// mechanism no site has: they stay in the atlas and its figures, out of the regime model
// (docs/decisions.md, "Grain-scale orifices").
inline constexpr double min_orifice_grains = 6.0;
// Whether an atlas run's orifice is under min_orifice_grains (false when its width is not known).
bool grain_scale_orifice(const AtlasRun& run);

struct ModelFit {
  Route route = Route::similarity;
  std::array<std::size_t, regime_classes> runs{};  // the atlas runs of each regime the model was fitted on
  std::size_t undecided = 0;                       // left out
  std::size_t grain_scale = 0;                     // decided, left out: grain_scale_orifice
  int iterations = 0;
  // The form and the ridge weight, chosen among knot_candidates x ridge_candidates by leave-one-point-out
  // cross-validation: each point of the atlas (its runs on every packing) predicted by the model fitted
  // without it, scored by the mean Brier score (lower is better). The scores, [form][ridge], and the points.
  int knots = 0;
  double ridge = 1.0;
  std::vector<std::vector<double>> cross_validated_brier;
  std::size_t points = 0;
  // Trained without the runs of the tallest cover, scored on them (Brier score, lower is better) against
  // the class frequencies of the training runs.
  double held_out_thickness = 0.0, held_out_brier = NAN, baseline_brier = NAN;
  std::size_t held_out_runs = 0;
};

struct ConvergenceRow {
  std::size_t samples = 0;
  double collapse = 0.0, standard_error = 0.0, seconds = 0.0;
};

struct FieldCheck {
  std::string check, route, outcome, explanation;  // outcome: "pass", "fail", "not checkable"
};

struct Assessment {
  Site site;
  std::string atlas_source, atlas_hash;
  double kappa = 0.0;
  std::size_t atlas_runs = 0;
  std::vector<Features> atlas_features;          // similarity features of the atlas runs (phase diagram)
  std::vector<analysis::Regime> atlas_regimes;
  std::vector<AtlasRun> atlas_sizes;             // the runs with a size, for the lambda / H figure
  // The ranges of the regime model's runs in the grain-scale groups no site can match: Delta / d, Coh.
  double orifice_grains_min = NAN, orifice_grains_max = NAN, coh_min = NAN, coh_max = NAN;
  std::vector<ModelFit> fits;
  SizeLaw dropout_law, subsidence_law;
  std::vector<ScenarioResult> scenarios;
  std::vector<ConvergenceRow> convergence;       // first scenario, similarity route
  std::vector<FieldCheck> field_checks;
  std::vector<std::string> warnings;             // codes: OUT_OF_DOMAIN_PI_C, NO_DROPOUT_RUNS, ...
  std::size_t bootstrap = 0;
  double seconds = 0.0;        // the assessment's wall time, the models' fits included
  double model_seconds = 0.0;  // the regime models' fits (shared by a district's rows: counted in each)
  bool out_of_domain = false;                    // under half the samples inside the atlas (first scenario)
};

// The route's log groups of an atlas run (route_feature_names).
Features features_of(Route route, const AtlasRun& run);

// The regime model of an atlas on one route: its form and ridge weight chosen by leave-one-point-out
// cross-validation, then fitted on every decided run (what assess() uses; the atlas's report draws its
// frontier). Throws SceneError when the atlas has fewer than 2 decided runs.
struct RouteModel {
  ModelFit fit;  // without the held-out scores (assess() adds them)
  RegimeModel model;
};
RouteModel fit_route_model(Route route, const Atlas& atlas);

// The regime models an assessment draws on, per route (in the order of `routes`): the model fitted on
// every decided run, its bootstrap refits (GSL's mt19937 from seed + 1), the atlas's domain and the fit's
// scores. They depend on the atlas, the refits and the seed only: the rows of a district share them.
struct RegimeModels {
  struct OfRoute {
    RegimeModel full;
    std::vector<RegimeModel> resampled;
    Domain domain{{}};
    ModelFit fit;
  };
  std::vector<OfRoute> routes;
  std::string atlas_hash;
  std::size_t bootstrap = 0;
  std::uint64_t seed = 0;
  double seconds = 0.0;  // the fits' wall time, the cross-validation's included
};
RegimeModels fit_regime_models(const Atlas& atlas, std::size_t bootstrap, std::uint64_t seed);

// Throws SceneError when the site is out of the atlas's domain and asks to refuse it. The second form
// takes models fitted on this atlas with the site's seed (std::invalid_argument otherwise).
inline constexpr std::size_t default_bootstrap = 200;  // refits for the bands
Assessment assess(const Site& site, const Atlas& atlas, std::size_t bootstrap = default_bootstrap);
Assessment assess(const Site& site, const Atlas& atlas, const RegimeModels& models);

// The field survey (data/field/*.csv): quantity, low, high, unit, source, confidence, use.
struct SurveyRow {
  std::string quantity, unit, source, confidence, use;
  double low = NAN, high = NAN;
};
std::vector<SurveyRow> read_field_survey(const std::string& path);

}  // namespace suffosion::hazard
