#pragma once
// Route manager of the repeat pass (design.md section 4, paper section III-B): a state
// machine over the chain of submaps of a route that tracks the closest reference pose,
// says when to hand over to the next submap, ends the route and makes safety stops.
//
// It sees only the 2D reference path of the current submap (poses in that submap's
// projection frame p) and ids, so it is tested with fakes and knows nothing of storage.
//
// Forward repeat, submaps overlapping by 50% (one path per submap, in its own frame):
//
//   submap k    |=========M=========|            M: middle (half the arc length)
//   submap k+1            |=========M=========|
//   vehicle  ------------>^ handoff at M of k: the vehicle is near the start of k+1
//
// Reverse repeat: submaps are visited last to first, each path from its end to its start,
// with the handoff at the middle too; the route ends at the first pose of the first submap.
// A stop (or the end of the route) is final: status stays, gate() returns zero velocity.
//
// How the repeat pipeline feeds it, per frame:
//   1. localize (or VO alone) and project to the current submap's plane: pose_p;
//   2. status = update({pose_p, localized, vo_distance_step});
//   3. if status.state == kHandoffDue and *status.next is loaded: carry the vehicle pose
//      into the next submap's frame through what the two share (never a global frame),
//      completeHandoff(next, next_path_p), tracker.setPath(currentPath(), direction,
//      currentPathEnd()), and continue with the pose in the new frame;
//   4. send gate(tracker.stepProjected(projection(), dt).command): the pose is projected onto the
//      path once per frame, here, and the tracker reuses that projection.
#include <optional>
#include <vector>

#include "vtr/control/path_tracker.hpp"
#include "vtr/control/reference_path.hpp"
#include "vtr/control/velocity_command.hpp"
#include "vtr/navigation/route_types.hpp"

namespace vtr::navigation {

class RouteManager {
 public:
  /// route: submap ids in teach order. Throws std::invalid_argument if it is empty or the
  /// config is invalid.
  RouteManager(std::vector<RouteSubmapId> route, control::Direction direction,
               RouteManagerConfig config = {});

  /// The submap to load first (first of the route forward, last in reverse).
  RouteSubmapId firstSubmap() const;

  /// Starts on submap `id` (firstSubmap() for a whole route, a later one in the driving
  /// direction to start part way) with its reference path (poses in its frame p). Throws
  /// std::invalid_argument naming the submap if the path is unusable, std::logic_error if
  /// id is not in the route or the route has already started.
  void start(RouteSubmapId id, const std::vector<control::Pose2D>& path_p);

  /// One frame. Throws std::logic_error before start().
  const RouteStatus& update(const RouteObservation& observation);

  /// Swaps in the next submap after update() reported kHandoffDue; later observations are
  /// in its frame. Throws std::logic_error if no handoff is due or id is not the next one,
  /// std::invalid_argument naming the submap if the path is unusable. Ignored once stopped.
  void completeHandoff(RouteSubmapId id, const std::vector<control::Pose2D>& path_p);

  /// Safety stop on request (kRequested by default; kMapUnusable for a submap that failed
  /// to load).
  void stop(std::string why, StopReason reason = StopReason::kRequested);

  /// The command to send: the given one while driving, zero before start() and once
  /// stopped or complete.
  control::VelocityCommand gate(const control::VelocityCommand& command) const;

  const RouteStatus& status() const { return status_; }
  /// The last update's projection of the pose onto the current path.
  const control::PathProjection& projection() const { return projection_; }
  bool started() const { return path_.has_value(); }
  bool finished() const;
  bool onLastSubmap() const;
  /// kStop on the route's last submap (the tracker stops at its end), else kContinue.
  control::PathEnd currentPathEnd() const;
  /// Throws std::logic_error before start().
  const control::ReferencePath& currentPath() const;

 private:
  void setPath(std::size_t index, const std::vector<control::Pose2D>& path_p);
  std::optional<std::size_t> nextIndex() const;
  void project(const control::Pose2D& pose_p);
  bool checkLimits();
  void makeStop(StopReason reason, std::string message);

  std::vector<RouteSubmapId> route_;
  control::Direction direction_;
  RouteManagerConfig config_;
  std::size_t index_ = 0;
  std::optional<control::ReferencePath> path_;
  std::optional<std::size_t> hint_;
  RouteStatus status_;
  control::PathProjection projection_;
  double path_offset_heading_ = 0.0;  // of the last observation
  // From a start farther off the path than max_lateral_error: the limit follows the distance
  // down (plus kApproachMargin) until the vehicle is within max_lateral_error once.
  bool approaching_ = false;
  double approach_limit_ = 0.0;
};

}  // namespace vtr::navigation
