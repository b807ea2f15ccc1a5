// Page, the colours and paddedRange() of page.hpp.
#include "vtr/plot/page.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace vtr::plot {

Colour seriesColour(std::size_t i) {
  static const Colour palette[] = {{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05},   {0.17, 0.63, 0.17},
                                   {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76},
                                   {0.5, 0.5, 0.5},    {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};
  return palette[i % (sizeof(palette) / sizeof(palette[0]))];
}

Colour colourRamp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // Piecewise-linear through five viridis stops.
  static const Colour stops[] = {{0.27, 0.00, 0.33},
                                 {0.23, 0.32, 0.55},
                                 {0.13, 0.57, 0.55},
                                 {0.37, 0.79, 0.38},
                                 {0.99, 0.91, 0.14}};
  const double s = t * 4.0;
  const int i = std::min(static_cast<int>(s), 3);
  const double f = s - i;
  const Colour& a = stops[i];
  const Colour& b = stops[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

std::pair<double, double> paddedRange(const std::vector<double>& values, double margin) {
  if (values.empty()) return {0.0, 1.0};
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double pad = std::max(1e-6, (*hi - *lo) * margin);
  return {*lo - pad, *hi + pad};
}

void setSource(cairo_t* cr, const Colour& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

Page::Page(int width, int height)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height)),
      cr_(cairo_create(surface_)) {
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

Page::~Page() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Page::text(double x, double y, const std::string& s, double size, bool bold) {
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
  cairo_set_source_rgb(cr_, 0.1, 0.1, 0.1);
  cairo_move_to(cr_, x, y);
  cairo_show_text(cr_, s.c_str());
}

void Page::verticalText(double x, double y, const std::string& s, double size) {
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_rotate(cr_, -std::numbers::pi / 2);
  text(0.0, 0.0, s, size);
  cairo_restore(cr_);
}

void Page::writePng(const std::string& file) const {
  cairo_surface_flush(surface_);
  if (cairo_surface_write_to_png(surface_, file.c_str()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write figure " + file);
}

}  // namespace vtr::plot
