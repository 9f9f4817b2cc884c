#include "solver/core/error.hpp"

#include <utility>

namespace suffosion {

static std::string compose(const std::string& where, const std::string& problem, const std::string& fix) {
  std::string text = where.empty() ? problem : where + ": " + problem;
  if (!fix.empty()) text += "\n  fix: " + fix;
  return text;
}

Error::Error(std::string where, std::string problem, std::string fix)
    : std::runtime_error(compose(where, problem, fix)),
      where_(std::move(where)),
      problem_(std::move(problem)),
      fix_(std::move(fix)) {}

InstabilityError::InstabilityError(std::int64_t step, std::string where, std::string problem, std::string fix,
                                   LatticeSpeedExcess excess)
    : Error(std::move(where), "step " + std::to_string(step) + ": " + problem, std::move(fix)),
      step_(step),
      excess_(excess) {}

}  // namespace suffosion
