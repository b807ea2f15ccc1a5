#pragma once
// The text vtr calibrate prints: every pair with its reprojection error (or
// why it was not used), both cameras, the baseline with its per-pair spread,
// the rectified rig, and the checks on the board corners and the views.
#include <string>

#include "vtr/calibration/calibrate_folder.hpp"

namespace vtr::calibration {

std::string formatCalibration(const CalibrationRun& run, const BoardConfig& board);

}  // namespace vtr::calibration
