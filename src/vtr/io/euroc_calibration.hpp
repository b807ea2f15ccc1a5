#pragma once
// EuRoC / ASL camera calibration (mav0/camN/sensor.yaml: pinhole intrinsics,
// radial-tangential distortion, T_BS = pose of the sensor in the body frame)
// and the stereo rectification of a raw pair (camera/raw_stereo.hpp:
// cv::stereoRectify with CALIB_ZERO_DISPARITY, alpha 0, once; maps for
// cv::remap per frame).
//
// Rectified left camera r0: p_r0 = R_rect0 * p_c0, so T_b_r0 = T_b_c0 * [R_rect0^T | 0].
#include <filesystem>
#include <opencv2/core.hpp>

#include "vtr/camera/raw_stereo.hpp"
#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/io/file_stereo_dataset.hpp"

namespace vtr::io {

struct AslCamera {
  cv::Matx33d K;
  cv::Vec4d distortion;  ///< k1 k2 p1 p2
  cv::Size size;
  geometry::Transform T_b_c = geometry::Transform::Identity();
};

/// Reads a sensor.yaml; throws DatasetError naming the file and the key.
AslCamera readAslCamera(const std::filesystem::path& sensor_yaml);

struct StereoRectification {
  camera::StereoRig rig;     ///< of the rectified images
  camera::RawStereo raw;     ///< both cameras, extrinsics and rectifying rotations
  camera::StereoRemap maps;  ///< raw -> rectified
  geometry::Transform T_b_r0 = geometry::Transform::Identity();  ///< rectified left in body
};

/// Rectifies cam0/cam1 (left/right); throws DatasetError naming `source`.
StereoRectification rectifyStereo(const AslCamera& left, const AslCamera& right,
                                  const std::string& source);

}  // namespace vtr::io
