#include "hazard/regime_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

// GCC 12 warns falsely in its own AVX-512 intrinsics as Eigen inlines them (-march=native): -Wmaybe-uninitialized.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#include <gsl/gsl_rng.h>

namespace suffosion::hazard {

namespace {
// The design row of a run: 1, then per feature its standardised value z and its hinges max(0, z - t).
Eigen::VectorXd design(const Features& x, const Features& mean, const Features& scale, int knots,
                       const std::array<std::array<double, max_knots>, model_features>& knot) {
  Eigen::VectorXd out(1 + model_features * (1 + knots));
  out(0) = 1.0;
  Eigen::Index i = 1;
  for (std::size_t j = 0; j < std::size_t(model_features); ++j) {
    const double z = (x[j] - mean[j]) / scale[j];
    out(i++) = z;
    for (int k = 0; k < knots; ++k) out(i++) = std::max(0.0, z - knot[j][std::size_t(k)]);
  }
  return out;
}

// Softmax over the reference class (logit 0) and the others' logits theta_k . z.
Eigen::VectorXd softmax(const Eigen::MatrixXd& theta, const Eigen::VectorXd& z) {
  const Eigen::Index m = theta.rows();
  Eigen::VectorXd logits(m + 1);
  logits(0) = 0.0;
  logits.tail(m) = theta * z;
  const double top = logits.maxCoeff();
  Eigen::VectorXd p = (logits.array() - top).exp();
  return p / p.sum();
}
}  // namespace

RegimeModel RegimeModel::fit(const std::vector<Features>& x, const std::vector<int>& labels, const FeatureSigns& signs,
                             double ridge, int knots) {
  if (x.size() != labels.size() || x.size() < 2) throw std::invalid_argument("a regime model needs 2 runs or more");
  if (knots < 0 || knots > max_knots) throw std::invalid_argument("a regime model has 0 to 3 knots per feature");
  RegimeModel m;
  m.knots_ = knots;
  for (int k = 0; k < regime_classes; ++k)
    if (std::find(labels.begin(), labels.end(), k) != labels.end()) m.classes_.push_back(k);
  const std::size_t n = x.size();
  for (int j = 0; j < model_features; ++j) {
    double s = 0.0, ss = 0.0;
    for (const Features& f : x) s += f[std::size_t(j)];
    const double mean = s / double(n);
    for (const Features& f : x) ss += (f[std::size_t(j)] - mean) * (f[std::size_t(j)] - mean);
    const double sd = std::sqrt(ss / double(n));
    m.mean_[std::size_t(j)] = mean;
    m.scale_[std::size_t(j)] = sd > 1e-12 ? sd : 1.0;  // a feature the runs do not vary carries no weight
    // The knots at the quantiles k / (knots + 1) of the standardised values (linear between order statistics).
    std::vector<double> sorted;
    for (const Features& f : x) sorted.push_back((f[std::size_t(j)] - mean) / m.scale_[std::size_t(j)]);
    std::sort(sorted.begin(), sorted.end());
    for (int k = 0; k < knots; ++k) {
      const double at = double(k + 1) / double(knots + 1) * double(n - 1);
      const std::size_t below = std::size_t(at);
      const double next = below + 1 < n ? sorted[below + 1] : sorted[below];
      m.knot_[std::size_t(j)][std::size_t(k)] = sorted[below] + (at - double(below)) * (next - sorted[below]);
    }
  }
  const int row = m.terms();
  const int others = int(m.classes_.size()) - 1;
  if (others <= 0) return m;  // one class: probability 1 everywhere
  std::vector<Eigen::VectorXd> z(n);
  std::vector<int> y(n);
  for (std::size_t i = 0; i < n; ++i) {
    z[i] = design(x[i], m.mean_, m.scale_, knots, m.knot_);
    y[i] = int(std::find(m.classes_.begin(), m.classes_.end(), labels[i]) - m.classes_.begin());
  }
  // Penalty: `ridge` on the weights; 1e-3 ridge on the intercepts, so that a class a resample lacks stays finite.
  Eigen::VectorXd penalty(row);
  penalty.setConstant(ridge);
  penalty(0) = 1e-3 * ridge;
  const int size = others * row;
  // The signs the physics asks of each weight against the stable cavity (the reference class when the atlas
  // has one): +1 for a group that can only make a collapse more likely, -1 for one that can only make it
  // less likely, 0 for none. Held by an active-set projected Newton method: a weight at its bound whose
  // gradient pushes it past stays there; the others take Newton's step on the reduced system.
  Eigen::VectorXi bound = Eigen::VectorXi::Zero(size);
  if (m.classes_.front() == 0)
    for (int k = 0; k < others; ++k)
      for (int j = 0; j < model_features; ++j)
        for (int t = 0; t <= knots; ++t) bound(k * row + 1 + j * (1 + knots) + t) = signs[std::size_t(j)];
  const auto project = [&](Eigen::VectorXd t) {
    for (int i = 0; i < size; ++i)
      if (bound(i) * t(i) < 0.0) t(i) = 0.0;
    return t;
  };
  const auto as_matrix = [&](const Eigen::VectorXd& t) {
    Eigen::MatrixXd mt(others, row);
    for (int k = 0; k < others; ++k) mt.row(k) = t.segment(k * row, row).transpose();
    return mt;
  };
  const auto objective = [&](const Eigen::VectorXd& t) {
    const Eigen::MatrixXd mt = as_matrix(t);
    double f = 0.0;
    for (std::size_t i = 0; i < n; ++i) f -= std::log(std::max(softmax(mt, z[i])(y[i]), 1e-300));
    for (int k = 0; k < others; ++k) f += 0.5 * (t.segment(k * row, row).array().square() * penalty.array()).sum();
    return f;
  };
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(size);
  double f = objective(theta);
  for (m.iterations_ = 1; m.iterations_ <= 200; ++m.iterations_) {
    const Eigen::MatrixXd mt = as_matrix(theta);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(size);
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(size, size);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::VectorXd p = softmax(mt, z[i]);
      const Eigen::MatrixXd zz = z[i] * z[i].transpose();
      for (int k = 0; k < others; ++k) {
        g.segment(k * row, row) += (p(k + 1) - (y[i] == k + 1 ? 1.0 : 0.0)) * z[i];
        for (int l = 0; l < others; ++l)
          h.block(k * row, l * row, row, row) += p(k + 1) * ((k == l ? 1.0 : 0.0) - p(l + 1)) * zz;
      }
    }
    for (int k = 0; k < others; ++k) {
      g.segment(k * row, row) += penalty.cwiseProduct(theta.segment(k * row, row));
      h.block(k * row, k * row, row, row).diagonal() += penalty;
    }
    std::vector<int> free;
    for (int i = 0; i < size; ++i)
      if (!(bound(i) != 0 && bound(i) * theta(i) <= 0.0 && bound(i) * g(i) >= 0.0)) free.push_back(i);
    Eigen::VectorXd step = Eigen::VectorXd::Zero(size);
    if (!free.empty()) {
      const Eigen::Index nf = Eigen::Index(free.size());
      Eigen::MatrixXd hf(nf, nf);
      Eigen::VectorXd gf(nf);
      for (Eigen::Index a = 0; a < nf; ++a) {
        gf(a) = g(free[std::size_t(a)]);
        for (Eigen::Index b = 0; b < nf; ++b) hf(a, b) = h(free[std::size_t(a)], free[std::size_t(b)]);
      }
      const Eigen::VectorXd sf = hf.ldlt().solve(gf);
      for (Eigen::Index a = 0; a < nf; ++a) step(free[std::size_t(a)]) = sf(a);
    }
    // Newton's step, projected and halved until the penalised likelihood improves.
    double scale = 1.0, f_new = f;
    Eigen::VectorXd trial = theta;
    for (int halvings = 0; halvings < 40; ++halvings, scale *= 0.5) {
      trial = project(theta - scale * step);
      f_new = objective(trial);
      if (f_new <= f) break;
    }
    const double moved = (trial - theta).norm();
    if (f_new <= f) theta = trial;
    const bool converged = moved < 1e-10 || std::abs(f - f_new) < 1e-13 * (1.0 + f);
    f = std::min(f, f_new);
    if (converged) break;
  }
  m.weights_.assign(std::size_t(size), 0.0);
  for (int k = 0; k < others; ++k)
    for (int j = 0; j < row; ++j) m.weights_[std::size_t(k * row + j)] = theta(k * row + j);
  return m;
}

