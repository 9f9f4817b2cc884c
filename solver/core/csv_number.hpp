#pragma once
// A CSV cell as a number, for the CSV inputs (an atlas export read or imported, a site's tables): NaN for an
// empty cell, SceneError naming the place and the fix for text that is not a number.
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/core/error.hpp"

namespace suffosion {

inline double csv_number(const std::string& text, const std::string& where, const std::string& fix) {
  if (text.empty()) return NAN;
  std::size_t used = 0;
  double v = NAN;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) throw SceneError(where, "\"" + text + "\" is not a number", fix);
  return v;
}

}  // namespace suffosion
