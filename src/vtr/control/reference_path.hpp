#pragma once
// A 2D reference path (one submap's taught poses in its projection frame p) with the
// geometry a path tracker needs: arc length, curvature, and projection of the vehicle
// pose onto the closest segment (design.md section 4, paper section III-B).
//
// Projection onto segment i (from pose i to pose i+1), t in [0, 1] along it:
//
//              vehicle (x, y, theta)
//                 *
//                 |  e_y > 0: vehicle left of the path (taught direction)
//   pose i  o-----+----------------o  pose i+1
//                 ^ closest point, s = arcLength(i) + t * |segment|
//
// e_theta = wrap(theta - theta_ref), theta_ref interpolated between the two poses'
// headings. The first and last segments are extended beyond the path ends (t < 0 on the
// first, t > 1 on the last) so that a vehicle just before the start or past the end still
// gets a perpendicular lateral error and an s outside [0, length()].
//
// Curvature at pose i: the arc through poses i-1 and i+1 with their headings, i.e.
// 2 sin(d/2) / |p_{i+1} - p_{i-1}| with d = wrap(theta_{i+1} - theta_{i-1}) (one neighbour
// at the path ends). The curvature at a point is interpolated between the segment's end
// poses, so it is continuous along the path and exactly 1/R on a sampled arc of radius R.
#include <cstddef>
#include <optional>
#include <vector>

#include "vtr/control/pose2d.hpp"

namespace vtr::control {

/// Where a vehicle pose lies relative to a reference path.
struct PathProjection {
  std::size_t segment = 0;        // index i of the closest segment (poses i, i+1)
  std::size_t closest_pose = 0;   // i or i+1, whichever is nearer along the segment
  double t = 0.0;                 // fraction along the segment (outside [0,1] only at the ends)
  double s = 0.0;                 // arc length of the closest point from the first pose, m
  double lateral_error = 0.0;     // signed, + to the left of the path, m
  double heading_error = 0.0;     // wrap(theta - theta_ref), rad
  double curvature = 0.0;         // reference curvature at the closest point, 1/m (+ = left)
  double distance_to_path = 0.0;  // Euclidean distance to the path polyline (ends not extended)
  Pose2D reference;               // the closest point with its interpolated heading
};

class ReferencePath {
 public:
  /// Throws std::invalid_argument if there are fewer than 2 poses, a pose is not finite,
  /// or the path has zero length. Consecutive duplicate positions are allowed.
  explicit ReferencePath(std::vector<Pose2D> poses);

  std::size_t size() const { return poses_.size(); }
  std::size_t numSegments() const { return poses_.size() - 1; }
  const std::vector<Pose2D>& poses() const { return poses_; }
  const Pose2D& pose(std::size_t i) const { return poses_.at(i); }
  double length() const { return arc_length_.back(); }
  /// Arc length from the first pose to pose i.
  double arcLength(std::size_t i) const { return arc_length_.at(i); }
  /// Curvature at pose i (average of its adjacent segments), 1/m.
  double curvatureAtPose(std::size_t i) const { return pose_curvature_.at(i); }

  /// Projects a pose onto the closest segment. With a hint (the previous segment) only the
  /// segments within +-window of it are searched, so the projection cannot jump to a far
  /// part of a path that comes back close to itself; without a hint all are searched.
  PathProjection project(const Pose2D& pose, std::optional<std::size_t> hint = std::nullopt,
                         std::size_t window = 10) const;

  /// Largest |curvature| at the poses with arc length in [min(s0,s1), max(s0,s1)] and at
  /// the two ends of that interval.
  double maxAbsCurvature(double s0, double s1) const;

  /// Curvature interpolated at arc length s (clamped to the path).
  double curvatureAt(double s) const;

 private:
  std::size_t segmentAt(double s) const;

  std::vector<Pose2D> poses_;
  std::vector<double> arc_length_;
  std::vector<double> pose_curvature_;
};

}  // namespace vtr::control
