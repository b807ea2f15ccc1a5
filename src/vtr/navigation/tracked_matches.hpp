#pragma once
// Landmark matches carried along visual odometry's feature tracks, frame to frame
// (localization::LocalizationConfig::carry_matches). After a localized frame, each inlier
// feature's track is remembered with its landmark (index and position in the submap frame
// m); a later frame whose feature continues that track offers the pair to the localizer as
// a CarriedMatch beside its descriptor matches. A frame that localizes replaces the set by
// its own inliers (a carried pair it rejected is forgotten); one that does not keeps the
// pairs whose tracks go on. When the localizer's landmark set changes, the indices are
// forgotten and the positions kept (forgetLandmarkIndices); at a handoff the positions move
// into the new submap's frame (moveTo), so the landmarks in view stay matched across it.
#include <unordered_map>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/localization/submap_localizer.hpp"
#include "vtr/odometry/track_id.hpp"

namespace vtr::navigation {

class TrackedMatches {
 public:
  void reset() { pairs_.clear(); }
  std::size_t size() const { return pairs_.size(); }

  /// The remembered pairs whose track continues in this frame (one id per feature).
  std::vector<localization::CarriedMatch> carried(
      const std::vector<odometry::TrackId>& track_ids) const;

  /// After localizing the frame with these track ids.
  void update(const std::vector<odometry::TrackId>& track_ids,
              const localization::LocalizationResult& result);

  /// The localizer's landmark set changed (same frame m): positions only from now on.
  void forgetLandmarkIndices();
  /// Handoff: the positions into the new submap's frame, T_mnew_mold * p_mold.
  void moveTo(const geometry::Transform& T_mnew_mold);

 private:
  struct Landmark {
    int index = -1;  ///< in the current landmark set, or -1
    geometry::Vec3 p_m = geometry::Vec3::Zero();
  };
  std::unordered_map<odometry::TrackId, Landmark> pairs_;
};

}  // namespace vtr::navigation
