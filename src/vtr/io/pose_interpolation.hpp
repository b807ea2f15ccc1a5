#pragma once
// Ground truth sampled at its own rate, brought to image times: linear
// interpolation of the position and slerp of the rotation between the two
// bracketing samples. A query before the first sample, after the last, or
// inside a gap longer than `max_gap` seconds gets nullopt.
#include <optional>
#include <vector>

#include "vtr/io/trajectory_io.hpp"

namespace vtr::io {

/// `samples` must be sorted by time.
std::vector<std::optional<geometry::Transform>> interpolatePoses(
    const std::vector<StampedPose>& samples, const std::vector<double>& times, double max_gap);

}  // namespace vtr::io
