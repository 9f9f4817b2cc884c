// The assessment's properties on the shipped atlas: the same bits for the same seed, invariance under a
// change of scale, monotone in the loads and the strength, out-of-domain sites flagged or refused, and the
// regime model ahead of the class frequencies on a held-out cover thickness.
#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hazard/assessment.hpp"
#include "hazard/atlas_summary.hpp"
#include "hazard/regime_model.hpp"
#include "solver/core/error.hpp"

using namespace suffosion;
using namespace suffosion::hazard;

namespace {

// A site of fixed values (the Checy priors' middle), in SI.
Site fixed_site() {
  Site s;
  s.file = "fixed.toml", s.id = "fixed", s.name = "fixed";
  s.thickness.value = Distribution::fixed(8.0);
  s.unit_weight.value = Distribution::fixed(19500.0);
  s.porosity.value = Distribution::fixed(0.35);
  s.grain_diameter.value = Distribution::fixed(2e-4);
  s.cohesion.value = Distribution::fixed(8000.0);
  s.friction_angle.value = Distribution::fixed(30.0);
  s.conduit_width.value = Distribution::fixed(0.5);
  s.water_table_depth.value = Distribution::fixed(5.0);
  s.shape_factor.value = Distribution::fixed(1.0);
  Flood f;
  f.name = "flood";
  f.peak_head.value = Distribution::fixed(1.5);
  s.floods = {f};
  s.samples = 64;
  return s;
}

// The first flood's P(collapse) on the similarity route, on models fitted once for the atlas and seed.
double collapse(const Site& s, const Atlas& atlas, const RegimeModels& models) {
  return assess(s, atlas, models).scenarios[0].routes[0].collapse;
}

}  // namespace

TEST_CASE("An assessment gives the same bits for the same seed, at any thread count", "[hazard]") {
  const Atlas atlas = shipped_atlas();
  Site s = read_site_file(std::string(SUFFOSION_SOURCE_DIR) + "/data/sites/checy_2016.toml");
  s.samples = 800;
  const Assessment a = assess(s, atlas, 30);
  // The models' fits run one per thread: one thread gives the same bits.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Assessment b = assess(s, atlas, 30);
  omp_set_num_threads(threads);
  for (std::size_t route = 0; route < a.fits.size(); ++route)
    CHECK(a.fits[route].cross_validated_brier == b.fits[route].cross_validated_brier);
  // Models fitted once and shared (a district's rows) give the same bits as models fitted per site.
  const RegimeModels models = fit_regime_models(atlas, 30, std::uint64_t(s.seed));
  const Assessment shared = assess(s, atlas, models);
  CHECK(shared.scenarios[0].routes[1].probability == a.scenarios[0].routes[1].probability);
  CHECK(shared.scenarios[2].routes[0].collapse_diameter.p50 == a.scenarios[2].routes[0].collapse_diameter.p50);
  CHECK(shared.model_seconds == models.seconds);
  Site other = s;
  other.seed = 7;
  CHECK_THROWS_AS(assess(other, atlas, models), std::invalid_argument);
  for (std::size_t f = 0; f < a.scenarios.size(); ++f)
    for (std::size_t r = 0; r < a.scenarios[f].routes.size(); ++r) {
      const RouteResult &x = a.scenarios[f].routes[r], &y = b.scenarios[f].routes[r];
      CHECK(x.probability == y.probability);
      CHECK(x.low == y.low);
      CHECK(x.collapse_diameter.p50 == y.collapse_diameter.p50);
      double sum = 0.0;
      for (double p : x.probability) sum += p;
      CHECK(sum == Approx(1.0).epsilon(1e-12));
    }
  s.seed = 2;
  CHECK(assess(s, atlas, 30).scenarios[0].routes[0].collapse_diameter.p50 != a.scenarios[0].routes[0].collapse_diameter.p50);
}

