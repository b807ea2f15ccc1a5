#include "vtr/report/map_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "vtr/map/ground_plane.hpp"
#include "vtr/map/projection_frame.hpp"
#include "vtr/plot/page.hpp"
#include "vtr/plot/panel.hpp"

namespace vtr::report {
namespace {

using geometry::Transform;
using geometry::Vec3;
using map::GroundPlaneConfig;
using map::MapMetadata;
using map::ReferencePose;
using map::Submap;
using plot::Colour;
using plot::colourRamp;
using plot::Panel;

const Colour kRed{0.85, 0.15, 0.1}, kBlue{0.1, 0.3, 0.85}, kGreen{0.1, 0.6, 0.2},
    kGrey{0.7, 0.7, 0.7}, kBrown{0.55, 0.4, 0.25}, kBlack{0.1, 0.1, 0.1};

/// Landmarks in p and their weights (eq. 5) for colouring.
struct WeightedPoints {
  std::vector<Vec3> q_p;
  std::vector<double> w;
};

WeightedPoints weightedPoints(const Submap& s, const GroundPlaneConfig& config) {
  std::vector<Vec3> r_m_v;
  for (std::size_t k = 0; k < s.reference.size(); ++k) r_m_v.push_back(s.T_m_v(k).translation());
  WeightedPoints out;
  const Transform T_p_m = s.T_m_p.inverse();
  for (Eigen::Index j = 0; j < s.landmarks_m.cols(); ++j) {
    const Vec3 q_m = s.landmarks_m.col(j).cast<double>();
    out.q_p.push_back(T_p_m * q_m);
    out.w.push_back(map::landmarkWeight(map::distanceToPath(q_m, r_m_v), config));
  }
  return out;
}

/// Height of the fitted plane in p: n^T q_m + b = 0 with q_m = r_m_v0 + C_m_p q_p gives z_p = h.
double planeHeightInP(const Submap& s) {
  return -(s.plane.b + s.plane.n.dot(s.T_m_p.translation()));
}

void drawLandmarks(Panel& panel, const WeightedPoints& pts, const GroundPlaneConfig& config,
                   int axis) {
  const double w_max = 1.0 / config.sigma_m, w_min = 1.0 / (config.tau_m + config.sigma_m);
  for (int pass = 0; pass < 2; ++pass) {  // unweighted first, weighted on top
    for (std::size_t i = 0; i < pts.q_p.size(); ++i) {
      const bool weighted = pts.w[i] > 0;
      if (weighted != (pass == 1)) continue;
      const double t = weighted ? std::log(pts.w[i] / w_min) / std::log(w_max / w_min) : 0;
      panel.dot(pts.q_p[i].x(), pts.q_p[i](axis), weighted ? 2.6 : 1.6,
                weighted ? colourRamp(t) : kGrey, weighted ? 0.95 : 0.6);
    }
  }
}

double percentile(std::vector<double> v, double q, double fallback) {
  if (v.empty()) return fallback;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

/// The window of the views: the path plus most landmarks, within limits.
struct Extent {
  double x1, z0, z1, y;
};

Extent extent(const WeightedPoints& pts, double x_end, double h) {
  std::vector<double> x, y, z;
  for (const Vec3& q : pts.q_p) {
    x.push_back(q.x());
    y.push_back(std::abs(q.y()));
    z.push_back(q.z());
  }
  Extent e;
  e.x1 = std::clamp(percentile(x, 0.9, 0.0), x_end + 8.0, x_end + 40.0);
  e.z0 = std::clamp(percentile(z, 0.05, h), h - 10.0, h - 2.0);
  e.z1 = std::clamp(percentile(z, 0.95, h), h + 4.0, h + 15.0);
  e.y = std::clamp(percentile(y, 0.9, 0.0), 6.0, 20.0);
  return e;
}

void drawFrames(Panel& panel, const Submap& s, const Transform& T_v_c, int axis) {
  for (const ReferencePose& pose : s.reference) {
    const Transform& T = pose.T_p_v;
    const Vec3 o = T.translation(), x = o + 0.4 * T.linear().col(0),
               z = o + 0.4 * T.linear().col(2);
    const Vec3 y = o + 0.4 * T.linear().col(1);
    panel.arrow(o.x(), o(axis), x.x(), x(axis), kRed);
    panel.arrow(o.x(), o(axis), axis == 2 ? z.x() : y.x(), axis == 2 ? z(axis) : y(axis),
                axis == 2 ? kBlue : kGreen);
    const Transform T_p_c = T * T_v_c;
    const Vec3 c = T_p_c.translation(), cz = c + 0.4 * T_p_c.linear().col(2);
    panel.dot(c.x(), c(axis), 3.0, kBlack);
    panel.arrow(c.x(), c(axis), cz.x(), cz(axis), kGreen, 1.5);
  }
}

}  // namespace

void drawSubmapFigure(const Submap& s, const MapMetadata& metadata, const GroundPlaneConfig& config,
                      const std::filesystem::path& png) {
  if (s.reference.empty()) throw std::runtime_error("submap has no reference poses");
  const WeightedPoints pts = weightedPoints(s, config);
  const double x_end = s.reference.back().T_p_v.translation().x();
  const double h = planeHeightInP(s);
  plot::Page page(1400, 1000);
  char title[256];
  std::snprintf(
      title, sizeof(title),
      "submap %lld: %.2f m path, %zu landmarks (%d weighted), plane %s, n_m = (%.3f %.3f %.3f)",
      static_cast<long long>(s.id.value), s.path_length_m, s.landmarkCount(),
      s.plane.weighted_landmarks, map::toString(s.plane.method), s.plane.n.x(), s.plane.n.y(),
      s.plane.n.z());
  page.text(60, 30, title, 16, true);
  const Extent e = extent(pts, x_end, h);
  Panel side(page, 70, 80, 1280, 380, -2.0, e.x1, e.z0, e.z1);
  side.frame(
      "side view in p (Fig. 4): vehicle frames (x red, z blue), camera (green), plane (brown)",
      "x_p [m]", "z_p [m] (ground normal)");
  side.clip();
  side.line(-100, h, 100, h, kBrown, 2.5);
  drawLandmarks(side, pts, config, 2);
  drawFrames(side, s, metadata.T_v_c, 2);
  side.unclip();
  Panel top(page, 70, 540, 1280, 400, -2.0, e.x1, -e.y, e.y);
  top.frame(
      "top view in p: colour = weight 1/(d + sigma), log scale from 1/(tau + sigma) (purple) to "
      "1/sigma (yellow); grey: beyond tau",
      "x_p [m]", "y_p [m]");
  top.clip();
  drawLandmarks(top, pts, config, 1);
  drawFrames(top, s, metadata.T_v_c, 1);
  top.unclip();
  page.writePng(png.string());
}

}  // namespace vtr::report
