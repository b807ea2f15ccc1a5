#pragma once
// Panel: an equal-scale metric view on a plot::Page (used by the map figures). It shows at
// least a given window, widened about its centre to fill the pixel rectangle at one scale for
// both axes, and draws a frame with metre ticks, labels and a title, lines, arrows and dots.
// Drawing is not clipped unless the caller brackets it with clip() / unclip().
// For charts (unequal scale, bars, legend) see axes.hpp.
#include <string>

#include "vtr/plot/page.hpp"

namespace vtr::plot {

class Panel {
 public:
  /// Pixel rectangle (px, py, pw, ph) showing at least [x0, x1] x [y0, y1] (non-empty ranges),
  /// equal scale.
  Panel(Page& page, double px, double py, double pw, double ph, double x0, double x1, double y0,
        double y1);

  double u(double x) const { return ox_ + (x - x0_) * scale_; }
  double v(double y) const { return oy_ - (y - y0_) * scale_; }
  /// Pixels per metre on both axes.
  double scale() const { return scale_; }
  /// Whether (x, y) lies in the (widened) window.
  bool inside(double x, double y) const;

  void frame(const std::string& title, const std::string& x_label, const std::string& y_label);
  /// Clip drawing to the panel rectangle until unclip() (cairo save / restore).
  void clip();
  void unclip();
  void line(double xa, double ya, double xb, double yb, const Colour& c, double width = 1.5);
  /// A line with a filled head at (xb, yb).
  void arrow(double xa, double ya, double xb, double yb, const Colour& c, double width = 2.0);
  /// A filled disc of radius_px pixels; its opacity is c.a * alpha.
  void dot(double x, double y, double radius_px, const Colour& c, double alpha = 1.0);

 private:
  Page& page_;
  double px_, py_, pw_, ph_;
  double x0_, x1_, y0_, y1_;
  double scale_, ox_, oy_;
};

}  // namespace vtr::plot