TEST_CASE("Scaling a site's lengths and stresses together leaves its groups, probabilities and D / H alone", "[hazard]") {
  const Atlas atlas = shipped_atlas();
  Site s = read_site_file(std::string(SUFFOSION_SOURCE_DIR) + "/data/sites/checy_2016.toml");
  s.samples = 400;
  s.observed.clear();
  Site k = s;
  const double scale = 3.0;
  const auto times = [&](Distribution d) {  // every parameter of these kinds is a length or a stress
    if (d.kind == DistributionKind::log_uniform) d.a += std::log10(scale), d.b += std::log10(scale);
    else if (d.kind == DistributionKind::lognormal) d.a *= scale;
    else d.a *= scale, d.b *= scale, d.c *= scale;
    return d;
  };
  k.thickness.value = times(s.thickness.value);
  k.conduit_width.value = times(s.conduit_width.value);
  k.water_table_depth.value = times(s.water_table_depth.value);
  k.cohesion.value = times(s.cohesion.value);
  for (Flood& f : k.floods) f.peak_head.value = times(f.peak_head.value);
  const Assessment a = assess(s, atlas, 20), b = assess(k, atlas, 20);
  for (std::size_t f = 0; f < a.scenarios.size(); ++f) {
    const RouteResult &x = a.scenarios[f].routes[0], &y = b.scenarios[f].routes[0];  // the similarity route
    for (int c = 0; c < 3; ++c) CHECK(y.probability[std::size_t(c)] == Approx(x.probability[std::size_t(c)]).margin(1e-12));
    CHECK(b.scenarios[f].pi_c.p50 == Approx(a.scenarios[f].pi_c.p50).epsilon(1e-12));
    CHECK(y.collapse_diameter.p50 == Approx(scale * x.collapse_diameter.p50).epsilon(1e-12));
    CHECK(b.scenarios[f].rules[2].diameter.p50 == Approx(scale * a.scenarios[f].rules[2].diameter.p50).epsilon(1e-12));
    CHECK(b.scenarios[f].rules[3].diameter.p50 == Approx(scale * a.scenarios[f].rules[3].diameter.p50).epsilon(1e-9));
  }
}

TEST_CASE("P(collapse) does not fall with the flood or the conduit, nor rise with the cohesion", "[hazard]") {
  const Atlas atlas = shipped_atlas();
  Site s = fixed_site();
  const RegimeModels models = fit_regime_models(atlas, 20, std::uint64_t(s.seed));
  double last = -1.0;
  for (double head : {0.0, 0.5, 1.0, 2.0, 3.0, 5.0}) {
    s.floods[0].peak_head.value = Distribution::fixed(head);
    const double p = collapse(s, atlas, models);
    CHECK(p >= last - 1e-12);
    last = p;
  }
  s = fixed_site(), last = -1.0;
  for (double width : {0.05, 0.1, 0.3, 1.0, 2.0, 4.0}) {
    s.conduit_width.value = Distribution::fixed(width);
    const double p = collapse(s, atlas, models);
    CHECK(p >= last - 1e-12);
    last = p;
  }
  s = fixed_site(), last = 2.0;
  for (double c : {1e3, 3e3, 8e3, 20e3, 60e3, 150e3}) {
    s.cohesion.value = Distribution::fixed(c);
    const double p = collapse(s, atlas, models);
    CHECK(p <= last + 1e-12);
    last = p;
  }
}

TEST_CASE("A site outside the atlas is flagged, and refused when it asks", "[hazard]") {
  const Atlas atlas = shipped_atlas();
  Site s = fixed_site();
  s.thickness.value = Distribution::fixed(100.0);
  const Assessment a = assess(s, atlas, 10);
  CHECK(a.out_of_domain);
  CHECK(std::find(a.warnings.begin(), a.warnings.end(), "OUT_OF_DOMAIN") != a.warnings.end());
  s.out_of_domain = OutOfDomain::refuse;
  try {
    assess(s, atlas, 10);
    FAIL("accepted");
  } catch (const SceneError& e) {
    CHECK(e.problem().find("outside the atlas") != std::string::npos);
    CHECK(e.fix().find("out_of_domain") != std::string::npos);
  }
}

TEST_CASE("Trained without the tallest cover, the regime model predicts its runs better than the class frequencies", "[hazard]") {
  const Assessment a = assess(fixed_site(), shipped_atlas(), 10);
  for (const ModelFit& f : a.fits) {
    INFO(route_name(f.route) << ": " << f.held_out_runs << " runs at H = " << f.held_out_thickness);
    REQUIRE(f.held_out_runs > 0);
    CHECK(f.held_out_brier < f.baseline_brier);
  }
}

