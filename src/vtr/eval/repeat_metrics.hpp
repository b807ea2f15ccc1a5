#pragma once
// Path-tracking, localization and cost metrics of a repeat pass (design.md section 7),
// defined once here: lateral error = signed distance (+ left) from the repeat vehicle
// position to the teach ground-truth track (a polyline in the world x-y plane), heading
// error = vehicle yaw minus the track heading there; RMS, 95th percentile and max;
// fraction of frames localized and the longest dropout in metres driven; ms per frame.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vtr::eval {

/// A teach track in the plane with arc length, for signed lateral errors.
class GroundTrack {
 public:
  /// Throws std::invalid_argument if fewer than 2 distinct points.
  explicit GroundTrack(std::vector<Eigen::Vector2d> xy);

  struct Projection {
    std::size_t segment = 0;
    double s = 0.0;        ///< arc length of the closest point, m
    double lateral = 0.0;  ///< signed, + left of the direction of travel, m
    double heading = 0.0;  ///< direction of the closest segment, rad
  };
  /// Closest point; with a hint only segments within +-window of it are searched.
  Projection project(const Eigen::Vector2d& p, std::optional<std::size_t> hint = std::nullopt,
                     std::size_t window = 60) const;
  double length() const { return s_.back(); }
  const std::vector<Eigen::Vector2d>& points() const { return xy_; }

 private:
  std::vector<Eigen::Vector2d> xy_;
  std::vector<double> s_;
};

/// One repeat frame as the metrics see it.
struct RepeatSample {
  double distance = 0.0;      ///< m driven since the start (ground truth)
  double x = 0.0, y = 0.0;    ///< true vehicle position, world
  double lateral_true = 0.0;  ///< m, to the teach track
  double heading_true = 0.0;  ///< rad
  bool localized = false;
  double processing_ms = 0.0;  ///< extraction + VO + localization + control (no rendering)
  bool handoff_waited = false;
  /// false: skipped for a sensor fault (the rover moved, nothing was localized or timed)
  bool processed = true;
  /// Visual odometry's state on the frame (navigation/odometry_watch.hpp): predicted by the
  /// command, lost, or else tracked; the estimated attitude of the vehicle in its submap's
  /// frame and the true one in the world, once the start is localized (started).
  bool vo_predicted = false, vo_lost = false;
  bool started = true;
  std::int64_t submap = 0;
  Eigen::Matrix3d R_m_v = Eigen::Matrix3d::Identity(), R_w_v = Eigen::Matrix3d::Identity();
};

struct ErrorStats {
  double rms = 0.0, p95 = 0.0, max = 0.0;
};

struct RepeatSummary {
  std::string name;
  bool completed = false;
  std::string outcome;  ///< "completed" or the stop reason and message
  std::size_t frames = 0;
  double distance_m = 0.0;
  ErrorStats lateral;      ///< m, |lateral_true|
  ErrorStats heading_deg;  ///< deg, |heading_true|
  /// Share of the distance driven while localized (a step counts as localized when the frame
  /// that ends it is); of the frames when the vehicle did not move.
  double localized_percent = 0.0;
  double longest_dropout_m = 0.0;
  double median_ms = 0.0, p95_ms = 0.0;
  std::size_t handoffs = 0;
  std::size_t handoff_waits = 0;
  double wall_s = 0.0;
  // Obstacles (simulator): contacts of the rover's body with any object, stops the obstacle
  // check made, the closest the body came to an object put on the route for this pass (none:
  // there was none), and detours driven around one. rejoin_m: the longest the rover drove
  // past an obstacle's far edge before it was back within kRejoinLateral of the taught path
  // (none: it passed none; infinity: it never came back).
  std::size_t collisions = 0;
  std::size_t obstacle_stops = 0;
  std::optional<double> closest_approach_m;
  std::size_t detours = 0;
  std::optional<double> rejoin_m;
  // Visual odometry: frames it predicted by the command and frames it was lost, and the
  // largest difference of the estimated heading from the true one on a frame it tracked: the
  // turn about the vehicle's up axis left between the two attitudes once each submap's frame
  // is turned onto the world by the mean rotation between them over its localized frames.
  std::size_t vo_predicted = 0, vo_lost = 0;
  double max_tracked_heading_error_deg = 0.0;
};

/// m from the taught path (true) that counts as back on it after an obstacle.
inline constexpr double kRejoinLateral = 0.10;

ErrorStats errorStats(std::vector<double> absolute_values);
/// Fills the error, localization and cost fields of `summary` from the samples.
void summarizeRepeat(const std::vector<RepeatSample>& samples, RepeatSummary& summary);
/// Quantile q in [0, 1] by linear interpolation (0 when empty).
double quantile(std::vector<double> values, double q);

}  // namespace vtr::eval
