#pragma once
// What the runtime tells its observers after every frame and every change of mode: one
// immutable, typed snapshot (shared as std::shared_ptr<const Snapshot>, never copied per
// observer). The left image and the features matched to the map come with it only when an
// observer asks for them (Observer::wantsImages), shared with the pushed frame.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vtr/control/velocity_command.hpp"
#include "vtr/geometry/pose2d.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/localization/submap_localizer.hpp"
#include "vtr/navigation/route_types.hpp"
#include "vtr/runtime/sensor_health.hpp"
#include "vtr/runtime/stereo_input.hpp"

namespace vtr::runtime {

enum class Mode { kIdle, kTeaching, kRepeating, kPaused, kStopped };
std::string_view toString(Mode mode);

/// The frame's left image and its features matched to the map, for viewers.
struct FrameView {
  cv::Mat left;
  std::vector<localization::MatchedFeature> features;
};

/// The repeat pass on this frame (design.md section 4).
struct RepeatState {
  std::int64_t submap = 0;           ///< id of the submap in memory: the frame of T_m_v and pose_p
  double submap_origin_stamp = 0.0;  ///< teach timestamp of its first reference pose (frame m)
  std::size_t route_index = 0;       ///< its position in the route (teach order)
  std::size_t route_submaps = 0;     ///< submaps in the route
  bool reverse = false;
  bool starting = false;  ///< still localizing the start (standing still)
  geometry::Transform T_m_v = geometry::Transform::Identity();
  geometry::Pose2D pose_p;     ///< 2D projection onto the submap's ground plane
  double lateral_error = 0.0;  ///< m, + left of the path (estimated)
  double heading_error = 0.0;  ///< rad (estimated)
  bool localized = false;
  int candidates = 0, matches = 0, inliers = 0;
  int experience_inliers = 0;          ///< of the inliers, from stored repeat experiences
  int experiences_selected = 0;        ///< stored experiences matched besides the teach
  int carried = 0;                     ///< of the matches, carried along VO tracks
  std::size_t experiences_stored = 0;  ///< by this pass so far
  double quality = 0.0;  ///< inliers / matches of the final estimate (0 if rejected before it)
  std::string localization_reason;    ///< why not localized
  double unlocalized_distance = 0.0;  ///< m on visual odometry alone
  double route_distance = 0.0;        ///< m along the route (driving direction)
  double route_to_go = 0.0;           ///< m left
  bool handoff = false;               ///< a handoff happened on this frame
  bool handoff_waited = false;
  std::size_t handoffs = 0;
  navigation::RouteState route_state = navigation::RouteState::kFollowing;
};

/// The teach pass on this frame.
struct TeachState {
  std::size_t submaps_written = 0;
  double length_m = 0.0;  ///< vehicle path length from odometry
  bool tracked = true;    ///< visual odometry measured this frame (not predicted)
  int vo_inliers = 0;
};

/// Milliseconds per stage on this frame.
struct StageTimes {
  double extract_ms = 0.0, odometry_ms = 0.0, localize_ms = 0.0, control_ms = 0.0;
  double teach_ms = 0.0;     ///< submap builder and store
  double pipeline_ms = 0.0;  ///< all of the above
  double handover_ms = 0.0;  ///< from push() to the processing thread taking the frame
  double runtime_ms =
      0.0;                 ///< the runtime's own work on the last frame (snapshot, observers, sink)
  double source_ms = 0.0;  ///< what the frame source says producing the frame took (render, read)
};

struct Counters {
  std::uint64_t received = 0;         ///< frames pushed
  std::uint64_t processed = 0;        ///< frames processed
  std::uint64_t dropped = 0;          ///< replaced by a newer frame before processing
  std::uint64_t rejected_stamps = 0;  ///< stamp not after the last one (or not finite)
};

struct Snapshot {
  std::uint64_t sequence = 0;  ///< increases with every snapshot
  double stamp = 0.0;          ///< of the frame (the last one, for a mode change)
  bool frame = true;           ///< false: published for a change of mode or a command
  Mode mode = Mode::kIdle;
  Mode paused_from = Mode::kIdle;  ///< kTeaching or kRepeating while kPaused
  std::string route;               ///< route of the pass (empty when idle)
  std::optional<RepeatState> repeat;
  std::optional<TeachState> teach;
  control::VelocityCommand command;  ///< as sent to the sink on this frame (zero if none)
  StageTimes times;
  Counters counters;
  SensorFaultCounts faults;  ///< of the current (or last) pass
  std::string frame_fault;   ///< this frame was skipped, for this fault ("images black")
  std::string last_refusal;  ///< the last refused command and why
  std::string stop_reason;   ///< why the runtime is stopped (kStopped)
  std::string last_event;    ///< e.g. "repeat of route r complete", "teach of route r saved"
  std::optional<GroundTruth> truth;       ///< from the frame source, for evaluation only
  std::shared_ptr<const FrameView> view;  ///< only when an observer wants images
};

using SnapshotPtr = std::shared_ptr<const Snapshot>;

}  // namespace vtr::runtime