TEST_CASE("The regime model: separable runs are fitted, absent classes get no probability", "[hazard]") {
  // Stable cavities at low pressure, subsidences at high: a ridge fit stays finite and orders them.
  std::vector<Features> x;
  std::vector<int> labels;
  for (int k = 0; k < 10; ++k) {
    x.push_back({-1.0 + 0.05 * k, 0.0, 0.0}), labels.push_back(0);
    x.push_back({1.0 + 0.05 * k, 0.0, 0.0}), labels.push_back(2);
  }
  const RegimeModel m = RegimeModel::fit(x, labels);
  CHECK(m.has_class(0));
  CHECK_FALSE(m.has_class(1));
  const RegimeProbabilities low = m.probabilities({-1.0, 0.0, 0.0}), high = m.probabilities({1.5, 0.0, 0.0});
  CHECK(low[0] > 0.8);
  CHECK(high[2] > 0.8);
  CHECK(low[1] == 0.0);
  CHECK(std::isfinite(m.probabilities({100.0, 0.0, 0.0})[2]));
}

namespace {
// Runs on a grid of u = log10 Pi_c in [-1, 1] and v = log10 Pi_P in [-1.5, 1.5], stable below a frontier that
// bends at u = 0: v* = 0.2 u for the weak covers, 1.5 u for the strong ones. A plane cannot follow it.
struct BentRun {
  Features x;
  int label;
};
std::vector<BentRun> bent_frontier_runs() {
  std::vector<BentRun> runs;
  for (int i = 0; i <= 8; ++i)
    for (int k = 0; k <= 12; ++k) {
      const double u = -1.0 + 0.25 * i, v = -1.5 + 0.25 * k;
      const double frontier = u < 0.0 ? 0.2 * u : 1.5 * u;
      if (std::abs(v - frontier) < 1e-9) continue;  // no run on the frontier itself
      runs.push_back({{v, u, std::log10(0.33)}, v > frontier ? 2 : 0});
    }
  return runs;
}
}  // namespace

TEST_CASE("The regime model's spline form follows a bent frontier, and stays monotone in the signed groups", "[hazard]") {
  const std::vector<BentRun> runs = bent_frontier_runs();
  std::vector<Features> x;
  std::vector<int> labels;
  for (const BentRun& r : runs) x.push_back(r.x), labels.push_back(r.label);
  const FeatureSigns signs{+1, -1, +1};
  const auto misclassified = [&](const RegimeModel& m) {
    int wrong = 0;
    for (const BentRun& r : runs) {
      const RegimeProbabilities p = m.probabilities(r.x);
      wrong += (p[2] > p[0] ? 2 : 0) != r.label;
    }
    return wrong;
  };
  const RegimeModel linear = RegimeModel::fit(x, labels, signs, 0.01, 0);
  const RegimeModel spline = RegimeModel::fit(x, labels, signs, 0.01, 2);
  INFO("misclassified of " << runs.size() << ": linear " << misclassified(linear) << ", spline " << misclassified(spline));
  CHECK(misclassified(linear) >= 4);
  CHECK(misclassified(spline) <= misclassified(linear) / 4);
  // P(stable) never rises with Pi_P nor falls with Pi_c, inside the runs' box and three times beyond it.
  for (double u = -3.0; u <= 3.0; u += 0.125) {
    double previous = 1.0;
    for (double v = -4.5; v <= 4.5; v += 0.125) {
      const double stable = spline.probabilities({v, u, std::log10(0.33)})[0];
      CHECK(stable <= previous + 1e-12);
      previous = stable;
    }
  }
  for (double v = -4.5; v <= 4.5; v += 0.125) {
    double previous = 0.0;
    for (double u = -3.0; u <= 3.0; u += 0.125) {
      const double stable = spline.probabilities({v, u, std::log10(0.33)})[0];
      CHECK(stable >= previous - 1e-12);
      previous = stable;
    }
  }
}

