#pragma once
// Runs the stereo front end and visual odometry over a dataset (`vtr odometry`), and sums
// it up with the drift figures when the dataset has ground truth (eval/drift.hpp).
#include <string>
#include <vector>

#include "vtr/io/stereo_dataset.hpp"
#include "vtr/io/trajectory_io.hpp"
#include "vtr/navigation/front_end.hpp"
#include "vtr/odometry/frame_estimate.hpp"

namespace vtr::passes {

struct OdometryRun {
  std::vector<io::StampedPose> poses;  ///< T_o_c per frame
  std::vector<odometry::FrameEstimate> estimates;
  std::vector<double> detect_ms, stereo_ms, odometry_ms;
  std::size_t predicted = 0;
};

OdometryRun runOdometry(const io::StereoDataset& dataset, std::size_t max_frames,
                        bool show_progress, const navigation::FrontEndConfig& config = {});

/// Frames, tracked/predicted counts, cost by stage and, with ground truth,
/// the drift figures.
std::string formatOdometrySummary(const io::StereoDataset& dataset, const OdometryRun& run);

}  // namespace vtr::passes
