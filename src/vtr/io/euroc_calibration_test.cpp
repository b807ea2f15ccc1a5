#include "vtr/io/euroc_calibration.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/test_folder.hpp"

namespace vtr::io {
namespace {

const std::string kCam = testing::sharedData("euroc-V1_01_easy-micro") + "/mav0/cam";

/// Raw (distorted) pixel of a body-frame point in camera `cam`.
cv::Point2d rawPixel(const AslCamera& cam, const geometry::Vec3& p_b) {
  const geometry::Vec3 p_c = cam.T_b_c.inverse() * p_b;
  std::vector<cv::Point3d> object{{p_c.x(), p_c.y(), p_c.z()}};
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, cv::Vec3d::all(0), cv::Vec3d::all(0), cv::Mat(cam.K), cam.distortion,
                    image);
  return image[0];
}

/// Raw pixel that the remap tables send to rectified pixel (u, v), interpolated.
cv::Point2d mapped(const cv::Mat& map_x, const cv::Mat& map_y, double u, double v) {
  cv::Mat x, y;
  const cv::Point2f at(static_cast<float>(u), static_cast<float>(v));
  cv::getRectSubPix(map_x, {1, 1}, at, x);
  cv::getRectSubPix(map_y, {1, 1}, at, y);
  return {x.at<float>(0, 0), y.at<float>(0, 0)};
}

TEST(EurocCalibration, RectifiedRigAndMountAgreeWithTheRawCameras) {
  const AslCamera cam0 = readAslCamera(kCam + "0/sensor.yaml");
  const AslCamera cam1 = readAslCamera(kCam + "1/sensor.yaml");
  EXPECT_NEAR(cam0.K(0, 0), 458.654, 1e-9);
  EXPECT_NEAR(cam1.distortion[0], -0.28368365, 1e-12);
  const StereoRectification rect = rectifyStereo(cam0, cam1, "test");
  // Points in front of the rectified left camera, projected two ways: with the
  // rectified rig (left at u, right at u - d on the same row) and with the raw
  // camera models through T_b_r0; the remap tables must connect the two.
  const std::vector<geometry::Vec3> points{{0.0, 0.0, 4.0}, {-1.0, 0.5, 3.0}, {1.2, -0.8, 6.0}};
  for (const geometry::Vec3& p_r0 : points) {
    const camera::StereoObservation obs = camera::project(rect.rig, p_r0);
    const geometry::Vec3 p_b = rect.T_b_r0 * p_r0;
    const cv::Point2d left = mapped(rect.maps.left_x, rect.maps.left_y, obs.u, obs.v);
    const cv::Point2d right = mapped(rect.maps.right_x, rect.maps.right_y, obs.u - obs.d, obs.v);
    EXPECT_LT(cv::norm(left - rawPixel(cam0, p_b)), 0.05) << p_r0.transpose();
    EXPECT_LT(cv::norm(right - rawPixel(cam1, p_b)), 0.05) << p_r0.transpose();
  }
}

TEST(EurocCalibration, MissingKeyIsNamed) {
  testing::TestFolder dir("asl");
  testing::writeText(dir.path() / "sensor.yaml",
                     "%YAML:1.0\ndistortion_model: radial-tangential\nintrinsics: [1, 1, 1, 1]\n");
  try {
    readAslCamera(dir.path() / "sensor.yaml");
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor.yaml: missing key 'distortion_coefficients'"),
              std::string::npos)
        << e.what();
  }
}

/// The message of readAslCamera on cam0's sensor.yaml with the line starting with `key`
/// replaced by `line` (appended when no line starts with it).
std::string errorWith(const std::string& key, const std::string& line) {
  testing::TestFolder dir("asl");
  std::string text;
  bool replaced = false;
  for (const std::string& l : readLines(kCam + "0/sensor.yaml")) {
    const bool match = !key.empty() && l.starts_with(key);
    text += (match ? line : l) + "\n";
    replaced = replaced || match;
  }
  if (key.empty())
    text = line;
  else if (!replaced)
    text += line + "\n";
  testing::writeText(dir.path() / "sensor.yaml", text);
  try {
    readAslCamera(dir.path() / "sensor.yaml");
  } catch (const DatasetError& e) {
    const std::string message = e.what();
    const std::string name = (dir.path() / "sensor.yaml").string() + ": ";
    return message.starts_with(name) ? message.substr(name.size()) : "(file not named) " + message;
  }
  return "";
}

// Found by fuzz/euroc_dataset.cpp: a file or key of another YAML type escaped as a YAML
// exception, a size beyond int was cast to int, non-finite numbers were read.
TEST(EurocCalibration, BadFilesAndKeysAreNamed) {
  EXPECT_EQ(errorWith("", "just a scalar\n"),
            "not a camera calibration (the file is not a YAML map)");
  EXPECT_EQ(errorWith("", "- [1, 2]\n"), "not a camera calibration (the file is not a YAML map)");
  EXPECT_EQ(errorWith("distortion_model", "distortion_model: [radtan]"),
            "key 'distortion_model' is not a name");
  EXPECT_EQ(errorWith("",
                      "distortion_model: radtan\nintrinsics: [1, 1, 1, 1]\n"
                      "distortion_coefficients: [0, 0, 0, 0]\nresolution: [2, 2]\nT_BS: 4\n"),
            "key 'T_BS' has no 'data' list");
  EXPECT_EQ(errorWith("resolution", "resolution: [1e300, 480]"),
            "key 'resolution' width must be a whole number of pixels in [1, 100000], got 1e+300");
  EXPECT_EQ(errorWith("resolution", "resolution: [752, 0]"),
            "key 'resolution' height must be a whole number of pixels in [1, 100000], got 0");
  EXPECT_EQ(errorWith("intrinsics", "intrinsics: [.nan, 457.296, 367.215, 248.375]"),
            "key 'intrinsics' holds a number that is not finite");
  EXPECT_EQ(errorWith("intrinsics", "intrinsics: [-458.654, 457.296, 367.215, 248.375]"),
            "intrinsics fu and fv must be > 0");
  EXPECT_EQ(errorWith("rate_hz", "rate_hz: 20"), "");
}

}  // namespace
}  // namespace vtr::io
