#include "vtr/map/ground_plane.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "vtr/geometry/rotations.hpp"

namespace vtr::map {
namespace {

using geometry::Transform;
using geometry::Vec3;

constexpr double kDeg = std::numbers::pi / 180.0;

double angleDeg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
}

/// Vehicle poses every 0.5 m along x of a plane frame g (g's z = plane normal),
/// expressed in m through T_m_g.
std::vector<Transform> pathOnPlane(const Transform& T_m_g, int count = 11) {
  std::vector<Transform> poses;
  for (int k = 0; k < count; ++k)
    poses.push_back(T_m_g *
                    geometry::makeTransform(geometry::Mat3::Identity(), Vec3(0.5 * k, 0, 0)));
  return poses;
}

struct Scene {
  Transform T_m_g;  // plane frame: z = true normal, origin on the plane
  std::vector<Transform> T_m_v;
  std::vector<Vec3> landmarks;
  int ground = 0;
};

/// Ground points within 1.4 m of the path with 1 cm noise, plus 30% clutter
/// 2-8 m off the corridor at any height.
Scene noisyGroundWithClutter(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  Scene scene;
  geometry::YawPitchRoll tilt{0.7, -12.0 * kDeg, 8.0 * kDeg};
  scene.T_m_g = geometry::makeTransform(geometry::fromYawPitchRoll(tilt), Vec3(3.0, -2.0, 1.0));
  scene.T_m_v = pathOnPlane(scene.T_m_g);
  const int total = 2000;
  for (int i = 0; i < total; ++i) {
    const double x = -1.0 + 7.0 * u(rng);
    if (i < 0.7 * total) {
      const double y = (2.0 * u(rng) - 1.0) * 1.4;
      const double y_clamped = x < 0 || x > 5 ? y * 0.5 : y;  // stay within tau of a pose
      scene.landmarks.push_back(scene.T_m_g * Vec3(x, y_clamped, noise(rng)));
      ++scene.ground;
    } else {
      const double side = u(rng) < 0.5 ? -1.0 : 1.0;
      const double y = side * (2.0 + 6.0 * u(rng));
      scene.landmarks.push_back(scene.T_m_g *
                                Vec3(std::clamp(x, 0.0, 5.0), y, -3.0 + 8.0 * u(rng)));
    }
  }
  return scene;
}

TEST(GroundPlane, RecoversKnownPlaneFromNoisyGroundWithClutter) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Scene scene = noisyGroundWithClutter(seed);
    const GroundPlane plane = fitGroundPlane(scene.landmarks, scene.T_m_v);
    const Vec3 n_true = scene.T_m_g.linear().col(2);
    EXPECT_EQ(plane.method, PlaneMethod::kWeightedLandmarks);
    EXPECT_LT(angleDeg(plane.n, n_true), 0.5) << "seed " << seed;
    EXPECT_GT(plane.n.dot(n_true), 0.0);  // oriented to the vehicle up side
    EXPECT_NEAR(plane.n.norm(), 1.0, 1e-12);
    EXPECT_NEAR(plane.signedDistance(scene.T_m_g.translation()), 0.0, 0.01);
    EXPECT_EQ(plane.weighted_landmarks, scene.ground);  // all clutter is beyond tau
  }
}

TEST(GroundPlane, WeightIsOneOverDistancePlusSigmaUpToTau) {
  const GroundPlaneConfig config;
  EXPECT_DOUBLE_EQ(landmarkWeight(0.0, config), 100.0);  // sigma caps the weight at 1/sigma
  EXPECT_DOUBLE_EQ(landmarkWeight(0.49, config), 2.0);
  EXPECT_DOUBLE_EQ(landmarkWeight(1.5, config), 1.0 / 1.51);
  EXPECT_EQ(landmarkWeight(1.5000001, config), 0.0);
  EXPECT_EQ(landmarkWeight(std::nan(""), config), 0.0);
  GroundPlaneConfig tight;
  tight.sigma_m = 0.1;
  tight.tau_m = 0.5;
  EXPECT_DOUBLE_EQ(landmarkWeight(0.0, tight), 10.0);
  EXPECT_EQ(landmarkWeight(0.6, tight), 0.0);
}

TEST(GroundPlane, LandmarksBeyondTauDoNotMoveThePlane) {
  const Scene scene = noisyGroundWithClutter(3);
  const GroundPlane base = fitGroundPlane(scene.landmarks, scene.T_m_v);
  std::vector<Vec3> more = scene.landmarks;
  // A wall of points 1.6 m beside the path: weight 0 with tau = 1.5 ...
  for (int i = 0; i < 500; ++i) more.push_back(scene.T_m_g * Vec3(0.01 * i, 1.6, -2.0 + 0.008 * i));
  const GroundPlane same = fitGroundPlane(more, scene.T_m_v);
  EXPECT_EQ(same.weighted_landmarks, base.weighted_landmarks);
  EXPECT_LT((same.n - base.n).norm(), 1e-12);
  EXPECT_NEAR(same.b, base.b, 1e-12);
  // ... and with tau = 2 m they are weighted and tilt the fit.
  GroundPlaneConfig wide;
  wide.tau_m = 2.0;
  const GroundPlane tilted = fitGroundPlane(more, scene.T_m_v, wide);
  EXPECT_GE(tilted.weighted_landmarks, base.weighted_landmarks + 250);  // |z| <= 1.2 m of the wall
  EXPECT_GT(angleDeg(tilted.n, base.n), 0.2);
}

