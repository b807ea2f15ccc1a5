#include "vtr/map/ground_plane.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace vtr::map {
namespace {

using geometry::Mat3;
using geometry::Transform;
using geometry::Vec3;

struct VehicleFrame {
  Vec3 mean_position = Vec3::Zero();
  Vec3 up = Vec3::UnitZ();  ///< normalised mean vehicle z axis
};

VehicleFrame meanVehicle(const std::vector<Transform>& T_m_v) {
  VehicleFrame f;
  Vec3 up_sum = Vec3::Zero();
  for (const Transform& T : T_m_v) {
    f.mean_position += T.translation();
    up_sum += T.linear().col(2);
  }
  f.mean_position /= static_cast<double>(T_m_v.size());
  // Opposite up axes cannot cancel for a vehicle on the ground; keep the first one then.
  f.up = up_sum.norm() > 1e-9 ? Vec3(up_sum.normalized()) : Vec3(T_m_v.front().linear().col(2));
  return f;
}

GroundPlane vehiclePlane(const VehicleFrame& vehicle, PlaneMethod why, int weighted, double W) {
  GroundPlane plane;
  plane.n = vehicle.up;
  plane.b = -plane.n.dot(vehicle.mean_position);
  plane.method = why;
  plane.weighted_landmarks = weighted;
  plane.weight_sum = W;
  return plane;
}

}  // namespace

const char* toString(PlaneMethod method) {
  switch (method) {
    case PlaneMethod::kWeightedLandmarks:
      return "landmarks";
    case PlaneMethod::kVehiclePosesTooFew:
      return "vehicle-poses (too few landmarks)";
    case PlaneMethod::kVehiclePosesLine:
      return "vehicle-poses (landmarks on a line)";
    case PlaneMethod::kVehiclePosesWall:
      return "vehicle-poses (landmark plane is a wall)";
  }
  return "unknown";
}

double landmarkWeight(double d, const GroundPlaneConfig& config) {
  if (!std::isfinite(d) || d > config.tau_m) return 0.0;
  return 1.0 / (d + config.sigma_m);
}

double distanceToPath(const Vec3& q_m, const std::vector<Vec3>& r_m_v) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& r : r_m_v) best = std::min(best, (q_m - r).squaredNorm());
  return std::sqrt(best);
}

GroundPlane fitGroundPlane(const std::vector<Vec3>& landmarks_m,
                           const std::vector<Transform>& T_m_v, const GroundPlaneConfig& config) {
  if (T_m_v.empty()) throw std::invalid_argument("fitGroundPlane: no vehicle poses");
  const VehicleFrame vehicle = meanVehicle(T_m_v);
  std::vector<Vec3> r_m_v;
  r_m_v.reserve(T_m_v.size());
  for (const Transform& T : T_m_v) r_m_v.push_back(T.translation());

  // Weighted sums of eq. (5); A is accumulated about the weighted mean, which
  // equals sum w q q^T - (1/W) s s^T exactly but loses no digits to cancellation.
  std::vector<std::pair<Vec3, double>> weighted;
  double W = 0.0;
  Vec3 s = Vec3::Zero();
  for (const Vec3& q : landmarks_m) {
    if (!q.allFinite()) continue;
    const double w = landmarkWeight(distanceToPath(q, r_m_v), config);
    if (w <= 0.0) continue;
    weighted.emplace_back(q, w);
    W += w;
    s += w * q;
  }
  const int count = static_cast<int>(weighted.size());
  if (count < config.min_weighted_landmarks)
    return vehiclePlane(vehicle, PlaneMethod::kVehiclePosesTooFew, count, W);

  const Vec3 mean = s / W;
  Mat3 A = Mat3::Zero();
  for (const auto& [q, w] : weighted) A += w * (q - mean) * (q - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(A);
  const Vec3 lambda = eig.eigenvalues();  // ascending
  if (eig.info() != Eigen::Success || !(lambda(2) > 0.0) ||
      lambda(1) < config.min_spread_ratio * lambda(2))
    return vehiclePlane(vehicle, PlaneMethod::kVehiclePosesLine, count, W);

  GroundPlane plane;
  plane.n = eig.eigenvectors().col(0).normalized();
  if (plane.n.dot(vehicle.up) < 0.0) plane.n = -plane.n;
  const double tilt_deg =
      std::acos(std::clamp(plane.n.dot(vehicle.up), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  if (tilt_deg > config.max_normal_tilt_deg)
    return vehiclePlane(vehicle, PlaneMethod::kVehiclePosesWall, count, W);
  plane.b = -plane.n.dot(mean);
  plane.method = PlaneMethod::kWeightedLandmarks;
  plane.weighted_landmarks = count;
  plane.weight_sum = W;
  return plane;
}

}  // namespace vtr::map
