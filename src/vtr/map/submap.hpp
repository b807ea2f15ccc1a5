#pragma once
// One submap of the teach pass (design.md 3.8): a short reference path, the
// landmarks seen around it with their descriptors, its local ground plane and
// projection frame, and its links to neighbouring submaps.
//
// Frames: m is the left camera frame of the submap's first reference pose
// (the submap is re-anchored there, so coordinates stay small and float
// positions keep sub-millimetre precision); p is the projection frame
// (projection_frame.hpp), T_m_p = (C_m_p, r_m_v0). T_o_m places m in the teach
// pass's odometry frame o: for figures only, the repeat pass never uses it.
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/map/ground_plane.hpp"
#include "vtr/map/submap_id.hpp"

namespace vtr::map {

struct ReferencePose {
  geometry::Transform T_p_v = geometry::Transform::Identity();  ///< vehicle pose in p
  std::int64_t frame_index = 0;                                 ///< teach frame it was taken at
  double timestamp = 0.0;                                       ///< seconds
};

/// An explicit link between two submaps: T_from_to = T_{m_from, m_to}, the pose
/// of the `to` submap's frame in the `from` submap's frame (from teach odometry).
struct SubmapEdge {
  SubmapId from;
  SubmapId to;
  geometry::Transform T_from_to = geometry::Transform::Identity();
};

struct Submap {
  SubmapId id;
  geometry::Transform T_o_m = geometry::Transform::Identity();  ///< display only
  geometry::Transform T_m_p = geometry::Transform::Identity();  ///< projection frame
  GroundPlane plane;                                            ///< in m
  std::vector<ReferencePose> reference;     ///< L >= 2 poses in p, first at the origin
  double path_length_m = 0.0;               ///< along the reference positions
  Eigen::Matrix3Xf landmarks_m;             ///< 3 x N landmark positions in m
  cv::Mat descriptors;                      ///< N x D, CV_8U (ORB: D = 32)
  std::vector<std::uint16_t> observations;  ///< frames each landmark was seen in (saturates)
  std::vector<SubmapEdge> edges;            ///< links touching this submap
  /// Landmark sets concatenated in landmarks_m: 1 for a stored submap, 1 + K when K
  /// experiences are appended for localization (navigation::combineLandmarks); the
  /// localizer's per-search candidate cap scales with it.
  int landmark_sets = 1;

  std::size_t landmarkCount() const { return static_cast<std::size_t>(landmarks_m.cols()); }
  /// Reference pose k as a vehicle pose in m: T_m_v = T_m_p T_p_v.
  geometry::Transform T_m_v(std::size_t k) const { return T_m_p * reference.at(k).T_p_v; }
};

}  // namespace vtr::map
