#pragma once
// Plain types of the repeat pass (repeat_pipeline.hpp): its configuration and the record
// it logs for every frame.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vtr/control/path_tracker_config.hpp"
#include "vtr/control/pose2d.hpp"
#include "vtr/control/velocity_command.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/localization/localization_config.hpp"
#include "vtr/localization/submap_localizer.hpp"
#include "vtr/map/submap_id.hpp"
#include "vtr/navigation/experience_config.hpp"
#include "vtr/navigation/obstacle_guard.hpp"
#include "vtr/navigation/odometry_watch.hpp"
#include "vtr/navigation/route_types.hpp"
#include "vtr/navigation/start_search_config.hpp"

namespace vtr::navigation {

/// The repeat pass's own tuning; the stereo front end and VO are configured apart
/// (FrontEndConfig), as they are shared with the teach pass.
struct RepeatConfig {
  control::PathTrackerConfig tracker;
  RouteManagerConfig route;
  localization::LocalizationConfig localization;
  double max_start_distance_m = 1.5;  ///< refuse a start farther than this from the path
  /// After a dropout, frames are still localized as while tracking (narrow search, normal
  /// inliers and gates: VO drifts ~1 %, so the prior stays good to a centimetre or two) until
  /// the vehicle has driven this far on VO alone; then the wide relocalizing search and gates.
  double relocalize_after_m = 5.0;
  /// Frames in a row whose fit (at least localization.relocalize_min_inliers inliers) was
  /// refused only by the tracking gate, all with the same correction, after which the next
  /// frame relocalizes at once: the prior is wrong (gate_refusals.hpp); 0 = never.
  int relocalize_after_refusals = 3;
  /// How the start searches while the vehicle stands still (zero command) before it is
  /// refused.
  StartSearchConfig start;
  /// What the pass stores of what it saw, and how many stored experiences it localizes
  /// against (experience_recorder.hpp, experience_selector.hpp).
  ExperienceConfig experiences;
  /// What is in the way ahead: slow down, stop before it, drive on once it has gone
  /// (obstacle_guard.hpp); forward repeats only (in reverse the camera faces away).
  ObstacleConfig obstacles;
  /// The commanded motion as VO's prior and check: tracked, predicted or lost
  /// (odometry_watch.hpp).
  OdometryWatchConfig odometry;
  /// Longest a handoff waits for the next submap's preload (s); then the pass stops, the map
  /// unusable (a store that hangs: a network disk gone, a lock held elsewhere).
  double preload_timeout_s = 20.0;
};

/// What a repeat pass did with experiences, for its summary.
struct ExperienceReport {
  bool recording = false;            ///< this pass stores its experiences
  std::int64_t pass = 0;             ///< its pass id in the store (0: none)
  std::size_t stored = 0;            ///< submap experiences written
  std::size_t dropped = 0;           ///< older experiences dropped by the cap
  std::vector<std::string> skipped;  ///< submaps not stored, with the reason
  std::vector<std::string> errors;   ///< writes that failed (the pass carries on)
  double length_m = 0.0;             ///< driven after the start
  double localized_fraction = 0.0;   ///< of that distance
};

/// Where a repeat starts: the route's start in the driving direction by default, or part way
/// along it (the vehicle must stand near that place on the path).
struct RepeatStart {
  /// Position of the submap in the route (teach order, 0 = first taught) to start on.
  std::optional<std::size_t> submap_index;
  /// Distance along the route in the driving direction (m) to start at.
  std::optional<double> distance_m;
};

/// Milliseconds spent per stage on one frame.
struct RepeatStageTimes {
  double extract_ms = 0.0;
  double odometry_ms = 0.0;
  double localize_ms = 0.0;
  double control_ms = 0.0;  ///< projection, route manager, handoff, tracker
  double total_ms = 0.0;
};

/// What the repeat pipeline knows and did on one frame: the per-frame log record, and the
/// repeat state the runtime's snapshot carries as it is (the caller adds ground truth).
struct RepeatFrame {
  std::size_t index = 0;
  double timestamp = 0.0;
  map::SubmapId submap;              ///< frame of T_m_v and pose_p (after any handoff this frame)
  double submap_origin_stamp = 0.0;  ///< teach timestamp of its first reference pose (frame m)
  std::size_t route_index = 0;       ///< position of that submap in the route (teach order)
  std::size_t route_submaps = 0;     ///< submaps in the route
  bool reverse = false;              ///< driving the route from its end
  bool starting = false;             ///< still localizing the start: command zero, not driving yet
  bool localized = false;
  int candidates = 0;  ///< landmarks predicted in view
  int matches = 0;
  int inliers = 0;
  int experience_inliers = 0;    ///< of the inliers, landmarks of stored repeat experiences
  int experiences_selected = 0;  ///< stored experiences matched besides the teach
  int carried = 0;               ///< of the matches, carried along VO tracks (tracked_matches.hpp)
  double quality = 0.0;
  std::string localization_reason;                     ///< why not localized
  std::vector<localization::MatchedFeature> features;  ///< matched to the map, with inlier flags
  geometry::Transform T_m_v = geometry::Transform::Identity();
  control::Pose2D pose_p;      ///< estimated 2D pose in the submap's p frame
  double lateral_error = 0.0;  ///< m, estimated (route manager, current path)
  double heading_error = 0.0;  ///< rad, estimated
  double distance_step = 0.0;  ///< m driven since the last frame (VO)
  /// The vehicle's motion since the last frame from visual odometry alone (identity when not
  /// measured): a continuous odometry (a ROS odom frame) is the product of these.
  geometry::Transform T_vprev_v = geometry::Transform::Identity();
  double unlocalized_distance = 0.0;     ///< m driven on VO alone since the last localized frame
  VoState vo_state = VoState::kTracked;  ///< how VO's motion was had (odometry_watch.hpp)
  double predicted_distance = 0.0;  ///< m on the command's prediction, since tracked or localized
  std::string vo_reason;            ///< why VO predicted (the fit refused, too few matches)
  double image_noise = 0.0;         ///< grey levels (vision/image_conditioning.hpp)
  double image_gain = 1.0;          ///< brightened by (1: not)
  bool denoised = false;
  double route_distance = 0.0;         ///< m along the route from its start (driving direction)
  double route_to_go = 0.0;            ///< m left to the end of the route
  bool handoff = false;                ///< a handoff happened this frame
  bool handoff_waited = false;         ///< the handoff waited for the next submap's load to finish
  std::size_t handoffs = 0;            ///< handoffs so far in the pass
  std::size_t experiences_stored = 0;  ///< submap experiences this pass has stored so far
  std::int64_t store_pass = 0;         ///< the pass's id in the map store (0: not stored)
  control::VelocityCommand command;    ///< as sent (gated)
  ObstacleStatus obstacle;             ///< the obstacle check's view ahead
  /// The pass asks to turn back (an obstacle that did not clear, obstacles.on_blocked
  /// return_home): the runtime ends it and repeats the route back from here.
  bool turn_back = false;
  RouteState state = RouteState::kFollowing;
  StopReason stop_reason = StopReason::kNone;
  std::string message;
  RepeatStageTimes times;
};

}  // namespace vtr::navigation
