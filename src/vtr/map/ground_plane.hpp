#pragma once
// Weighted ground-plane fit of a submap (paper eq. 5, design.md 3.5).
//
// Each landmark q_i (in the submap frame m) is weighted by its distance d_i to
// the nearest reference vehicle position:
//
//     w_i = 1 / (d_i + sigma)   if d_i <= tau,   else 0
//
// With W = sum w_i and A = sum w_i q_i q_i^T - (1/W)(sum w_i q_i)(sum w_i q_i)^T,
// the normal n is the eigenvector of A with the smallest eigenvalue and
// b = -n^T (sum w_i q_i) / W, so the plane is { q : n^T q + b = 0 }; n points
// to the vehicle's up side.
//
//            n ^        vehicle poses (reference path)
//              |   o----o----o----o
//      . .  .  |  .   .  .   .  .  .   <- landmarks within tau weigh 1/(d+sigma)
//    ==========+========================  fitted plane
//
// Degenerate input falls back to the plane of the vehicle poses (normal = the
// normalised mean vehicle z axis, through the mean vehicle position) and says
// why: too few weighted landmarks, all of them on a line, or a "wall" (fitted
// normal tilted more than max_normal_tilt_deg from the vehicle up axis).
// The result is never NaN.
#include <cstdint>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/map/submap_builder_config.hpp"

namespace vtr::map {

enum class PlaneMethod : std::uint8_t {
  kWeightedLandmarks = 0,   ///< eq. (5) on the landmarks
  kVehiclePosesTooFew = 1,  ///< fallback: fewer than min_weighted_landmarks with w > 0
  kVehiclePosesLine = 2,    ///< fallback: weighted landmarks (nearly) collinear
  kVehiclePosesWall = 3,    ///< fallback: fitted normal far from the vehicle up axis
};

const char* toString(PlaneMethod method);

struct GroundPlane {
  geometry::Vec3 n = geometry::Vec3::UnitZ();  ///< unit normal in m, towards vehicle up
  double b = 0.0;                              ///< offset: n^T q + b = 0 on the plane
  PlaneMethod method = PlaneMethod::kWeightedLandmarks;
  int weighted_landmarks = 0;  ///< landmarks with w > 0
  double weight_sum = 0.0;     ///< W

  /// Signed distance of q (in m) above the plane.
  double signedDistance(const geometry::Vec3& q_m) const { return n.dot(q_m) + b; }
};

/// w = 1/(d + sigma) for d <= tau, else 0 (also 0 for a non-finite d).
double landmarkWeight(double distance_m, const GroundPlaneConfig& config);

/// Distance from q to the nearest of the reference positions r_m_v (infinity if none).
double distanceToPath(const geometry::Vec3& q_m, const std::vector<geometry::Vec3>& r_m_v);

/// Fits the plane to landmarks_m given the reference vehicle poses T_m_v (at least one).
GroundPlane fitGroundPlane(const std::vector<geometry::Vec3>& landmarks_m,
                           const std::vector<geometry::Transform>& T_m_v,
                           const GroundPlaneConfig& config = {});

}  // namespace vtr::map
