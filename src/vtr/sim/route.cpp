#include "vtr/sim/route.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vtr::sim {
namespace {

using Vec2 = Eigen::Vector2d;

// Centripetal Catmull-Rom between p1 and p2 at t in [0, 1].
Vec2 catmullRom(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3, double t) {
  auto knot = [](double ti, const Vec2& a, const Vec2& b) {
    return ti + std::sqrt(std::max((b - a).norm(), 1e-6));
  };
  const double t0 = 0.0;
  const double t1 = knot(t0, p0, p1);
  const double t2 = knot(t1, p1, p2);
  const double t3 = knot(t2, p2, p3);
  const double u = t1 + t * (t2 - t1);
  const Vec2 a1 = (t1 - u) / (t1 - t0) * p0 + (u - t0) / (t1 - t0) * p1;
  const Vec2 a2 = (t2 - u) / (t2 - t1) * p1 + (u - t1) / (t2 - t1) * p2;
  const Vec2 a3 = (t3 - u) / (t3 - t2) * p2 + (u - t2) / (t3 - t2) * p3;
  const Vec2 b1 = (t2 - u) / (t2 - t0) * a1 + (u - t0) / (t2 - t0) * a2;
  const Vec2 b2 = (t3 - u) / (t3 - t1) * a2 + (u - t1) / (t3 - t1) * a3;
  return (t2 - u) / (t2 - t1) * b1 + (u - t1) / (t2 - t1) * b2;
}

}  // namespace

Route::Route(const std::vector<Vec2>& waypoints, double spacing) {
  for (const Vec2& w : waypoints) {
    if (waypoints_.empty() || (w - waypoints_.back()).norm() > 1e-6) waypoints_.push_back(w);
  }
  if (waypoints_.size() < 2)
    throw std::invalid_argument("route needs at least 2 distinct waypoints");
  double polyline = 0.0;  // the curve is at least this long
  for (std::size_t i = 0; i < waypoints_.size(); ++i) {
    if (!waypoints_[i].allFinite())
      throw std::invalid_argument("waypoint " + std::to_string(i) + " is not finite");
    if (i > 0) polyline += (waypoints_[i] - waypoints_[i - 1]).norm();
  }
  if (!(polyline <= kMaxRouteLengthM))
    throw std::invalid_argument("the route is " + std::to_string(std::llround(polyline / 1e3)) +
                                " km long; the limit is " +
                                std::to_string(std::llround(kMaxRouteLengthM / 1e3)) + " km");
  if (!(spacing > 0.0 && std::isfinite(spacing)))
    throw std::invalid_argument("route spacing must be > 0");
  std::vector<Vec2> dense;
  const auto n = waypoints_.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec2& p1 = waypoints_[i];
    const Vec2& p2 = waypoints_[i + 1];
    const Vec2 p0 = i == 0 ? 2 * p1 - p2 : waypoints_[i - 1];
    const Vec2 p3 = i + 2 >= n ? 2 * p2 - p1 : waypoints_[i + 2];
    const int steps = std::max(1, static_cast<int>(std::ceil((p2 - p1).norm() / (0.25 * spacing))));
    for (int k = 0; k < steps; ++k) dense.push_back(catmullRom(p0, p1, p2, p3, double(k) / steps));
  }
  dense.push_back(waypoints_.back());
  // Resample at uniform arc length.
  double s = 0.0;
  double next = 0.0;
  for (std::size_t i = 0; i + 1 < dense.size(); ++i) {
    const double seg = (dense[i + 1] - dense[i]).norm();
    while (next <= s + seg && seg > 0) {
      const Vec2 p = dense[i] + (next - s) / seg * (dense[i + 1] - dense[i]);
      const Vec2 d = dense[i + 1] - dense[i];
      points_.push_back({next, p.x(), p.y(), 0.0, std::atan2(d.y(), d.x())});
      next += spacing;
    }
    s += seg;
  }
  const Vec2 d = dense.back() - dense[dense.size() - 2];
  points_.push_back({s, dense.back().x(), dense.back().y(), 0.0, std::atan2(d.y(), d.x())});
}

RoutePoint Route::at(double s) const {
  if (s <= 0.0) return points_.front();
  if (s >= length()) return points_.back();
  auto it = std::upper_bound(points_.begin(), points_.end(), s,
                             [](double value, const RoutePoint& p) { return value < p.s; });
  const RoutePoint& b = *it;
  const RoutePoint& a = *(it - 1);
  const double t = (s - a.s) / std::max(b.s - a.s, 1e-12);
  RoutePoint p = a;
  p.s = s;
  p.x += t * (b.x - a.x);
  p.y += t * (b.y - a.y);
  p.z += t * (b.z - a.z);
  p.heading = std::atan2(b.y - a.y, b.x - a.x);
  return p;
}

RouteProjection Route::project(double x, double y) const {
  RouteProjection best;
  double best_d2 = 1e300;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Vec2 a(points_[i].x, points_[i].y);
    const Vec2 ab = Vec2(points_[i + 1].x, points_[i + 1].y) - a;
    const double len2 = std::max(ab.squaredNorm(), 1e-12);
    const double t = std::clamp((Vec2(x, y) - a).dot(ab) / len2, 0.0, 1.0);
    const Vec2 q = a + t * ab;
    const double d2 = (Vec2(x, y) - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      const double cross = ab.x() * (y - a.y()) - ab.y() * (x - a.x());
      best.s = points_[i].s + t * std::sqrt(len2);
      best.lateral = (cross >= 0 ? 1.0 : -1.0) * std::sqrt(d2);
      best.heading = std::atan2(ab.y(), ab.x());
    }
  }
  return best;
}

}  // namespace vtr::sim
