#pragma once
// Unicycle path tracker on a 2D reference path (design.md section 4; the paper's section
// III-B "unicycle-model version of the planar path-tracking algorithm" of its ref. [3]).
//
// Errors (see reference_path.hpp): lateral error e_y (+ left of the path), heading error
// e_theta = theta - theta_ref, reference curvature kappa, all at the closest point s.
// Frenet kinematics of the unicycle (x' = v cos theta, y' = v sin theta, theta' = omega):
//
//   s'       = v cos(e_theta) / (1 - kappa e_y)
//   e_y'     = v sin(e_theta)
//   e_theta' = omega - kappa s'
//
// Steering law (kinematic feedforward plus feedback), with sinc(a) = sin(a)/a:
//
//   omega = v kappa cos(e_theta)/(1 - kappa e_y) - k_theta |v| e_theta - k_y v e_y sinc(e_theta)
//
// Stability: with it, e_theta' = -k_theta |v| e_theta - k_y v e_y sinc(e_theta). Take
// V = k_y e_y^2 / 2 + e_theta^2 / 2. Then
//   V' = k_y e_y v sin(e_theta) - k_theta |v| e_theta^2 - k_y v e_y sin(e_theta)
//      = -k_theta |v| e_theta^2 <= 0,
// for either sign of v. V never grows, so |e_y| <= sqrt(2 V(0) / k_y) and
// |e_theta| <= sqrt(2 V(0)); while |v| >= v_min > 0, the integral of k_theta |v| e_theta^2
// is bounded and its integrand uniformly continuous, so (Barbalat) e_theta -> 0, hence
// e_theta' -> 0, hence k_y v e_y -> 0, so e_y -> 0 (LaSalle for constant v and kappa).
// Valid while 1 - kappa e_y > 0 (the vehicle stays inside the radius of curvature) and
// |e_theta| < pi/2 (it makes progress along the path). Example: from e_y = 0.3 m and
// e_theta = 10 deg with the default gains, |e_y| stays below 0.32 m and |e_theta| below 28 deg.
// The lateral term carries v, not |v|: in reverse (v < 0, vehicle still facing the taught
// direction) its sign flips, which is what keeps the reverse loop stable. In arc length
// driven the linearised dynamics are e_y'' + k_theta e_y' + k_y e_y = 0 in both directions,
// independent of speed: k_theta = 2 sqrt(k_y) is critically damped.
//
// Every term of omega is proportional to v, so omega = c v with a commanded curvature c.
// Speed is scheduled as the minimum of: the nominal speed; sqrt(a_lat / |kappa|) over a
// lookahead; a factor shrinking with |e_y| and |e_theta|; sqrt(2 a_stop d) with d the
// distance left before the goal (smooth stop); and max_omega / |c| (so the path driven is
// unchanged when omega would saturate). |v| is then rate limited (smooth start ramp).
// Scaling v does not change the arc-length dynamics above, so the argument holds.
#include <optional>

#include "vtr/control/path_tracker_config.hpp"
#include "vtr/control/reference_path.hpp"
#include "vtr/control/velocity_command.hpp"

namespace vtr::control {

/// Whether the vehicle stops at the end of this path (last submap of a route) or drives
/// on (an intermediate submap; the route manager hands over before the end).
enum class PathEnd { kStop, kContinue };

struct TrackerOutput {
  VelocityCommand command;
  double lateral_error = 0.0;    // m, + left of the path
  double heading_error = 0.0;    // rad
  double curvature = 0.0;        // 1/m, reference curvature at the closest point
  std::size_t segment = 0;       // closest segment
  std::size_t closest_pose = 0;  // closest reference pose
  double distance_to_end = 0.0;  // m along the path to the end in the driving direction
  bool done = false;             // reached the end (PathEnd::kStop only); command is zero
};

class PathTracker {
 public:
  /// Throws std::invalid_argument naming the bad field.
  explicit PathTracker(PathTrackerConfig config = {});

  /// Sets the path to follow. The commanded speed is kept (a submap handoff must not jerk
  /// the vehicle); the closest-segment search restarts over the whole new path.
  void setPath(ReferencePath path, Direction direction, PathEnd end = PathEnd::kStop);

  /// Forgets the commanded speed (next command ramps up from zero) and the search hint.
  void reset();

  /// One control step: pose of the vehicle in the path's frame p, dt since the last step
  /// (s, > 0). Throws std::logic_error if no path is set.
  TrackerOutput step(const Pose2D& pose_p, double dt);
  /// The same step from a projection onto the current path that the caller already made
  /// (the route manager projects once per frame). Throws std::logic_error if no path is set.
  TrackerOutput stepProjected(const PathProjection& projection, double dt);

  const PathTrackerConfig& config() const { return config_; }
  bool hasPath() const { return path_.has_value(); }

 private:
  double commandedCurvature(const PathProjection& proj) const;
  double targetSpeed(const PathProjection& proj, double distance_to_end, double curvature) const;
  double rateLimit(double target, double dt) const;

  PathTrackerConfig config_;
  std::optional<ReferencePath> path_;
  Direction direction_ = Direction::kForward;
  PathEnd end_ = PathEnd::kStop;
  std::optional<std::size_t> hint_;
  double speed_ = 0.0;  // |v| of the last command
  bool done_ = false;
};

}  // namespace vtr::control
