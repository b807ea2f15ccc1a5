#pragma once
// Going around an obstacle (the paper's future work: "detecting changes ... planning around
// them, and finding the previously taught route"). The obstacle check keeps evidence cells
// of stereo points above the taught ground in a band either side of the path as wide as the
// detour corridor (obstacle_guard.hpp). When a cell blocks the path the vehicle is on (the
// taught one, or the detour it is driving), the planner looks for a lateral offset o* within
// max_offset either side such that the vehicle's body, on the profile
//
//   from where it is -> o* from front_margin before the obstacle to past its back -> 0
//
// (detour_profile.hpp), stays `clearance` clear of every cell it holds, on the whole sweep of
// its length (front and rear). The smallest |o*| wins; once the vehicle is on a detour it
// keeps its side. The back of the obstacle is not seen (the camera sees its face): it is
// taken to reach assumed_depth beyond the farthest point seen, and the profile is extended
// when more of it comes into view. The choice waits until the ramp in must begin (a face
// seen in part far ahead would send the vehicle to the wrong side). No offset that fits: no
// detour (one not yet begun is dropped), the check stops the vehicle before the obstacle as
// without one.
//
//   top view       taught path ----------------------------------------
//                          \__________________/        ___  cells of the obstacle
//                     ramp_in       [###]       ramp_out
#include <chrono>
#include <cstddef>
#include <optional>
#include <vector>

#include "vtr/navigation/detour_profile.hpp"
#include "vtr/navigation/obstacle_config.hpp"

namespace vtr::navigation {

/// The extent of the points seen in one evidence cell, along and across the route.
struct ObstacleCell {
  double s_min = 0.0, s_max = 0.0;      ///< m along the route
  double lat_min = 0.0, lat_max = 0.0;  ///< m, + left of the taught path
};

/// Lateral band of the vehicle's body: half width, widened to the left and the right.
struct BodyBand {
  double half_width = 0.0;
  double widen_left = 0.0;   ///< >= 0
  double widen_right = 0.0;  ///< >= 0
};

/// Whether the body, driving `profile` (front and rear from the origin), meets the cell at
/// some origin s in [from_s, cell.s_max + rear].
bool bodyMeets(const ObstacleCell& cell, const DetourProfile& profile, double front, double rear,
               const BodyBand& band, double from_s);

class DetourPlanner {
 public:
  explicit DetourPlanner(ObstacleConfig config);

  /// One frame: the cells the check holds, where the vehicle is along the route, and the
  /// cells that block its current profile (ahead of its front). Replans when any does.
  const DetourProfile& update(const std::vector<ObstacleCell>& cells,
                              const std::vector<ObstacleCell>& blocking, double vehicle_s);
  const DetourProfile& profile() const { return profile_; }
  bool active() const { return !profile_.empty(); }
  std::size_t detours() const { return detours_; }
  /// The last replan found no offset that fits (the check stops before the obstacle).
  bool noRoom() const { return no_room_; }
  /// Time of the last update, ms (planning only: 0 when nothing was replanned).
  double lastMs() const { return last_ms_; }
  void reset();

 private:
  /// Whether a detour around the blocking cells must be decided now: its ramp in would begin
  /// within a few frames. Until then the vehicle drives on (slowing if it must) and sees more
  /// of the obstacle: a face seen in part at 6 m would send it to the wrong side.
  bool due(const std::vector<ObstacleCell>& blocking, double vehicle_s) const;
  std::optional<DetourProfile> plan(const std::vector<ObstacleCell>& cells,
                                    const std::vector<ObstacleCell>& blocking,
                                    double vehicle_s) const;
  std::optional<DetourProfile> candidate(double offset, double full_begin, double full_end,
                                         double vehicle_s) const;
  bool fits(const DetourProfile& p, const std::vector<ObstacleCell>& cells, double vehicle_s) const;

  ObstacleConfig config_;
  DetourProfile profile_;
  std::size_t detours_ = 0;
  bool no_room_ = false;
  double last_ms_ = 0.0;
};

}  // namespace vtr::navigation