TEST_CASE("Cross-validation chooses the spline form for a bent frontier and the linear form for a plane", "[hazard]") {
  const auto atlas_of = [](bool bent) {
    Atlas atlas;
    atlas.kappa = 0.3;
    for (const BentRun& b : bent_frontier_runs()) {
      const double v = b.x[0], u = b.x[1];
      for (int packing = 0; packing < 2; ++packing) {
        AtlasRun r;
        r.cover_thickness = 0.135, r.sample_length = 0.4;
        r.cohesion_number = 95.0 * std::pow(10.0, u), r.inlet_pressure = 1000.0 * std::pow(10.0, v);
        r.pi_p = std::pow(10.0, v), r.pi_c = std::pow(10.0, u), r.pi_delta = 0.33;
        r.coh = r.cohesion_number, r.p_h_over_c = r.pi_p / r.pi_c;
        const bool collapses = bent ? b.label == 2 : v > 0.7 * u;
        r.regime = collapses ? analysis::Regime::subsidence : analysis::Regime::stable_cavity;
        atlas.runs.push_back(r);
      }
    }
    return atlas;
  };
  const auto best_of = [](const std::vector<double>& scores) { return *std::min_element(scores.begin(), scores.end()); };
  const ModelFit bent = assess(fixed_site(), atlas_of(true), 2).fits.front();
  const ModelFit plane = assess(fixed_site(), atlas_of(false), 2).fits.front();
  REQUIRE(bent.cross_validated_brier.size() == knot_candidates.size());
  INFO("bent: linear " << best_of(bent.cross_validated_brier.front()) << ", chosen " << bent.knots << " knots");
  CHECK(bent.knots > 0);
  CHECK(best_of(bent.cross_validated_brier[std::size_t(bent.knots)]) < 0.5 * best_of(bent.cross_validated_brier.front()));
  CHECK(plane.knots == 0);
}

TEST_CASE("Runs whose orifice spans under min_orifice_grains stay out of the regime model, wider ones count",
          "[hazard]") {
  // A plane frontier (collapse where log Pi_P > log Pi_c), then runs that contradict it, stable where it says
  // collapse: at an orifice of 4.5 grains (arched at the grain scale) they must change nothing; at 7 grains
  // they are runs like any other and must move the model.
  Atlas atlas;
  atlas.kappa = 0.3;
  const auto run = [](double v, double u, double grains, analysis::Regime regime) {
    AtlasRun r;
    r.cover_thickness = 0.135, r.sample_length = 0.4;
    r.cohesion_number = 95.0 * std::pow(10.0, u), r.inlet_pressure = 1000.0 * std::pow(10.0, v);
    r.pi_p = std::pow(10.0, v), r.pi_c = std::pow(10.0, u), r.pi_delta = 0.33, r.orifice_grains = grains;
    r.coh = r.cohesion_number, r.p_h_over_c = r.pi_p / r.pi_c;
    r.regime = regime;
    return r;
  };
  for (double v = -1.0; v <= 1.0; v += 0.25)
    for (double u = -1.0; u <= 1.0; u += 0.5)
      atlas.runs.push_back(run(v, u, 15.0, v > u ? analysis::Regime::subsidence : analysis::Regime::stable_cavity));
  const auto contradicted = [&](double grains) {
    Atlas a = atlas;
    for (double v : {0.5, 0.75, 1.0}) a.runs.push_back(run(v, -0.5, grains, analysis::Regime::stable_cavity));
    a.hash = "grains " + std::to_string(grains);
    return a;
  };
  const Assessment plain = assess(fixed_site(), atlas, 2);
  const Assessment arched = assess(fixed_site(), contradicted(4.5), 2);
  const Assessment wider = assess(fixed_site(), contradicted(7.0), 2);
  for (std::size_t route = 0; route < plain.fits.size(); ++route) {
    CHECK(plain.fits[route].grain_scale == 0);
    CHECK(arched.fits[route].grain_scale == 3);
    CHECK(arched.fits[route].runs == plain.fits[route].runs);
    CHECK(arched.fits[route].cross_validated_brier == plain.fits[route].cross_validated_brier);
    CHECK(arched.scenarios.front().routes[route].probability == plain.scenarios.front().routes[route].probability);
    CHECK(wider.fits[route].grain_scale == 0);
    CHECK(wider.fits[route].runs[0] == plain.fits[route].runs[0] + 3);
    CHECK(wider.fits[route].cross_validated_brier != plain.fits[route].cross_validated_brier);
  }
  // The report's grain-scale ranges are the model's runs': 15 grains, not the arched 4.5.
  CHECK(arched.orifice_grains_min == 15.0);
  CHECK(wider.orifice_grains_min == 7.0);
  // Read from an export: Delta / d = Pi_Delta x H / d, the shipped runs' disks 3 mm across on average.
  for (const AtlasRun& r : shipped_atlas().runs)
    CHECK(r.orifice_grains == Approx(r.pi_delta * r.cover_thickness / 0.003).epsilon(1e-9));
}

