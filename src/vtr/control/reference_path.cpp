#include "vtr/control/reference_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "vtr/geometry/rotations.hpp"

namespace vtr::control {
namespace {

using geometry::wrapAngle;

struct SegmentFit {
  double t = 0.0;  // unclamped fraction along the segment
  double t_clamped = 0.0;
  double distance = 0.0;  // to the clamped closest point
};

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

SegmentFit fitSegment(const Pose2D& a, const Pose2D& b, const Pose2D& q) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  SegmentFit fit;
  if (len2 > 1e-18) fit.t = ((q.x - a.x) * dx + (q.y - a.y) * dy) / len2;
  fit.t_clamped = std::clamp(fit.t, 0.0, 1.0);
  fit.distance = std::hypot(q.x - (a.x + fit.t_clamped * dx), q.y - (a.y + fit.t_clamped * dy));
  return fit;
}

void validatePoses(const std::vector<Pose2D>& poses) {
  if (poses.size() < 2) {
    throw std::invalid_argument("reference path has " + std::to_string(poses.size()) +
                                " pose(s), need at least 2");
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!poses[i].isFinite()) {
      throw std::invalid_argument("reference path pose " + std::to_string(i) + " is not finite");
    }
  }
}

}  // namespace

ReferencePath::ReferencePath(std::vector<Pose2D> poses) : poses_(std::move(poses)) {
  validatePoses(poses_);
  const std::size_t n = poses_.size();
  arc_length_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    arc_length_[i] = arc_length_[i - 1] +
                     std::hypot(poses_[i].x - poses_[i - 1].x, poses_[i].y - poses_[i - 1].y);
  }
  if (!(length() > 1e-9)) throw std::invalid_argument("reference path has zero length");
  pose_curvature_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1;
    const std::size_t hi = i + 1 == n ? i : i + 1;
    // A chord of an arc of radius R turning by d has length 2 R sin(d/2): exact on arcs.
    const double chord = std::hypot(poses_[hi].x - poses_[lo].x, poses_[hi].y - poses_[lo].y);
    if (chord > 1e-9) {
      const double turn = wrapAngle(poses_[hi].theta - poses_[lo].theta);
      pose_curvature_[i] = 2.0 * std::sin(0.5 * turn) / chord;
    }
  }
}

PathProjection ReferencePath::project(const Pose2D& pose, std::optional<std::size_t> hint,
                                      std::size_t window) const {
  std::size_t first = 0;
  std::size_t last = numSegments() - 1;
  if (hint) {
    const std::size_t h = std::min(*hint, last);
    first = h > window ? h - window : 0;
    last = std::min(last, h + window);
  }
  std::size_t best = first;
  SegmentFit best_fit;
  best_fit.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = first; i <= last; ++i) {
    const SegmentFit fit = fitSegment(poses_[i], poses_[i + 1], pose);
    if (fit.distance < best_fit.distance) {
      best = i;
      best_fit = fit;
    }
  }
  const Pose2D& a = poses_[best];
  const Pose2D& b = poses_[best + 1];
  const bool extend =
      (best == 0 && best_fit.t < 0.0) || (best == numSegments() - 1 && best_fit.t > 1.0);
  const double t = extend ? best_fit.t : best_fit.t_clamped;
  const double seg_len = arc_length_[best + 1] - arc_length_[best];
  const double heading_ref = wrapAngle(a.theta + best_fit.t_clamped * wrapAngle(b.theta - a.theta));
  // Direction of the segment; a zero-length segment uses its heading.
  double ux = std::cos(a.theta);
  double uy = std::sin(a.theta);
  if (seg_len > 1e-9) {
    ux = (b.x - a.x) / seg_len;
    uy = (b.y - a.y) / seg_len;
  }
  PathProjection out;
  out.segment = best;
  out.t = t;
  out.closest_pose = best_fit.t_clamped < 0.5 ? best : best + 1;
  out.s = arc_length_[best] + t * seg_len;
  out.reference = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), heading_ref};
  const double rx = pose.x - out.reference.x;
  const double ry = pose.y - out.reference.y;
  out.lateral_error = cross(ux, uy, rx, ry);
  if (!extend && best_fit.t != best_fit.t_clamped) {
    // Beyond an interior vertex: the signed distance to that vertex.
    const double side = cross(ux, uy, pose.x - a.x, pose.y - a.y);
    out.lateral_error = std::copysign(std::hypot(rx, ry), side);
  }
  out.heading_error = wrapAngle(pose.theta - heading_ref);
  out.curvature = (1.0 - best_fit.t_clamped) * pose_curvature_[best] +
                  best_fit.t_clamped * pose_curvature_[best + 1];
  out.distance_to_path = best_fit.distance;
  return out;
}

std::size_t ReferencePath::segmentAt(double s) const {
  const auto it = std::upper_bound(arc_length_.begin(), arc_length_.end(), s);
  const std::size_t idx = it == arc_length_.begin() ? 0 : std::size_t(it - arc_length_.begin()) - 1;
  return std::min(idx, numSegments() - 1);
}

double ReferencePath::curvatureAt(double s) const {
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segmentAt(s);
  const double seg_len = arc_length_[i + 1] - arc_length_[i];
  const double t = seg_len > 1e-9 ? std::clamp((s - arc_length_[i]) / seg_len, 0.0, 1.0) : 0.0;
  return (1.0 - t) * pose_curvature_[i] + t * pose_curvature_[i + 1];
}

double ReferencePath::maxAbsCurvature(double s0, double s1) const {
  const double lo = std::min(s0, s1);
  const double hi = std::max(s0, s1);
  double result = std::max(std::abs(curvatureAt(lo)), std::abs(curvatureAt(hi)));
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    if (arc_length_[i] >= lo && arc_length_[i] <= hi) {
      result = std::max(result, std::abs(pose_curvature_[i]));
    }
  }
  return result;
}

}  // namespace vtr::control
