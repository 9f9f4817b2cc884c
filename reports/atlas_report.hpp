#pragma once
// The regime atlas's own report (`suffosion atlas`): atlas.md with its points and their regimes, the size
// laws and what the atlas lacks for the hazard module; the phase diagrams in the similarity groups and in
// the paper's P H against Delta (its Fig. 12a); lambda and the trough width against H with the fits, Sowers
// and the paper.
#include <string>
#include <vector>

#include "hazard/atlas.hpp"
#include "hazard/atlas_summary.hpp"

namespace suffosion::reports {

// Writes atlas.md and its figures into dir; returns the files written.
std::vector<std::string> write_atlas_report(const std::string& dir, const hazard::Atlas& atlas,
                                            const hazard::AtlasSummary& summary, const std::string& command);

}  // namespace suffosion::reports
