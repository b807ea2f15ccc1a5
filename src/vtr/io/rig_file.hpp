#pragma once
// Our stereo-rig file, rig.yaml (docs/data-formats.md):
//
//   vtr_stereo_rig: 1            # format version
//   image: {width: 640, height: 480}
//   intrinsics: {fx: 400.0, fy: 400.0, cx: 320.0, cy: 240.0}   # rectified
//   baseline: 0.24               # metres
//   T_v_c: [16 numbers, row-major 4x4]   # optional camera mount in the vehicle frame
//
// The loader validates every key and throws DatasetError "<file>: key '<key>': <problem>"
// (missing key, wrong type, non-positive focal length or baseline, non-rigid T_v_c).
#include <filesystem>
#include <optional>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::io {

/// Reads and validates a rig file; the mount goes to *T_v_c_out when asked for
/// (nullopt when the file has none).
camera::StereoRig loadRigFile(const std::filesystem::path& file,
                              std::optional<geometry::Transform>* T_v_c_out = nullptr);

/// Writes a rig file (exact to 17 significant digits); throws on an invalid rig.
void saveRigFile(const std::filesystem::path& file, const camera::StereoRig& rig,
                 const std::optional<geometry::Transform>& T_v_c = std::nullopt);

}  // namespace vtr::io
