#include "vtr/localization/feature_grid.hpp"

#include <algorithm>
#include <cmath>

namespace vtr::localization {

FeatureGrid::FeatureGrid(const vision::StereoFrame& frame, int width, int height, double cell_px)
    : cell_(std::max(cell_px, 1.0)),
      cols_(std::max(1, static_cast<int>(std::ceil(width / cell_)))),
      rows_(std::max(1, static_cast<int>(std::ceil(height / cell_)))),
      start_(static_cast<std::size_t>(cols_ * rows_) + 1, 0),
      entries_(frame.size()) {
  // Counting sort by cell: count, prefix sums, place.
  std::vector<std::uint32_t> cell_of(frame.size());
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const auto& o = frame.features[i].obs;
    cell_of[i] = static_cast<std::uint32_t>(row(o.v) * cols_ + col(o.u));
    ++start_[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const auto& o = frame.features[i].obs;
    entries_[next[cell_of[i]]++] = {static_cast<float>(o.u), static_cast<float>(o.v),
                                    static_cast<float>(o.d), static_cast<int>(i)};
  }
}

int FeatureGrid::col(double u) const {
  if (!(u > 0.0)) return 0;  // also NaN
  return std::min(static_cast<int>(u / cell_), cols_ - 1);
}

int FeatureGrid::row(double v) const {
  if (!(v > 0.0)) return 0;
  return std::min(static_cast<int>(v / cell_), rows_ - 1);
}

}  // namespace vtr::localization
