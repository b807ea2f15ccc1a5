#include "vtr/calibration/view_checks.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <sstream>

namespace vtr::calibration {
namespace {

constexpr double kDeg = 180.0 / M_PI;

/// Span of the corners over all views as a share of the image width and height.
cv::Point2d coverage(const std::vector<std::vector<cv::Point2f>>& views, cv::Size size) {
  float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
  for (const auto& view : views) {
    for (const cv::Point2f& p : view) {
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
    }
  }
  if (x1 < x0) return {0.0, 0.0};
  return {std::clamp((x1 - x0) / size.width, 0.0f, 1.0f),
          std::clamp((y1 - y0) / size.height, 0.0f, 1.0f)};
}

}  // namespace

ViewSpread measureSpread(const std::vector<std::vector<cv::Point2f>>& left_corners,
                         const std::vector<std::vector<cv::Point2f>>& right_corners,
                         cv::Size image_size, const std::vector<cv::Mat>& rvecs,
                         const std::vector<cv::Mat>& tvecs, cv::Point3f centre) {
  ViewSpread s;
  s.views = rvecs.size();
  const cv::Point2d cover_l = coverage(left_corners, image_size);
  const cv::Point2d cover_r = coverage(right_corners, image_size);
  s.coverage_x = std::min(cover_l.x, cover_r.x);
  s.coverage_y = std::min(cover_l.y, cover_r.y);
  std::vector<cv::Vec3d> normals;
  s.nearest = 1e300;
  for (std::size_t i = 0; i < rvecs.size(); ++i) {
    cv::Matx33d R;
    cv::Rodrigues(rvecs[i], R);
    const cv::Vec3d t(tvecs[i].at<double>(0), tvecs[i].at<double>(1), tvecs[i].at<double>(2));
    const cv::Vec3d c = R * cv::Vec3d(centre.x, centre.y, centre.z) + t;
    s.nearest = std::min(s.nearest, cv::norm(c));
    s.farthest = std::max(s.farthest, cv::norm(c));
    normals.push_back(R * cv::Vec3d(0, 0, 1));
  }
  for (std::size_t i = 0; i < normals.size(); ++i) {
    for (std::size_t j = i + 1; j < normals.size(); ++j) {
      const double cosine = std::clamp(std::abs(normals[i].dot(normals[j])), 0.0, 1.0);
      s.normal_spread_deg = std::max(s.normal_spread_deg, std::acos(cosine) * kDeg);
    }
  }
  if (rvecs.empty()) s.nearest = 0.0;
  return s;
}

std::optional<std::string> spreadProblem(const ViewSpread& s, const SpreadLimits& limits) {
  std::ostringstream os;
  os.precision(3);
  if (s.views < limits.min_views) {
    os << "only " << s.views << " pair" << (s.views == 1 ? "" : "s")
       << " with the board found in both images; need at least " << limits.min_views
       << " (10-20 recommended), with the board at different distances, tilts and all over the "
          "image";
    return os.str();
  }
  if (s.coverage_x < limits.min_coverage || s.coverage_y < limits.min_coverage) {
    os << "degenerate views: over all pairs the board corners span only " << 100.0 * s.coverage_x
       << " % of the image width and " << 100.0 * s.coverage_y << " % of its height (need "
       << 100.0 * limits.min_coverage
       << " %): the board was always on one side; show it near every edge and corner";
    return os.str();
  }
  if (s.farthest < limits.min_distance_ratio * s.nearest) {
    os << "degenerate views: the board was always at about the same distance (" << s.nearest
       << " to " << s.farthest << " m, need a ratio of " << limits.min_distance_ratio
       << "): add views with the board nearer and farther";
    return os.str();
  }
  if (s.normal_spread_deg < limits.min_normal_spread_deg) {
    os << "degenerate views: the board planes are all within " << s.normal_spread_deg
       << " deg of parallel (need " << limits.min_normal_spread_deg
       << "): the focal length cannot be recovered; tilt the board left, right, up and down";
    return os.str();
  }
  return std::nullopt;
}

}  // namespace vtr::calibration
