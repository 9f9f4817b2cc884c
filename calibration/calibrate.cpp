#include "calibrate.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "core/timer.hpp"

namespace suffosion::calibration {

namespace {

struct Problem {
  std::vector<data::LabResult> rows;  // traction rows
  const CalibrationSpec* spec;
  const std::function<void(const Evaluation&)>* on_evaluation;
  std::vector<Evaluation> evaluations;
  std::vector<dem::Grains> samples;   // per row and seed, made once: the common random numbers
};

TractionSpec test_for(const CalibrationSpec& spec, const data::LabResult& row, std::uint64_t seed, double c) {
  TractionSpec t = spec.traction;
  if (row.sample_length > 0) t.length = row.sample_length;
  if (row.sample_height > 0) t.height = row.sample_height;
  if (row.grain_diameter > 0) t.mean_radius = 0.5 * row.grain_diameter;
  t.seed = seed;
  t.bond_strength = c;
  return t;
}

Evaluation evaluate(Problem& p, double c) {
  Stopwatch clock;
  Evaluation e;
  e.c = c;
  double sum = 0.0;
  std::size_t n = 0;
  try {
    std::size_t k = 0;
    for (const auto& row : p.rows)
      for (std::uint64_t seed : p.spec->seeds) {
        const TractionSpec t = test_for(*p.spec, row, seed, c);
        if (p.samples.size() <= k) p.samples.push_back(p.spec->runner ? dem::Grains{} : make_traction_sample(t));
        const dem::Grains& sample = p.samples[k++];
        const double peak = p.spec->runner ? p.spec->runner(t, sample) : run_traction_test(t, &sample).peak_stress;
        e.peaks.push_back(peak);
        const double r = (peak - row.peak_stress) / row.peak_stress;
        sum += r * r;
        ++n;
      }
    e.objective = sum / double(n);
  } catch (const Error& err) {  // an unstable or refused test: infeasible, and the loop goes on
    e.feasible = false;
    e.objective = 1e6;
    e.note = err.what();
  }
  e.wall_s = clock.seconds();
  p.evaluations.push_back(e);
  if (*p.on_evaluation) (*p.on_evaluation)(e);
  return e;
}

double objective(unsigned, const double* x, double*, void* data) {
  auto& p = *static_cast<Problem*>(data);
  return evaluate(p, std::exp(x[0])).objective;
}

}  // namespace

CalibrationResult calibrate_traction(const std::vector<data::LabResult>& lab, const CalibrationSpec& spec,
                                     const std::function<void(const Evaluation&)>& on_evaluation) {
  if (!(spec.c_min > 0.0 && spec.c_max > spec.c_min))
    throw SceneError("calibration.bounds", "the bounds of C must satisfy 0 < c_min < c_max",
                     "give positive bounds, the lower below the upper (N/m)");
  if (spec.seeds.empty())
    throw SceneError("calibration.seeds", "no packing seed to run the tests on", "give at least one seed (three or more for a spread)");
  Stopwatch clock;
  Problem p{{}, &spec, &on_evaluation, {}, {}};
  for (const auto& row : lab)
    if (row.test == "traction") p.rows.push_back(row);
  if (p.rows.empty())
    throw SceneError("--tests", "the lab file has no traction result", "add traction rows, or calibrate on the tests it has");

  // Global, then local, over x = log C.
  std::vector<double> x = {0.5 * (std::log(spec.c_min) + std::log(spec.c_max))};
  double best = 0.0;
  for (int stage = 0; stage < 2; ++stage) {
    nlopt::opt opt(stage == 0 ? nlopt::GN_DIRECT_L : nlopt::LN_SBPLX, 1);
    opt.set_lower_bounds({std::log(spec.c_min)});
    opt.set_upper_bounds({std::log(spec.c_max)});
    opt.set_min_objective(objective, &p);
    opt.set_maxeval(stage == 0 ? spec.global_evaluations : spec.local_evaluations);
    opt.set_xtol_rel(1e-4);
    if (stage == 1) opt.set_initial_step(0.1);
    try {
      opt.optimize(x, best);
    } catch (const nlopt::roundoff_limited&) {  // converged as far as the objective's round-off allows
    }
  }
  // The best evaluation seen (the optimiser's own point is one of them).
  const auto best_eval = std::min_element(p.evaluations.begin(), p.evaluations.end(),
                                          [](const Evaluation& a, const Evaluation& b) { return a.objective < b.objective; });
  CalibrationResult r;
  r.c = best_eval->c;
  r.objective = best_eval->objective;
  r.rms_misfit = std::sqrt(r.objective);
  // Per row: the mean simulated peak at the fit; kappa; and the C each seed alone would give (the peak is
  // linear in C: C_s = C sigma_lab / sigma_s).
  const std::size_t ns = spec.seeds.size();
  std::vector<double> per_seed_c(ns, 0.0);
  double kappa = 0.0;
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    double mean = 0.0;
    for (std::size_t s = 0; s < ns; ++s) {
      const double peak = best_eval->peaks[i * ns + s];
      mean += peak / double(ns);
      per_seed_c[s] += r.c * p.rows[i].peak_stress / peak / double(p.rows.size());
      kappa += peak * 2.0 * test_for(spec, p.rows[i], spec.seeds[s], r.c).mean_radius / r.c;
    }
    r.simulated.push_back(mean);
    r.measured.push_back(p.rows[i].peak_stress);
  }
  r.kappa = kappa / double(p.rows.size() * ns);
  if (ns > 1) {
    const double m = std::accumulate(per_seed_c.begin(), per_seed_c.end(), 0.0) / double(ns);
    double v = 0.0;
    for (double c : per_seed_c) v += (c - m) * (c - m);
    r.c_seed_sd = std::sqrt(v / double(ns - 1));
  }
  // Curvature: J'' at the fit from two more evaluations at C (1 +- h); for J = mean of n squared residuals,
  // var(C) = 2 J_min / ((n - 1) J'').
  const double h = 0.02;
  const double jm = evaluate(p, r.c * (1 - h)).objective, jp = evaluate(p, r.c * (1 + h)).objective;
  const double d2 = (jp - 2.0 * r.objective + jm) / ((h * r.c) * (h * r.c));
  const double n = double(p.rows.size() * ns);
  if (d2 > 0 && n > 1) r.c_curvature_sd = std::sqrt(2.0 * r.objective / ((n - 1.0) * d2));
  r.evaluations = p.evaluations;
  r.wall_s = clock.seconds();
  return r;
}

}  // namespace suffosion::calibration
