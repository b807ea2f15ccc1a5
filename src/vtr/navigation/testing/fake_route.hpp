#pragma once
// Fake route for route-manager tests: a 2D route in a ground-truth frame w, cut into
// submaps of `poses_per_submap` reference poses overlapping by 50%, each path expressed in
// its own projection frame p (origin at its first pose, first heading 0), like the teach
// pass would store them. Ids are deliberately not consecutive. Header-only, tests only.
#include <cmath>
#include <cstddef>
#include <vector>

#include "vtr/control/pose2d.hpp"
#include "vtr/control/reference_path.hpp"
#include "vtr/control/testing/unicycle.hpp"
#include "vtr/geometry/rotations.hpp"
#include "vtr/navigation/route_types.hpp"

namespace vtr::navigation::testing {

using control::Pose2D;

struct FakeSubmap {
  RouteSubmapId id;
  std::size_t first_pose = 0;  // index of its first pose in the route
  Pose2D origin_w;             // its projection frame in w
  std::vector<Pose2D> path_p;  // its reference path in its frame p
};

class FakeRoute {
 public:
  FakeRoute(const std::vector<double>& curvatures, std::size_t poses_per_submap = 11)
      : poses_w_(control::testing::pathFromCurvatures(curvatures)), path_w_(poses_w_) {
    const std::size_t step = (poses_per_submap - 1) / 2;
    for (std::size_t first = 0; first + poses_per_submap <= poses_w_.size(); first += step) {
      FakeSubmap sm{
          RouteSubmapId{100 + 3 * std::int64_t(submaps_.size())}, first, poses_w_[first], {}};
      for (std::size_t i = first; i < first + poses_per_submap; ++i) {
        sm.path_p.push_back(toFrame(sm.origin_w, poses_w_[i]));
      }
      submaps_.push_back(sm);
    }
  }

  const std::vector<FakeSubmap>& submaps() const { return submaps_; }
  std::vector<RouteSubmapId> ids() const {
    std::vector<RouteSubmapId> out;
    for (const FakeSubmap& s : submaps_) out.push_back(s.id);
    return out;
  }
  std::size_t indexOf(RouteSubmapId id) const {
    for (std::size_t k = 0; k < submaps_.size(); ++k) {
      if (submaps_[k].id == id) return k;
    }
    return submaps_.size();
  }
  double length() const { return path_w_.length(); }
  /// The whole route in w (ground truth).
  const control::ReferencePath& path_w() const { return path_w_; }
  double arcLength(std::size_t pose) const { return path_w_.arcLength(pose); }
  /// Arc length in the route where submap k's path has its middle.
  double middleOf(std::size_t k) const {
    const std::size_t a = submaps_[k].first_pose;
    const std::size_t b = a + submaps_[k].path_p.size() - 1;
    return 0.5 * (arcLength(a) + arcLength(b));
  }

  /// Route pose at arc length s (interpolated), moved `left` metres to its left.
  Pose2D poseAt(double s, double left = 0.0) const {
    std::size_t i = 0;
    while (i + 2 < poses_w_.size() && arcLength(i + 1) <= s) ++i;
    const double len = arcLength(i + 1) - arcLength(i);
    const double t = (s - arcLength(i)) / len;
    const Pose2D& a = poses_w_[i];
    const Pose2D& b = poses_w_[i + 1];
    const double th = a.theta + t * geometry::wrapAngle(b.theta - a.theta);
    return {a.x + t * (b.x - a.x) - left * std::sin(th),
            a.y + t * (b.y - a.y) + left * std::cos(th), th};
  }

  /// A pose in w expressed in submap k's frame p.
  Pose2D toSubmap(std::size_t k, const Pose2D& pose_w) const {
    return toFrame(submaps_[k].origin_w, pose_w);
  }

 private:
  static Pose2D toFrame(const Pose2D& o, const Pose2D& q) {
    const double c = std::cos(o.theta);
    const double s = std::sin(o.theta);
    const double dx = q.x - o.x;
    const double dy = q.y - o.y;
    return {c * dx + s * dy, -s * dx + c * dy, geometry::wrapAngle(q.theta - o.theta)};
  }

  std::vector<Pose2D> poses_w_;
  control::ReferencePath path_w_;
  std::vector<FakeSubmap> submaps_;
};

/// 20 m at 0.5 m per segment: straight, a left bend, a right bend, straight (40 segments,
/// 7 submaps).
inline std::vector<double> bendyCurvatures() {
  std::vector<double> k(10, 0.0);
  k.insert(k.end(), 10, 0.15);
  k.insert(k.end(), 10, -0.15);
  k.insert(k.end(), 10, 0.0);
  return k;
}

}  // namespace vtr::navigation::testing
