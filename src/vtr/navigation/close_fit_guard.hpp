#pragma once
// Keeps fits on few inliers from walking the pose (localization.close_*): each such fit is
// accepted by the localizer when it moves the pose by at most the close gate from this
// frame's VO prior, so a run of them could carry the pose step by step away from where VO
// alone would have it. The guard follows VO from the last fit on the normal rule (enough
// inliers) and refuses a close-tier fit that lands farther than the close gate from there.
#include <string>

#include "vtr/geometry/se3.hpp"
#include "vtr/localization/localization_config.hpp"
#include "vtr/localization/submap_localizer.hpp"

namespace vtr::navigation {

class CloseFitGuard {
 public:
  explicit CloseFitGuard(const localization::LocalizationConfig& config) : config_(config) {}

  /// The pose of a fit on the normal rule (or the start): VO is followed from here.
  void anchor(const geometry::Transform& T_m_c) { T_m_c_vo_ = T_m_c; }
  /// VO's increment of this frame, T_prev_c.
  void propagate(const geometry::Transform& T_prev_c) { T_m_c_vo_ = T_m_c_vo_ * T_prev_c; }
  /// Handoff: into the new submap's frame.
  void moveTo(const geometry::Transform& T_mnew_mold) { T_m_c_vo_ = T_mnew_mold * T_m_c_vo_; }

  /// After localizing this frame against `prior`: refuses a close-tier fit too far from VO
  /// since the anchor (result.localized = false, T_m_c = prior, the reason), and anchors on a
  /// fit on the normal rule. True if it refused.
  bool check(localization::LocalizationResult& result, const geometry::Transform& prior);

  const geometry::Transform& voPose() const { return T_m_c_vo_; }

 private:
  localization::LocalizationConfig config_;
  geometry::Transform T_m_c_vo_ = geometry::Transform::Identity();
};

}  // namespace vtr::navigation
