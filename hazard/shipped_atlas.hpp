#pragma once
// data/atlas/atlas_runs.csv, built into the program (cmake/embed_file.cmake), so that an assessment runs
// from any folder on the atlas the program was shipped with.
#include <string_view>

namespace suffosion::hazard {
std::string_view shipped_atlas_csv();
}
