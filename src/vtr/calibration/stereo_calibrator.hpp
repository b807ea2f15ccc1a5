#pragma once
// Stereo calibration from board corners seen by both cameras (Zhang, IEEE PAMI
// 2000, for each camera; then a joint refinement of both cameras and their
// relative pose; Bouguet's rectification):
//
//   1. cv::calibrateCamera per camera: intrinsics, distortion, board poses.
//   2. the views must be varied enough (view_checks.hpp), else CalibrationError.
//   3. cv::stereoCalibrate from those (CALIB_USE_INTRINSIC_GUESS): both cameras
//      and T_r_l refined together; per-pair reprojection RMS.
//   4. sanity: the right camera is to the right, the two look the same way.
//   5. camera::rectify (cv::stereoRectify, alpha 0): the rectified rig.
//
// Each pair also gives its own baseline from the two board poses of step 1
// (|t| of T_r_b T_l_b^-1): their spread shows how well the baseline is
// determined independently of the joint fit.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vtr/calibration/view_checks.hpp"
#include "vtr/camera/raw_stereo.hpp"

namespace vtr::calibration {

/// The board corners of one pair that both cameras saw.
struct PairObservation {
  std::string name;
  std::vector<cv::Point3f> board;  ///< board frame, metres
  std::vector<cv::Point2f> left, right;
};

struct CalibrationConfig {
  SpreadLimits limits;
  /// 5: k1 k2 p1 p2 k3 (OpenCV's default model); 4: k3 fixed at 0 (narrow lenses, few views).
  int distortion_coefficients = 5;
  double alpha = 0.0;              ///< stereoRectify: 0 keeps only valid pixels
  double max_rotation_deg = 30.0;  ///< between the two cameras' optical axes
};

struct PairResult {
  std::string name;
  double rms_left = 0.0, rms_right = 0.0;  ///< px, after the joint fit
  double baseline = 0.0;                   ///< m, from this pair's two board poses alone
};

struct StereoCalibration {
  camera::RectifiedStereo rectified;  ///< raw cameras, T_r_l, rectification and the rig
  double rms = 0.0;                   ///< px, cv::stereoCalibrate over all corners of both cameras
  double mono_rms_left = 0.0, mono_rms_right = 0.0;  ///< px, step 1
  std::vector<PairResult> pairs;
  ViewSpread spread;
};

/// Calibrates from pairs of `image_size` images; throws CalibrationError with
/// the reason (too few pairs, degenerate views, swapped or diverging cameras).
StereoCalibration calibrateStereo(const std::vector<PairObservation>& pairs, cv::Size image_size,
                                  const CalibrationConfig& config = {});

}  // namespace vtr::calibration
