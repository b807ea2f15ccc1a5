#include "vtr/camera/raw_stereo.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace vtr::camera {
namespace {

/// Two webcam-like cameras 12 cm apart, a degree out of parallel, with barrel distortion.
RawStereo webcamPair() {
  RawStereo raw;
  raw.size = {640, 480};
  raw.left.K = {410, 0, 322, 0, 412, 238, 0, 0, 1};
  raw.left.distortion = {-0.28, 0.08, 0.0005, -0.0003, 0.0};
  raw.right.K = {405, 0, 318, 0, 405, 243, 0, 0, 1};
  raw.right.distortion = {-0.27, 0.07, 0.0, 0.0};
  const geometry::Mat3 C_r_l = geometry::expSO3({0.009, 0.017, -0.004});
  raw.T_r_l = geometry::makeTransform(C_r_l, {-0.12, 0.002, 0.001});
  return raw;
}

cv::Point2d project(const RawCamera& cam, const geometry::Vec3& p) {
  std::vector<cv::Point3d> object{{p.x(), p.y(), p.z()}};
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, cv::Vec3d::all(0), cv::Vec3d::all(0), cv::Mat(cam.K), cam.distortion,
                    image);
  return image[0];
}

cv::Point2d lookup(const cv::Mat& map_x, const cv::Mat& map_y, cv::Point2d at) {
  cv::Mat x, y;
  const cv::Point2f p(static_cast<float>(at.x), static_cast<float>(at.y));
  cv::getRectSubPix(map_x, {1, 1}, p, x);
  cv::getRectSubPix(map_y, {1, 1}, p, y);
  return {x.at<float>(0, 0), y.at<float>(0, 0)};
}

const std::vector<geometry::Vec3> kPoints{
    {0.0, 0.0, 4.0}, {-1.0, 0.5, 3.0}, {1.2, -0.8, 6.0}, {0.3, 0.6, 1.5}};

TEST(RawStereo, RectifiedRigIsConsistentAndSeesTheSamePoints) {
  const RectifiedStereo r = rectify(webcamPair(), "test");
  EXPECT_FALSE(rectificationError(r.raw, r.rig).has_value());
  EXPECT_NEAR(r.rig.baseline, webcamPair().T_r_l.translation().norm(), 1e-12);
  EXPECT_DOUBLE_EQ(r.rig.fx, r.rig.fy);
  const StereoRemap maps = rectifyMaps(r.raw, r.rig);
  ASSERT_EQ(maps.out_size, cv::Size(640, 480));
  for (const geometry::Vec3& p_lr : kPoints) {
    // Same row in both rectified images, and the maps lead to the raw projections.
    const StereoObservation obs = camera::project(r.rig, p_lr);
    const geometry::Vec3 p_l = r.raw.C_lr_l.transpose() * p_lr;
    const geometry::Vec3 p_r = r.raw.T_r_l * p_l;
    const cv::Point2d left = lookup(maps.left_x, maps.left_y, {obs.u, obs.v});
    const cv::Point2d right = lookup(maps.right_x, maps.right_y, {obs.u - obs.d, obs.v});
    EXPECT_LT(cv::norm(left - project(r.raw.left, p_l)), 0.02) << p_lr.transpose();
    EXPECT_LT(cv::norm(right - project(r.raw.right, p_r)), 0.02) << p_lr.transpose();
  }
}

TEST(RawStereo, DistortMapsInvertRectifyMaps) {
  const RectifiedStereo r = rectify(webcamPair(), "test");
  const StereoRemap to_rect = rectifyMaps(r.raw, r.rig);
  const StereoRemap to_raw = distortMaps(r.raw, r.rig);
  ASSERT_EQ(to_raw.out_size, r.raw.size);
  double worst = 0.0;
  for (int v = 40; v < 440; v += 37) {
    for (int u = 40; u < 600; u += 41) {
      // rectified (u, v) -> raw -> rectified again
      const cv::Point2d raw = lookup(to_rect.left_x, to_rect.left_y, {1.0 * u, 1.0 * v});
      const cv::Point2d back = lookup(to_raw.left_x, to_raw.left_y, raw);
      worst = std::max(worst, cv::norm(back - cv::Point2d(u, v)));
    }
  }
  EXPECT_LT(worst, 0.01);
}

TEST(RawStereo, SwappedCamerasAreRefused) {
  RawStereo raw = webcamPair();
  raw.T_r_l = raw.T_r_l.inverse();
  try {
    rectify(raw, "pairs");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("swapped"), std::string::npos) << e.what();
  }
}

TEST(RawStereo, BadCalibrationIsDescribed) {
  RawStereo raw = webcamPair();
  raw.left.distortion = {0.1, 0.2, 0.3};
  EXPECT_NE(validationError(raw).value_or("").find("left camera: distortion needs"),
            std::string::npos);
  raw = webcamPair();
  raw.right.K(0, 2) = 900;
  EXPECT_NE(validationError(raw).value_or("").find("right camera: principal point"),
            std::string::npos);
  raw = webcamPair();
  raw.T_r_l.translation().setZero();
  EXPECT_NE(validationError(raw).value_or("").find("baseline 0"), std::string::npos);
}

TEST(RawStereo, InconsistentRectificationIsDescribed) {
  RectifiedStereo r = rectify(webcamPair(), "test");
  StereoRig rig = r.rig;
  rig.baseline *= 1.01;
  EXPECT_NE(rectificationError(r.raw, rig).value_or("").find("expected"), std::string::npos);
  r.raw.C_rr_r = geometry::expSO3({0.0, 0.01, 0.0}) * r.raw.C_rr_r;
  EXPECT_NE(rectificationError(r.raw, r.rig).value_or("").find("not parallel"), std::string::npos);
  rig = r.rig;
  rig.width = 320;
  rig.cx = 160;
  EXPECT_NE(rectificationError(rectify(webcamPair(), "t").raw, rig).value_or("").find("differs"),
            std::string::npos);
}

}  // namespace
}  // namespace vtr::camera