RegimeProbabilities RegimeModel::probabilities(const Features& x) const {
  // Plain loops, not Eigen: an assessment calls this for every sample and bootstrap model (millions).
  RegimeProbabilities out{};
  if (classes_.empty()) return out;
  constexpr std::size_t most_terms = 1 + model_features * (1 + max_knots);
  std::array<double, most_terms> z{};
  std::size_t terms = 1;
  z[0] = 1.0;
  for (std::size_t j = 0; j < std::size_t(model_features); ++j) {
    const double v = (x[j] - mean_[j]) / scale_[j];
    z[terms++] = v;
    for (int k = 0; k < knots_; ++k) z[terms++] = std::max(0.0, v - knot_[j][std::size_t(k)]);
  }
  std::array<double, regime_classes> logit{};
  double top = 0.0;  // the reference class's logit
  for (std::size_t k = 1; k < classes_.size(); ++k) {
    const double* w = &weights_[(k - 1) * terms];
    double v = 0.0;
    for (std::size_t t = 0; t < terms; ++t) v += w[t] * z[t];
    logit[k] = v, top = std::max(top, v);
  }
  double sum = 0.0;
  for (std::size_t k = 0; k < classes_.size(); ++k) sum += logit[k] = std::exp(logit[k] - top);
  for (std::size_t k = 0; k < classes_.size(); ++k) out[std::size_t(classes_[k])] = logit[k] / sum;
  return out;
}

