#include "vtr/io/euroc_calibration.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "vtr/io/dataset_files.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

/// yaml-cpp rejects OpenCV's "%YAML:1.0" directive: drop it.
YAML::Node loadOpenCvYaml(const fs::path& file) {
  requireFile(file, "camera calibration");
  std::istringstream in(readText(file, "camera calibration", kMaxSettingsFileBytes));
  std::string text;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with("%YAML")) text += line + "\n";
  }
  return parseYaml(text, file);
}

/// The node of `key` (T_BS: its `data`), which must be there.
YAML::Node valueOf(const YAML::Node& root, const std::string& key, const fs::path& file) {
  const YAML::Node node = root[key];
  if (!node) throw DatasetError(file.string() + ": missing key '" + key + "'");
  if (key != "T_BS") return node;
  if (!node.IsMap() || !node["data"])
    throw DatasetError(file.string() + ": key 'T_BS' has no 'data' list");
  return node["data"];
}

/// The `count` finite numbers of `key`.
std::vector<double> numbers(const YAML::Node& root, const std::string& key, std::size_t count,
                            const fs::path& file) {
  const YAML::Node node = valueOf(root, key, file);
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
  for (const double x : v)
    if (!std::isfinite(x))
      throw DatasetError(file.string() + ": key '" + key + "' holds a number that is not finite");
  return v;
}

std::string distortionModel(const YAML::Node& root, const fs::path& file) {
  const YAML::Node node = root["distortion_model"];
  if (!node) return "";
  if (!node.IsScalar())
    throw DatasetError(file.string() + ": key 'distortion_model' is not a name");
  return node.Scalar();
}

}  // namespace

AslCamera readAslCamera(const fs::path& file) {
  const YAML::Node root = loadOpenCvYaml(file);
  if (!root.IsMap())
    throw DatasetError(file.string() + ": not a camera calibration (the file is not a YAML map)");
  const std::string model = distortionModel(root, file);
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
  cam.size = cv::Size(imageSidePx(res[0], "key 'resolution' width", file),
                      imageSidePx(res[1], "key 'resolution' height", file));
  cam.T_b_c = transformFromRowMajor(T);
  if (k[0] <= 0 || k[1] <= 0) {
    throw DatasetError(file.string() + ": intrinsics fu and fv must be > 0");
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
  camera::RawStereo raw;
  raw.size = left.size;
  raw.left = {left.K,
              {left.distortion[0], left.distortion[1], left.distortion[2], left.distortion[3]}};
  raw.right = {
      right.K,
      {right.distortion[0], right.distortion[1], right.distortion[2], right.distortion[3]}};
  raw.T_r_l = right.T_b_c.inverse() * left.T_b_c;
  camera::RectifiedStereo rectified;
  try {
    rectified = camera::rectify(raw, source);
  } catch (const std::invalid_argument& e) {
    throw DatasetError(e.what());
  }
  StereoRectification out;
  out.rig = rectified.rig;
  out.raw = rectified.raw;
  out.maps = camera::rectifyMaps(out.raw, out.rig);
  out.T_b_r0 =
      left.T_b_c * geometry::makeTransform(out.raw.C_lr_l.transpose(), geometry::Vec3::Zero());
  return out;
}

}  // namespace vtr::io
