#pragma once
// The report of a deposited sample (`suffosion sample`, scene::make_packing), into `dir`: grains.vtp,
// force_network.png, stress_determinant.png and sample.md (its size, grains, bonds, solid fraction, C with
// its cohesion number under water, and what the deposition cost).
#include <string>

#include "solver/dem/system.hpp"
#include "solver/scene/packing.hpp"

namespace suffosion::reports {

void write_sample_report(const std::string& dir, const scene::PackingSpec& spec, double bond_strength,
                         const scene::PackingReport& report, const dem::DemSystem& sample);

}  // namespace suffosion::reports
