#include "vtr/navigation/experience_config.hpp"

#include <cmath>

namespace vtr::navigation {

std::optional<std::string> validationError(const ExperienceConfig& c) {
  if (c.select < 0 || c.select > 16)
    return "select must be in [0, 16], got " + std::to_string(c.select);
  if (c.max_per_submap < 1)
    return "max_per_submap must be >= 1, got " + std::to_string(c.max_per_submap);
  if (!(c.dead_reckon_limit_m >= 0.0) || !std::isfinite(c.dead_reckon_limit_m))
    return "dead_reckon_limit_m must be >= 0";
  if (!(c.max_reacquire_correction_m > 0.0) || !std::isfinite(c.max_reacquire_correction_m))
    return "max_reacquire_correction_m must be > 0";
  if (!(c.min_usable_fraction >= 0.0 && c.min_usable_fraction <= 1.0))
    return "min_usable_fraction must be in [0, 1]";
  if (c.min_landmarks < 3)
    return "min_landmarks must be >= 3, got " + std::to_string(c.min_landmarks);
  if (c.max_landmarks < c.min_landmarks)
    return "max_landmarks must be >= min_landmarks (" + std::to_string(c.min_landmarks) +
           "), got " + std::to_string(c.max_landmarks);
  if (c.min_track_frames < 1)
    return "min_track_frames must be >= 1, got " + std::to_string(c.min_track_frames);
  if (c.reselect_frames < 1)
    return "reselect_frames must be >= 1, got " + std::to_string(c.reselect_frames);
  if (c.vote_distance < 0 || c.vote_distance > 256)
    return "vote_distance must be in [0, 256], got " + std::to_string(c.vote_distance);
  if (c.vote_features < 1)
    return "vote_features must be >= 1, got " + std::to_string(c.vote_features);
  if (!(c.success_weight >= 0.0) || !std::isfinite(c.success_weight))
    return "success_weight must be >= 0";
  return std::nullopt;
}

}  // namespace vtr::navigation
