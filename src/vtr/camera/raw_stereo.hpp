#pragma once
// A raw stereo pair as a calibration gives it (two distorted pinhole cameras
// and their relative pose) and its rectification to the StereoRig vtr works
// with, Bouguet's method as cv::stereoRectify implements it (Bradski & Kaehler,
// Learning OpenCV, ch. 12):
//
//          raw left  l --C_lr_l--> lr  rectified left     p_lr = C_lr_l p_l
//   T_r_l  |                        |  same orientation,  p_rr = p_lr - (b, 0, 0)
//          raw right r --C_rr_r--> rr  rectified right    p_rr = C_rr_r p_r
//
// p_r = T_r_l p_l are OpenCV's stereoCalibrate R, T; C_lr_l and C_rr_r are
// stereoRectify's R1, R2. Both rectified cameras have the rig's intrinsics
// (fx, fy, cx, cy) and image size, so consistency means
// C_rr_r C_r_l C_lr_l^T = I and C_rr_r t_r_l = (-b, 0, 0).
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::camera {

/// One distorted pinhole camera in OpenCV's model.
struct RawCamera {
  cv::Matx33d K = cv::Matx33d::eye();
  /// OpenCV order k1 k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4 [tx ty]]]]: 0, 4, 5, 8, 12 or 14 values.
  std::vector<double> distortion;
};

/// Two raw cameras of the same image size, their extrinsics and the rotations
/// that rectify them (identity until rectify() fills them in).
struct RawStereo {
  cv::Size size;  ///< of each raw image
  RawCamera left, right;
  geometry::Transform T_r_l = geometry::Transform::Identity();  ///< left camera in the right one
  geometry::Mat3 C_lr_l = geometry::Mat3::Identity();           ///< raw left -> rectified left
  geometry::Mat3 C_rr_r = geometry::Mat3::Identity();           ///< raw right -> rectified right
};

/// What is wrong with the raw cameras (size, focal length, principal point,
/// distortion count, non-finite values, non-rigid extrinsics), or nothing.
std::optional<std::string> validationError(const RawStereo& raw);

/// What is wrong with `rig` as the rectification of `raw` (rotations not
/// orthonormal, rectified cameras not parallel, baseline not along x, size
/// differs), or nothing. Tolerances: 1e-6 on rotations, 1e-6 relative on the
/// baseline.
std::optional<std::string> rectificationError(const RawStereo& raw, const StereoRig& rig);

struct RectifiedStereo {
  RawStereo raw;  ///< with C_lr_l, C_rr_r set
  StereoRig rig;  ///< the rectified rig, same image size as the raw images
};

/// cv::stereoRectify with CALIB_ZERO_DISPARITY; alpha 0 keeps only valid
/// pixels, 1 keeps every raw pixel. Throws std::invalid_argument naming
/// `source` when the cameras are invalid or the right camera is not to the
/// right of the left one.
RectifiedStereo rectify(const RawStereo& raw, const std::string& source, double alpha = 0.0);

/// Lookup tables for cv::remap of a stereo pair: out(x, y) = in(map_x(x, y), map_y(x, y)).
struct StereoRemap {
  cv::Size in_size, out_size;
  cv::Mat left_x, left_y, right_x, right_y;  ///< CV_32FC1 of out_size

  /// Remaps both images (bilinear, black outside the input).
  void apply(const cv::Mat& left_in, const cv::Mat& right_in, cv::Mat* left_out,
             cv::Mat* right_out) const;
};

/// Raw images -> rectified images of `rig` (cv::initUndistortRectifyMap).
StereoRemap rectifyMaps(const RawStereo& raw, const StereoRig& rig);

/// Rectified images of `rig` -> raw images, the inverse of rectifyMaps (raw
/// pixel grid through cv::undistortPoints): makes a raw recording from
/// rendered rectified images.
StereoRemap distortMaps(const RawStereo& raw, const StereoRig& rig);

}  // namespace vtr::camera
