#include "hazard/assessment.hpp"

#pragma GCC diagnostic ignored "-Wstringop-truncation"  // fast-cpp-csv-parser's strncpy, bounded by design
#include <libfccp/csv.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>

// GCC 12 warns falsely in its own AVX-512 intrinsics as Eigen inlines them (-march=native): -Wmaybe-uninitialized.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#include <gsl/gsl_cdf.h>

#include "hazard/rules.hpp"
#include "hazard/sampling.hpp"
#include "solver/analysis/groups.hpp"
#include "solver/core/concurrent.hpp"
#include "solver/core/csv_number.hpp"
#include "solver/core/error.hpp"

namespace suffosion::hazard {

namespace {

constexpr double water_density = 1000.0;  // kg/m^3
constexpr double gravity = 9.81;          // m/s^2
constexpr double water_unit_weight = water_density * gravity;

// The sampled inputs, one column of the hypercube each.
enum Dim { thickness, unit_weight, porosity, grain, cohesion, friction, conduit, water_table, shape, head,
           dropout_noise, subsidence_noise, dims };

double log10_positive(double x) { return std::log10(std::max(x, 1e-12)); }

Features sample_features(Route r, const analysis::Groups& g) {
  if (r == Route::similarity) return {log10_positive(g.pressure), log10_positive(g.cohesion), log10_positive(g.conduit)};
  return {log10_positive(g.pressure_thickness_per_bond), log10_positive(g.conduit), log10_positive(g.cohesion_number)};
}

// The signs of the features' effects on a collapse: more head drop, a wider conduit and a weaker cover can
// only favour it; the P H grouping grows with the head, Coh with the strength.
FeatureSigns signs_of(Route r) {
  return r == Route::similarity ? FeatureSigns{+1, -1, +1} : FeatureSigns{+1, +1, -1};
}

// The q-quantile of values weighted by weights (NaN values and zero weights skipped).
struct Weighted {
  std::vector<std::pair<double, double>> items;
  void add(double v, double w) {
    if (std::isfinite(v) && w > 0.0) items.emplace_back(v, w);
  }
  Quantiles quantiles() {
    Quantiles q;
    if (items.empty()) return q;
    std::sort(items.begin(), items.end());
    double total = 0.0;
    for (const auto& it : items) total += it.second;
    const double at[5] = {0.05, 0.10, 0.50, 0.90, 0.95};
    double* out[5] = {&q.p05, &q.p10, &q.p50, &q.p90, &q.p95};
    for (int k = 0; k < 5; ++k) {
      double cum = 0.0;
      for (const auto& it : items) {
        cum += it.second;
        if (cum >= at[k] * total) {
          *out[k] = it.first;
          break;
        }
      }
    }
    return q;
  }
  double share_above(double x) const {
    double above = 0.0, total = 0.0;
    for (const auto& it : items) total += it.second, above += it.first > x ? it.second : 0.0;
    return total > 0.0 ? above / total : 0.0;
  }
};

Quantiles plain_quantiles(const std::vector<double>& v) {
  Weighted w;
  for (double x : v) w.add(x, 1.0);
  return w.quantiles();
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const std::size_t k = std::size_t(at);
  const double f = at - double(k);
  return k + 1 < v.size() ? v[k] * (1.0 - f) + v[k + 1] * f : v[k];
}

// SNiP 22-02-2003, Appendix Zh: the class of the mean diameter of collapses.
std::string diameter_class(double d) {
  if (!std::isfinite(d)) return "none (no collapse predicted)";
  if (d > 20.0) return "A (> 20 m)";
  if (d > 10.0) return "B (10-20 m)";
  if (d > 3.0) return "V (3-10 m)";
  return "G (<= 3 m)";
}

std::string probability_class(double p, const Site& s) {
  if (p >= s.probability_high) return "high";
  if (p >= s.probability_moderate) return "moderate";
  return "low";
}

SizeLaw dropout_law(const Atlas& atlas) {
  SizeLaw law;
  law.name = "dropout collapse width lambda / H";
  std::vector<double> logs;
  for (const AtlasRun& r : atlas.runs)
    if (r.regime == analysis::Regime::dropout && std::isfinite(r.collapse_width)) {
      if (r.collapse_width_lower_bound) {
        ++law.lower_bounds;
        continue;
      }
      logs.push_back(std::log(r.collapse_width / r.cover_thickness));
    }
  law.runs = logs.size();
  if (logs.size() >= 3) {
    const double mean = std::accumulate(logs.begin(), logs.end(), 0.0) / double(logs.size());
    double ss = 0.0;
    for (double v : logs) ss += (v - mean) * (v - mean);
    law.intercept = mean, law.spread = std::sqrt(ss / double(logs.size() - 1));
    law.from_atlas = true;
    law.source = "the atlas's " + std::to_string(logs.size()) + " dropouts with a measured lambda (lognormal)";
  } else {
    // The paper's lambda = 1.0 H, and its remark that lambda spreads by up to a factor 2 at one H, taken as
    // the 95 % range: ln(2) / 1.96.
    law.intercept = 0.0, law.spread = std::log(2.0) / 1.96;
    law.source = "a prior: the paper's lambda = 1.0 H, x/÷ 2 at 95 % (Luu et al. 2019); the atlas has " +
                 std::to_string(logs.size()) + " dropouts with a measured lambda, under the 3 a fit needs";
  }
  law.box_min.fill(-INFINITY), law.box_max.fill(INFINITY);
  return law;
}

// ln(W / H) regressed on the similarity features of the atlas's subsidences (Eigen's least squares, with a
// ridge of 1e-6 so that features the runs do not vary drop out).
SizeLaw subsidence_law(const Atlas& atlas) {
  SizeLaw law;
  law.name = "subsidence trough width W / H";
  std::vector<Features> x;
  std::vector<double> y;
  for (const AtlasRun& r : atlas.runs)
    if (r.regime == analysis::Regime::subsidence && std::isfinite(r.trough_width) && r.trough_width > 0.0) {
      x.push_back(features_of(Route::similarity, r));
      y.push_back(std::log(r.trough_width / r.cover_thickness));
      law.lower_bounds += r.trough_width_lower_bound ? 1 : 0;
    }
  law.runs = x.size();
  law.box_min.fill(INFINITY), law.box_max.fill(-INFINITY);
  for (const Features& f : x)
    for (std::size_t j = 0; j < f.size(); ++j)
      law.box_min[j] = std::min(law.box_min[j], f[j]), law.box_max[j] = std::max(law.box_max[j], f[j]);
  if (x.size() < 5) {
    law.source = "not available: the atlas has " + std::to_string(x.size()) + " subsidences with a trough, under the 5 a fit needs";
    law.intercept = NAN;
    return law;
  }
  const Eigen::Index n = Eigen::Index(x.size()), p = model_features + 1;
  Eigen::MatrixXd a(n, p);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a(i, 0) = 1.0;
    for (int j = 0; j < model_features; ++j) a(i, j + 1) = x[std::size_t(i)][std::size_t(j)];
    b(i) = y[std::size_t(i)];
  }
  Eigen::MatrixXd normal = a.transpose() * a;
  normal.diagonal().array() += 1e-6;
  const Eigen::VectorXd beta = normal.ldlt().solve(a.transpose() * b);
  const Eigen::VectorXd residual = b - a * beta;
  law.intercept = beta(0);
  for (int j = 0; j < model_features; ++j) law.slope[std::size_t(j)] = beta(j + 1);
  law.spread = std::sqrt(residual.squaredNorm() / double(std::max<Eigen::Index>(1, n - p)));
  law.from_atlas = true;
  law.source = "the atlas's " + std::to_string(x.size()) + " subsidences: ln(W/H) linear in the similarity groups";
  return law;
}

double brier(const RegimeProbabilities& p, int label) {
  double s = 0.0;
  for (int k = 0; k < regime_classes; ++k) s += std::pow(p[std::size_t(k)] - (k == label ? 1.0 : 0.0), 2);
  return s;
}

// Runs at one point of the atlas: the same scene but for the packing (cover, sample length, orifice,
// cohesion number and inlet pressure, to 1e-9 relative).
bool same_point(const AtlasRun& a, const AtlasRun& b) {
  const auto same = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y)); };
  return same(a.cover_thickness, b.cover_thickness) && same(a.sample_length, b.sample_length) &&
         same(a.pi_delta * a.cover_thickness, b.pi_delta * b.cover_thickness) &&
         same(a.cohesion_number, b.cohesion_number) && same(a.inlet_pressure, b.inlet_pressure);
}

