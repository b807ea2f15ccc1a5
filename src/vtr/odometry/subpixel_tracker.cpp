#include "vtr/odometry/subpixel_tracker.hpp"

#include <array>
#include <cmath>

namespace vtr::odometry {
namespace {

constexpr int kMaxSide = 15;
constexpr int kMaxArea = kMaxSide * kMaxSide;

double bilinear(const cv::Mat& img, double x, double y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double ax = x - x0, ay = y - y0;
  const std::uint8_t* r0 = img.ptr<std::uint8_t>(y0) + x0;
  const std::uint8_t* r1 = img.ptr<std::uint8_t>(y0 + 1) + x0;
  return (1 - ay) * ((1 - ax) * r0[0] + ax * r0[1]) + ay * ((1 - ax) * r1[0] + ax * r1[1]);
}

}  // namespace

std::optional<cv::Point2d> SubpixelTracker::track(const cv::Mat& ref, int ur, int vr,
                                                  const cv::Mat& cur, cv::Point2d p) const {
  const int h = config_.half_window;
  const int side = 2 * h + 1;
  if (side > kMaxSide || ur - h - 1 < 0 || vr - h - 1 < 0 || ur + h + 1 >= ref.cols ||
      vr + h + 1 >= ref.rows)
    return std::nullopt;
  // Template, its zero mean and gradients (central differences).
  std::array<double, kMaxArea> T{}, gx{}, gy{};
  double mean_t = 0.0;
  for (int dy = -h, k = 0; dy <= h; ++dy) {
    const std::uint8_t* row = ref.ptr<std::uint8_t>(vr + dy);
    const std::uint8_t* up = ref.ptr<std::uint8_t>(vr + dy - 1);
    const std::uint8_t* down = ref.ptr<std::uint8_t>(vr + dy + 1);
    for (int dx = -h; dx <= h; ++dx, ++k) {
      T[k] = row[ur + dx];
      gx[k] = 0.5 * (row[ur + dx + 1] - row[ur + dx - 1]);
      gy[k] = 0.5 * (down[ur + dx] - up[ur + dx]);
      mean_t += T[k];
    }
  }
  const int n = side * side;
  mean_t /= n;
  // The residual compares zero-mean patches, so its Jacobian is the zero-mean gradient;
  // with the raw gradient the Hessian gains n * mean(g) mean(g)^T, the steps come out
  // short along the mean gradient and the loop stops before it converges.
  double mean_gx = 0.0, mean_gy = 0.0;
  for (int k = 0; k < n; ++k) mean_gx += gx[k], mean_gy += gy[k];
  mean_gx /= n;
  mean_gy /= n;
  double hxx = 0, hxy = 0, hyy = 0;
  for (int k = 0; k < n; ++k) {
    gx[k] -= mean_gx;
    gy[k] -= mean_gy;
    hxx += gx[k] * gx[k];
    hxy += gx[k] * gy[k];
    hyy += gy[k] * gy[k];
  }
  const double det = hxx * hyy - hxy * hxy;
  if (det < 1e-6 * (hxx + hyy) * (hxx + hyy) || det <= 0.0) return std::nullopt;  // flat/edge
  const cv::Point2d start = p;
  std::array<double, kMaxArea> I{};
  double mean_abs = 0.0;
  for (int it = 0; it < config_.iterations; ++it) {
    if (p.x - h < 0 || p.y - h < 0 || p.x + h + 1 >= cur.cols || p.y + h + 1 >= cur.rows)
      return std::nullopt;
    double mean_i = 0.0;
    for (int dy = -h, k = 0; dy <= h; ++dy)
      for (int dx = -h; dx <= h; ++dx, ++k) mean_i += I[k] = bilinear(cur, p.x + dx, p.y + dy);
    mean_i /= n;
    double bx = 0, by = 0;
    mean_abs = 0.0;
    for (int k = 0; k < n; ++k) {
      const double e = (I[k] - mean_i) - (T[k] - mean_t);
      bx += gx[k] * e;
      by += gy[k] * e;
      mean_abs += std::abs(e);
    }
    mean_abs /= n;
    const double sx = (hyy * bx - hxy * by) / det;
    const double sy = (hxx * by - hxy * bx) / det;
    p.x -= sx;
    p.y -= sy;
    if (std::hypot(p.x - start.x, p.y - start.y) > config_.max_shift_px) return std::nullopt;
    if (sx * sx + sy * sy < 1e-4) break;
  }
  if (mean_abs > config_.max_mean_error) return std::nullopt;
  return p;
}

}  // namespace vtr::odometry
