#include "vtr/io/rig_reader.hpp"

#include <cmath>
#include <sstream>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::io {
namespace {

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream in(key);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

std::string join(const std::vector<std::string>& parts, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) out += (i ? "." : "") + parts[i];
  return out;
}

}  // namespace

RigReader::RigReader(const std::filesystem::path& file, YAML::Node root)
    : file_(file.string()), root_(root) {}

void RigReader::fail(const std::string& key, const std::string& problem) const {
  throw DatasetError(file_ + ": key '" + key + "': " + problem);
}

bool RigReader::has(const std::string& key) const {
  // Nodes are only copy-constructed: YAML::Node::operator= would write into the tree.
  std::vector<YAML::Node> chain{root_};
  for (const std::string& part : split(key)) {
    const YAML::Node& current = chain.back();
    if (!current.IsMap() || !current[part]) return false;
    chain.push_back(current[part]);
  }
  return true;
}

YAML::Node RigReader::node(const std::string& key) const {
  const auto parts = split(key);
  std::vector<YAML::Node> chain{root_};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const YAML::Node& current = chain.back();
    if (!current.IsMap()) fail(join(parts, i), "missing or not a map");
    const YAML::Node child = current[parts[i]];
    if (!child)
      fail(join(parts, i + 1), i + 1 == parts.size() ? "missing" : "missing or not a map");
    chain.push_back(child);
  }
  return chain.back();
}

double RigReader::number(const std::string& key) const {
  const double v = get<double>(key, "a number");
  if (!std::isfinite(v)) fail(key, "must be a finite number");
  return v;
}

double RigReader::positive(const std::string& key) const {
  const double v = get<double>(key, "a number");
  if (!std::isfinite(v) || v <= 0.0) fail(key, "must be > 0, got " + std::to_string(v));
  return v;
}

std::vector<double> RigReader::numbers(const std::string& key,
                                       std::initializer_list<std::size_t> counts) const {
  const auto v = get<std::vector<double>>(key, "a list of numbers");
  bool count_ok = false;
  std::string allowed;
  for (std::size_t c : counts) {
    count_ok = count_ok || v.size() == c;
    allowed += (allowed.empty() ? "" : ", ") + std::to_string(c);
  }
  if (!count_ok) fail(key, "needs " + allowed + " numbers, has " + std::to_string(v.size()));
  for (double x : v) {
    if (!std::isfinite(x)) fail(key, "holds a number that is not finite");
  }
  return v;
}

geometry::Transform RigReader::rigid(const std::string& key) const {
  const auto m = numbers(key, {16});
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = m[static_cast<std::size_t>(i)];
  const Eigen::Matrix3d C = M.topLeftCorner<3, 3>();
  const bool rigid = (C * C.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                     C.determinant() > 0 &&
                     (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() < 1e-12;
  if (!rigid) fail(key, "not a rigid transform (rotation not orthonormal or last row != 0 0 0 1)");
  geometry::Transform T;
  T.matrix() = M;
  return T;
}

geometry::Mat3 RigReader::rotation(const std::string& key) const {
  const auto m = numbers(key, {9});
  geometry::Mat3 C;
  for (int i = 0; i < 9; ++i) C(i / 3, i % 3) = m[static_cast<std::size_t>(i)];
  if ((C * C.transpose() - geometry::Mat3::Identity()).norm() > 1e-6 || C.determinant() <= 0)
    fail(key, "not a rotation matrix (not orthonormal with determinant +1)");
  return C;
}

void RigReader::onlyKeys(const std::string& group,
                         std::initializer_list<const char*> allowed) const {
  const YAML::Node n = node(group);
  if (!n.IsMap()) fail(group, "must be a map");
  for (const auto& entry : n) {
    if (!entry.first.IsScalar()) fail(group + ".?", "a key must be a plain name");
    const std::string& name = entry.first.Scalar();
    bool known = false;
    for (const char* a : allowed) known = known || name == a;
    if (!known) fail(group + "." + name, "unknown key");
  }
}

}  // namespace vtr::io
