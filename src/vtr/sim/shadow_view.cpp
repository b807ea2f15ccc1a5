#include "vtr/sim/shadow_view.hpp"

#include <algorithm>
#include <cmath>

namespace vtr::sim {

using geometry::Vec3;

namespace {

constexpr double kMinSunElevation = 1.0 * M_PI / 180.0;

// Rounds x to a multiple of `step`.
double snapTo(double x, double step) { return step * std::round(x / step); }

// A step of about `snap` metres that is a whole number of texels.
double texelStep(double snap, double texel) {
  return texel * std::max(1.0, std::round(snap / texel));
}

}  // namespace

Eigen::Matrix4d LightView::clipFromWorld() const {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d scale(1.0 / half_u, 1.0 / half_v, -1.0 / reach);
  M.topLeftCorner<3, 3>() = scale.asDiagonal() * R_l_w;
  M.topRightCorner<3, 1>() = -(scale.asDiagonal() * R_l_w * origin_w);
  return M;
}

Eigen::Matrix4d LightView::textureFromWorld() const {
  Eigen::Matrix4d B = Eigen::Matrix4d::Identity();
  B.topLeftCorner<3, 3>() *= 0.5;
  B.topRightCorner<3, 1>().setConstant(0.5);
  return B * clipFromWorld();
}

bool LightView::touches(const Vec3& centre_w, double radius) const {
  const Vec3 q = toLight(centre_w);
  return std::abs(q.x()) <= half_u + radius && std::abs(q.y()) <= half_v + radius &&
         std::abs(q.z()) <= reach + radius;
}

bool LightView::operator==(const LightView& o) const {
  return R_l_w == o.R_l_w && origin_w == o.origin_w && half_u == o.half_u && half_v == o.half_v &&
         reach == o.reach && size == o.size;
}

std::optional<LightView> lightView(const Vec3& sun_w, const geometry::Transform& T_w_c,
                                   const ShadowConfig& config) {
  if (config.map_size <= 0 || sun_w.norm() <= 0.0) return std::nullopt;
  const Vec3 z_l = sun_w.normalized();
  const double elevation = std::asin(std::clamp(z_l.z(), -1.0, 1.0));
  if (elevation < kMinSunElevation) return std::nullopt;
  // Level and across the sun's azimuth (world x when the sun is straight up).
  Vec3 x_l = Vec3::UnitZ().cross(z_l);
  x_l = x_l.norm() > 1e-6 ? x_l.normalized() : Vec3::UnitX();
  const Vec3 y_l = z_l.cross(x_l);
  LightView view;
  view.R_l_w.row(0) = x_l.transpose();
  view.R_l_w.row(1) = y_l.transpose();
  view.R_l_w.row(2) = z_l.transpose();
  view.size = config.map_size;
  view.half_u = config.radius;
  view.half_v = config.radius * std::sin(elevation) + config.height_range * std::cos(elevation);
  view.reach = config.reach;
  // Focus: ahead of the camera along its level viewing direction.
  Vec3 forward = T_w_c.linear().col(2);
  forward.z() = 0.0;
  const Vec3 ahead_w =
      forward.norm() > 1e-6 ? Vec3(config.ahead * forward.normalized()) : Vec3::Zero();
  const Vec3 focus_w = T_w_c.translation() + ahead_w;
  const Vec3 q = view.R_l_w * focus_w;
  const Vec3 snapped(snapTo(q.x(), texelStep(config.snap, 2.0 * view.half_u / view.size)),
                     snapTo(q.y(), texelStep(config.snap, 2.0 * view.half_v / view.size)),
                     snapTo(q.z(), 0.1 * config.reach));  // depth: no texels to align
  view.origin_w = view.R_l_w.transpose() * snapped;
  return view;
}

std::array<RoverBox, 3> roverBoxes(const RoverShape& s) {
  auto box = [](const Vec3& centre_v, const Vec3& size) {
    return RoverBox{centre_v - 0.5 * size, centre_v + 0.5 * size};
  };
  const double body_top = s.body_clearance + s.body_size.z();
  const double mast_height = std::max(0.0, s.mast_top - body_top);
  return {box({0.0, 0.0, s.body_clearance + 0.5 * s.body_size.z()}, s.body_size),
          box({s.mast_forward, 0.0, body_top + 0.5 * mast_height},
              {s.mast_width, s.mast_width, mast_height}),
          box({s.mast_forward, 0.0, s.mast_top}, s.head_size)};
}

}  // namespace vtr::sim
