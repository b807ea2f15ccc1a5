#pragma once
// Spreads keypoints over the image: a grid of cells, the strongest few per cell.
#include <opencv2/core/types.hpp>
#include <vector>

namespace vtr::vision {

struct GridConfig {
  int cols = 16;
  int rows = 6;
  int per_cell = 20;
  /// A cell the detector leaves with fewer keypoints gets FAST corners of its own up to
  /// this many (cell_fill.hpp); 0 = off.
  int fill_per_cell = 5;
  int fill_threshold = 7;  ///< FAST threshold of the fill (grey levels)
};

/// The cell (row-major index) of `grid` that image point `pt` falls in; points outside
/// the image go to the nearest cell.
int gridCell(const cv::Point2f& pt, int width, int height, const GridConfig& grid);

/// Indices of the kept keypoints (strongest response first within a cell).
std::vector<int> bucketKeypoints(const std::vector<cv::KeyPoint>& keypoints, int width, int height,
                                 const GridConfig& config);

}  // namespace vtr::vision