bool RegimeModel::has_class(int k) const { return std::find(classes_.begin(), classes_.end(), k) != classes_.end(); }

Domain::Domain(const std::vector<Features>& runs) : runs_(runs) {
  min_.fill(INFINITY), max_.fill(-INFINITY);
  for (const Features& f : runs)
    for (std::size_t j = 0; j < f.size(); ++j) min_[j] = std::min(min_[j], f[j]), max_[j] = std::max(max_[j], f[j]);
  for (std::size_t j = 0; j < scale_.size(); ++j) {
    double s = 0.0, ss = 0.0;
    for (const Features& f : runs) s += f[j];
    const double mean = runs.empty() ? 0.0 : s / double(runs.size());
    for (const Features& f : runs) ss += (f[j] - mean) * (f[j] - mean);
    const double sd = runs.empty() ? 0.0 : std::sqrt(ss / double(runs.size()));
    scale_[j] = sd > 1e-12 ? sd : 1.0;
  }
  // The largest distance from a run to its nearest other run (runs at one point are each other's nearest).
  for (std::size_t i = 0; i < runs.size(); ++i) {
    double best = INFINITY;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      if (k == i) continue;
      double d2 = 0.0;
      for (std::size_t j = 0; j < scale_.size(); ++j) d2 += std::pow((runs[i][j] - runs[k][j]) / scale_[j], 2);
      best = std::min(best, d2);
    }
    if (std::isfinite(best)) reach_ = std::max(reach_, std::sqrt(best));
  }
}

double Domain::nearest(const Features& x) const {
  double best = INFINITY;
  for (const Features& r : runs_) {
    double d2 = 0.0;
    for (std::size_t j = 0; j < scale_.size(); ++j) d2 += std::pow((x[j] - r[j]) / scale_[j], 2);
    best = std::min(best, d2);
  }
  return std::sqrt(best);
}

std::vector<int> Domain::outside_features(const Features& x) const {
  std::vector<int> out;
  for (std::size_t j = 0; j < x.size(); ++j)
    if (!(x[j] >= min_[j] && x[j] <= max_[j])) out.push_back(int(j));
  return out;
}

bool Domain::inside(const Features& x) const { return outside_features(x).empty() && nearest(x) <= reach_; }

std::vector<std::vector<std::size_t>> bootstrap_resamples(std::size_t n, std::size_t count, std::uint64_t seed) {
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
  std::vector<std::vector<std::size_t>> out(count, std::vector<std::size_t>(n));
  for (auto& sample : out)
    for (auto& i : sample) i = std::size_t(gsl_rng_uniform_int(rng.get(), static_cast<unsigned long>(n)));
  return out;
}

}  // namespace suffosion::hazard
