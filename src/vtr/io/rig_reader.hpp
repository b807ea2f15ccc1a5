#pragma once
// Checked access to the keys of a parsed rig file (rig_file.hpp): keys are
// dotted paths ("raw.left.intrinsics.fx") and every failure throws
// DatasetError "<file>: key '<key>': <problem>".
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "vtr/geometry/se3.hpp"

namespace vtr::io {

class RigReader {
 public:
  RigReader(const std::filesystem::path& file, YAML::Node root);

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  bool has(const std::string& key) const;
  /// The node at `key`; its parent must be a map ("missing or not a map").
  YAML::Node node(const std::string& key) const;

  template <typename T>
  T get(const std::string& key, const char* type) const {
    const YAML::Node n = node(key);
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, std::string("must be ") + type);
    }
  }

  /// A finite number > 0.
  double positive(const std::string& key) const;
  /// A finite number.
  double number(const std::string& key) const;
  /// A list of finite numbers whose count is one of `counts`.
  std::vector<double> numbers(const std::string& key,
                              std::initializer_list<std::size_t> counts) const;
  /// 16 numbers, row-major 4x4, a rigid transform.
  geometry::Transform rigid(const std::string& key) const;
  /// 9 numbers, row-major 3x3, a rotation.
  geometry::Mat3 rotation(const std::string& key) const;
  /// Fails on a key of the map at `group` that is not in `allowed`.
  void onlyKeys(const std::string& group, std::initializer_list<const char*> allowed) const;

 private:
  std::string file_;
  YAML::Node root_;
};

}  // namespace vtr::io
