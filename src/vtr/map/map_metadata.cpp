#include "vtr/map/map_metadata.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace vtr::map {
namespace {

std::string exact(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

const std::string& require(const std::map<std::string, std::string>& rows, const std::string& key) {
  const auto it = rows.find(key);
  if (it == rows.end()) throw std::invalid_argument("metadata key '" + key + "' is missing");
  return it->second;
}

std::vector<double> numbers(const std::map<std::string, std::string>& rows, const std::string& key,
                            std::size_t count) {
  const std::string& text = require(rows, key);
  std::vector<double> values;
  const char* p = text.data();
  const char* end = text.data() + text.size();
  while (p < end) {
    while (p < end && *p == ' ') ++p;
    if (p == end) break;
    double v = 0.0;
    const auto result = std::from_chars(p, end, v);
    if (result.ec != std::errc() || !std::isfinite(v))
      throw std::invalid_argument("metadata key '" + key + "' is not a list of numbers: " + text);
    values.push_back(v);
    p = result.ptr;
  }
  if (values.size() != count)
    throw std::invalid_argument("metadata key '" + key + "' has " + std::to_string(values.size()) +
                                " numbers, expected " + std::to_string(count));
  return values;
}

double number(const std::map<std::string, std::string>& rows, const std::string& key) {
  return numbers(rows, key, 1).front();
}

/// A whole number in [lo, hi], checked before it becomes an int.
int integer(const std::map<std::string, std::string>& rows, const std::string& key, int lo,
            int hi) {
  const double v = number(rows, key);
  if (!(v >= lo && v <= hi && v == std::floor(v)))
    throw std::invalid_argument("metadata key '" + key + "' must be an integer in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                rows.at(key));
  return static_cast<int>(v);
}

/// The camera mount: a rigid transform (orthonormal rotation, last row 0 0 0 1).
geometry::Transform mount(const std::map<std::string, std::string>& rows) {
  const std::vector<double> v = numbers(rows, "T_v_c", 16);
  geometry::Transform T;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T.matrix()(r, c) = v[static_cast<std::size_t>(4 * r + c)];
  const geometry::Mat3 C = T.linear();
  const bool rigid = (C * C.transpose() - geometry::Mat3::Identity()).norm() < 1e-6 &&
                     C.determinant() > 0.0 &&
                     (T.matrix().row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() == 0.0;
  if (!rigid)
    throw std::invalid_argument(
        "metadata key 'T_v_c' is not a rigid transform (rotation not orthonormal or last row "
        "not 0 0 0 1)");
  return T;
}

}  // namespace

std::map<std::string, std::string> toKeyValues(const MapMetadata& m) {
  std::map<std::string, std::string> rows;
  rows["rig.fx"] = exact(m.rig.fx);
  rows["rig.fy"] = exact(m.rig.fy);
  rows["rig.cx"] = exact(m.rig.cx);
  rows["rig.cy"] = exact(m.rig.cy);
  rows["rig.baseline"] = exact(m.rig.baseline);
  rows["rig.width"] = std::to_string(m.rig.width);
  rows["rig.height"] = std::to_string(m.rig.height);
  std::ostringstream T;
  for (int i = 0; i < 16; ++i) T << (i > 0 ? " " : "") << exact(m.T_v_c.matrix()(i / 4, i % 4));
  rows["T_v_c"] = T.str();
  rows["feature_type"] = vision::toString(m.feature_type);
  rows["descriptor_bytes"] = std::to_string(m.descriptor_bytes);
  rows["config"] = m.config;
  rows["created_utc"] = m.created_utc;
  rows["source"] = m.source;
  rows["state"] = m.state;
  rows["completed_utc"] = m.completed_utc;
  return rows;
}

MapMetadata fromKeyValues(const std::map<std::string, std::string>& rows) {
  MapMetadata m;
  m.rig.fx = number(rows, "rig.fx");
  m.rig.fy = number(rows, "rig.fy");
  m.rig.cx = number(rows, "rig.cx");
  m.rig.cy = number(rows, "rig.cy");
  m.rig.baseline = number(rows, "rig.baseline");
  m.rig.width = integer(rows, "rig.width", 1, camera::kMaxImageSidePx);
  m.rig.height = integer(rows, "rig.height", 1, camera::kMaxImageSidePx);
  if (const auto error = camera::validationError(m.rig))
    throw std::invalid_argument("metadata key 'rig': invalid stereo calibration: " + *error);
  m.T_v_c = mount(rows);
  const std::string& type = require(rows, "feature_type");
  if (type == vision::toString(vision::FeatureType::kOrb))
    m.feature_type = vision::FeatureType::kOrb;
  else if (type == vision::toString(vision::FeatureType::kOrbUpright))
    m.feature_type = vision::FeatureType::kOrbUpright;
  else
    throw std::invalid_argument("metadata key 'feature_type' is '" + type +
                                "', expected 'orb' or 'orb-upright'");
  m.descriptor_bytes = integer(rows, "descriptor_bytes", 1, 256);
  m.config = require(rows, "config");
  m.created_utc = require(rows, "created_utc");
  m.source = require(rows, "source");
  m.state = require(rows, "state");
  const auto completed = rows.find("completed_utc");
  if (completed != rows.end()) m.completed_utc = completed->second;
  return m;
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

}  // namespace vtr::map
