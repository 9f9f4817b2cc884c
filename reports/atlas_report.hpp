#pragma once
// The regime atlas's own report (`suffosion atlas`): atlas.md with its points and their regimes, the points
// run at several resolutions, and the size laws; the phase diagrams in the similarity groups (with the
// regime model's frontier), in the paper's P H against Coh and against the orifice (its Fig. 12a);
// the collapse's onset against P_inlet; lambda / H against H with its fit and 95 % band (its Fig. 15) and the
// widths against H, beside Sowers and the paper.
#include <string>
#include <vector>

#include "hazard/atlas.hpp"
#include "hazard/atlas_summary.hpp"

namespace suffosion::reports {

// Writes atlas.md and its figures into dir; returns the files written.
std::vector<std::string> write_atlas_report(const std::string& dir, const hazard::Atlas& atlas,
                                            const hazard::AtlasSummary& summary, const std::string& command);

}  // namespace suffosion::reports
