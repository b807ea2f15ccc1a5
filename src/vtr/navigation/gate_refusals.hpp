#pragma once
// Notices a wrong prior. While tracking, a fit that moves the pose more than the tracking
// gate (localization.gate_m / gate_deg) is refused, so one bad match cannot jump the pose.
// But when frame after frame gives a well-supported fit (at least relocalize_min_inliers)
// refused only by that gate, all with the same correction, it is the prior that is wrong (a
// start taken on a false fit, a jump in VO): after `needed` such frames in a row the next
// frame searches and gates as after a dropout, without waiting for repeat.relocalize_after_m
// on VO.
#include "vtr/geometry/se3.hpp"
#include "vtr/localization/localization_config.hpp"
#include "vtr/localization/submap_localizer.hpp"

namespace vtr::navigation {

class GateRefusals {
 public:
  /// needed: refused frames in a row that make the next one relocalize; 0 = never.
  GateRefusals(const localization::LocalizationConfig& config, int needed)
      : config_(config), needed_(needed) {}

  /// This frame's result and the prior it was localized from.
  void observe(const localization::LocalizationResult& result, const geometry::Transform& prior);
  /// The next frame should relocalize.
  bool relocalize() const { return needed_ > 0 && streak_ >= needed_; }
  int streak() const { return streak_; }

 private:
  localization::LocalizationConfig config_;
  int needed_;
  int streak_ = 0;
  geometry::Transform last_correction_ = geometry::Transform::Identity();  ///< prior^-1 fit
};

}  // namespace vtr::navigation