// Leave-one-point-out cross-validation of the form and the ridge weight on the decided runs: fills fit.knots
// and fit.ridge (the candidate of the lowest mean Brier score; of equal scores, the fewer knots and the
// stronger ridge), the scores and the points.
void choose_ridge(Route route, const std::vector<const AtlasRun*>& decided, ModelFit& fit) {
  std::vector<std::size_t> point(decided.size());
  std::size_t points = 0;
  for (std::size_t i = 0; i < decided.size(); ++i) {
    point[i] = points;
    for (std::size_t k = 0; k < i; ++k)
      if (same_point(*decided[i], *decided[k])) {
        point[i] = point[k];
        break;
      }
    if (point[i] == points) ++points;
  }
  fit.points = points;
  // Each point's fold, gathered once for every candidate: the runs of the other points, and its own.
  struct Fold {
    std::vector<Features> x, held;
    std::vector<int> labels, held_labels;
  };
  std::vector<Fold> folds(points);
  for (std::size_t held = 0; held < points; ++held)
    for (std::size_t i = 0; i < decided.size(); ++i) {
      Fold& f = folds[held];
      const Features x = features_of(route, *decided[i]);
      const int label = int(decided[i]->regime);
      if (point[i] != held) f.x.push_back(x), f.labels.push_back(label);
      else f.held.push_back(x), f.held_labels.push_back(label);
    }
  // The candidates' scores are independent: one job each, on the threads; each sums its folds in the
  // points' order, so the scores and the choice are the same bits at every thread count.
  const std::size_t ridges = ridge_candidates.size();
  std::vector<double> scores(knot_candidates.size() * ridges, 0.0);
  std::vector<std::function<void()>> jobs;
  for (std::size_t c = 0; c < scores.size(); ++c)
    jobs.emplace_back([&, c] {
      const int knots = knot_candidates[c / ridges];
      const double ridge = ridge_candidates[c % ridges];
      double score = 0.0;
      for (const Fold& f : folds) {
        if (f.x.size() < 2) continue;
        const RegimeModel model = RegimeModel::fit(f.x, f.labels, signs_of(route), ridge, knots);
        for (std::size_t i = 0; i < f.held.size(); ++i) score += brier(model.probabilities(f.held[i]), f.held_labels[i]);
      }
      scores[c] = score / double(decided.size());
    });
  run_concurrently(jobs);
  fit.cross_validated_brier.assign(knot_candidates.size(), {});
  double best = INFINITY;
  for (std::size_t c = 0; c < scores.size(); ++c) {
    fit.cross_validated_brier[c / ridges].push_back(scores[c]);
    if (scores[c] < best - 1e-12) best = scores[c], fit.knots = knot_candidates[c / ridges], fit.ridge = ridge_candidates[c % ridges];
  }
}

