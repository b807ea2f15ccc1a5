#pragma once
// Test helper: a few frames of a small textured stereo pair in memory (an io::StereoDataset
// with a rig, a mount and ground truth), for bags that are written only to be refused.
#include <cstddef>
#include <memory>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::rosbag_io::testing {

/// `frames` frames 0.1 s apart of 64x48 images, the right one shifted 4 px.
std::unique_ptr<io::StereoDataset> tinyDataset(std::size_t frames = 5);

}  // namespace vtr::rosbag_io::testing
