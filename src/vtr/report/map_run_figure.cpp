// Fig. 5 of the paper: a run of overlapping submaps with their ground planes
// and reference paths (declared in map_figures.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "vtr/plot/page.hpp"
#include "vtr/plot/panel.hpp"
#include "vtr/report/map_figures.hpp"

namespace vtr::report {
namespace {

using geometry::Transform;
using geometry::Vec3;
using map::ReferencePose;
using map::Submap;

constexpr double kHalfWidth = 1.5;  // plane patch half width (tau) around the path

struct Ribbon {
  std::vector<Vec3> path_d, left_d, right_d;  // in the display frame d
};

/// Path and plane patch of a submap in the display frame d (x forward, z up at the run start).
Ribbon ribbon(const Submap& s, const Transform& T_d_o) {
  const Transform T_d_p = T_d_o * s.T_o_m * s.T_m_p;
  const double h = -(s.plane.b + s.plane.n.dot(s.T_m_p.translation()));
  Ribbon r;
  for (const ReferencePose& pose : s.reference) {
    const Vec3 p = pose.T_p_v.translation();
    const Vec3 x = pose.T_p_v.linear().col(0);
    const Vec3 left = Vec3(-x.y(), x.x(), 0.0).normalized() * kHalfWidth;
    r.path_d.push_back(T_d_p * p);
    r.left_d.push_back(T_d_p * Vec3(p.x() + left.x(), p.y() + left.y(), h));
    r.right_d.push_back(T_d_p * Vec3(p.x() - left.x(), p.y() - left.y(), h));
  }
  return r;
}

struct View {
  double az, el;
  double u(const Vec3& d) const { return d.x() * std::cos(az) + d.y() * std::sin(az); }
  double v(const Vec3& d) const {
    return d.z() * std::cos(el) + (-d.x() * std::sin(az) + d.y() * std::cos(az)) * std::sin(el);
  }
};

void drawRibbon(plot::Page& page, plot::Panel& panel, const Ribbon& r, const View* view,
                const plot::Colour& c) {
  auto U = [&](const Vec3& d) { return view ? view->u(d) : d.x(); };
  auto V = [&](const Vec3& d) { return view ? view->v(d) : d.y(); };
  cairo_t* cr = page.cr();
  cairo_move_to(cr, panel.u(U(r.left_d.front())), panel.v(V(r.left_d.front())));
  for (const Vec3& d : r.left_d) cairo_line_to(cr, panel.u(U(d)), panel.v(V(d)));
  for (auto it = r.right_d.rbegin(); it != r.right_d.rend(); ++it)
    cairo_line_to(cr, panel.u(U(*it)), panel.v(V(*it)));
  cairo_close_path(cr);
  cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.25);
  cairo_fill_preserve(cr);
  cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.9);
  cairo_set_line_width(cr, 1.2);
  cairo_stroke(cr);
  for (std::size_t k = 0; k < r.path_d.size(); ++k) {
    if (k > 0)
      panel.line(U(r.path_d[k - 1]), V(r.path_d[k - 1]), U(r.path_d[k]), V(r.path_d[k]),
                 {0.1, 0.1, 0.1}, 1.5);
    panel.dot(U(r.path_d[k]), V(r.path_d[k]), 2.5, {0.1, 0.1, 0.1});
  }
}

struct Bounds {
  double u0 = std::numeric_limits<double>::max(), u1 = -u0, v0 = u0, v1 = -u0;
  void add(double u, double v) {
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
};

Bounds bounds(const std::vector<Ribbon>& ribbons, const View* view) {
  Bounds b;
  for (const Ribbon& r : ribbons)
    for (const auto* pts : {&r.left_d, &r.right_d, &r.path_d})
      for (const Vec3& d : *pts) b.add(view ? view->u(d) : d.x(), view ? view->v(d) : d.y());
  return b;
}

}  // namespace

void drawSubmapRunFigure(const std::vector<Submap>& submaps, const std::filesystem::path& png) {
  if (submaps.empty()) throw std::runtime_error("no submaps to draw");
  const Transform T_d_o = (submaps.front().T_o_m * submaps.front().T_m_v(0)).inverse();
  std::vector<Ribbon> ribbons;
  for (const Submap& s : submaps) ribbons.push_back(ribbon(s, T_d_o));
  plot::Page page(1400, 1000);
  char title[200];
  std::snprintf(title, sizeof(title),
                "submaps %lld-%lld (Fig. 5): ground planes (+-%.1f m) and reference paths",
                static_cast<long long>(submaps.front().id.value),
                static_cast<long long>(submaps.back().id.value), kHalfWidth);
  page.text(60, 30, title, 16, true);
  const View view{-0.35, 0.35};
  const Bounds ob = bounds(ribbons, &view);
  plot::Panel oblique(page, 70, 80, 1280, 420, ob.u0 - 1, ob.u1 + 1, ob.v0 - 1, ob.v1 + 1);
  oblique.frame("oblique view (teach odometry frame, display only)", "", "");
  const Bounds tb = bounds(ribbons, nullptr);
  plot::Panel top(page, 70, 560, 1280, 380, tb.u0 - 1, tb.u1 + 1, tb.v0 - 1, tb.v1 + 1);
  top.frame("top view", "x [m] (first vehicle heading)", "y [m]");
  for (std::size_t i = 0; i < ribbons.size(); ++i) {
    const plot::Colour c = plot::colourRamp(
        ribbons.size() > 1 ? static_cast<double>(i) / (ribbons.size() - 1) * 0.85 : 0.0);
    drawRibbon(page, oblique, ribbons[i], &view, c);
    drawRibbon(page, top, ribbons[i], nullptr, c);
  }
  page.writePng(png.string());
}

}  // namespace vtr::report
