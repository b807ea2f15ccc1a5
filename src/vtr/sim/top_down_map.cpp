#include "vtr/sim/top_down_map.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vtr/geometry/rotations.hpp"

namespace vtr::sim {
namespace {

struct MapFrame {
  Vec2 lo;
  double m_per_px;
  int rows;
  cv::Point px(const Vec2& p) const {
    return {static_cast<int>((p.x() - lo.x()) / m_per_px),
            rows - 1 - static_cast<int>((p.y() - lo.y()) / m_per_px)};
  }
};

cv::Vec3b tint(Material m) {
  switch (m) {
    case Material::kGravel:
      return {150, 160, 170};
    case Material::kSoil:
      return {80, 120, 160};
    case Material::kGrass:
      return {80, 170, 90};
    case Material::kConcrete:
      return {190, 190, 190};
    case Material::kAsphalt:
      return {90, 90, 90};
    case Material::kRock:
      return {120, 130, 150};
    default:
      return {200, 200, 200};
  }
}

void shadeTerrain(cv::Mat& img, const World& world, const MapFrame& f) {
  const geometry::Vec3 light = geometry::Vec3(-0.5, 0.5, 0.7).normalized();
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      const double x = f.lo.x() + (c + 0.5) * f.m_per_px;
      const double y = f.lo.y() + (img.rows - 1 - r + 0.5) * f.m_per_px;
      const double shade = 0.45 + 0.55 * std::max(0.0, world.terrain().normal(x, y).dot(light));
      const cv::Vec3b t = tint(world.terrain().material(x, y));
      img.at<cv::Vec3b>(r, c) =
          cv::Vec3b(cv::saturate_cast<uchar>(t[0] * shade), cv::saturate_cast<uchar>(t[1] * shade),
                    cv::saturate_cast<uchar>(t[2] * shade));
    }
  }
}

}  // namespace

cv::Mat drawTopDownMap(const World& world, int max_pixels) {
  Vec2 lo = Vec2::Constant(1e30);
  Vec2 hi = Vec2::Constant(-1e30);
  for (const RoutePoint& p : world.route().points()) {
    lo = lo.cwiseMin(Vec2(p.x, p.y));
    hi = hi.cwiseMax(Vec2(p.x, p.y));
  }
  lo -= Vec2::Constant(15.0);
  hi += Vec2::Constant(15.0);
  const double m_per_px = std::max((hi - lo).maxCoeff() / max_pixels, 0.05);
  const int cols = static_cast<int>((hi.x() - lo.x()) / m_per_px) + 1;
  const int rows = static_cast<int>((hi.y() - lo.y()) / m_per_px) + 1;
  const MapFrame f{lo, m_per_px, rows};
  cv::Mat img(rows, cols, CV_8UC3);
  shadeTerrain(img, world, f);
  for (const Object& o : world.allObjects()) {
    if (o.centre.x() < lo.x() || o.centre.y() < lo.y() || o.centre.x() > hi.x() ||
        o.centre.y() > hi.y())
      continue;
    if (!o.on_ground && o.base_z > 1.0) continue;  // roofs and lintels hide the floor
    const cv::RotatedRect box(
        f.px(o.centre), cv::Size2f(float(o.size.x() / m_per_px), float(o.size.y() / m_per_px)),
        float(-o.yaw * 180.0 / M_PI));
    cv::Point2f corners[4];
    box.points(corners);
    std::vector<cv::Point> poly(corners, corners + 4);
    cv::fillConvexPoly(img, poly, cv::Scalar(60, 60, 60), cv::LINE_AA);
  }
  for (const Zone& z : world.spec().zones) {
    cv::rectangle(img, f.px(z.min), f.px(z.max),
                  z.indoor ? cv::Scalar(40, 40, 200) : cv::Scalar(200, 120, 40), 2);
    cv::putText(img, z.name, f.px(Vec2(z.min.x(), z.max.y())) + cv::Point(4, 16),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(20, 20, 120), 1, cv::LINE_AA);
  }
  std::vector<cv::Point> route;
  for (const RoutePoint& p : world.route().points()) route.push_back(f.px(Vec2(p.x, p.y)));
  cv::polylines(img, route, false, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
  cv::circle(img, route.front(), 6, cv::Scalar(0, 200, 0), -1, cv::LINE_AA);
  cv::circle(img, route.back(), 6, cv::Scalar(200, 0, 200), -1, cv::LINE_AA);
  const std::string label = world.spec().name + "  route " +
                            std::to_string(static_cast<int>(world.route().length())) + " m";
  cv::putText(img, label, cv::Point(10, 24), cv::FONT_HERSHEY_SIMPLEX, 0.7, cv::Scalar(0, 0, 0), 2,
              cv::LINE_AA);
  return img;
}

std::vector<AttitudeSample> attitudeAlongRoute(const World& world, const RoverConfig& rover,
                                               double spacing) {
  std::vector<AttitudeSample> out;
  const auto ground = [&world](double x, double y) { return world.groundHeight(x, y); };
  for (double s = 0.0; s <= world.route().length(); s += spacing) {
    const RoutePoint p = world.route().at(s);
    const geometry::Transform T_w_v =
        settleOnGround(ground, p.x, p.y, p.heading, rover.wheelbase, rover.track);
    const geometry::YawPitchRoll ypr = geometry::toYawPitchRoll(T_w_v.linear());
    out.push_back({s, ypr.pitch, ypr.roll});
  }
  return out;
}

}  // namespace vtr::sim
