#pragma once
// A small Cairo plotting helper for the repeat report: a PNG page with axes panels that
// map a data window to a pixel rectangle (optionally equal scale on both axes), with
// ticks, labels, a title, polylines, dots, bars and a legend.
#include <cairo.h>

#include <string>
#include <vector>

namespace vtr::eval {

struct Colour {
  double r = 0, g = 0, b = 0, a = 1;
};

/// A distinct colour for series i (a fixed qualitative palette).
Colour seriesColour(std::size_t i);

class PlotPage {
 public:
  PlotPage(int width, int height);
  ~PlotPage();
  PlotPage(const PlotPage&) = delete;
  PlotPage& operator=(const PlotPage&) = delete;
  cairo_t* cr() const { return cr_; }
  void text(double x, double y, const std::string& s, double size = 13.0, bool bold = false);
  /// Throws std::runtime_error naming the file when it cannot be written.
  void writePng(const std::string& file) const;

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

class Axes {
 public:
  /// Panel at pixels (px, py, pw, ph) showing [x0, x1] x [y0, y1]; `equal` widens one
  /// range so both axes have the same scale.
  Axes(PlotPage& page, double px, double py, double pw, double ph, double x0, double x1, double y0,
       double y1, bool equal = false);
  double u(double x) const { return px_ + (x - x0_) * sx_; }
  double v(double y) const { return py_ + ph_ - (y - y0_) * sy_; }
  double scaleX() const { return sx_; }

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
  void legend(const std::vector<std::string>& names, const std::vector<Colour>& colours);

 private:
  void clip(bool on);
  PlotPage& page_;
  double px_, py_, pw_, ph_;
  double x0_, x1_, y0_, y1_;
  double sx_ = 1, sy_ = 1;
};

/// [lo, hi] of the values with a margin, never empty.
std::pair<double, double> paddedRange(const std::vector<double>& values,
                                      double margin_fraction = 0.05);

}  // namespace vtr::eval
