#include "vtr/report/long_run_figures.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>

#include "vtr/plot/axes.hpp"
#include "vtr/plot/page.hpp"

namespace vtr::report {
namespace {

using plot::Axes;
using plot::Colour;
using plot::paddedRange;
using plot::seriesColour;

const Colour kTruth{0, 0, 0};
const Colour kChain{0.85, 0.15, 0.1};

std::vector<double> component(const std::vector<geometry::Vec3>& points, int axis) {
  std::vector<double> out;
  out.reserve(points.size());
  for (const geometry::Vec3& p : points) out.push_back(p[axis]);
  return out;
}

std::vector<double> joined(std::vector<double> a, const std::vector<double>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

using SampleField = std::function<double(const eval::ProfileSample&)>;

/// One panel of `field` against distance, one line per pass; y from 0 unless negative.
void profilePanel(plot::Page& page, double py, double ph,
                  const std::vector<eval::PassProfile>& passes, const SampleField& field,
                  const std::string& title, const std::string& unit) {
  std::vector<double> ys;
  double length = 1.0;
  for (const eval::PassProfile& p : passes)
    for (const eval::ProfileSample& s : p.samples)
      ys.push_back(field(s)), length = std::max(length, s.distance_m);
  const auto [lo, hi] = paddedRange(ys);
  Axes ax(page, 80, py, 1290, ph, 0, length, std::min(0.0, lo), std::max(hi, 1.0));
  std::vector<std::string> names;
  std::vector<Colour> colours;
  for (std::size_t i = 0; i < passes.size(); ++i) {
    std::vector<double> x, y;
    for (const eval::ProfileSample& s : passes[i].samples)
      x.push_back(s.distance_m), y.push_back(field(s));
    ax.polyline(x, y, seriesColour(i), 1.5);
    names.push_back(passes[i].name);
    colours.push_back(seriesColour(i));
  }
  ax.frame(title, "distance driven (m)", unit);
  ax.legend(names, colours);
}

}  // namespace

void reconstructionFigure(const std::filesystem::path& file, const eval::Reconstruction& r) {
  plot::Page page(1600, 1240);
  const std::vector<double> xe = component(r.p_w_est, 0), ye = component(r.p_w_est, 1),
                            ze = component(r.p_w_est, 2);
  const std::vector<double> xt = component(r.p_w_true, 0), yt = component(r.p_w_true, 1),
                            zt = component(r.p_w_true, 2);
  const auto [x0, x1] = paddedRange(joined(xe, xt));
  const auto [y0, y1] = paddedRange(joined(ye, yt));
  Axes top(page, 80, 40, 1490, 760, x0, x1, y0, y1, true);
  top.polyline(xt, yt, kTruth, 1.5);
  top.polyline(xe, ye, kChain, 1.5);
  char title[200];
  std::snprintf(title, sizeof title,
                "Teach reconstruction: submaps chained through their edges vs ground truth, top "
                "view (final error %.2f m = %.2f %% of %.0f m)",
                r.final_error_m, r.final_error_percent, r.length_m);
  top.frame(title, "x (m)", "y (m)");
  top.legend({"ground truth", "chained submaps"}, {kTruth, kChain});
  const auto [z0, z1] = paddedRange(joined(ze, zt));
  const double length = std::max(1.0, r.length_m);
  Axes side(page, 80, 880, 1490, 300, 0, length, std::min(z0, -1.0), std::max(z1, 1.0));
  side.polyline(r.distance_m, zt, kTruth, 1.5);
  side.polyline(r.distance_m, ze, kChain, 1.5);
  std::snprintf(title, sizeof title, "Side view: height along the route (final %+.2f m)",
                r.final_height_error_m);
  side.frame(title, "distance along the true route (m)", "z (m)");
  side.legend({"ground truth", "chained submaps"}, {kTruth, kChain});
  page.writePng(file.string());
}

void memoryFigure(const std::filesystem::path& file, const std::vector<eval::PassProfile>& passes) {
  plot::Page page(1400, 460);
  profilePanel(
      page, 40, 360, passes, [](const eval::ProfileSample& s) { return s.rss_mb; },
      "Resident memory of the process (VmRSS) against distance", "MB");
  page.writePng(file.string());
}

void profileFigure(const std::filesystem::path& file,
                   const std::vector<eval::PassProfile>& passes) {
  plot::Page page(1400, 1100);
  profilePanel(
      page, 40, 260, passes, [](const eval::ProfileSample& s) { return s.ms_per_frame; },
      "Processing cost per frame (mean between samples) against distance", "ms");
  profilePanel(
      page, 400, 260, passes, [](const eval::ProfileSample& s) { return double(s.submaps); },
      "Submaps written (teach) and loaded (repeat) against distance", "submaps");
  profilePanel(
      page, 760, 260, passes, [](const eval::ProfileSample& s) { return double(s.handoff_waits); },
      "Handoffs that waited for the next submap's preload (cumulative)", "waits");
  page.writePng(file.string());
}

}  // namespace vtr::report
