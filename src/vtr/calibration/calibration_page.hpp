#pragma once
// The PNG page vtr calibrate writes beside the rig file, to look at before
// trusting a calibration:
//
//   +---------------------------------------------------------------+
//   | summary: pairs used, RMS, baseline, rectified focal length    |
//   | [left|right] [left|right] [left|right]   every pair, corners  |
//   |   01 L 0.21 R 0.24 px   10 board not found in the right image |
//   | [ rectified left        |  rectified right       ]            |
//   |   with horizontal lines: a point must sit on the same line    |
//   +---------------------------------------------------------------+
//
// Composed with OpenCV (imgproc drawing, imgcodecs PNG).
#include <filesystem>
#include <opencv2/core.hpp>

#include "vtr/calibration/calibrate_folder.hpp"

namespace vtr::calibration {

/// The page as a BGR image.
cv::Mat drawCalibrationPage(const CalibrationRun& run, const BoardConfig& board);

/// Draws the page and writes it as PNG; throws CalibrationError naming the file.
void writeCalibrationPage(const std::filesystem::path& file, const CalibrationRun& run,
                          const BoardConfig& board);

}  // namespace vtr::calibration
