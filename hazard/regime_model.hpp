#pragma once
// The regime as a function of the groups: a multinomial logistic regression (softmax) of the atlas runs'
// regimes on their log10 groups, fitted by Newton's method with a ridge penalty (Eigen for the linear
// algebra). Each group enters linearly or, with knots, as a linear spline (hinges max(0, z - t) at the
// runs' quantiles), so that a frontier between regimes can bend: a strong cover's critical head need not be
// a power of its strength that holds for weak ones. Classes no run of the atlas shows are left out of the fit and get probability 0: the report
// says so. The penalty, on standardised features, is a normal prior of sd 1/sqrt(ridge) on each weight
// (the runs of an atlas often separate perfectly, where an unpenalised fit diverges). Where the physics
// knows the sign of a group's effect on a collapse (a larger head or conduit, a weaker cover: never more
// stable), the fit is held to it, so that a few runs confounded in H cannot reverse it: every term of that
// group (its slope and its hinges') keeps the sign, so each regime's logit against the stable cavity is
// monotone in the group everywhere, inside the runs' box and beyond it.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace suffosion::hazard {

constexpr int regime_classes = 3;  // stable cavity, dropout, subsidence (analysis::Regime's first three)
constexpr int model_features = 3;
constexpr int max_knots = 3;  // interior knots per feature at most
using Features = std::array<double, model_features>;
using RegimeProbabilities = std::array<double, regime_classes>;
// Per feature: +1 when a larger value can only make a collapse (against a stable cavity) more likely, -1 when
// only less likely, 0 when the physics does not say. The fit keeps each weight on its side.
using FeatureSigns = std::array<int, model_features>;

class RegimeModel {
 public:
  RegimeModel() = default;
  // labels in [0, regime_classes); x and labels of the same size, 2 runs or more. knots in [0, max_knots]:
  // per feature, hinges at the quantiles k / (knots + 1) of the runs' values (0: linear in the groups).
  static RegimeModel fit(const std::vector<Features>& x, const std::vector<int>& labels, const FeatureSigns& signs = {},
                         double ridge = 1.0, int knots = 0);
  RegimeProbabilities probabilities(const Features& x) const;
  bool has_class(int k) const;
  int iterations() const { return iterations_; }

 private:
  std::vector<int> classes_;           // the classes seen, the first the reference
  std::vector<double> weights_;        // (classes - 1) x terms, row-major, on standardised features
  Features mean_{}, scale_{};
  int knots_ = 0;
  std::array<std::array<double, max_knots>, model_features> knot_{};  // standardised
  int terms() const { return 1 + model_features * (1 + knots_); }    // the intercept, then per feature
  int iterations_ = 0;
};

// Where a point lies against the runs a model was fitted on, in features standardised by the runs' spread:
// inside the box of the runs (every feature within the runs' range) and no farther from its nearest run
// than the runs lie from theirs (the largest nearest-neighbour distance among them).
class Domain {
 public:
  explicit Domain(const std::vector<Features>& runs);
  bool inside(const Features& x) const;
  // The features of x outside the runs' range, by index.
  std::vector<int> outside_features(const Features& x) const;
  const Features& min() const { return min_; }
  const Features& max() const { return max_; }

 private:
  double nearest(const Features& x) const;
  std::vector<Features> runs_;
  Features min_{}, max_{}, scale_{};
  double reach_ = 0.0;
};

// Bootstrap resamples of n runs (indices drawn with replacement, GSL's mt19937 from `seed`).
std::vector<std::vector<std::size_t>> bootstrap_resamples(std::size_t n, std::size_t count, std::uint64_t seed);

}  // namespace suffosion::hazard
