#pragma once
// The risk report of a site assessment (hazard::Assessment): risk.md for a reader, risk.csv for a program
// (one row per flood x route, SI, units in the column names, the same numbers as the Markdown) and the
// figures: the regime probabilities with their bands, the diameters beside the rules, the site's samples on
// the atlas's phase diagram, the sizes over H against Sowers, the paper and the field, the head histories.
#include <string>
#include <vector>

#include "hazard/assessment.hpp"

namespace suffosion::reports {

// How the report was made, for its "Reproduce" section.
struct RiskProvenance {
  std::string command, code_version;
  std::int64_t stored_run = -1;  // the assessment's row in the store (-1: not stored)
};

// The one-line verdict: "P(collapse | flood) = 0.62 [0.48-0.75]; D50 = 1.4 m [0.4-3.9]; class ...".
std::string risk_verdict(const hazard::Assessment& a);

// Writes risk.md, risk.csv and the figures into dir; returns the files written.
std::vector<std::string> write_risk_report(const std::string& dir, const hazard::Assessment& a,
                                           const RiskProvenance& provenance);

// A district's summary: district.md (a row per site: its inputs, verdict, classes and report) and
// district.csv (every site's risk.csv rows under one header), and district.png (P(collapse) per site with
// its band). Returns the files written, district.md first.
std::vector<std::string> write_district_summary(const std::string& dir, const std::vector<hazard::Assessment>& sites,
                                                const std::string& code_version, const std::string& command);

// A number as both risk.md and risk.csv show it: 3 significant digits ("0.62", "1.4e+03"), "" for NaN in the
// CSV and "-" in the Markdown.
std::string risk_number(double x);

}  // namespace suffosion::reports
