#pragma once
// An estimated trajectory lined up with a dataset's frames, for comparing it with the
// dataset's ground truth (`vtr eval`): one pose per frame in order, or (TUM) by timestamp,
// within half a frame interval.
#include <optional>
#include <string>
#include <vector>

#include "vtr/io/stereo_dataset.hpp"
#include "vtr/io/trajectory_io.hpp"

namespace vtr::io {

/// One entry per dataset frame, empty where no pose matches. Throws std::runtime_error
/// naming `file` when the counts differ (KITTI) or a pose time matches no frame (TUM).
std::vector<std::optional<geometry::Transform>> associateWithFrames(
    const std::vector<StampedPose>& estimate, const StereoDataset& dataset, TrajectoryFormat format,
    const std::string& file);

}  // namespace vtr::io
