#pragma once
// Are the calibration views varied enough? Zhang's method (IEEE PAMI 2000,
// section 3.3) cannot recover the focal length from board planes that are all
// parallel, and distortion is only pinned down where the board has been: a
// board always in one part of the image, always at one distance or always
// facing the camera squarely gives a calibration that fits the views and
// nothing else. measureSpread() summarises the views (board poses from the
// per-camera calibration), spreadProblem() says in words what is missing.
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace vtr::calibration {

struct ViewSpread {
  std::size_t views = 0;
  /// Share of the image width / height that the corners span over all views
  /// (the smaller of the two cameras), in [0, 1].
  double coverage_x = 0.0, coverage_y = 0.0;
  /// Distance of the board centre from the left camera, metres.
  double nearest = 0.0, farthest = 0.0;
  /// Largest angle between two views' board normals, degrees.
  double normal_spread_deg = 0.0;
};

struct SpreadLimits {
  std::size_t min_views = 6;
  double min_coverage = 0.5;         ///< of width and of height
  double min_distance_ratio = 1.15;  ///< farthest / nearest
  double min_normal_spread_deg = 10.0;
};

/// One camera's corners of every view, and the left camera's board poses
/// (cv::calibrateCamera rvecs, tvecs); `centre` is the board centre in the
/// board frame.
ViewSpread measureSpread(const std::vector<std::vector<cv::Point2f>>& left_corners,
                         const std::vector<std::vector<cv::Point2f>>& right_corners,
                         cv::Size image_size, const std::vector<cv::Mat>& rvecs,
                         const std::vector<cv::Mat>& tvecs, cv::Point3f centre);

/// The first limit the views break, as advice to the user, or nothing.
std::optional<std::string> spreadProblem(const ViewSpread& spread, const SpreadLimits& limits);

}  // namespace vtr::calibration
