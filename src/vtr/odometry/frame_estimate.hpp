#pragma once
// What visual odometry says about one frame.
#include <string>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/odometry/track_id.hpp"

namespace vtr::odometry {

enum class TrackingStatus {
  kFirstFrame,  ///< the first frame: T_o_c is identity
  kTracked,     ///< motion estimated from matches
  kPredicted,   ///< bad frame (blur, too few matches): motion predicted, not measured
};

const char* toString(TrackingStatus status);

struct StageTimes {
  double match_ms = 0.0;
  double ransac_ms = 0.0;
  double refine_ms = 0.0;
  double total_ms = 0.0;
};

struct FrameEstimate {
  std::size_t frame_index = 0;
  double timestamp = 0.0;
  /// Pose of the left camera in the odometry frame o (the first frame's camera).
  geometry::Transform T_o_c = geometry::Transform::Identity();
  /// Motion from the previous frame: T_prev_curr = T_o_prev^-1 * T_o_c.
  geometry::Transform T_prev_c = geometry::Transform::Identity();
  TrackingStatus status = TrackingStatus::kFirstFrame;
  std::string failure_reason;  ///< why the frame was predicted, empty otherwise
  int matches = 0;             ///< candidate matches against the reference frame
  int inliers = 0;             ///< inliers of the final estimate
  /// One id per feature of the input StereoFrame (same index). A feature
  /// matched to an earlier frame inherits that frame's id; others get new ids.
  std::vector<TrackId> track_ids;
  StageTimes times;
};

}  // namespace vtr::odometry
