#include "vtr/calibration/row_offset.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>

namespace vtr::calibration {
namespace {

/// Vertex offset in (-0.5, 0.5) of the parabola through (-1, a), (0, b), (1, c).
double parabolaPeak(double a, double b, double c) {
  const double denominator = a - 2.0 * b + c;
  if (std::abs(denominator) < 1e-12) return 0.0;
  return std::clamp(0.5 * (a - c) / denominator, -0.5, 0.5);
}

/// Sub-pixel position in `right` of the left patch at integer `at`, searched
/// around `guess`; nothing near the border, on a weak peak or a peak on the
/// window's edge.
std::optional<cv::Point2f> refine(const cv::Mat& left, const cv::Mat& right, cv::Point at,
                                  cv::Point guess, const RowMatchConfig& config) {
  const int h = config.patch_half, s = config.search;
  const cv::Rect patch(at.x - h, at.y - h, 2 * h + 1, 2 * h + 1);
  const cv::Rect window(guess.x - h - s, guess.y - h - s, 2 * (h + s) + 1, 2 * (h + s) + 1);
  const cv::Rect inside(0, 0, left.cols, left.rows);
  if ((patch & inside) != patch || (window & inside) != window) return std::nullopt;
  cv::Mat score;
  cv::matchTemplate(right(window), left(patch), score, cv::TM_CCOEFF_NORMED);
  double best = 0.0;
  cv::Point peak;
  cv::minMaxLoc(score, nullptr, &best, nullptr, &peak);
  if (best < config.min_correlation || peak.x == 0 || peak.y == 0 || peak.x == score.cols - 1 ||
      peak.y == score.rows - 1) {
    return std::nullopt;
  }
  auto at_score = [&](int dx, int dy) { return score.at<float>(peak.y + dy, peak.x + dx); };
  const double ox = parabolaPeak(at_score(-1, 0), at_score(0, 0), at_score(1, 0));
  const double oy = parabolaPeak(at_score(0, -1), at_score(0, 0), at_score(0, 1));
  return cv::Point2f(static_cast<float>(window.x + h + peak.x + ox),
                     static_cast<float>(window.y + h + peak.y + oy));
}

}  // namespace

std::vector<RowMatch> matchAcrossRows(const cv::Mat& left, const cv::Mat& right,
                                      const RowMatchConfig& config) {
  if (left.empty() || left.type() != CV_8UC1 || right.type() != CV_8UC1 ||
      left.size() != right.size()) {
    throw std::invalid_argument("row offset: need two 8-bit gray images of the same size");
  }
  auto orb = cv::ORB::create(config.features);
  std::vector<cv::KeyPoint> kl, kr;
  cv::Mat dl, dr;
  orb->detectAndCompute(left, cv::noArray(), kl, dl);
  orb->detectAndCompute(right, cv::noArray(), kr, dr);
  std::vector<RowMatch> out;
  if (dl.empty() || dr.empty()) return out;
  cv::BFMatcher matcher(cv::NORM_HAMMING, true);
  std::vector<cv::DMatch> matches;
  matcher.match(dl, dr, matches);
  const double max_disparity = config.max_disparity_share * left.cols;
  for (const cv::DMatch& m : matches) {
    const cv::Point2f a = kl[static_cast<std::size_t>(m.queryIdx)].pt;
    const cv::Point2f b = kr[static_cast<std::size_t>(m.trainIdx)].pt;
    if (m.distance > config.max_hamming || std::abs(a.y - b.y) > config.max_row_offset ||
        a.x - b.x < -1.0 || a.x - b.x > max_disparity) {
      continue;
    }
    const cv::Point at(cvRound(a.x), cvRound(a.y));
    if (auto r = refine(left, right, at, {cvRound(b.x), cvRound(b.y)}, config)) {
      out.push_back({cv::Point2f(static_cast<float>(at.x), static_cast<float>(at.y)), *r});
    }
  }
  return out;
}

double medianAbsRowOffset(const std::vector<RowMatch>& matches) {
  if (matches.empty()) return 0.0;
  std::vector<double> dy;
  for (const RowMatch& m : matches) dy.push_back(std::abs(m.dy()));
  std::nth_element(dy.begin(), dy.begin() + static_cast<long>(dy.size() / 2), dy.end());
  return dy[dy.size() / 2];
}

}  // namespace vtr::calibration
