#include "vtr/camera/stereo_rig.hpp"

#include <gtest/gtest.h>

namespace vtr::camera {
namespace {

StereoRig kittiLike() { return {721.5377, 721.5377, 609.5593, 172.854, 0.5372, 1242, 375}; }

TEST(StereoRig, ProjectTriangulateRoundTrip) {
  const StereoRig rig = kittiLike();
  const geometry::Vec3 p(1.5, -0.7, 12.0);
  const StereoObservation obs = project(rig, p);
  EXPECT_NEAR(obs.d, rig.fb() / 12.0, 1e-12);
  EXPECT_LT((triangulate(rig, obs) - p).norm(), 1e-12);
}

TEST(StereoRig, DepthUncertaintyGrowsWithSquaredDepth) {
  const StereoRig rig = kittiLike();
  const auto near = triangulationCovariance(rig, project(rig, {0, 0, 5}), 0.5);
  const auto far = triangulationCovariance(rig, project(rig, {0, 0, 20}), 0.5);
  // sigma_z = z^2 / fb * sqrt(2) sigma_px.
  EXPECT_NEAR(std::sqrt(near(2, 2)), 25.0 / rig.fb() * std::sqrt(2.0) * 0.5, 1e-9);
  EXPECT_NEAR(std::sqrt(far(2, 2)) / std::sqrt(near(2, 2)), 16.0, 1e-9);
}

TEST(StereoRig, ValidationNamesTheProblem) {
  StereoRig rig = kittiLike();
  EXPECT_FALSE(validationError(rig).has_value());
  rig.fx = -700;
  ASSERT_TRUE(validationError(rig).has_value());
  EXPECT_NE(validationError(rig)->find("fx"), std::string::npos);
  rig = kittiLike();
  rig.baseline = 0.0;
  EXPECT_NE(validationError(rig)->find("baseline"), std::string::npos);
  try {
    validateOrThrow(rig, "calib.yaml");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("calib.yaml"), std::string::npos);
  }
}

TEST(StereoRig, ValidationRefusesNumbersOutOfRange) {
  StereoRig rig = kittiLike();
  rig.baseline = 1e-9;
  ASSERT_TRUE(validationError(rig).has_value());
  EXPECT_EQ(*validationError(rig), "baseline must be >= 1 mm, got 1e-09");
  rig.baseline = kMinBaselineM;
  EXPECT_FALSE(validationError(rig).has_value());
  rig = kittiLike();
  rig.fx = 7e9;
  EXPECT_EQ(*validationError(rig), "fx (focal length) must be <= 100000 pixels, got 7e+09");
  rig = kittiLike();
  rig.width = 1 << 30;
  EXPECT_NE(validationError(rig)->find("width must be 1 to 100000 pixels"), std::string::npos);
}

TEST(StereoRig, SameRigTolerance) {
  StereoRig a = kittiLike(), b = kittiLike();
  b.fx *= 1.0001;
  EXPECT_TRUE(sameRig(a, b));
  b.baseline = 0.24;
  EXPECT_FALSE(sameRig(a, b));
}

}  // namespace
}  // namespace vtr::camera