ModelFit held_out_fit(Route route, const Atlas& atlas, ModelFit fit) {
  double tallest = 0.0;
  for (const AtlasRun& r : atlas.runs) tallest = std::max(tallest, r.cover_thickness);
  std::vector<Features> x;
  std::vector<int> labels;
  std::vector<std::pair<Features, int>> test;
  for (const AtlasRun& r : atlas.runs) {
    if (r.regime == analysis::Regime::undecided || grain_scale_orifice(r)) continue;
    if (r.cover_thickness > tallest * (1.0 - 1e-9))
      test.emplace_back(features_of(route, r), int(r.regime));
    else
      x.push_back(features_of(route, r)), labels.push_back(int(r.regime));
  }
  fit.held_out_thickness = tallest;
  fit.held_out_runs = test.size();
  if (x.size() < 2 || test.empty()) return fit;
  const RegimeModel model = RegimeModel::fit(x, labels, signs_of(route), fit.ridge, fit.knots);
  RegimeProbabilities frequency{};
  for (int l : labels) frequency[std::size_t(l)] += 1.0 / double(labels.size());
  double model_score = 0.0, base_score = 0.0;
  for (const auto& [f, label] : test) model_score += brier(model.probabilities(f), label), base_score += brier(frequency, label);
  fit.held_out_brier = model_score / double(test.size());
  fit.baseline_brier = base_score / double(test.size());
  return fit;
}

std::string percent(double x) { return std::to_string(int(std::lround(100.0 * x))) + " %"; }

}  // namespace

bool grain_scale_orifice(const AtlasRun& run) { return run.orifice_grains < min_orifice_grains; }

Features features_of(Route r, const AtlasRun& run) {
  if (r == Route::similarity) return {std::log10(run.pi_p), std::log10(run.pi_c), std::log10(run.pi_delta)};
  return {std::log10(run.p_h_over_c), std::log10(run.pi_delta), std::log10(run.coh)};
}

RouteModel fit_route_model(Route route, const Atlas& atlas) {
  RouteModel out;
  out.fit.route = route;
  std::vector<Features> x;
  std::vector<int> labels;
  std::vector<const AtlasRun*> decided;
  for (const AtlasRun& r : atlas.runs) {
    if (r.regime == analysis::Regime::undecided) {
      ++out.fit.undecided;
      continue;
    }
    if (grain_scale_orifice(r)) {
      ++out.fit.grain_scale;
      continue;
    }
    x.push_back(features_of(route, r)), labels.push_back(int(r.regime)), decided.push_back(&r);
    ++out.fit.runs[std::size_t(r.regime)];
  }
  if (x.size() < 2)
    throw SceneError(atlas.source, "the atlas has " + std::to_string(x.size()) + " runs with a decided regime",
                     "an assessment needs 2 or more: run the atlas longer (data/atlas/README.md)");
  choose_ridge(route, decided, out.fit);
  out.model = RegimeModel::fit(x, labels, signs_of(route), out.fit.ridge, out.fit.knots);
  out.fit.iterations = out.model.iterations();
  return out;
}

