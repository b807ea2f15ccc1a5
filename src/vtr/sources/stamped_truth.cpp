#include "vtr/sources/stamped_truth.hpp"

#include <algorithm>

namespace vtr::sources {

StampedTruth::StampedTruth(const io::StereoDataset& data)
    : StampedTruth(data, data.groundTruth()) {}

StampedTruth::StampedTruth(const io::StereoDataset& data,
                           const std::optional<io::GroundTruth>& gt) {
  if (!gt || gt->translation_only) return;
  for (std::size_t i = 0; i < data.size() && i < gt->T_w_c.size(); ++i)
    if (gt->T_w_c[i]) poses_.push_back({data.timestamp(i), *gt->T_w_c[i]});
  std::sort(poses_.begin(), poses_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
}

std::optional<geometry::Transform> StampedTruth::at(double t) const {
  auto it = std::lower_bound(poses_.begin(), poses_.end(), t - 1e-3,
                             [](const auto& p, double v) { return p.first < v; });
  if (it == poses_.end() || it->first > t + 1e-3) return std::nullopt;
  return it->second;
}

}  // namespace vtr::sources
