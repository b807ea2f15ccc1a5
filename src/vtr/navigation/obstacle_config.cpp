#include "vtr/navigation/obstacle_config.hpp"

namespace vtr::navigation {

std::optional<std::string> validationError(const ObstacleConfig& c) {
  if (c.max_height <= c.min_height) return "max_height must be above min_height";
  if (c.stop_distance >= c.look_ahead) return "stop_distance must be below look_ahead";
  const DetourConfig& d = c.detour;
  if (d.enabled && d.step > d.max_offset) return "detour.step must not exceed detour.max_offset";
  return std::nullopt;
}

}  // namespace vtr::navigation
