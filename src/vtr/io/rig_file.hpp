#pragma once
// Our stereo-rig file, rig.yaml (docs/data-formats.md):
//
//   vtr_stereo_rig: 1            # format version
//   image: {width: 640, height: 480}
//   intrinsics: {fx: 400.0, fy: 400.0, cx: 320.0, cy: 240.0}   # rectified
//   baseline: 0.24               # metres
//   T_v_c: [16 numbers, row-major 4x4]   # optional camera mount in the vehicle frame
//   raw:                         # optional: the images on disk are raw (vtr calibrate writes it)
//     image: {width: 640, height: 480}
//     left:  {intrinsics: {fx, fy, cx, cy}, distortion: [k1, k2, p1, p2, k3], C_rect_raw: [9]}
//     right: {intrinsics: {fx, fy, cx, cy}, distortion: [...], C_rect_raw: [9]}
//     T_r_l: [16 numbers]        # raw left camera in the raw right camera (p_r = T_r_l p_l)
//   frames: side-by-side         # optional: one image per frame, left half | right half
//
// The first block is the rectified rig every reader hands out. With `raw`, the
// recording's images are as the cameras gave them and readers undistort and
// rectify them (camera/raw_stereo.hpp: C_rect_raw are stereoRectify's R1, R2).
// The loader validates every key and throws DatasetError "<file>: key '<key>':
// <problem>" (missing key, wrong type, non-positive focal length or baseline,
// non-rigid T_v_c, unknown key in `raw`, a rectification that does not match
// the raw extrinsics).
#include <filesystem>
#include <optional>

#include "vtr/camera/raw_stereo.hpp"
#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::io {

/// How a recording stores a stereo frame.
enum class FrameLayout {
  kSeparate,    ///< left/%06d.png and right/%06d.png
  kSideBySide,  ///< stereo/%06d.png, twice as wide: left half, right half
};

/// Everything a rig file holds.
struct RigFile {
  RigFile() = default;
  explicit RigFile(const camera::StereoRig& rectified,
                   const std::optional<geometry::Transform>& mount = std::nullopt)
      : rig(rectified), T_v_c(mount) {}

  camera::StereoRig rig;  ///< of the rectified images
  std::optional<geometry::Transform> T_v_c;
  std::optional<camera::RawStereo> raw;  ///< set when the images on disk are raw
  FrameLayout frames = FrameLayout::kSeparate;

  /// Size of one camera's image as stored (raw size when raw, else the rig's).
  cv::Size storedImageSize() const;
};

/// Reads and validates a rig file with all its optional sections.
RigFile readRigFile(const std::filesystem::path& file);

/// Writes a rig file (each number as the shortest text that reads back exactly,
/// std::to_chars); throws on an invalid rig
/// or a raw section that does not rectify to the rig.
void writeRigFile(const std::filesystem::path& file, const RigFile& rig_file);

/// Reads and validates a rig file; the mount goes to *T_v_c_out when asked for
/// (nullopt when the file has none).
camera::StereoRig loadRigFile(const std::filesystem::path& file,
                              std::optional<geometry::Transform>* T_v_c_out = nullptr);

/// Writes a rig file without raw calibration.
void saveRigFile(const std::filesystem::path& file, const camera::StereoRig& rig,
                 const std::optional<geometry::Transform>& T_v_c = std::nullopt);

}  // namespace vtr::io
