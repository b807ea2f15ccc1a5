#pragma once
// Fills the grid cells the detector left sparse. ORB keeps its strongest candidates
// over the whole image, so a view of strong texture (gravel in sunlight) leaves cells of
// weaker but stable texture (a wall, far terrain, a shaded slope) with nothing; those
// are the landmarks a change of the ground does not move. Each cell holding fewer than
// GridConfig::fill_per_cell keypoints gets FAST corners of its own, found at
// GridConfig::fill_threshold, strongest first, up to that many (the per-cell fallback
// ORB-SLAM uses).
#include <opencv2/core.hpp>
#include <vector>

#include "vtr/vision/grid_bucketing.hpp"

namespace vtr::vision {

struct CellFillOptions {
  int border = 19;        ///< px kept free at the image edge (the descriptor's reach)
  float size = 31.0f;     ///< keypoint size (the descriptor patch)
  bool oriented = false;  ///< fill in the intensity-centroid angle (steered ORB)
};

/// cv::KeyPoint::class_id of the fill's keypoints (the detector's keep -1); the marker
/// survives descriptor extraction, which may reorder keypoints.
inline constexpr int kFillClassId = 1;

/// New keypoints (octave 0, class_id kFillClassId) for the cells of `grid` where `kept` has fewer
/// than grid.fill_per_cell; none when fill_per_cell is 0. `image`: 8-bit grayscale.
std::vector<cv::KeyPoint> fillSparseCells(const cv::Mat& image,
                                          const std::vector<cv::KeyPoint>& kept,
                                          const GridConfig& grid, const CellFillOptions& options);

/// Intensity-centroid angle (degrees, [0, 360)) of a disc of `radius` px around `pt`,
/// ORB's orientation; the disc must lie inside the image.
float intensityCentroidAngle(const cv::Mat& image, cv::Point2f pt, int radius);

}  // namespace vtr::vision
