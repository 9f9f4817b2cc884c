#include "calibration/calibrate.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

#include "solver/core/error.hpp"
#include "solver/core/timer.hpp"

namespace suffosion::calibration {

TestOutcome run_test(const LabTest& test, const dem::Grains& sample) {
  TestOutcome o;
  if (test.kind == LabTest::Kind::traction) {
    auto r = run_traction_test(test.traction, &sample);
    o.peak = r.peak_stress, o.displacement = std::move(r.displacement), o.stress = std::move(r.stress);
  } else {
    auto r = run_shear_test(test.shear, &sample);
    o.peak = r.peak_shear_stress, o.displacement = std::move(r.displacement), o.stress = std::move(r.shear_stress);
  }
  return o;
}

double curve_misfit(const TestOutcome& sim, const data::LabCurve& lab, double lab_peak) {
  if (lab.displacement.empty() || sim.displacement.empty()) return 0.0;
  double sum = 0.0;
  std::size_t j = 0;  // the simulated segment [j, j + 1] holding u (both curves increase in u)
  for (std::size_t i = 0; i < lab.displacement.size(); ++i) {
    const double u = lab.displacement[i];
    while (j + 1 < sim.displacement.size() && sim.displacement[j + 1] < u) ++j;
    double s = sim.stress.back();
    if (u <= sim.displacement.front()) s = sim.stress.front() * (sim.displacement.front() > 0 ? u / sim.displacement.front() : 1.0);
    else if (j + 1 < sim.displacement.size()) {
      const double w = (u - sim.displacement[j]) / (sim.displacement[j + 1] - sim.displacement[j]);
      s = (1.0 - w) * sim.stress[j] + w * sim.stress[j + 1];
    }
    const double r = (s - lab.stress[i]) / lab_peak;
    sum += r * r;
  }
  return sum / double(lab.displacement.size());
}

LabTest test_for(const CalibrationSpec& spec, const data::LabResult& row, std::uint64_t seed, double c,
                 double friction, double stiffness) {
  LabTest t;
  t.kind = row.test == "shear" ? LabTest::Kind::shear : LabTest::Kind::traction;
  t.traction = spec.traction;
  t.shear = spec.shear;
  t.shear.normal_stress = row.normal_stress;
  SampleSpec& s = t.sample();
  if (row.sample_length > 0) s.length = row.sample_length;
  if (row.sample_height > 0) s.height = row.sample_height;
  if (row.grain_diameter > 0) s.mean_radius = 0.5 * row.grain_diameter;
  s.seed = seed;
  s.bond_strength = c;
  s.friction = friction;
  s.normal_stiffness = stiffness;
  return t;
}

namespace {

// The fitted parameters' place in x, and back.
struct Parameters {
  const CalibrationSpec* spec;
  std::size_t count() const { return 1 + spec->fit_friction + spec->fit_stiffness; }
  std::vector<double> lower() const { return pack(spec->c_min, spec->friction_min, spec->stiffness_min); }
  std::vector<double> upper() const { return pack(spec->c_max, spec->friction_max, spec->stiffness_max); }
  std::vector<double> pack(double c, double mu, double kn) const {
    std::vector<double> x = {std::log(c)};
    if (spec->fit_friction) x.push_back(mu);
    if (spec->fit_stiffness) x.push_back(std::log(kn));
    return x;
  }
  // (C, mu, k_n) of x; the ones not fitted are spec.traction.sample's (the shear tests take them too).
  std::tuple<double, double, double> unpack(const double* x) const {
    std::size_t k = 1;
    const double mu = spec->fit_friction ? x[k++] : spec->traction.sample.friction;
    const double kn = spec->fit_stiffness ? std::exp(x[k++]) : spec->traction.sample.normal_stiffness;
    return {std::exp(x[0]), mu, kn};
  }
};

struct Problem {
  std::vector<data::LabResult> rows;  // the rows of the tests asked for
  const CalibrationSpec* spec;
  const std::function<void(const Evaluation&)>* on_evaluation;
  std::vector<Evaluation> evaluations;
  // Samples per (length, height, radius, seed), made once with the starting stiffness: the common random
  // numbers. Rows of the same size share them.
  std::map<std::tuple<double, double, double, std::uint64_t>, dem::Grains> samples;

