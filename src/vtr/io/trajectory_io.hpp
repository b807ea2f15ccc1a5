#pragma once
// Trajectory files, one pose per line (docs/data-formats.md):
//   KITTI: 12 numbers, the row-major 3x4 matrix [C | r] of T_w_c (no time);
//   TUM:   "t tx ty tz qx qy qz qw" (time in seconds, unit quaternion last-w).
// Blank lines and lines starting with '#' are skipped. Readers reject a
// malformed line with "<file>:<line>: <problem>" (std::runtime_error).
#include <filesystem>
#include <optional>
#include <vector>

#include "vtr/geometry/se3.hpp"

namespace vtr::io {

enum class TrajectoryFormat { kKitti, kTum };

struct StampedPose {
  double t = 0.0;  ///< seconds (0 for KITTI files, which carry no time)
  geometry::Transform T = geometry::Transform::Identity();
};

/// Writes poses with 17 significant digits (exact round trip to ~1e-15).
void writeTrajectory(const std::filesystem::path& file, const std::vector<StampedPose>& poses,
                     TrajectoryFormat format);

/// Reads a trajectory; throws std::runtime_error naming file:line on bad input.
std::vector<StampedPose> readTrajectory(const std::filesystem::path& file, TrajectoryFormat format);

/// Guesses the format from the first data line (12 numbers: KITTI, 8: TUM).
std::optional<TrajectoryFormat> detectTrajectoryFormat(const std::filesystem::path& file);

/// "kitti" / "tum" <-> enum; parse throws std::invalid_argument on other names.
TrajectoryFormat parseTrajectoryFormat(const std::string& name);
const char* toString(TrajectoryFormat format);

}  // namespace vtr::io
