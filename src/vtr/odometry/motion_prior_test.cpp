// The commanded motion as visual odometry's prior: compare() in the vehicle frame, and a
// synthetic drive through a turn whose frames 6-9 are corrupted (every match consistent with
// a heading 6 degrees off, as a diverging fit would be): with the command's prior VO refuses
// those fits and follows the command; without it the estimate turns with the corruption.
#include "vtr/odometry/motion_prior.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "vtr/odometry/testing/synthetic_scene.hpp"
#include "vtr/odometry/visual_odometry.hpp"

namespace vtr::odometry {
namespace {

using geometry::Transform;
using geometry::Vec3;
constexpr double kDeg = std::numbers::pi / 180.0;

/// Camera: z forward, x right, y down; vehicle: x forward, y left, z up; camera 0.3 m ahead
/// and 1 m up.
Transform cameraOnVehicle() {
  geometry::Mat3 C;
  C << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // columns: the camera's axes in v
  return geometry::makeTransform(C, Vec3(0.3, 0.0, 1.0));
}

MotionPrior priorOf(double v, double omega, double dt) {
  MotionPrior p;
  p.T_v_c = cameraOnVehicle();
  p.along_m = v * dt;
  p.yaw_rad = omega * dt;
  p.along_tolerance_m = 0.02;
  p.lateral_tolerance_m = 0.02;
  p.yaw_tolerance_rad = 0.6 * kDeg;
  return p;
}

TEST(MotionPrior, TheArcItPredictsAgreesAndASidewaysJumpOrATurnDoesNot) {
  const MotionPrior p = priorOf(0.5, 0.4, 0.1);
  EXPECT_NEAR(compare(p, p.T_prev_c()).ratio, 0.0, 1e-9);
  // The camera's motion in its own axes: forward is +z.
  EXPECT_NEAR(p.T_prev_c().translation().z(), 0.05, 1e-3);
  const Transform T_c_v = p.T_v_c.inverse();
  const auto moved = [&](double dx, double dy, double dyaw) {
    Transform d = Transform::Identity();
    d.linear() = Eigen::AngleAxisd(dyaw, Vec3::UnitZ()).toRotationMatrix();
    d.translation() = Vec3(dx, dy, 0.0);
    return T_c_v * (p.T_vprev_v() * d) * p.T_v_c;
  };
  const MotionDisagreement side = compare(p, moved(0.0, 0.5, 0.0));  // 0.5 m sideways
  EXPECT_NEAR(side.lateral_m, 0.5, 1e-3);
  EXPECT_GT(side.ratio, 20.0);
  const MotionDisagreement turn = compare(p, moved(0.0, 0.0, -2.3 * kDeg));
  EXPECT_NEAR(turn.yaw_rad, -2.3 * kDeg, 1e-3);
  EXPECT_NEAR(turn.ratio, 2.3 / 0.6, 0.05);
  EXPECT_NE(turn.text().find("yaw -2.3 deg"), std::string::npos) << turn.text();
  EXPECT_LT(compare(p, moved(0.01, -0.01, 0.3 * kDeg)).ratio, 1.0);  // within tolerance
  // Pitch and height (the terrain) are not checked.
  Transform bump = p.T_vprev_v();
  bump.linear() = bump.linear() * Eigen::AngleAxisd(5 * kDeg, Vec3::UnitY()).toRotationMatrix();
  bump.translation().z() += 0.05;
  EXPECT_LT(compare(p, T_c_v * bump * p.T_v_c).ratio, 0.2);
}

/// The vehicle on a unicycle arc at (v, omega), dt a frame: its pose at frame k.
Transform vehicleAt(int k, double v, double omega, double dt) {
  Transform T = Transform::Identity();
  for (int i = 0; i < k; ++i) T = T * priorOf(v, omega, dt).T_vprev_v();
  return T;
}

struct Drive {
  std::vector<FrameEstimate> frames;
  double max_heading_error_deg = 0.0;  ///< of the estimate against the truth
};

Drive driveWithCorruptedFrames(bool with_prior) {
  const camera::StereoRig rig = testing::testRig();
  const testing::Scene scene = testing::makeScene(3000, 21);
  std::mt19937 rng(5);
  constexpr double v = 0.5, omega = 0.35, dt = 0.1;
  const Transform T_v_c = cameraOnVehicle();
  // The world is the first camera's frame: the scene lies ahead of it.
  const auto camera = [&](const Transform& T_v0_v) { return T_v_c.inverse() * T_v0_v * T_v_c; };
  VisualOdometry vo(rig);
  Drive run;
  for (int k = 0; k < 16; ++k) {
    const Transform T_v0_v = vehicleAt(k, v, omega, dt);
    Transform seen = T_v0_v;
    if (k >= 6 && k <= 9)  // corrupted: every match says the vehicle turned 6 degrees more
      seen = T_v0_v * priorOf(0.0, 6.0 * kDeg, 1.0).T_vprev_v();
    const vision::StereoFrame frame = testing::observe(scene, rig, camera(seen), 0.2, rng);
    const MotionPrior prior = priorOf(v, omega, dt);
    run.frames.push_back(vo.process(frame, with_prior && k > 0 ? &prior : nullptr));
    const Transform error = camera(T_v0_v).inverse() * run.frames.back().T_o_c;
    run.max_heading_error_deg =
        std::max(run.max_heading_error_deg, geometry::rotationAngle(error) / kDeg);
  }
  return run;
}

TEST(VisualOdometry, FitsThatDisagreeWithTheCommandArePredictedByItInstead) {
  const Drive run = driveWithCorruptedFrames(true);
  // Frames 6 and 7 are refused; after two, VO keys the frame at the predicted pose, so 8 and
  // 9 (corrupted alike) track against it, and the good frames 10 and 11 are refused in turn.
  for (int k = 1; k < 16; ++k) {
    const FrameEstimate& f = run.frames[k];
    const bool refused = k == 6 || k == 7 || k == 10 || k == 11;
    EXPECT_EQ(f.status, refused ? TrackingStatus::kPredicted : TrackingStatus::kTracked)
        << "frame " << k << ": " << f.failure_reason;
    if (refused) {
      EXPECT_NE(f.failure_reason.find("commanded motion"), std::string::npos) << f.failure_reason;
    }
  }
  EXPECT_LT(run.max_heading_error_deg, 0.5);
}

TEST(VisualOdometry, WithoutTheCommandTheSameFitsTurnTheEstimate) {
  const Drive run = driveWithCorruptedFrames(false);
  EXPECT_EQ(run.frames[6].status, TrackingStatus::kTracked);
  EXPECT_GT(run.max_heading_error_deg, 5.0);
}

}  // namespace
}  // namespace vtr::odometry
