#pragma once
// Verlet neighbour list over a linked-cell grid, O(N): all pairs (i < j) closer than r_i + r_j + skin.
// DemSystem::step rebuilds it only when two grains may have closed in by the skin since the last build (the
// sum of the two largest displacements; until then no pair can have come into contact unseen).
#include <cstdint>
#include <vector>

#include "solver/dem/grains.hpp"

namespace suffosion::dem {

struct PairList {
  std::vector<std::int32_t> i, j;  // i < j, sorted by (i, j)
  std::size_t size() const { return i.size(); }
};

// Builds the list; cell size 2 r_max + skin.
PairList build_pairs(const Grains& g, double skin);

}  // namespace suffosion::dem