TEST(GroundPlane, NearPointsDominateThroughTheirWeight) {
  // Two parallel sheets: 100 points right on the path (d ~ 0) at z = 0 and 100
  // at z = 0.2 m, 1.4 m away. The weighted offset is pulled to the near sheet.
  std::vector<Transform> T_m_v = pathOnPlane(Transform::Identity());
  std::vector<Vec3> q;
  for (int i = 0; i < 100; ++i) {
    q.push_back(Vec3(0.05 * i, (i % 2 ? 1 : -1) * 0.001, 0.0));
    q.push_back(Vec3(0.05 * i, (i % 2 ? 1 : -1) * 1.4, 0.2));
  }
  const GroundPlane plane = fitGroundPlane(q, T_m_v);
  EXPECT_EQ(plane.method, PlaneMethod::kWeightedLandmarks);
  EXPECT_EQ(plane.weighted_landmarks, 200);
  // The plane passes through the weighted mean: height = (sum w_i z_i) / W with
  // w_i = 1/(d_i + sigma), far below the unweighted mean of 0.1 m.
  std::vector<Vec3> r_m_v;
  for (const Transform& T : T_m_v) r_m_v.push_back(T.translation());
  double W = 0.0;
  Vec3 wq = Vec3::Zero();
  for (const Vec3& p : q) {
    const double w = 1.0 / (distanceToPath(p, r_m_v) + 0.01);
    W += w;
    wq += w * p;
  }
  EXPECT_NEAR(plane.weight_sum, W, 1e-9);
  EXPECT_NEAR(plane.signedDistance(wq / W), 0.0, 1e-12);  // b = -n^T (sum w q) / W
  EXPECT_LT(wq.z() / W, 0.01);
  EXPECT_NEAR(plane.signedDistance(Vec3(2.5, 0, 0)), 0.0, 0.01);
}

TEST(GroundPlane, TooFewWeightedLandmarksFallsBackToVehiclePoses) {
  const Transform T_m_g = geometry::makeTransform(geometry::rotX(0.2).transpose(), Vec3(1, 2, 3));
  const std::vector<Transform> T_m_v = pathOnPlane(T_m_g);
  std::vector<Vec3> q = {T_m_g * Vec3(1, 0.5, 0), T_m_g * Vec3(2, -0.5, 0), T_m_g * Vec3(50, 0, 0)};
  const GroundPlane plane = fitGroundPlane(q, T_m_v);
  EXPECT_EQ(plane.method, PlaneMethod::kVehiclePosesTooFew);
  EXPECT_EQ(plane.weighted_landmarks, 2);
  EXPECT_LT((plane.n - T_m_g.linear().col(2)).norm(), 1e-12);
  Vec3 mean = Vec3::Zero();
  for (const Transform& T : T_m_v) mean += T.translation() / 11.0;
  EXPECT_NEAR(plane.signedDistance(mean), 0.0, 1e-12);
  const GroundPlane empty = fitGroundPlane({}, T_m_v);
  EXPECT_EQ(empty.method, PlaneMethod::kVehiclePosesTooFew);
  EXPECT_TRUE(empty.n.allFinite());
  EXPECT_TRUE(std::isfinite(empty.b));
}

TEST(GroundPlane, CollinearLandmarksFallBackToVehiclePoses) {
  const std::vector<Transform> T_m_v = pathOnPlane(Transform::Identity());
  std::vector<Vec3> q;
  for (int i = 0; i < 100; ++i) q.push_back(Vec3(0.05 * i, 0.3, -0.1));
  q.push_back(Vec3(std::nan(""), 0, 0));  // a non-finite landmark is ignored
  const GroundPlane plane = fitGroundPlane(q, T_m_v);
  EXPECT_EQ(plane.method, PlaneMethod::kVehiclePosesLine);
  EXPECT_EQ(plane.weighted_landmarks, 100);
  EXPECT_LT((plane.n - Vec3::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(plane.b, 0.0, 1e-12);
}

TEST(GroundPlane, WallInsteadOfGroundFallsBackToVehiclePoses) {
  const std::vector<Transform> T_m_v = pathOnPlane(Transform::Identity());
  std::vector<Vec3> q;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) q.push_back(Vec3(0.25 * i, 1.0, 0.1 * j));  // wall y = 1
  const GroundPlane plane = fitGroundPlane(q, T_m_v);
  EXPECT_EQ(plane.method, PlaneMethod::kVehiclePosesWall);
  EXPECT_LT((plane.n - Vec3::UnitZ()).norm(), 1e-12);
}

TEST(GroundPlane, NormalPointsToVehicleUpInACameraFrame) {
  // m = a camera frame (y down): ground 1.2 m below the camera is y = +1.2, up = -y.
  geometry::Mat3 C_m_v;
  C_m_v.col(0) = Vec3(0, 0, 1);
  C_m_v.col(1) = Vec3(-1, 0, 0);
  C_m_v.col(2) = Vec3(0, -1, 0);
  std::vector<Transform> T_m_v;
  for (int k = 0; k < 11; ++k)
    T_m_v.push_back(geometry::makeTransform(C_m_v, Vec3(0, 1.2, 0.5 * k)));
  std::vector<Vec3> q;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 5; ++j) q.push_back(Vec3(-1.0 + 0.5 * j, 1.2, 0.1 * i));
  const GroundPlane plane = fitGroundPlane(q, T_m_v);
  EXPECT_EQ(plane.method, PlaneMethod::kWeightedLandmarks);
  EXPECT_LT((plane.n - Vec3(0, -1, 0)).norm(), 1e-9);
  EXPECT_NEAR(plane.b, 1.2, 1e-9);
}

}  // namespace
}  // namespace vtr::map
