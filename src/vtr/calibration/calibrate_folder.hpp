#pragma once
// vtr calibrate's pipeline: a folder of stereo pairs of a board in, a
// calibrated and rectified stereo rig out, with what happened to every pair.
//
//   pairs (image_pairs.hpp) -> board corners in both images (board.hpp)
//     -> corners both cameras saw -> calibrateStereo (stereo_calibrator.hpp)
//     -> checks of the result on the board corners (rectified rows, square size)
#include <filesystem>
#include <string>
#include <vector>

#include "vtr/calibration/board.hpp"
#include "vtr/calibration/image_pairs.hpp"
#include "vtr/calibration/stereo_calibrator.hpp"

namespace vtr::calibration {

struct PairDetection {
  ImagePair pair;
  BoardDetection left, right;
  bool used = false;
  std::string problem;  ///< why the pair was not used ("board not found in the right image")
};

/// The calibration judged on its own board corners, rectified with the result.
struct BoardCheck {
  std::size_t corners = 0;
  double median_row_offset = 0.0;  ///< px, median |v_left - v_right| after rectification
  double max_row_offset = 0.0;     ///< px
  double square = 0.0;             ///< m, median adjacent-corner distance triangulated with the rig
};

struct CalibrationRun {
  cv::Size image_size;
  std::vector<PairDetection> detections;  ///< every pair of the folder, in order
  StereoCalibration calibration;
  BoardCheck check;
};

/// Runs the whole calibration; throws CalibrationError naming the folder, the
/// file or the pairs (no images, no board found anywhere, too few or
/// degenerate views, left/right mismatches, sizes that differ).
CalibrationRun calibrateFolder(const std::filesystem::path& dir, const BoardConfig& board,
                               bool side_by_side, const CalibrationConfig& config = {});

/// Rectifies the corners of the pairs with `rectified` and triangulates them.
BoardCheck checkOnBoards(const camera::RectifiedStereo& rectified,
                         const std::vector<PairObservation>& pairs, double square);

}  // namespace vtr::calibration
