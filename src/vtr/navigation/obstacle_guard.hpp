#pragma once
// The obstacle check of a forward repeat, from the stereo points the front end already
// triangulates (no dense depth, no second camera): each frame's points are placed in the
// corridor of the taught path ahead (corridor.hpp), those above the taught ground and inside
// the vehicle's width plus a margin (widened to where the vehicle is when it is off the
// path) are binned in cells along and across the route, and a cell hit on confirm_frames
// frames blocks the way. A blocking cell is forgotten only after clear_frames frames in which
// it was in view and empty; out of view (too close under the camera) it stays. The vehicle
// slows so that it can stop stop_distance before the nearest blocking cell (front to cell),
// stands there, and drives on once it clears. The command of a frame is min(v, limit).
// With detours on, the cells are kept in a band as wide as the detour corridor, and what
// blocks is what the vehicle's body would meet on the path it is on: the taught one, or the
// detour the planner laid around an obstacle that leaves room (detour_planner.hpp).
//
//   corridor ahead (top view)      |<- look_ahead ->|
//   vehicle [==]>  . . . . . . [#][#]. . . . . . . .    # blocking cells
//                  ^ front     ^ distance_m
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/navigation/corridor.hpp"
#include "vtr/navigation/detour_planner.hpp"
#include "vtr/navigation/obstacle_config.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::navigation {

enum class ObstacleState {
  kOff,        ///< not checked (disabled, reverse: the camera faces away, not started)
  kClear,      ///< nothing in the corridor ahead
  kSlowing,    ///< something ahead: the speed is limited to stop before it
  kStopped,    ///< standing before it, waiting for it to clear
  kDetouring,  ///< driving a detour around it, nothing in the way of the detour
};
std::string_view toString(ObstacleState state);

/// What the check saw and did on a frame, for the record, the snapshot and the log.
struct ObstacleStatus {
  ObstacleState state = ObstacleState::kOff;
  std::optional<double> distance_m;  ///< front to the nearest blocking cell, along the route
  int points = 0;                    ///< stereo points in the corridor this frame
  double speed_limit = std::numeric_limits<double>::infinity();  ///< m/s
  double stopped_s = 0.0;                                        ///< standing for it so far
  std::size_t stops = 0;       ///< obstacle stops in the pass so far
  bool timed_out = false;      ///< stopped for wait_timeout_s
  double detour_offset = 0.0;  ///< m, + left: the detour's offset at the vehicle (0 on the path)
  double detour_peak = 0.0;    ///< m, + left: the current detour's widest offset (0 for none)
  std::size_t detours = 0;     ///< detours begun in the pass so far
  bool no_room = false;        ///< in the way, and no detour fits
  double check_ms = 0.0;       ///< this frame's check, planning included
  double plan_ms = 0.0;        ///< this frame's detour planning (0 when none was needed)
};

/// A point of the frame inside the corridor ahead and above its ground; with `use` (one
/// flag per feature), only the features it flags.
std::vector<CorridorPlace> obstaclePoints(const vision::StereoFrame& frame,
                                          const geometry::Transform& T_m_c,
                                          const Corridor& corridor, double vehicle_route_s,
                                          double lateral_error, const ObstacleConfig& config,
                                          const std::vector<bool>* use = nullptr);

class ObstacleGuard {
 public:
  ObstacleGuard(ObstacleConfig config, camera::StereoRig rig);

  /// One frame: the points of obstaclePoints(), the corridor they were placed in, the camera
  /// pose, where the vehicle is along the route and off the taught path (+ left), the
  /// frame's stamp (s).
  const ObstacleStatus& update(const std::vector<CorridorPlace>& points, const Corridor& corridor,
                               const geometry::Transform& T_m_c, double vehicle_route_s,
                               double lateral_error, double stamp);
  /// obstaclePoints() and update() of a frame, timed (status().check_ms). T_prev_c: VO's
  /// motion since the frame before (config.persistent_only: each point must have been seen
  /// there; an identity with no frame before lets none through on the first frame).
  const ObstacleStatus& check(const vision::StereoFrame& frame, const geometry::Transform& T_prev_c,
                              const Corridor& corridor, const geometry::Transform& T_m_c,
                              double vehicle_route_s, double lateral_error, double stamp);
  /// The path to follow: the detour being driven, or none (the taught path).
  const DetourProfile& detour() const { return planner_.profile(); }
  /// A frame on which nothing is checked (state kOff; the cells are kept).
  void skip() {
    status_.state = ObstacleState::kOff;
    last_points_.clear();
  }
  const ObstacleStatus& status() const { return status_; }
  const ObstacleConfig& config() const { return config_; }
  /// The forward speed to send: v limited by the status (zero while stopped).
  double limit(double v) const;

 private:
  struct Cell {
    CorridorPlace centre;  ///< where its points were (mean of the last hit)
    ObstacleCell extent;   ///< and the extent of all its points (and sparse ones beside it)
    int hits = 0;          ///< frames it was hit in
    int empty = 0;         ///< frames in a row in view and not hit, since the last hit
  };
  using Key = std::pair<long, long>;
  Key keyOf(const CorridorPlace& p) const;
  void observe(const std::vector<CorridorPlace>& points);
  void forget(const Corridor& corridor, const geometry::Transform& T_m_c, double vehicle_route_s);
  bool inView(const geometry::Vec3& p_m, const geometry::Transform& T_c_m) const;
  /// Confirmed cells; those ahead of the front that the body meets on the current path.
  void confirmed(double vehicle_route_s, double lateral_error, std::vector<ObstacleCell>& all,
                 std::vector<ObstacleCell>& blocking) const;
  std::optional<double> nearestBlocking(double vehicle_route_s,
                                        const std::vector<ObstacleCell>& blocking) const;
  void setState(double stamp);
  /// Which features the frame before saw at the same place (carried by T_prev_c); keeps
  /// this frame's points for the next.
  std::vector<bool> persistent(const vision::StereoFrame& frame,
                               const geometry::Transform& T_prev_c);
  struct Sighting {
    geometry::Vec3 p_c = geometry::Vec3::Zero();
    double sigma = 0.0;  ///< m, sqrt(trace(cov_c))
  };

  ObstacleConfig config_;
  camera::StereoRig rig_;
  std::map<Key, Cell> cells_;
  ObstacleStatus status_;
  std::optional<double> stopped_since_;
  DetourPlanner planner_;
  std::vector<Sighting> last_points_;  ///< the last checked frame's points, near enough
};

}  // namespace vtr::navigation
