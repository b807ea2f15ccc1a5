#pragma once
// The shared Cairo drawing page of vtr's PNG figures (repeat report, map figures): a white
// ARGB page with text and PNG output, the colours the figures use (a qualitative series
// palette and a viridis-like ramp) and paddedRange() for data windows. The panels drawn on
// a page are in axes.hpp (charts) and panel.hpp (equal-scale metric views).
#include <cairo.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace vtr::plot {

/// An RGBA colour, components in [0, 1]; opaque unless `a` says otherwise.
struct Colour {
  double r = 0, g = 0, b = 0, a = 1;
};

/// Sets c (with its alpha) as the source of cr.
void setSource(cairo_t* cr, const Colour& c);

/// A distinct colour for series i (a fixed qualitative palette of 9, repeating).
Colour seriesColour(std::size_t i);

/// A perceptual purple-blue-green-yellow ramp (viridis-like) for t in [0, 1] (clamped).
Colour colourRamp(double t);

/// [lo, hi] of the values widened by margin_fraction of their span on each side (at least
/// 1e-6), never empty: {0, 1} for no values.
std::pair<double, double> paddedRange(const std::vector<double>& values,
                                      double margin_fraction = 0.05);

/// A width x height pixel page, painted white; draw on it with cr() or a panel.
class Page {
 public:
  Page(int width, int height);
  ~Page();
  Page(const Page&) = delete;
  Page& operator=(const Page&) = delete;

  cairo_t* cr() const { return cr_; }
  /// Dark-grey sans-serif text with its baseline starting at pixel (x, y).
  void text(double x, double y, const std::string& s, double size = 13.0, bool bold = false);
  /// The same, turned 90 degrees counter-clockwise (reading upwards), e.g. a y-axis label.
  void verticalText(double x, double y, const std::string& s, double size = 12.0);
  /// Writes the page as PNG; throws std::runtime_error naming the file when it cannot.
  void writePng(const std::string& file) const;

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

}  // namespace vtr::plot
