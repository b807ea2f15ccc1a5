#pragma once
// Axes: a chart panel on a plot::Page (used by the repeat report). It maps a data window to a
// pixel rectangle, optionally at equal scale on both axes, and draws clipped polylines, bands,
// dots, bars, horizontal lines, a frame with round-numbered ticks, labels, a title and a legend.
// For metric views with arrows and manual clipping see panel.hpp.
#include <string>
#include <vector>

#include "vtr/plot/page.hpp"

namespace vtr::plot {

class Axes {
 public:
  /// Panel at pixels (px, py, pw, ph) showing [x0, x1] x [y0, y1] (an empty range becomes
  /// one unit wide); `equal` widens one range about its centre so both axes have the same scale.
  Axes(Page& page, double px, double py, double pw, double ph, double x0, double x1, double y0,
       double y1, bool equal = false);
  double u(double x) const { return px_ + (x - x0_) * sx_; }
  double v(double y) const { return py_ + ph_ - (y - y0_) * sy_; }
  double scaleX() const { return sx_; }
  double scaleY() const { return sy_; }

  /// Border, ticks (x ticks only when x_ticks, e.g. not for a bar chart), labels and title.
  void frame(const std::string& title, const std::string& x_label, const std::string& y_label,
             bool x_ticks = true);
  void polyline(const std::vector<double>& x, const std::vector<double>& y, const Colour& c,
                double width_px = 1.5);
  /// A polyline stroked `width_m` wide in data units of x (equal-scale panels), round joins.
  void band(const std::vector<double>& x, const std::vector<double>& y, double width_m,
            const Colour& c);
  void dots(const std::vector<double>& x, const std::vector<double>& y, double radius_px,
            const Colour& c);
  void rect(double x0, double y0, double x1, double y1, const Colour& c);
  void hline(double y, const Colour& c, double width_px = 1.0);
  /// Colour swatches and names stacked in the top-right corner.
  void legend(const std::vector<std::string>& names, const std::vector<Colour>& colours);

 private:
  void clip(bool on);
  Page& page_;
  double px_, py_, pw_, ph_;
  double x0_, x1_, y0_, y1_;
  double sx_ = 1, sy_ = 1;
};

}  // namespace vtr::plot
