#pragma once
// Is a stereo rig good enough for teach and repeat? Judged on a short
// recording of real motion, read as vtr reads it (rectified by the dataset
// reader), on frames spread over the recording:
//
//   row offset      dy of features matched across rows (row_offset.hpp):
//                   vtr's stereo matchers search one row, so a rectification
//                   error shows up as lost or wrong stereo points.
//   stereo points   what vtr's StereoExtractor gets per frame, the input of
//                   odometry and of the map.
//   disparities     their spread: a scene far for the baseline gives small
//                   disparities and poor depth (dz = z^2 / (f b) * sigma_d).
//
// The verdict is the worst of the three against RigCheckConfig's limits,
// with a sentence for each finding.
#include <string>
#include <vector>

#include "vtr/calibration/row_offset.hpp"
#include "vtr/io/stereo_dataset.hpp"

namespace vtr::calibration {

struct RigCheckConfig {
  std::size_t frames = 20;  ///< checked frames, spread evenly over the recording
  RowMatchConfig matching;
  double good_row_offset = 0.5;        ///< px, median |dy| up to this is good
  double poor_row_offset = 1.0;        ///< px, above this the rig must be recalibrated
  double good_stereo_points = 150;     ///< median per frame
  double poor_stereo_points = 40;      ///< odometry needs a few dozen inliers
  double good_median_disparity = 4.0;  ///< px
  double poor_median_disparity = 1.5;  ///< px
  double disparity_sigma = 0.5;        ///< px, for the depth precision
};

enum class Verdict { kGood, kMarginal, kBad };
const char* toString(Verdict v);

struct FrameCheck {
  std::size_t index = 0;
  std::size_t stereo_points = 0;
  std::size_t row_matches = 0;
  double median_abs_dy = 0.0;  ///< px
};

struct RigCheckReport {
  std::string dataset;
  camera::StereoRig rig;
  std::vector<FrameCheck> frames;
  std::size_t row_matches = 0;
  double median_dy = 0.0, median_abs_dy = 0.0, p90_abs_dy = 0.0;  ///< px, over all matches
  double dy_slope = 0.0;  ///< px of dy per 100 px of column (a roll between the cameras)
  double disparity_p5 = 0.0, disparity_median = 0.0, disparity_p95 = 0.0;  ///< px
  double median_stereo_points = 0.0;
  double depth_median = 0.0;            ///< m at the median disparity
  double depth_precision_median = 0.0;  ///< m, at that depth
  Verdict verdict = Verdict::kGood;
  std::vector<std::string> findings;  ///< one sentence each, worst first
};

/// Checks `config.frames` frames of `dataset`; throws DatasetError when a
/// frame cannot be read.
RigCheckReport checkRig(const io::StereoDataset& dataset, const RigCheckConfig& config = {});

/// Sets the verdict and the findings of a report from its figures.
void judgeRigCheck(RigCheckReport* report, const RigCheckConfig& config = {});

/// The report as text: figures, findings, and the verdict in words.
std::string formatRigCheck(const RigCheckReport& report);

}  // namespace vtr::calibration
