#include "data/analysis/regime_map.hpp"

namespace suffosion::data {

std::string map_point_folder(const std::vector<std::string>& keys, const std::vector<std::string>& values) {
  std::string name;
  for (std::size_t k = 0; k < keys.size() && k < values.size(); ++k) {
    if (k) name += "__";
    name += keys[k];
    name += "=";
    name += values[k];
  }
  return name;
}

}  // namespace suffosion::data
