#include "vtr/io/euroc_calibration.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "vtr/io/dataset_files.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

/// yaml-cpp rejects OpenCV's "%YAML:1.0" directive: drop it.
YAML::Node loadOpenCvYaml(const fs::path& file) {
  requireFile(file, "camera calibration");
  std::ifstream in(file);
  std::stringstream text;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with("%YAML")) text << line << "\n";
  }
  try {
    return YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw DatasetError(file.string() + ": not valid YAML: " + e.what());
  }
}

std::vector<double> numbers(const YAML::Node& root, const std::string& key, std::size_t count,
                            const fs::path& file) {
  const YAML::Node node = key == "T_BS" ? root[key]["data"] : root[key];
  if (!node) throw DatasetError(file.string() + ": missing key '" + key + "'");
  std::vector<double> v;
  try {
    v = node.as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    throw DatasetError(file.string() + ": key '" + key + "' is not a list of numbers");
  }
  if (v.size() != count) {
    throw DatasetError(file.string() + ": key '" + key + "' needs " + std::to_string(count) +
                       " numbers, has " + std::to_string(v.size()));
  }
  return v;
}

}  // namespace

AslCamera readAslCamera(const fs::path& file) {
  const YAML::Node root = loadOpenCvYaml(file);
  const auto model = root["distortion_model"] ? root["distortion_model"].as<std::string>() : "";
  if (model != "radial-tangential" && model != "radtan") {
    throw DatasetError(file.string() + ": distortion_model '" + model +
                       "' not supported (need radial-tangential)");
  }
  const auto k = numbers(root, "intrinsics", 4, file);
  const auto d = numbers(root, "distortion_coefficients", 4, file);
  const auto res = numbers(root, "resolution", 2, file);
  const auto T = numbers(root, "T_BS", 16, file);
  AslCamera cam;
  cam.K = cv::Matx33d(k[0], 0, k[2], 0, k[1], k[3], 0, 0, 1);
  cam.distortion = cv::Vec4d(d[0], d[1], d[2], d[3]);
  cam.size = cv::Size(static_cast<int>(res[0]), static_cast<int>(res[1]));
  cam.T_b_c = transformFromRowMajor(T);
  if (k[0] <= 0 || k[1] <= 0 || cam.size.width <= 0 || cam.size.height <= 0) {
    throw DatasetError(file.string() + ": intrinsics/resolution must be positive");
  }
  const Eigen::Matrix3d C = cam.T_b_c.linear();
  if ((C * C.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-4) {
    throw DatasetError(file.string() + ": T_BS rotation is not orthonormal");
  }
  return cam;
}

StereoRectification rectifyStereo(const AslCamera& left, const AslCamera& right,
                                  const std::string& source) {
  if (left.size != right.size) throw DatasetError(source + ": cam0 and cam1 resolutions differ");
  const geometry::Transform T_c1_c0 = right.T_b_c.inverse() * left.T_b_c;
  cv::Matx33d R;
  cv::Vec3d t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = T_c1_c0.linear()(r, c);
    t[r] = T_c1_c0.translation()(r);
  }
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(left.K, left.distortion, right.K, right.distortion, left.size, R, t, R1, R2, P1,
                    P2, Q, cv::CALIB_ZERO_DISPARITY, 0.0, left.size);
  StereoRectification out;
  out.rig = {P1.at<double>(0, 0), P1.at<double>(1, 1), P1.at<double>(0, 2), P1.at<double>(1, 2),
             cv::norm(t),         left.size.width,     left.size.height};
  checkRig(out.rig, source);
  out.maps.raw_size = left.size;
  cv::initUndistortRectifyMap(left.K, left.distortion, R1, P1, left.size, CV_32FC1, out.maps.left_x,
                              out.maps.left_y);
  cv::initUndistortRectifyMap(right.K, right.distortion, R2, P2, right.size, CV_32FC1,
                              out.maps.right_x, out.maps.right_y);
  Eigen::Matrix3d C_r0_c0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) C_r0_c0(r, c) = R1.at<double>(r, c);
  }
  out.T_b_r0 = left.T_b_c * geometry::makeTransform(C_r0_c0.transpose(), geometry::Vec3::Zero());
  return out;
}

}  // namespace vtr::io