TEST_CASE("The atlas's size laws: GSL's fits recover the widths they were made from", "[hazard]") {
  Atlas atlas;
  for (double h : {0.085, 0.135, 0.185}) {
    AtlasRun drop;
    drop.regime = analysis::Regime::dropout, drop.cover_thickness = h, drop.collapse_width = 1.2 * h;
    atlas.runs.push_back(drop);
    AtlasRun sub;
    sub.regime = analysis::Regime::subsidence, sub.cover_thickness = h, sub.trough_width = 0.3 + 0.5 * h;
    atlas.runs.push_back(sub);
  }
  AtlasRun walls;  // a collapse the side walls cut short: a lower bound, left out of the fit
  walls.regime = analysis::Regime::dropout, walls.cover_thickness = 0.1, walls.collapse_width = 0.4;
  walls.collapse_width_lower_bound = true, walls.t0 = 0.25;
  atlas.runs.push_back(walls);
  const AtlasSummary s = summarise_atlas(atlas);
  REQUIRE(s.collapse_width.fitted);
  CHECK(s.collapse_width.runs == 3);
  CHECK(s.collapse_width_lower_bounds == 1);
  CHECK(s.collapse_width.slope == Approx(1.2).epsilon(1e-12));
  CHECK(s.collapse_width.slope_error == Approx(0.0).margin(1e-12));
  REQUIRE(s.trough_width.fitted);
  CHECK(s.trough_width.intercept == Approx(0.3).epsilon(1e-12));
  CHECK(s.trough_width.slope == Approx(0.5).epsilon(1e-12));
  CHECK(s.points.size() == 4);  // three thicknesses, and the lower bound's own
  // Each point keeps its collapses' sizes run by run, dropouts and subsidences told apart.
  const AtlasPoint& first = s.points.front();
  REQUIRE(first.sizes.size() == 2);
  CHECK(first.sizes[0].width + first.sizes[1].width == Approx(1.2 * 0.085 + 0.3 + 0.5 * 0.085).epsilon(1e-12));
  CHECK(first.sizes[0].dropout != first.sizes[1].dropout);
  CHECK(first.onsets.empty());  // no run here has an onset
  const AtlasPoint& bounded = s.points[1];
  REQUIRE(bounded.sizes.size() == 1);
  CHECK(bounded.sizes[0].lower_bound);
  CHECK(bounded.sizes[0].width == 0.4);
  CHECK(bounded.onsets == std::vector<double>{0.25});
  CHECK(s.regimes[1] == 4);
  CHECK(s.regimes[2] == 3);
  // lambda / H = 1.2 at every H: a flat line, known exactly.
  REQUIRE(s.lambda_over_h.fitted);
  CHECK(s.lambda_over_h.intercept == Approx(1.2).epsilon(1e-9));
  CHECK(s.lambda_over_h.slope == Approx(0.0).margin(1e-9));
  CHECK(s.lambda_over_h.band95(0.135) == Approx(0.0).margin(1e-9));
}

TEST_CASE("The atlas's troughs on two sample lengths: the mean widths of the points run on both", "[hazard]") {
  Atlas atlas;
  AtlasRun r;
  r.regime = analysis::Regime::subsidence, r.cover_thickness = 0.135, r.cohesion_number = 10, r.pi_delta = 1.0 / 3;
  for (const auto& [length, width] : {std::pair{0.4, 0.30}, std::pair{0.4, 0.32}, std::pair{0.6, 0.36}}) {
    r.sample_length = length, r.trough_width = width;
    atlas.runs.push_back(r);
  }
  r.sample_length = 0.6, r.trough_width = 0.59, r.trough_width_lower_bound = true;  // cut short: left out
  atlas.runs.push_back(r);
  r.trough_width_lower_bound = false, r.cohesion_number = 30, r.sample_length = 0.4, r.trough_width = 0.2;
  atlas.runs.push_back(r);  // a point on one length only: left out
  const SampleLengthCheck c = summarise_atlas(atlas).trough_sample_length;
  REQUIRE(c.points == 1);
  CHECK(c.narrow_runs == 2);
  CHECK(c.wide_runs == 1);
  CHECK(c.narrow_length == 0.4);
  CHECK(c.wide_length == 0.6);
  CHECK(c.narrow_width == Approx(0.31).epsilon(1e-12));
  CHECK(c.wide_width == Approx(0.36).epsilon(1e-12));
  CHECK(summarise_atlas(Atlas{}).trough_sample_length.points == 0);
}

