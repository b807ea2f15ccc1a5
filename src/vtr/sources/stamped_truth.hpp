#pragma once
// Ground-truth camera poses of a recording, looked up by timestamp (within 1 ms).
#include <optional>
#include <utility>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/io/stereo_dataset.hpp"

namespace vtr::sources {

class StampedTruth {
 public:
  /// Empty when the recording has no 6-DoF ground truth.
  explicit StampedTruth(const io::StereoDataset& data);
  /// `truth` (one entry per frame of `data`, e.g. put in another recording's frame) by
  /// `data`'s timestamps; empty for nothing or translation-only truth.
  StampedTruth(const io::StereoDataset& data, const std::optional<io::GroundTruth>& truth);
  bool empty() const { return poses_.empty(); }
  std::optional<geometry::Transform> at(double t) const;

 private:
  std::vector<std::pair<double, geometry::Transform>> poses_;
};

}  // namespace vtr::sources
