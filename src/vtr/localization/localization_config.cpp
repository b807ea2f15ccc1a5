#include "vtr/localization/localization_config.hpp"

#include <sstream>

namespace vtr::localization {
namespace {

std::optional<std::string> positive(const char* name, double value) {
  if (value > 0.0) return std::nullopt;
  std::ostringstream out;
  out << name << " must be > 0, got " << value;
  return out.str();
}

}  // namespace

std::optional<std::string> validationError(const LocalizationConfig& c) {
  const std::pair<const char*, double> checks[] = {
      {"match.search_radius_px", c.match.search_radius_px},
      {"relocalize_search_radius_px", c.relocalize_search_radius_px},
      {"match.max_depth_m", c.match.max_depth_m},
      {"match.ratio", c.match.ratio},
      {"ransac.threshold_px", c.ransac.threshold_px},
      {"ransac.max_iterations", c.ransac.max_iterations},
      {"min_inliers", c.min_inliers},
      {"relocalize_min_inliers", c.relocalize_min_inliers},
      {"max_rms_px", c.max_rms_px},
      {"gate_m", c.gate_m},
      {"gate_deg", c.gate_deg},
      {"close_gate_m", c.close_gate_m},
      {"close_gate_deg", c.close_gate_deg},
      {"relocalize_gate_m", c.relocalize_gate_m},
      {"relocalize_gate_deg", c.relocalize_gate_deg},
      {"search_radius_px", c.search_radius_px},
      {"cauchy_scale_px", c.cauchy_scale_px}};
  for (const auto& [name, value] : checks)
    if (auto error = positive(name, value)) return error;
  if (c.match.ratio > 1.0) return "match.ratio must be <= 1, got " + std::to_string(c.match.ratio);
  if (c.min_inliers < 3) return "min_inliers must be >= 3, got " + std::to_string(c.min_inliers);
  if (c.close_min_inliers < 3)  // above min_inliers it has no effect
    return "close_min_inliers must be >= 3, got " + std::to_string(c.close_min_inliers);
  if (c.search_min_ransac_inliers < 3)
    return "search_min_ransac_inliers must be >= 3, got " +
           std::to_string(c.search_min_ransac_inliers);
  if (c.ransac.min_iterations < 1 || c.ransac.min_iterations > c.ransac.max_iterations)
    return "ransac.min_iterations must be in [1, max_iterations], got " +
           std::to_string(c.ransac.min_iterations);
  if (c.ransac.confidence <= 0.0 || c.ransac.confidence >= 1.0)
    return "ransac.confidence must be in (0, 1), got " + std::to_string(c.ransac.confidence);
  return std::nullopt;
}

}  // namespace vtr::localization
