#include "vtr/vision/grid_bucketing.hpp"

#include <algorithm>
#include <numeric>

namespace vtr::vision {

std::vector<int> bucketKeypoints(const std::vector<cv::KeyPoint>& keypoints, int width, int height,
                                 const GridConfig& config) {
  std::vector<int> order(keypoints.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return keypoints[a].response > keypoints[b].response; });
  const int cells = config.cols * config.rows;
  std::vector<int> count(cells, 0);
  std::vector<int> kept;
  kept.reserve(std::min<std::size_t>(keypoints.size(), cells * config.per_cell));
  for (int i : order) {
    const cv::Point2f& pt = keypoints[i].pt;
    const int cx = std::clamp(static_cast<int>(pt.x * config.cols / width), 0, config.cols - 1);
    const int cy = std::clamp(static_cast<int>(pt.y * config.rows / height), 0, config.rows - 1);
    int& n = count[cy * config.cols + cx];
    if (n < config.per_cell) {
      ++n;
      kept.push_back(i);
    }
  }
  return kept;
}

}  // namespace vtr::vision
