#include "vtr/navigation/tracked_matches.hpp"

#include <algorithm>

namespace vtr::navigation {

std::vector<localization::CarriedMatch> TrackedMatches::carried(
    const std::vector<odometry::TrackId>& track_ids) const {
  std::vector<localization::CarriedMatch> out;
  if (pairs_.empty()) return out;
  for (std::size_t i = 0; i < track_ids.size(); ++i) {
    const auto it = pairs_.find(track_ids[i]);
    if (it != pairs_.end()) out.push_back({static_cast<int>(i), it->second.index, it->second.p_m});
  }
  return out;
}

void TrackedMatches::update(const std::vector<odometry::TrackId>& track_ids,
                            const localization::LocalizationResult& result) {
  std::unordered_map<odometry::TrackId, Landmark> next;
  if (result.localized) {
    const std::size_t n = std::min({result.inlier_features.size(), result.inlier_landmarks.size(),
                                    result.inlier_points_m.size()});
    for (std::size_t k = 0; k < n; ++k) {
      const int feature = result.inlier_features[k];
      if (feature < 0 || static_cast<std::size_t>(feature) >= track_ids.size()) continue;
      next[track_ids[static_cast<std::size_t>(feature)]] = {result.inlier_landmarks[k],
                                                            result.inlier_points_m[k]};
    }
  } else {
    for (const odometry::TrackId& id : track_ids) {
      const auto it = pairs_.find(id);
      if (it != pairs_.end()) next.emplace(id, it->second);
    }
  }
  pairs_ = std::move(next);
}

void TrackedMatches::forgetLandmarkIndices() {
  for (auto& [id, landmark] : pairs_) landmark.index = -1;
}

void TrackedMatches::moveTo(const geometry::Transform& T_mnew_mold) {
  for (auto& [id, landmark] : pairs_) landmark = {-1, T_mnew_mold * landmark.p_m};
}

}  // namespace vtr::navigation