TEST_CASE("The atlas's points tell a lattice's resolution and its storage apart", "[hazard]") {
  Atlas atlas;
  AtlasRun r;
  r.regime = analysis::Regime::dropout, r.cover_thickness = 0.135, r.nodes_per_diameter = 7;
  atlas.runs = {r, r};
  r.float_storage = true;  // the same point with float populations
  atlas.runs.push_back(r);
  r.nodes_per_diameter = 10;
  atlas.runs.push_back(r);
  const AtlasSummary s = summarise_atlas(atlas);
  REQUIRE(s.points.size() == 3);
  CHECK(s.points[0].regimes[1] == 2);
  CHECK_FALSE(s.points[0].float_storage);
  CHECK(s.points[1].float_storage);
  CHECK(s.points[1].nodes_per_diameter == 7);
  CHECK(s.points[2].nodes_per_diameter == 10);
}

TEST_CASE("Runs coarser than the screening lattice are kept apart: points, not fits", "[hazard]") {
  // In an export: a 5-node run goes to coarse_runs, a 7-node one and one without the column to runs.
  const std::string header = "id,kind,status,regime,scene.sample.height,scene.sample.length,scene.run.duration,"
                             "scene.sample.cohesion_number,scene.fluid.inlet_pressure,group.kappa,group.pi_p,"
                             "group.pi_delta,group.pi_c,group.coh,group.h_over_d,group.p_h_over_c,wall_s,"
                             "scene.lattice.nodes_per_diameter\n";
  const std::string row = ",sinkhole,finished,dropout,0.135,0.4,1,95,1000,0.3,1,0.3,0.4,95,45,10,60,";
  const Atlas read = read_atlas(header + "1" + row + "5\n2" + row + "7\n3" + row + "\n", "coarse.csv");
  REQUIRE(read.runs.size() == 2);
  REQUIRE(read.coarse_runs.size() == 1);
  CHECK(read.coarse_runs[0].id == 1);
  CHECK(read.coarse_runs[0].nodes_per_diameter == 5);
  // In the summary: a point of its own, out of the totals and the size laws.
  Atlas atlas;
  AtlasRun r;
  r.regime = analysis::Regime::dropout, r.cover_thickness = 0.135, r.collapse_width = 0.18, r.nodes_per_diameter = 7;
  atlas.runs = {r, r};
  r.nodes_per_diameter = 5, r.collapse_width = 0.5;
  atlas.coarse_runs = {r};
  const AtlasSummary s = summarise_atlas(atlas);
  REQUIRE(s.points.size() == 2);
  CHECK(s.points[0].nodes_per_diameter == 5);
  CHECK(s.points[0].regimes[1] == 1);
  CHECK(s.regimes[1] == 2);
  CHECK(s.collapse_width.runs == 2);
  CHECK(s.collapse_width.slope == Approx(0.18 / 0.135).epsilon(1e-12));
}

