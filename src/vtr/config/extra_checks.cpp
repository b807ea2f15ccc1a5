#include "vtr/config/extra_checks.hpp"

#include "vtr/config/scalar_text.hpp"

namespace vtr::config {

std::optional<std::string> disparityRangeError(const vision::PatchStereoConfig& c) {
  if (c.max_disparity <= c.min_disparity || c.max_disparity - c.min_disparity + 1 > 256) {
    return "max_disparity must be in (min_disparity, min_disparity + 255] = (" +
           std::to_string(c.min_disparity) + ", " + std::to_string(c.min_disparity + 255) +
           "], got " + std::to_string(c.max_disparity);
  }
  return std::nullopt;
}

std::optional<std::string> gridFillError(const vision::GridConfig& c, int max_keypoints) {
  const long long fill = static_cast<long long>(c.cols) * c.rows * c.fill_per_cell;
  if (fill <= max_keypoints) return std::nullopt;
  return "fill_per_cell must be at most " + std::to_string(max_keypoints) +
         " / (cols x rows) = " + std::to_string(max_keypoints / (c.cols * c.rows)) + " for a " +
         std::to_string(c.cols) + "x" + std::to_string(c.rows) + " grid, got " +
         std::to_string(c.fill_per_cell);
}

std::optional<std::string> disparityRangeError(const vision::StereoMatchConfig& c) {
  if (c.max_disparity <= c.min_disparity) {
    return "max_disparity must be > min_disparity (" + formatDouble(c.min_disparity) + "), got " +
           formatDouble(c.max_disparity);
  }
  return std::nullopt;
}

}  // namespace vtr::config
