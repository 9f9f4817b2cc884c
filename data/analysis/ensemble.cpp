#include "data/analysis/ensemble.hpp"

#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <iomanip>
#include <sstream>


namespace suffosion::data {

SpreadOf spread_of(const std::vector<double>& values) {
  std::vector<double> v;
  for (double x : values)
    if (!std::isnan(x)) v.push_back(x);
  SpreadOf s;
  s.count = v.size();
  if (v.empty()) return s;
  s.mean = gsl_stats_mean(v.data(), 1, v.size());
  s.sd = v.size() > 1 ? gsl_stats_sd_m(v.data(), 1, v.size(), s.mean) : 0.0;  // n - 1 in the denominator
  gsl_stats_minmax(&s.min, &s.max, v.data(), 1, v.size());
  return s;
}

EnsembleSummary summarise_ensemble(const std::vector<EnsembleMember>& members) {
  EnsembleSummary s;
  s.runs = members.size();
  std::vector<double> t0, lambda, eroded;
  for (const EnsembleMember& m : members) {
    s.count[int(m.regime)] += 1;
    s.lines[m.decided_by.empty() ? "not analysed" : m.decided_by] += 1;
    t0.push_back(m.t0);
    lambda.push_back(m.lambda);
    eroded.push_back(m.eroded_mass);
  }
  for (int r = 0; r < 4; ++r)
    if (2 * s.count[r] > s.runs) {
      s.majority = analysis::Regime(r);
      s.majority_share = double(s.count[r]) / double(s.runs);
    }
  if (s.majority == analysis::Regime::undecided) s.majority_share = 0.0;
  s.t0 = spread_of(t0);
  s.lambda = spread_of(lambda);
  s.eroded_mass = spread_of(eroded);
  return s;
}

const char* majority_label(const EnsembleSummary& s) {
  if (s.runs == 0) return "no run";
  if (s.majority != analysis::Regime::undecided) return analysis::regime_name(s.majority);
  return 2 * s.count[int(analysis::Regime::undecided)] > s.runs ? "undecided" : "split";
}

std::string lines_text(const EnsembleSummary& s) {
  std::string text;
  for (const auto& [line, count] : s.lines) {
    if (!text.empty()) text += ", ";
    text += line + " " + std::to_string(count);
  }
  return text;
}

std::string report_number(double x, int digits) {
  if (std::isnan(x)) return "-";
  std::ostringstream o;
  o << std::setprecision(digits) << x;
  return o.str();
}

}  // namespace suffosion::data
