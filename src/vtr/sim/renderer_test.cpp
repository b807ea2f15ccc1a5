// Geometry of the renderer against the pinhole model: markers land on their
// projected pixel, rendered surfaces have disparity f b / z, images repeat.
#include "vtr/sim/renderer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vtr/geometry/rotations.hpp"
#include "vtr/sim/projection.hpp"

namespace vtr::sim {
namespace {

using geometry::Transform;
using geometry::Vec3;

camera::StereoRig testRig() {
  camera::StereoRig rig;
  rig.fx = 400.0;
  rig.fy = 410.0;
  rig.cx = 318.3;
  rig.cy = 241.7;
  rig.baseline = 0.24;
  rig.width = 640;
  rig.height = 480;
  return rig;
}

Renderer& sharedRenderer() {
  static RendererConfig config = [] {
    RendererConfig c;
    c.texture_size = 1024;
    return c;
  }();
  static Renderer renderer(config);
  return renderer;
}

Lighting flatLight() {
  Lighting l;
  l.sun = 0.0;
  l.ambient = 1.0;
  l.exposure = 1.0;
  l.sky = 0.0;
  return l;
}

FrameEffects noNoise() {
  FrameEffects e;
  e.noise_sigma = 0.0;
  return e;
}

// A camera looking roughly along world +x, slightly rotated, 1 m above ground.
Transform testCameraPose() {
  geometry::Mat3 C_w_c0;  // columns: camera x, y, z in world (x fwd, y left, z up)
  C_w_c0 << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Transform T_w_c = Transform::Identity();
  T_w_c.linear() = geometry::fromYawPitchRoll({0.2, 0.1, -0.05}) * C_w_c0;
  T_w_c.translation() = Vec3(3.0, -2.0, 1.0);
  return T_w_c;
}

cv::Point2d centroid(const cv::Mat& image) {
  const cv::Moments m = cv::moments(image, false);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

TEST(Renderer, MarkerRendersAtItsProjectedPixelInBothCameras) {
  Renderer& renderer = sharedRenderer();
  const camera::StereoRig rig = testRig();
  const Transform T_w_c = testCameraPose();
  const std::vector<Vec3> points_c = {
      {0.0, 0.0, 5.0}, {-1.3, 0.7, 6.0}, {1.7, -1.1, 4.5}, {0.37, 0.91, 8.0}};
  for (const Vec3& p_c : points_c) {
    Mesh mesh;
    mesh.origin_w = T_w_c * p_c + Vec3(0.4, 0.2, 0.0);
    appendMarkerDisc(mesh, T_w_c * p_c, T_w_c.linear().col(2), 0.15);
    const auto handle = renderer.upload(mesh);
    const camera::StereoPair pair = renderer.renderStereo(rig, T_w_c, flatLight(), noNoise());
    const cv::Mat& left = pair.left;
    const cv::Mat& right = pair.right;
    renderer.release(handle);
    const camera::StereoObservation obs = camera::project(rig, p_c);
    const cv::Point2d l = centroid(left);
    const cv::Point2d r = centroid(right);
    EXPECT_NEAR(l.x, obs.u, 0.5) << p_c.transpose();
    EXPECT_NEAR(l.y, obs.v, 0.5) << p_c.transpose();
    EXPECT_NEAR(r.x, obs.u - obs.d, 0.5) << p_c.transpose();
    EXPECT_NEAR(r.y, obs.v, 0.5) << p_c.transpose();
    EXPECT_NEAR(l.x - r.x, obs.d, 0.5) << p_c.transpose();
  }
}

// Sub-pixel horizontal shift of the left patch at (u, v) in the right image.
// The patch is wide and short: on the ground, disparity changes along rows.
double matchDisparity(const cv::Mat& left, const cv::Mat& right, int u, int v, int max_d) {
  constexpr int kHalfW = 12;
  constexpr int kHalfH = 2;
  const cv::Mat patch = left(cv::Rect(u - kHalfW, v - kHalfH, 2 * kHalfW + 1, 2 * kHalfH + 1));
  const cv::Mat strip =
      right(cv::Rect(u - kHalfW - max_d, v - kHalfH, max_d + 2 * kHalfW + 1, 2 * kHalfH + 1));
  cv::Mat cost;
  cv::matchTemplate(strip, patch, cost, cv::TM_SQDIFF);
  cv::Point best;
  cv::minMaxLoc(cost, nullptr, nullptr, &best, nullptr);
  double offset = best.x;
  if (best.x > 0 && best.x < cost.cols - 1) {
    const float a = cost.at<float>(0, best.x - 1);
    const float b = cost.at<float>(0, best.x);
    const float c = cost.at<float>(0, best.x + 1);
    offset += 0.5 * (a - c) / (a - 2 * b + c);
  }
  return max_d - offset;
}

TEST(Renderer, DisparityOfAFrontoParallelWallIsFbOverZ) {
  Renderer& renderer = sharedRenderer();
  const camera::StereoRig rig = testRig();
  const Transform T_w_c = testCameraPose();
  const double z = 5.0;
  Mesh mesh;
  mesh.origin_w = T_w_c.translation();
  const Vec3 corner_c(-6.0, -5.0, z);
  appendQuad(mesh, T_w_c * corner_c, T_w_c.linear() * Vec3(12, 0, 0),
             T_w_c.linear() * Vec3(0, 10, 0), 4, {Material::kGravel, 1.0, false});
  const auto handle = renderer.upload(mesh);
  Lighting light = flatLight();
  light.exposure = 1.4;
  const camera::StereoPair pair = renderer.renderStereo(rig, T_w_c, light, noNoise());
  const cv::Mat& left = pair.left;
  const cv::Mat& right = pair.right;
  renderer.release(handle);
  const double expected = rig.fb() / z;
  for (int v = 60; v < 440; v += 60) {
    for (int u = 100; u < 600; u += 100) {
      EXPECT_NEAR(matchDisparity(left, right, u, v, 40), expected, 0.5) << u << "," << v;
    }
  }
}

TEST(Renderer, DisparityOfTheGroundFollowsItsDepth) {
  Renderer& renderer = sharedRenderer();
  const camera::StereoRig rig = testRig();
  Transform T_w_c = Transform::Identity();  // level camera 1.2 m above z = 0, looking +x
  T_w_c.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T_w_c.translation() = Vec3(0, 0, 1.2);
  Mesh mesh;
  appendQuad(mesh, Vec3(0, -20, 0), Vec3(40, 0, 0), Vec3(0, 40, 0), 16,
             {Material::kGravel, 1.0, false});
  const auto handle = renderer.upload(mesh);
  Lighting light = flatLight();
  light.exposure = 1.4;
  const cv::Mat left = renderer.render(rig, T_w_c, light, noNoise());
  const cv::Mat right = renderer.render(rig, rightCameraPose(rig, T_w_c), light, noNoise());
  renderer.release(handle);
  if (const char* dir = std::getenv("VTR_SIM_TEST_OUT")) {
    cv::imwrite(std::string(dir) + "/ground_left.png", left);
  }
  for (int v = 330; v < 470; v += 30) {
    const double z = rig.fy * 1.2 / (v - rig.cy);  // depth of the ground seen on row v
    for (int u = 150; u < 550; u += 100) {
      EXPECT_NEAR(matchDisparity(left, right, u, v, 60), rig.fb() / z, 0.5) << u << "," << v;
    }
  }
}

TEST(Renderer, SameSceneAndSeedGiveTheSameImage) {
  Renderer& renderer = sharedRenderer();
  const camera::StereoRig rig = testRig();
  Mesh mesh;
  appendQuad(mesh, Vec3(0, -20, 0), Vec3(40, 0, 0), Vec3(0, 40, 0), 16,
             {Material::kSoil, 1.0, false});
  const auto handle = renderer.upload(mesh);
  Transform T_w_c = testCameraPose();
  FrameEffects effects;
  effects.noise_sigma = 2.0;
  effects.noise_seed = 42;
  const cv::Mat a = renderer.render(rig, T_w_c, Lighting{}, effects);
  const cv::Mat b = renderer.render(rig, T_w_c, Lighting{}, effects);
  effects.noise_seed = 43;
  const cv::Mat c = renderer.render(rig, T_w_c, Lighting{}, effects);
  renderer.release(handle);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 1000.0);  // the noise seed changes the noise
}

TEST(Renderer, OnePassStereoEqualsTwoSingleRenders) {
  Renderer& renderer = sharedRenderer();
  const camera::StereoRig rig = testRig();
  Mesh mesh;
  appendQuad(mesh, Vec3(0, -20, 0), Vec3(40, 0, 0), Vec3(0, 40, 0), 16,
             {Material::kGrass, 1.0, false});
  appendBox(mesh, geometry::Transform(Eigen::Translation3d(8, 1, 0.5)), Vec3(1, 1, 1),
            {Material::kWall, 1.0, false});
  const auto handle = renderer.upload(mesh);
  const Transform T_w_c = testCameraPose();
  const camera::StereoPair pair = renderer.renderStereo(rig, T_w_c, Lighting{}, noNoise());
  const cv::Mat left = renderer.render(rig, T_w_c, Lighting{}, noNoise());
  const cv::Mat right = renderer.render(rig, rightCameraPose(rig, T_w_c), Lighting{}, noNoise());
  renderer.release(handle);
  EXPECT_EQ(cv::norm(pair.left, left, cv::NORM_INF), 0.0);
  // Rasterising at a viewport offset may round a few pixels differently.
  EXPECT_LE(cv::norm(pair.right, right, cv::NORM_INF), 1.0);
  EXPECT_LT(cv::norm(pair.right, right, cv::NORM_L1) / right.total(), 0.01);
  EXPECT_GT(cv::norm(left, right, cv::NORM_L1), 1000.0);
}

}  // namespace
}  // namespace vtr::sim