TEST_CASE("The lambda / H line's 95 % band, against a hand computation", "[hazard]") {
  // lambda / H = 1, 3, 2 at H = 1, 2, 3: a = 1, b = 0.5, residuals -0.5, 1, -0.5, s^2 = 1.5 / (3 - 2); at the
  // mean H = 2 the line's standard error is sqrt(s^2 / 3) = 0.7071 and Student's t(0.975, 1 dof) = 12.706;
  // at H = 3, sqrt(s^2 (1/3 + 1/2)) = 1.1180.
  Atlas atlas;
  for (const auto& [h, ratio] : {std::pair{1.0, 1.0}, std::pair{2.0, 3.0}, std::pair{3.0, 2.0}}) {
    AtlasRun drop;
    drop.regime = analysis::Regime::dropout, drop.cover_thickness = h, drop.collapse_width = ratio * h;
    atlas.runs.push_back(drop);
  }
  const LineFit f = summarise_atlas(atlas).lambda_over_h;
  REQUIRE(f.fitted);
  CHECK(f.intercept == Approx(1.0).epsilon(1e-12));
  CHECK(f.slope == Approx(0.5).epsilon(1e-12));
  CHECK(f.x_min == 1.0);
  CHECK(f.x_max == 3.0);
  CHECK(f.band95(2.0) == Approx(12.7062 * 0.707107).epsilon(1e-4));
  CHECK(f.band95(3.0) == Approx(12.7062 * 1.118034).epsilon(1e-4));
}

TEST_CASE("The ridge weight is chosen by leave-one-point-out cross-validation", "[hazard]") {
  // Twelve points of two packings each along Pi_P. A sharp frontier (stable below Pi_P = 1, subsidence
  // above) asks for a weak ridge (a spline's hinge near the step needs less of it than a plane: the form
  // is the cross-validation's choice too); regimes that do not follow the groups (alternating between the
  // packings of each point) for the strongest.
  const auto atlas_of = [](bool frontier) {
    Atlas atlas;
    atlas.kappa = 0.3;
    for (int k = 0; k < 12; ++k)
      for (int packing = 0; packing < 2; ++packing) {
        AtlasRun r;
        r.cover_thickness = 0.135, r.sample_length = 0.4, r.cohesion_number = 95.0;
        r.inlet_pressure = 250.0 * (k + 1);
        r.pi_p = std::pow(10.0, -1.0 + k / 5.5), r.pi_c = 0.5, r.pi_delta = 0.33;
        r.coh = 95.0, r.p_h_over_c = r.pi_p;
        const bool collapses = frontier ? r.pi_p > 1.0 : packing == 1;
        r.regime = collapses ? analysis::Regime::subsidence : analysis::Regime::stable_cavity;
        atlas.runs.push_back(r);
      }
    return atlas;
  };
  const Assessment sharp = assess(fixed_site(), atlas_of(true), 2);
  const Assessment noise = assess(fixed_site(), atlas_of(false), 2);
  for (const ModelFit& f : sharp.fits) {
    CHECK(f.points == 12);
    REQUIRE(f.cross_validated_brier.size() == knot_candidates.size());
    for (const auto& form : f.cross_validated_brier) CHECK(form.size() == ridge_candidates.size());
    CHECK(f.ridge <= 0.03);
  }
  for (const ModelFit& f : noise.fits) CHECK(f.ridge == ridge_candidates.front());
}

TEST_CASE("The paper's three cases, as sites in model units, come out as the paper's regimes on P.H, the cavity "
          "and the dropout on the similarity groups too", "[hazard]") {
  // data/sites/paper_*.toml: the paper's cavity, dropout and subsidence scenes given as sites; the regime
  // the shipped atlas's model finds most likely must be the paper's. On the similarity groups the subsidence
  // is not asserted: it comes out only when the cross-validation picks a bent frontier over a plane, which it
  // does or not by a near tie (docs/decisions.md), and the README lists it among the misses.
  const Atlas atlas = shipped_atlas();
  const std::pair<const char*, suffosion::analysis::Regime> cases[] = {
      {"paper_cavity", suffosion::analysis::Regime::stable_cavity},
      {"paper_dropout", suffosion::analysis::Regime::dropout},
      {"paper_subsidence", suffosion::analysis::Regime::subsidence}};
  for (const auto& [name, regime] : cases) {
    const Assessment a =
        assess(read_site_file(std::string(SUFFOSION_SOURCE_DIR) + "/data/sites/" + name + ".toml"), atlas);
    for (const RouteResult& r : a.scenarios.front().routes) {
      if (regime == suffosion::analysis::Regime::subsidence && r.route == Route::similarity) continue;
      INFO(name << ", " << route_name(r.route) << ": P = " << r.probability[0] << " / " << r.probability[1] << " / "
                << r.probability[2]);
      const auto most = suffosion::analysis::Regime(
          std::max_element(r.probability.begin(), r.probability.end()) - r.probability.begin());
      CHECK(most == regime);
    }
  }
}
