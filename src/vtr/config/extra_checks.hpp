#pragma once
// Cross-field rules of the stereo matchers, which (unlike the localization, submap builder,
// path tracker and route manager configs) have no validationError of their own. Same
// contract: "KEY PROBLEM" for the first bad value, or nothing.
#include <optional>
#include <string>

#include "vtr/vision/grid_bucketing.hpp"
#include "vtr/vision/patch_stereo_matcher.hpp"
#include "vtr/vision/stereo_matcher.hpp"

namespace vtr::config {

/// PatchStereoMatcher's rule: min_disparity < max_disparity, at most 256 disparities.
std::optional<std::string> disparityRangeError(const vision::PatchStereoConfig& config);

/// The grid's fill adds up to cols x rows x fill_per_cell corners a frame: at most
/// `max_keypoints`.
std::optional<std::string> gridFillError(const vision::GridConfig& config, int max_keypoints);

/// StereoMatcher: min_disparity < max_disparity.
std::optional<std::string> disparityRangeError(const vision::StereoMatchConfig& config);

}  // namespace vtr::config
