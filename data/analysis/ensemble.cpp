#include "analysis/ensemble.hpp"

#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "io/vtk_writer.hpp"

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

namespace {

std::string spread_text(const SpreadOf& s, const char* unit) {
  if (s.count == 0) return "none";
  std::ostringstream o;
  o << report_number(s.mean) << " " << unit << " (sd " << report_number(s.sd, 2) << ", " << report_number(s.min)
    << " to " << report_number(s.max) << ", " << s.count << (s.count == 1 ? " run)" : " runs)");
  return o.str();
}

}  // namespace

void write_ensemble_report(const std::string& dir, const std::string& scene_name, double cover_height,
                           const std::vector<EnsembleMember>& members, const EnsembleSummary& summary,
                           const std::vector<std::string>& failed) {
  std::ostringstream csv;
  csv << "seed,grains,regime,confidence,decided_by,t0_s,lambda_m,lambda_over_h,eroded_mass_kg_m,"
         "rule_variants_agreeing,rule_variants,wall_s\n";
  csv << std::setprecision(8);
  for (const EnsembleMember& m : members)  // decided_by has no commas (RegimeCall::decided_by)
    csv << m.seed << "," << m.grains << "," << analysis::regime_name(m.regime) << "," << m.confidence << ","
        << m.decided_by << "," << m.t0 << "," << m.lambda << "," << m.lambda / cover_height << "," << m.eroded_mass
        << "," << m.variants_agreeing << "," << m.variants << "," << m.wall_s << "\n";
  io::write_file_atomic(dir + "/ensemble.csv", csv.str());

  std::ostringstream md;
  md << "# Ensemble of " << scene_name << " over " << summary.runs << " packings\n\n"
     << "The same scene on the packings of seeds " << (members.empty() ? 0 : members.front().seed) << " to "
     << (members.empty() ? 0 : members.back().seed)
     << " (sample.seed), each run analysed as `suffosion run` does (its folder seed_N holds analysis.md).\n\n"
     << "| seed | grains | regime | confidence | the rule's line | the same with the rule's numbers moved | t0 (s) "
        "| lambda (m) | lambda / H | eroded (kg/m) | wall (s) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const EnsembleMember& m : members)
    md << "| " << m.seed << " | " << m.grains << " | " << analysis::regime_name(m.regime) << " | "
       << report_number(m.confidence, 2) << " | " << m.decided_by << " | "
       << (m.variants ? std::to_string(m.variants_agreeing) + " of " + std::to_string(m.variants) : std::string("-"))
       << " | " << report_number(m.t0) << " | " << report_number(m.lambda) << " | "
       << report_number(m.lambda / cover_height, 3) << " | " << report_number(m.eroded_mass) << " | "
       << report_number(m.wall_s) << " |\n";
  md << "\n| summary | |\n|---|---|\n| runs per regime | ";
  for (int r = 0; r < 4; ++r)
    md << (r ? ", " : "") << analysis::regime_name(analysis::Regime(r)) << " " << summary.count[r];
  md << " |\n| runs per line of the rule | " << lines_text(summary) << " |\n| majority (more than half of the runs) | "
     << (summary.majority == analysis::Regime::undecided
             ? std::string("none: the packings disagree, or most runs are undecided")
             : std::string(analysis::regime_name(summary.majority)) + " (" +
                   report_number(100.0 * summary.majority_share, 3) + " % of the runs)")
     << " |\n| t0 | " << spread_text(summary.t0, "s") << " |\n| lambda at t0 | " << spread_text(summary.lambda, "m")
     << (summary.lambda.count ? " = " + report_number(summary.lambda.mean / cover_height, 3) + " H" : std::string())
     << " |\n| eroded mass at the end | " << spread_text(summary.eroded_mass, "kg/m") << " |\n";
  bool shorter = false;
  for (const EnsembleMember& m : members)
    if (!m.shorter_run.empty()) {
      if (!shorter)
        md << "\nCounted from a shorter run (the continuation failed; its folder holds that run and FAILED.txt):\n\n";
      shorter = true;
      md << "- seed " << m.seed << ": " << m.shorter_run << "\n";
    }
  if (!failed.empty()) {
    md << "\nLeft out, the run failed (its folder holds FAILED.txt):\n\n";
    for (const std::string& f : failed) md << "- " << f << "\n";
  }
  io::write_file_atomic(dir + "/ensemble.md", md.str());
}

}  // namespace suffosion::data
