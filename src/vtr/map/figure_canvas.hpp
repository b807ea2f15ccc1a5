#pragma once
// A small Cairo drawing helper for the map figures: a PNG page holding plot
// panels, each mapping a metric window (equal scale on both axes) to a pixel
// rectangle with a frame, ticks, labels and a title.
#include <cairo.h>

#include <string>

namespace vtr::map {

struct Rgb {
  double r = 0, g = 0, b = 0;
};

/// A perceptual blue-green-yellow ramp (viridis-like) for t in [0, 1].
Rgb colourRamp(double t);

class FigurePage {
 public:
  FigurePage(int width, int height);
  ~FigurePage();
  FigurePage(const FigurePage&) = delete;
  FigurePage& operator=(const FigurePage&) = delete;

  cairo_t* cr() const { return cr_; }
  void text(double x, double y, const std::string& s, double size = 14.0, bool bold = false);
  /// Writes the page; throws std::runtime_error naming the file on failure.
  void writePng(const std::string& file) const;

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

class PlotPanel {
 public:
  /// Pixel rectangle (x, y, w, h) showing at least [x0, x1] x [y0, y1], equal scale.
  PlotPanel(FigurePage& page, double px, double py, double pw, double ph, double x0, double x1,
            double y0, double y1);

  double u(double x) const { return ox_ + (x - x0_) * scale_; }
  double v(double y) const { return oy_ - (y - y0_) * scale_; }
  double scale() const { return scale_; }
  bool inside(double x, double y) const;

  void frame(const std::string& title, const std::string& x_label, const std::string& y_label);
  void clip();
  void unclip();
  void line(double xa, double ya, double xb, double yb, const Rgb& c, double width = 1.5);
  void arrow(double xa, double ya, double xb, double yb, const Rgb& c, double width = 2.0);
  void dot(double x, double y, double radius_px, const Rgb& c, double alpha = 1.0);

 private:
  FigurePage& page_;
  double px_, py_, pw_, ph_;
  double x0_, x1_, y0_, y1_;
  double scale_, ox_, oy_;
};

}  // namespace vtr::map
