#include "vtr/io/rig_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/stereo_dataset.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

class RigReader {
 public:
  RigReader(const fs::path& file, YAML::Node root) : file_(file.string()), root_(root) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw DatasetError(file_ + ": key '" + key + "': " + problem);
  }

  YAML::Node node(const std::string& group, const std::string& key) const {
    const std::string name = group.empty() ? key : group + "." + key;
    const YAML::Node parent = group.empty() ? root_ : root_[group];
    if (!parent || !parent.IsMap()) fail(group, "missing or not a map");
    const YAML::Node n = parent[key];
    if (!n) fail(name, "missing");
    return n;
  }

  template <typename T>
  T get(const std::string& group, const std::string& key, const char* type) const {
    const YAML::Node n = node(group, key);
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(group.empty() ? key : group + "." + key, std::string("must be ") + type);
    }
  }

  double positive(const std::string& group, const std::string& key) const {
    const double v = get<double>(group, key, "a number");
    if (!std::isfinite(v) || v <= 0.0) {
      fail(group.empty() ? key : group + "." + key, "must be > 0, got " + std::to_string(v));
    }
    return v;
  }

  std::optional<geometry::Transform> mount() const {
    if (!root_["T_v_c"]) return std::nullopt;
    const auto m = get<std::vector<double>>("", "T_v_c", "a list of 16 numbers");
    if (m.size() != 16) fail("T_v_c", "needs 16 numbers, has " + std::to_string(m.size()));
    Eigen::Matrix4d M;
    for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = m[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d C = M.topLeftCorner<3, 3>();
    const bool rigid = (C * C.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                       C.determinant() > 0 &&
                       (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() < 1e-12;
    if (!rigid)
      fail("T_v_c", "not a rigid transform (rotation not orthonormal or last row != 0 0 0 1)");
    geometry::Transform T;
    T.matrix() = M;
    return T;
  }

 private:
  std::string file_;
  YAML::Node root_;
};

YAML::Node parse(const fs::path& file) {
  requireFile(file, "rig");
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw DatasetError(file.string() + ": not valid YAML: " + e.what());
  }
}

}  // namespace

camera::StereoRig loadRigFile(const fs::path& file, std::optional<geometry::Transform>* T_v_c_out) {
  const YAML::Node root = parse(file);
  const RigReader r(file, root);
  if (!root.IsMap()) r.fail("vtr_stereo_rig", "missing (file is not a YAML map)");
  const int version = r.get<int>("", "vtr_stereo_rig", "an integer format version");
  if (version != 1) r.fail("vtr_stereo_rig", "unsupported version " + std::to_string(version));
  camera::StereoRig rig;
  rig.width = r.get<int>("image", "width", "an integer");
  rig.height = r.get<int>("image", "height", "an integer");
  if (rig.width <= 0) r.fail("image.width", "must be > 0");
  if (rig.height <= 0) r.fail("image.height", "must be > 0");
  rig.fx = r.positive("intrinsics", "fx");
  rig.fy = r.positive("intrinsics", "fy");
  rig.cx = r.get<double>("intrinsics", "cx", "a number");
  rig.cy = r.get<double>("intrinsics", "cy", "a number");
  rig.baseline = r.positive("", "baseline");
  checkRig(rig, file.string());
  const auto mount = r.mount();
  if (T_v_c_out) *T_v_c_out = mount;
  return rig;
}

void saveRigFile(const fs::path& file, const camera::StereoRig& rig,
                 const std::optional<geometry::Transform>& T_v_c) {
  checkRig(rig, file.string());
  std::ofstream out(file);
  if (!out) throw DatasetError(file.string() + ": cannot open for writing");
  out.precision(17);
  out << "vtr_stereo_rig: 1\n"
      << "image: {width: " << rig.width << ", height: " << rig.height << "}\n"
      << "intrinsics: {fx: " << rig.fx << ", fy: " << rig.fy << ", cx: " << rig.cx
      << ", cy: " << rig.cy << "}\n"
      << "baseline: " << rig.baseline << "\n";
  if (T_v_c) {
    out << "T_v_c: [";
    for (int i = 0; i < 16; ++i) out << (i ? ", " : "") << T_v_c->matrix()(i / 4, i % 4);
    out << "]\n";
  }
  if (!out) throw DatasetError(file.string() + ": write failed");
}

}  // namespace vtr::io
