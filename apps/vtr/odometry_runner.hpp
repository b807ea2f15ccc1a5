#pragma once
// Runs the stereo front end and visual odometry over a dataset, for the
// odometry and benchmark commands.
#include <string>
#include <vector>

#include "vtr/io/stereo_dataset.hpp"
#include "vtr/io/trajectory_io.hpp"
#include "vtr/odometry/frame_estimate.hpp"

namespace vtr::cli {

struct OdometryRun {
  std::vector<io::StampedPose> poses;  ///< T_o_c per frame
  std::vector<odometry::FrameEstimate> estimates;
  std::vector<double> detect_ms, stereo_ms, odometry_ms;
  std::size_t predicted = 0;
};

OdometryRun runOdometry(const io::StereoDataset& dataset, std::size_t max_frames,
                        bool show_progress);

/// Frames, tracked/predicted counts, cost by stage and, with ground truth,
/// the drift figures.
std::string formatOdometrySummary(const io::StereoDataset& dataset, const OdometryRun& run);

}  // namespace vtr::cli