const char* route_name(Route r) { return r == Route::similarity ? "similarity groups" : "paper's P H grouping"; }
const char* route_key(Route r) { return r == Route::similarity ? "similarity" : "paper_ph"; }
std::array<const char*, model_features> route_feature_names(Route r) {
  if (r == Route::similarity) return {"log10 Pi_P", "log10 Pi_c", "log10 Pi_Delta"};
  return {"log10 P H / C", "log10 Pi_Delta", "log10 Coh"};
}

double SizeLaw::median_ratio(const Features& x) const {
  double v = intercept;
  for (std::size_t j = 0; j < x.size(); ++j) v += slope[j] * std::clamp(x[j], box_min[j], box_max[j]);
  return std::exp(v);
}

RegimeModels fit_regime_models(const Atlas& atlas, std::size_t bootstrap, std::uint64_t seed) {
  const auto started = std::chrono::steady_clock::now();
  RegimeModels out;
  out.atlas_hash = atlas.hash, out.bootstrap = bootstrap, out.seed = seed;
  for (Route route : routes) {
    RouteModel fitted = fit_route_model(route, atlas);
    std::vector<Features> x, all;
    std::vector<int> labels;
    for (const AtlasRun& r : atlas.runs) {
      if (grain_scale_orifice(r)) continue;
      all.push_back(features_of(route, r));
      if (r.regime != analysis::Regime::undecided) x.push_back(all.back()), labels.push_back(int(r.regime));
    }
    RegimeModels::OfRoute m;
    m.full = std::move(fitted.model);
    // The refits are independent: one job each, on the threads, each into its own place.
    const auto resamples = bootstrap_resamples(x.size(), bootstrap, seed + 1);
    m.resampled.resize(resamples.size());
    std::vector<std::function<void()>> jobs;
    for (std::size_t b = 0; b < resamples.size(); ++b)
      jobs.emplace_back([&, b] {
        std::vector<Features> bx;
        std::vector<int> bl;
        for (std::size_t i : resamples[b]) bx.push_back(x[i]), bl.push_back(labels[i]);
        m.resampled[b] = RegimeModel::fit(bx, bl, signs_of(route), fitted.fit.ridge, fitted.fit.knots);
      });
    run_concurrently(jobs);
    m.domain = Domain(all);
    m.fit = held_out_fit(route, atlas, fitted.fit);
    out.routes.push_back(std::move(m));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

Assessment assess(const Site& site, const Atlas& atlas, std::size_t bootstrap) {
  return assess(site, atlas, fit_regime_models(atlas, bootstrap, std::uint64_t(site.seed)));
}

Assessment assess(const Site& site, const Atlas& atlas, const RegimeModels& fitted) {
  if (fitted.atlas_hash != atlas.hash || fitted.seed != std::uint64_t(site.seed))
    throw std::invalid_argument("assess: regime models fitted on another atlas or seed");
  const auto started = std::chrono::steady_clock::now();
  // Wall times count the models' fits as if made here, so that every assessment reports its whole cost.
  const auto elapsed = [&] {
    return fitted.seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  const std::size_t bootstrap = fitted.bootstrap;
  const std::vector<RegimeModels::OfRoute>& models = fitted.routes;
  Assessment out;
  out.site = site;
  out.atlas_source = atlas.source, out.atlas_hash = atlas.hash, out.kappa = atlas.kappa;
  out.atlas_runs = atlas.runs.size();
  out.bootstrap = bootstrap;
  out.model_seconds = fitted.seconds;
  for (const AtlasRun& r : atlas.runs) {
    out.atlas_features.push_back(features_of(Route::similarity, r));
    out.atlas_regimes.push_back(r.regime);
    if (std::isfinite(r.collapse_width) || std::isfinite(r.trough_width)) out.atlas_sizes.push_back(r);
    if (grain_scale_orifice(r)) continue;
    out.orifice_grains_min = std::fmin(out.orifice_grains_min, r.orifice_grains);
    out.orifice_grains_max = std::fmax(out.orifice_grains_max, r.orifice_grains);
    out.coh_min = std::fmin(out.coh_min, r.coh), out.coh_max = std::fmax(out.coh_max, r.coh);
  }
  for (const RegimeModels::OfRoute& m : models) out.fits.push_back(m.fit);
  out.dropout_law = dropout_law(atlas);
  out.subsidence_law = subsidence_law(atlas);

  const LatinHypercube cube(std::size_t(site.samples), dims, std::uint64_t(site.seed));
  const std::size_t n = cube.size();
  const std::size_t m = cube.replicate_size();
  for (std::size_t f = 0; f < site.floods.size(); ++f) {
    const Flood& flood = site.floods[f];
    ScenarioResult sr;
    sr.flood = flood.name;
    sr.head_recession = flood.history.fastest_recession();
    sr.time_flooded = flood.history.time_flooded();
    std::vector<double> heads(n), drops(n), covers(n), conduits(n), cohesions(n), grains(n), pi_p(n), pi_c(n), pi_d(n);
    std::vector<double> hidden(n);
    const std::size_t routes_count = models.size();
    std::vector<std::vector<RegimeProbabilities>> p(routes_count, std::vector<RegimeProbabilities>(n));
    std::vector<std::vector<double>> collapse(routes_count, std::vector<double>(n));
    std::vector<std::vector<double>> boot_means(routes_count, std::vector<double>(bootstrap * regime_classes, 0.0));
    std::vector<double> in_domain(routes_count, 0.0);
    std::vector<std::vector<std::array<double, 2>>> outside(routes_count, std::vector<std::array<double, 2>>(model_features));
    std::vector<double> drop_size(n), sub_size(n);
    std::vector<double> rule_values[5];
    std::size_t drumm_stable[2] = {0, 0}, drumm_beyond[2] = {0, 0};
    for (std::size_t s = 0; s < n; ++s) {
      const auto q = [&](const SiteInput& in, Dim d) { return in.value.quantile(cube.u(s, std::size_t(d))); };
      const double h = q(site.thickness, thickness), gamma_sat = q(site.unit_weight, unit_weight);
      const double n_por = q(site.porosity, porosity), d50 = q(site.grain_diameter, grain), c = q(site.cohesion, cohesion);
      const double phi = q(site.friction_angle, friction), delta = q(site.conduit_width, conduit);
      const double wt = q(site.water_table_depth, water_table), f3d = q(site.shape_factor, shape);
      const double flood_head = q(flood.peak_head, head);
      const double drop = flood_head + wt;  // m: the karst's head stays at the water table
      analysis::CoverQuantities cq;
      cq.cover_thickness = h, cq.porosity = n_por;
      cq.fluid_density = water_density, cq.gravity = gravity;
      // gamma_sat = ((1 - n) rho_s + n rho_w) g, so gamma' = gamma_sat - gamma_w = (1 - n)(rho_s - rho_w) g.
      cq.solid_density = (gamma_sat / gravity - n_por * water_density) / (1.0 - n_por);
      cq.excess_pressure = water_unit_weight * drop;
      cq.conduit_width = delta, cq.grain_diameter = d50;
      cq.kappa = atlas.kappa;
      cq.bond_strength = analysis::bond_strength_for_cohesion(c, atlas.kappa, d50);
      const analysis::Groups g = analysis::groups(cq);
      heads[s] = flood_head, drops[s] = drop, covers[s] = h, conduits[s] = delta, cohesions[s] = c, grains[s] = d50;
      pi_p[s] = g.pressure, pi_c[s] = g.cohesion, pi_d[s] = g.conduit;
      const Features xa = sample_features(Route::similarity, g);
      if (sr.cloud.size() < 600 && s % std::max<std::size_t>(1, n / 600) == 0) sr.cloud.push_back(xa);
      for (std::size_t r = 0; r < routes_count; ++r) {
        const Features x = sample_features(routes[r], g);
        p[r][s] = models[r].full.probabilities(x);
        collapse[r][s] = p[r][s][1] + p[r][s][2];
        in_domain[r] += models[r].domain.inside(x) ? 1.0 : 0.0;
        for (std::size_t j = 0; j < x.size(); ++j) {
          outside[r][j][0] += x[j] < models[r].domain.min()[j] ? 1.0 : 0.0;
          outside[r][j][1] += x[j] > models[r].domain.max()[j] ? 1.0 : 0.0;
        }
        for (std::size_t b = 0; b < bootstrap; ++b) {
          const RegimeProbabilities pb = models[r].resampled[b].probabilities(x);
          for (int k = 0; k < regime_classes; ++k) boot_means[r][b * regime_classes + std::size_t(k)] += pb[std::size_t(k)];
        }
      }
      const double normal_drop = gsl_cdf_ugaussian_Pinv(cube.u(s, dropout_noise));
      const double normal_sub = gsl_cdf_ugaussian_Pinv(cube.u(s, subsidence_noise));
      drop_size[s] = f3d * h * out.dropout_law.median_ratio(xa) * std::exp(out.dropout_law.spread * normal_drop);
      sub_size[s] = f3d * h * out.subsidence_law.median_ratio(xa) * std::exp(out.subsidence_law.spread * normal_sub);
      // The rules.
      const double gamma_buoyant = gamma_sat - water_unit_weight, gradient = drop / h;
      rule_values[0].push_back(sowers_diameter(h));
      rule_values[1].push_back(paper_collapse_width(h));
      rule_values[2].push_back(terzaghi_span(c, gamma_buoyant, gradient, water_unit_weight));
      hidden[s] = rule_values[2].back();
      const DrummResult undrained = drumm_critical_diameter(drumm_undrained(1.0), h, gamma_sat, c);
      const DrummResult drained =
          drumm_critical_diameter(drumm_drained(phi), h, gamma_buoyant + gradient * water_unit_weight, c);
      const DrummResult* dr[2] = {&undrained, &drained};
      for (int k = 0; k < 2; ++k) {
        if (dr[k]->stable) ++drumm_stable[k];
        else rule_values[3 + k].push_back(dr[k]->diameter);
        if (dr[k]->beyond_chart) ++drumm_beyond[k];
      }
      if (f == 0 && (s + 1) % m == 0) {
        const std::size_t done = (s + 1) / m;
        if ((done & (done - 1)) == 0 || done == cube.replicates()) {
          // 1, 2, 4, ... replicates: the estimate from the samples so far, and its error from their spread.
          std::vector<double> so_far(collapse[0].begin(), collapse[0].begin() + std::ptrdiff_t(s + 1));
          const MonteCarloEstimate e = estimate(so_far, done);
          out.convergence.push_back({s + 1, e.mean, done > 1 ? e.standard_error : NAN, elapsed()});
        }
      }
    }
    sr.peak_head = plain_quantiles(heads), sr.head_drop = plain_quantiles(drops), sr.thickness = plain_quantiles(covers);
    sr.conduit = plain_quantiles(conduits), sr.cohesion = plain_quantiles(cohesions), sr.grain = plain_quantiles(grains);
    sr.pi_p = plain_quantiles(pi_p), sr.pi_c = plain_quantiles(pi_c), sr.pi_delta = plain_quantiles(pi_d);
    sr.hidden_void = plain_quantiles(hidden);
    for (std::size_t r = 0; r < routes_count; ++r) {
      RouteResult rr;
      rr.route = routes[r];
      for (int k = 0; k < regime_classes; ++k) {
        double sum = 0.0;
        for (std::size_t s = 0; s < n; ++s) sum += p[r][s][std::size_t(k)];
        rr.probability[std::size_t(k)] = sum / double(n);
        std::vector<double> across(bootstrap);
        for (std::size_t b = 0; b < bootstrap; ++b) across[b] = boot_means[r][b * regime_classes + std::size_t(k)] / double(n);
        rr.low[std::size_t(k)] = percentile(across, 0.05), rr.high[std::size_t(k)] = percentile(across, 0.95);
      }
      std::vector<double> boot_collapse(bootstrap);
      for (std::size_t b = 0; b < bootstrap; ++b)
        boot_collapse[b] = (boot_means[r][b * regime_classes + 1] + boot_means[r][b * regime_classes + 2]) / double(n);
      const MonteCarloEstimate e = estimate(collapse[r], cube.replicates());
      rr.collapse = e.mean, rr.collapse_error = e.standard_error;
      rr.collapse_low = percentile(boot_collapse, 0.05), rr.collapse_high = percentile(boot_collapse, 0.95);
      rr.in_domain = in_domain[r] / double(n);
      const auto names = route_feature_names(routes[r]);
      for (std::size_t j = 0; j < model_features; ++j)
        rr.outside.push_back({names[j], outside[r][j][0] / double(n), outside[r][j][1] / double(n)});
      Weighted mixture, given_collapse;
      for (std::size_t s = 0; s < n; ++s) {
        mixture.add(0.0, p[r][s][0]);
        mixture.add(drop_size[s], p[r][s][1]), given_collapse.add(drop_size[s], p[r][s][1]);
        mixture.add(sub_size[s], p[r][s][2]), given_collapse.add(sub_size[s], p[r][s][2]);
      }
      rr.diameter = mixture.quantiles();
      rr.collapse_diameter = given_collapse.quantiles();
      rr.exceed_3m = mixture.share_above(3.0), rr.exceed_10m = mixture.share_above(10.0);
      rr.diameter_class = diameter_class(rr.collapse_diameter.p50);
      rr.probability_class = probability_class(rr.collapse, site);
      if (r == 0)
        for (const auto& [v, w] : given_collapse.items) sr.collapse_sizes.push_back(v), sr.collapse_weights.push_back(w);
      sr.routes.push_back(rr);
    }
    const char* keys[5] = {"sowers", "paper", "terzaghi", "drumm_undrained", "drumm_drained"};
    const char* names[5] = {"Sowers: 2/3 H", "the paper's dropouts: lambda = H", "Terzaghi's span 2c / (gamma' + i gamma_w)",
                            "Drumm et al., undrained (alpha = 1, gamma_sat)", "Drumm et al., drained (phi', gamma' + i gamma_w)"};
    const char* sources[5] = {"Sowers 1996, via Luu et al. 2019", "Luu et al. 2019",
                              "Terzaghi's trapdoor, with the seepage gradient", "Drumm et al. 2009, as USACE RMC implements it",
                              "Drumm et al. 2009, as USACE RMC implements it"};
    for (int k = 0; k < 5; ++k) {
      RuleResult rule;
      rule.key = keys[k], rule.name = names[k], rule.source = sources[k];
      rule.diameter = plain_quantiles(rule_values[k]);
      if (k >= 3) rule.share_without = double(drumm_stable[k - 3]) / double(n), rule.share_beyond = double(drumm_beyond[k - 3]) / double(n);
      sr.rules.push_back(rule);
    }
    out.scenarios.push_back(std::move(sr));
  }

  // Warnings.
  const ScenarioResult& first = out.scenarios.front();
  const RouteResult& main_route = first.routes.front();
  out.out_of_domain = main_route.in_domain < 0.5;
  const char* regime_names[3] = {"STABLE_CAVITY", "DROPOUT", "SUBSIDENCE"};
  for (int k = 0; k < regime_classes; ++k)
    if (out.fits.front().runs[std::size_t(k)] == 0) out.warnings.push_back(std::string("NO_") + regime_names[k] + "_RUNS");
  if (out.out_of_domain) out.warnings.push_back("OUT_OF_DOMAIN");
  const char* group_codes[3] = {"PI_P", "PI_C", "PI_DELTA"};
  for (std::size_t j = 0; j < model_features; ++j)
    if (main_route.outside[j].below + main_route.outside[j].above > 0.5)
      out.warnings.push_back(std::string("OUT_OF_DOMAIN_") + group_codes[j]);
  if (!out.dropout_law.from_atlas) out.warnings.push_back("DROPOUT_SIZE_PRIOR");
  if (!out.subsidence_law.from_atlas) out.warnings.push_back("NO_SUBSIDENCE_SIZE");
  else if (2 * out.subsidence_law.lower_bounds > out.subsidence_law.runs) out.warnings.push_back("SUBSIDENCE_SIZE_LOWER_BOUNDS");
  out.warnings.push_back("SHAPE_FACTOR_PRIOR");
  if (std::abs(first.routes[0].collapse - first.routes[1].collapse) > 0.3) out.warnings.push_back("MODEL_FORM_SPREAD_HIGH");
  if (first.rules[3].share_beyond > 0.1 || first.rules[4].share_beyond > 0.1) out.warnings.push_back("DRUMM_BEYOND_CHART");

  if (out.out_of_domain && site.out_of_domain == OutOfDomain::refuse) {
    std::string groups;
    for (const GroupShare& g : main_route.outside)
      if (g.below + g.above > 0.0) groups += (groups.empty() ? "" : ", ") + g.group + " (" + percent(g.below) + " below, " + percent(g.above) + " above)";
    throw SceneError(site.file + ": assessment.out_of_domain",
                     percent(1.0 - main_route.in_domain) + " of the samples lie outside the atlas's runs: " + groups,
                     "run atlas sweeps that reach those groups (data/atlas/README.md), or set out_of_domain = \"flag\" "
                     "to see the extrapolation flagged");
  }

  // The field check.
  if (!site.observed.empty()) {
    const std::vector<SurveyRow> survey = read_field_survey(site.observed);
    const auto row = [&](const std::string& q) -> const SurveyRow* {
      for (const SurveyRow& r : survey)
        if (r.quantity == q) return &r;
      return nullptr;
    };
    const SurveyRow* typical = row("diameter_typical");
    const SurveyRow* window = row("diameter_median_window");
    const auto size_check = [&](const std::string& route, const Quantiles& d) {
      FieldCheck c{"size", route, "not checkable", ""};
      if (!typical || !window) {
        c.explanation = "the survey has no diameter_typical or diameter_median_window row";
      } else if (!std::isfinite(d.p50)) {
        c.explanation = "no diameter: no collapse predicted on this route";
      } else {
        const bool overlap = d.p10 <= typical->high && d.p90 >= typical->low;
        const bool median = d.p50 >= window->low && d.p50 <= window->high;
        c.outcome = overlap && median ? "pass" : "fail";
        char buffer[400];
        std::snprintf(buffer, sizeof buffer,
                      "10-90 %% of D %.2f-%.2f m %s the surveyed %.1f-%.1f m; median %.2f m %s %.1f-%.1f m", d.p10,
                      d.p90, overlap ? "overlaps" : "misses", typical->low, typical->high, d.p50,
                      median ? "inside" : "outside", window->low, window->high);
        c.explanation = buffer;
      }
      out.field_checks.push_back(c);
    };
    for (const RouteResult& r : first.routes) size_check(route_name(r.route), r.collapse_diameter);
    for (const RuleResult& r : first.rules) size_check(r.name, r.diameter);
    for (std::size_t r = 0; r < first.routes.size(); ++r) {
      const RouteResult& rr = first.routes[r];
      FieldCheck c{"regime", route_name(rr.route), "", ""};
      char buffer[300];
      std::snprintf(buffer, sizeof buffer, "P(subsidence) = %.2f, P(dropout) = %.2f; most Checy sinkholes were hourglass-shaped (subsidence)",
                    rr.probability[2], rr.probability[1]);
      c.explanation = buffer;
      if (out.fits[r].runs[1] == 0) {
        c.outcome = "not checkable";
        c.explanation += ": the atlas has no dropout run, so P(dropout) = 0 by construction";
      } else {
        c.outcome = rr.probability[2] >= rr.probability[1] ? "pass" : "fail";
      }
      out.field_checks.push_back(c);
    }
    // Flood insensitivity: between the floods of the lowest and the highest median peak head.
    std::size_t low = 0, high = 0;
    for (std::size_t f = 0; f < out.scenarios.size(); ++f) {
      if (out.scenarios[f].peak_head.p50 < out.scenarios[low].peak_head.p50) low = f;
      if (out.scenarios[f].peak_head.p50 > out.scenarios[high].peak_head.p50) high = f;
    }
    const auto flood_check = [&](const std::string& route, double d_low, double d_high) {
      FieldCheck c{"flood", route, "not checkable", ""};
      if (low == high) {
        c.explanation = "the site has one flood level: give floods of different peak heads";
      } else if (!(d_low > 0.0) || !std::isfinite(d_high)) {
        c.explanation = "no median diameter at one of the flood levels";
      } else {
        const double change = std::abs(d_high - d_low) / d_low;
        c.outcome = change < 0.5 ? "pass" : "fail";
        char buffer[300];
        std::snprintf(buffer, sizeof buffer, "median D %.2f m at %.2f m of flood, %.2f m at %.2f m: %+.0f %% (the survey: "
                      "no dependence on the flood level)", d_low, out.scenarios[low].peak_head.p50, d_high,
                      out.scenarios[high].peak_head.p50, 100.0 * (d_high - d_low) / d_low);
        c.explanation = buffer;
      }
      out.field_checks.push_back(c);
    };
    for (std::size_t r = 0; r < first.routes.size(); ++r)
      flood_check(route_name(first.routes[r].route), out.scenarios[low].routes[r].collapse_diameter.p50,
                  out.scenarios[high].routes[r].collapse_diameter.p50);
    for (std::size_t k = 0; k < first.rules.size(); ++k)
      flood_check(first.rules[k].name, out.scenarios[low].rules[k].diameter.p50, out.scenarios[high].rules[k].diameter.p50);
  }
  out.seconds = elapsed();
  return out;
}

std::vector<SurveyRow> read_field_survey(const std::string& path) {
  std::vector<SurveyRow> rows;
  try {
    io::CSVReader<7, io::trim_chars<' '>, io::double_quote_escape<',', '"'>, io::throw_on_overflow,
                  io::single_and_empty_line_comment<'#'>>
        in(path);
    in.read_header(io::ignore_extra_column, "quantity", "low", "high", "unit", "source", "confidence", "use");
    SurveyRow r;
    std::string low, high;
    while (in.read_row(r.quantity, low, high, r.unit, r.source, r.confidence, r.use)) {
      const auto number = [&](const std::string& t) {
        return csv_number(t, path + ":" + std::to_string(in.get_file_line()),
                          "write low and high as plain numbers, or leave them empty");
      };
      r.low = number(low), r.high = number(high);
      rows.push_back(r);
    }
  } catch (const io::error::base& e) {
    throw SceneError(path, std::string("not a field survey CSV: ") + e.what(),
                     "give the columns quantity,low,high,unit,source,confidence,use (data/field/checy_2016.csv)");
  }
  return rows;
}

}  // namespace suffosion::hazard