  const dem::Grains& sample_of(const LabTest& t) {
    const SampleSpec& s = t.sample();
    const auto key = std::make_tuple(s.length, s.height, s.mean_radius, s.seed);
    auto it = samples.find(key);
    if (it == samples.end()) {
      SampleSpec preparation = s;
      preparation.normal_stiffness = spec->traction.sample.normal_stiffness;
      it = samples.emplace(key, spec->runner ? dem::Grains{} : make_test_sample(preparation)).first;
    }
    return it->second;
  }
};

Evaluation evaluate(Problem& p, double c, double mu, double kn) {
  Stopwatch clock;
  Evaluation e;
  e.c = c, e.friction = mu, e.stiffness = kn;
  double sum = 0.0;
  // Rows that ask for the same test (the same sample and normal stress: several lab samples of one kind)
  // share its run.
  std::map<std::tuple<bool, double, double, double, std::uint64_t, double>, TestOutcome> done;
  try {
    for (const auto& row : p.rows)
      for (std::uint64_t seed : p.spec->seeds) {
        const LabTest t = test_for(*p.spec, row, seed, c, mu, kn);
        const SampleSpec& s = t.sample();
        const auto key = std::make_tuple(t.kind == LabTest::Kind::shear, s.length, s.height, s.mean_radius, s.seed,
                                         t.shear.normal_stress);
        auto it = done.find(key);
        if (it == done.end()) {
          const dem::Grains& sample = p.sample_of(t);
          it = done.emplace(key, p.spec->runner ? p.spec->runner(t, sample) : run_test(t, sample)).first;
        }
        const TestOutcome& outcome = it->second;
        e.peaks.push_back(outcome.peak);
        const double r = (outcome.peak - row.peak_stress) / row.peak_stress;
        sum += r * r;
        if (p.spec->fit_curves) sum += curve_misfit(outcome, row.curve, row.peak_stress);
      }
    e.objective = sum / double(e.peaks.size());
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

struct Objective {
  Problem* problem;
  Parameters parameters;
};
double objective(unsigned, const double* x, double*, void* data) {
  auto& o = *static_cast<Objective*>(data);
  const auto [c, mu, kn] = o.parameters.unpack(x);
  return evaluate(*o.problem, c, mu, kn).objective;
}

// Standard error of one parameter from the objective's curvature, the others held at the fit: J'' from
// J at value (1 +- h) (relative) or value +- h (absolute); for J the mean of n squared residuals and m
// fitted parameters, var = 2 J_min / ((n - m) J''). Returns the two evaluations too (for the sensitivity).
struct Curvature {
  double sd = 0.0;
  Evaluation minus, plus;
  double step = 0.0;
};
Curvature curvature(Problem& p, const Evaluation& best, int which, double h, std::size_t n, std::size_t m) {
  auto at = [&](double sign) {
    double c = best.c, mu = best.friction, kn = best.stiffness;
    if (which == 0) c *= 1.0 + sign * h;
    if (which == 1) mu += sign * h;
    if (which == 2) kn *= 1.0 + sign * h;
    return evaluate(p, c, mu, kn);
  };
  Curvature k;
  k.sd = NAN;  // unless the objective is convex there: the brittle peaks of bonded samples may not be
  k.minus = at(-1.0), k.plus = at(1.0);
  const double value = which == 0 ? best.c : which == 1 ? best.friction : best.stiffness;
  k.step = which == 1 ? h : h * value;
  const double d2 = (k.plus.objective - 2.0 * best.objective + k.minus.objective) / (k.step * k.step);
  if (k.minus.feasible && k.plus.feasible && d2 > 0 && n > m) k.sd = std::sqrt(2.0 * best.objective / (double(n - m) * d2));
  return k;
}

}  // namespace

CalibrationResult calibrate(const std::vector<data::LabResult>& lab, const CalibrationSpec& spec,
                            const std::function<void(const Evaluation&)>& on_evaluation) {
  if (!(spec.c_min > 0.0 && spec.c_max > spec.c_min && std::isfinite(spec.c_max)))
    throw SceneError("calibration.bounds", "the bounds of C must be finite, with 0 < c_min < c_max",
                     "give positive bounds, the lower below the upper (N/m)");
  if (spec.fit_friction && !(spec.friction_min >= 0.0 && spec.friction_max > spec.friction_min))
    throw SceneError("calibration.friction", "the bounds of the friction must satisfy 0 <= min < max",
                     "give friction bounds such as 0.1 and 1.0");
  if (spec.fit_stiffness && !(spec.stiffness_min > 0.0 && spec.stiffness_max > spec.stiffness_min))
    throw SceneError("calibration.stiffness", "the bounds of the stiffness must satisfy 0 < min < max",
                     "give stiffness bounds such as 1e6 and 1.6e7 N/m");
  if (spec.seeds.empty())
    throw SceneError("calibration.seeds", "no packing seed to run the tests on", "give at least one seed (three or more for a spread)");
  for (const auto& name : spec.tests)
    if (name != "traction" && name != "shear")
      throw SceneError("--tests", "unknown test '" + name + "'", "use traction, shear or traction,shear");
  Stopwatch clock;
  Problem p{{}, &spec, &on_evaluation, {}, {}};
  for (const auto& row : lab)
    if (std::find(spec.tests.begin(), spec.tests.end(), row.test) != spec.tests.end()) p.rows.push_back(row);
  if (p.rows.empty())
    throw SceneError("--tests", "the lab file has no result of the tests asked for",
                     "add rows of those tests, or calibrate on the tests the file has (--tests)");

  // Global, then local.
  const Parameters params{&spec};
  const std::size_t m = params.count();
  Objective o{&p, params};
  std::vector<double> x = params.lower(), hi = params.upper();
  for (std::size_t k = 0; k < m; ++k) x[k] = 0.5 * (x[k] + hi[k]);
  double best_j = 0.0;
  for (int stage = 0; stage < 2; ++stage) {
    const auto local = m == 1 ? nlopt::LN_SBPLX : nlopt::LN_BOBYQA;
    nlopt::opt opt(stage == 0 ? nlopt::GN_DIRECT_L : local, unsigned(m));
    opt.set_lower_bounds(params.lower());
    opt.set_upper_bounds(hi);
    opt.set_min_objective(objective, &o);
    opt.set_maxeval(int(m) * (stage == 0 ? spec.global_evaluations : spec.local_evaluations));
    opt.set_xtol_rel(1e-4);
    if (stage == 1) opt.set_initial_step(std::vector<double>(m, 0.1));
    try {
      opt.optimize(x, best_j);
    } catch (const nlopt::roundoff_limited&) {  // converged as far as the objective's round-off allows
    }
  }
  // No feasible evaluation: there is no fit, and no peaks to read one from.
  if (std::none_of(p.evaluations.begin(), p.evaluations.end(), [](const Evaluation& e) { return e.feasible; })) {
    const std::string note = p.evaluations.empty() ? std::string("no evaluation ran") : p.evaluations.back().note;
    throw SceneError("calibration", "every one of the " + std::to_string(p.evaluations.size()) +
                                        " simulated evaluations was infeasible (the last: " + note + ")",
                     "check the lab file's sample size (a sample must hold many grains and fit in memory) and the "
                     "bounds of C; `suffosion run` on a traction scene of that size shows why it fails");
  }
  // The best evaluation seen (the optimiser's own point is one of them).
  const Evaluation best = *std::min_element(p.evaluations.begin(), p.evaluations.end(),
                                            [](const Evaluation& a, const Evaluation& b) { return a.objective < b.objective; });
  CalibrationResult r;
  r.c = best.c, r.friction = best.friction, r.stiffness = best.stiffness;
  r.objective = best.objective;
  r.rms_misfit = std::sqrt(r.objective);
  r.rows = p.rows;
  const std::size_t ns = spec.seeds.size(), n = p.rows.size() * ns;

  const Curvature kc = curvature(p, best, 0, 0.02, n, m);
  r.c_curvature_sd = kc.sd;
  if (spec.fit_friction) r.friction_curvature_sd = curvature(p, best, 1, 0.02, n, m).sd;
  if (spec.fit_stiffness) r.stiffness_curvature_sd = curvature(p, best, 2, 0.02, n, m).sd;

  // Per row: the mean simulated peak at the fit, and kappa for traction rows. The sensitivity
  // S = d ln(peak) / d ln C from the curvature's two evaluations; the C each seed alone would give, to first
  // order, is C exp(-rbar_s / S), rbar_s its mean log residual ln(peak / lab) over the rows.
  std::vector<double> seed_residual(ns, 0.0);
  double kappa = 0.0, sensitivity = 0.0;
  std::size_t traction_rows = 0, sensitive = 0;
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    double mean = 0.0;
    for (std::size_t s = 0; s < ns; ++s) {
      const std::size_t k = i * ns + s;
      mean += best.peaks[k] / double(ns);
      seed_residual[s] += std::log(best.peaks[k] / p.rows[i].peak_stress) / double(p.rows.size());
      if (kc.minus.feasible && kc.plus.feasible && kc.minus.peaks[k] > 0 && kc.plus.peaks[k] > 0) {
        sensitivity += std::log(kc.plus.peaks[k] / kc.minus.peaks[k]) / std::log(1.02 / 0.98);
        ++sensitive;
      }
      if (p.rows[i].test == "traction") {
        const LabTest t = test_for(spec, p.rows[i], spec.seeds[s], r.c, r.friction, r.stiffness);
        kappa += best.peaks[k] * 2.0 * t.sample().mean_radius / r.c;
      }
    }
    traction_rows += p.rows[i].test == "traction";
    r.simulated.push_back(mean);
  }
  if (traction_rows) r.kappa = kappa / double(traction_rows * ns);
  if (sensitive) r.sensitivity = sensitivity / double(sensitive);
  if (ns > 1 && r.sensitivity > 0.0) {
    std::vector<double> per_seed_c;
    for (double rs : seed_residual) per_seed_c.push_back(r.c * std::exp(-rs / r.sensitivity));
    const double mean = std::accumulate(per_seed_c.begin(), per_seed_c.end(), 0.0) / double(ns);
    double v = 0.0;
    for (double c : per_seed_c) v += (c - mean) * (c - mean);
    r.c_seed_sd = std::sqrt(v / double(ns - 1));
  }
  r.evaluations = p.evaluations;
  r.wall_s = clock.seconds();
  return r;
}

std::vector<TestOutcome> curves_at_fit(const CalibrationSpec& spec, const CalibrationResult& result) {
  std::vector<TestOutcome> curves;
  for (const auto& row : result.rows) {
    const LabTest t = test_for(spec, row, spec.seeds.front(), result.c, result.friction, result.stiffness);
    SampleSpec preparation = t.sample();
    preparation.normal_stiffness = spec.traction.sample.normal_stiffness;  // as the loop made it
    const dem::Grains sample = spec.runner ? dem::Grains{} : make_test_sample(preparation);
    curves.push_back(spec.runner ? spec.runner(t, sample) : run_test(t, sample));
  }
  return curves;
}

}  // namespace suffosion::calibration
