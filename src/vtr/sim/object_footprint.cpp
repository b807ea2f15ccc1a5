#include "vtr/sim/object_footprint.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace vtr::sim {
namespace {

/// A rock's mesh reaches 1.2 radii sideways and 0.84 radii up and down from its centre,
/// which sits 0.3 radii above the ground (scene_streamer.cpp, mesh.cpp appendRock).
constexpr double kRockReach = 1.2;
constexpr double kRockHalfHeight = 0.84;
constexpr double kRockCentreHeight = 0.3;

double pointToRectangle(const Vec2& p, const Vec2& half) {
  return (p.cwiseAbs() - half).cwiseMax(0.0).norm();
}

/// Liang-Barsky: the first t at which segment a-b is inside the rectangle |x| <= half.
std::optional<double> entersRectangle(const Vec2& a, const Vec2& b, const Vec2& half) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int i = 0; i < 2; ++i) {
    for (double side : {-1.0, 1.0}) {  // inside: side * (a + t d)_i <= half_i
      const double q = half(i) - side * a(i);
      const double p = side * d(i);
      if (std::abs(p) < 1e-15) {
        if (q < 0.0) return std::nullopt;
        continue;
      }
      const double t = q / p;
      if (p < 0.0) t0 = std::max(t0, t);
      if (p > 0.0) t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

std::array<Vec2, 4> corners(const Footprint& f) {
  const Eigen::Rotation2Dd C_w_f(f.yaw);
  std::array<Vec2, 4> out;
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i)
    out[i] = f.centre + C_w_f * Vec2(sx[i] * f.half.x(), sy[i] * f.half.y());
  return out;
}

bool insideFootprint(const Footprint& f, const Vec2& p_w) {
  const Vec2 p = Eigen::Rotation2Dd(-f.yaw) * (p_w - f.centre);
  return std::abs(p.x()) <= f.half.x() && std::abs(p.y()) <= f.half.y();
}

}  // namespace

SegmentApproach pointToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return {t, (a + t * ab - p).norm()};
}

SegmentApproach segmentToBox(const Object& box, Vec2 a, Vec2 b) {
  const Eigen::Rotation2Dd C_b_w(-box.yaw);
  a = C_b_w * (a - box.centre);
  b = C_b_w * (b - box.centre);
  const Vec2 half(0.5 * box.size.x(), 0.5 * box.size.y());
  if (const auto t = entersRectangle(a, b, half)) return {*t, 0.0};
  SegmentApproach best{0.0, pointToRectangle(a, half)};
  if (const double d = pointToRectangle(b, half); d < best.distance) best = {1.0, d};
  for (double x : {-half.x(), half.x()}) {
    for (double y : {-half.y(), half.y()}) {
      const SegmentApproach c = pointToSegment(Vec2(x, y), a, b);
      if (c.distance < best.distance) best = c;
    }
  }
  return best;
}

SegmentApproach segmentToDisc(const Vec2& centre, double radius, const Vec2& a, const Vec2& b) {
  const SegmentApproach c = pointToSegment(centre, a, b);
  if (c.distance >= radius) return {c.t, c.distance - radius};
  // Inside: the first t with |a + t (b - a) - centre| = radius (or 0 when a is inside).
  const Vec2 d = b - a, f = a - centre;
  const double qa = std::max(d.squaredNorm(), 1e-12), qb = 2.0 * f.dot(d);
  const double qc = f.squaredNorm() - radius * radius;
  const double t = (-qb - std::sqrt(std::max(qb * qb - 4.0 * qa * qc, 0.0))) / (2.0 * qa);
  return {std::clamp(t, 0.0, 1.0), 0.0};
}

SegmentApproach segmentToObject(const Object& o, const Vec2& a, const Vec2& b) {
  return o.kind == Object::Kind::kRock ? segmentToDisc(o.centre, footprintRadius(o), a, b)
                                       : segmentToBox(o, a, b);
}

double footprintRadius(const Object& o) {
  return o.kind == Object::Kind::kRock ? kRockReach * o.size.x()
                                       : 0.5 * std::hypot(o.size.x(), o.size.y());
}

HeightRange objectHeightRange(const World& world, const Object& o) {
  const double at_object = world.groundHeight(o.centre.x(), o.centre.y());
  if (o.kind == Object::Kind::kRock) {
    const double centre = at_object + kRockCentreHeight * o.size.x();
    return {centre - kRockHalfHeight * o.size.x(), centre + kRockHalfHeight * o.size.x()};
  }
  const double bottom = o.on_ground ? at_object : o.base_z;
  return {bottom, bottom + o.size.z()};
}

double footprintDistance(const Footprint& f, const Object& o) {
  if (insideFootprint(f, o.centre)) return 0.0;  // wholly inside: no edge crosses it
  const std::array<Vec2, 4> c = corners(f);
  double best = 1e300;
  for (int i = 0; i < 4; ++i)
    best = std::min(best, segmentToObject(o, c[i], c[(i + 1) % 4]).distance);
  return best;
}

}  // namespace vtr::sim
