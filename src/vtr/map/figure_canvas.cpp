#include "vtr/map/figure_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace vtr::map {

Rgb colourRamp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // Piecewise-linear through five viridis stops.
  static const Rgb stops[] = {{0.27, 0.00, 0.33},
                              {0.23, 0.32, 0.55},
                              {0.13, 0.57, 0.55},
                              {0.37, 0.79, 0.38},
                              {0.99, 0.91, 0.14}};
  const double s = t * 4.0;
  const int i = std::min(static_cast<int>(s), 3);
  const double f = s - i;
  const Rgb& a = stops[i];
  const Rgb& b = stops[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

FigurePage::FigurePage(int width, int height)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height)),
      cr_(cairo_create(surface_)) {
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

FigurePage::~FigurePage() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void FigurePage::text(double x, double y, const std::string& s, double size, bool bold) {
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
  cairo_set_source_rgb(cr_, 0.1, 0.1, 0.1);
  cairo_move_to(cr_, x, y);
  cairo_show_text(cr_, s.c_str());
}

void FigurePage::writePng(const std::string& file) const {
  cairo_surface_flush(surface_);
  if (cairo_surface_write_to_png(surface_, file.c_str()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write figure " + file);
}

PlotPanel::PlotPanel(FigurePage& page, double px, double py, double pw, double ph, double x0,
                     double x1, double y0, double y1)
    : page_(page), px_(px), py_(py), pw_(pw), ph_(ph), x0_(x0), x1_(x1), y0_(y0), y1_(y1) {
  scale_ = std::min(pw / (x1 - x0), ph / (y1 - y0));
  // Centre the window; widen it to fill the panel.
  const double extra_x = (pw / scale_ - (x1 - x0)) / 2;
  const double extra_y = (ph / scale_ - (y1 - y0)) / 2;
  x0_ -= extra_x;
  x1_ += extra_x;
  y0_ -= extra_y;
  y1_ += extra_y;
  ox_ = px;
  oy_ = py + ph;
}

bool PlotPanel::inside(double x, double y) const {
  return x >= x0_ && x <= x1_ && y >= y0_ && y <= y1_;
}

void PlotPanel::frame(const std::string& title, const std::string& x_label,
                      const std::string& y_label) {
  cairo_t* cr = page_.cr();
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, px_, py_, pw_, ph_);
  cairo_stroke(cr);
  const double span = std::max(x1_ - x0_, y1_ - y0_);
  const double step = span > 40 ? 10.0 : span > 16 ? 5.0 : span > 6 ? 2.0 : 1.0;
  char label[32];
  for (double x = std::ceil(x0_ / step) * step; x <= x1_; x += step) {
    line(x, y0_, x, y0_ + 6 / scale_, {0.3, 0.3, 0.3}, 1.0);
    std::snprintf(label, sizeof(label), "%g", std::abs(x) < 1e-9 ? 0.0 : x);
    page_.text(u(x) - 6, py_ + ph_ + 16, label, 11);
  }
  for (double y = std::ceil(y0_ / step) * step; y <= y1_; y += step) {
    line(x0_, y, x0_ + 6 / scale_, y, {0.3, 0.3, 0.3}, 1.0);
    std::snprintf(label, sizeof(label), "%g", std::abs(y) < 1e-9 ? 0.0 : y);
    page_.text(px_ - 30, v(y) + 4, label, 11);
  }
  page_.text(px_, py_ - 10, title, 15, true);
  page_.text(px_ + pw_ / 2 - 40, py_ + ph_ + 34, x_label, 12);
  cairo_save(cr);
  cairo_move_to(cr, px_ - 38, py_ + ph_ / 2 + 30);
  cairo_rotate(cr, -std::numbers::pi / 2);
  cairo_set_font_size(cr, 12);
  cairo_show_text(cr, y_label.c_str());
  cairo_restore(cr);
}

void PlotPanel::clip() {
  cairo_save(page_.cr());
  cairo_rectangle(page_.cr(), px_, py_, pw_, ph_);
  cairo_clip(page_.cr());
}

void PlotPanel::unclip() { cairo_restore(page_.cr()); }

void PlotPanel::line(double xa, double ya, double xb, double yb, const Rgb& c, double width) {
  cairo_t* cr = page_.cr();
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_set_line_width(cr, width);
  cairo_move_to(cr, u(xa), v(ya));
  cairo_line_to(cr, u(xb), v(yb));
  cairo_stroke(cr);
}

void PlotPanel::arrow(double xa, double ya, double xb, double yb, const Rgb& c, double width) {
  line(xa, ya, xb, yb, c, width);
  const double du = u(xb) - u(xa), dv = v(yb) - v(ya);
  const double len = std::hypot(du, dv);
  if (len < 1e-6) return;
  const double ux = du / len, uy = dv / len, head = std::min(8.0, 0.4 * len);
  cairo_t* cr = page_.cr();
  cairo_move_to(cr, u(xb), v(yb));
  cairo_line_to(cr, u(xb) - head * ux + 0.5 * head * uy, v(yb) - head * uy - 0.5 * head * ux);
  cairo_line_to(cr, u(xb) - head * ux - 0.5 * head * uy, v(yb) - head * uy + 0.5 * head * ux);
  cairo_close_path(cr);
  cairo_fill(cr);
}

void PlotPanel::dot(double x, double y, double radius_px, const Rgb& c, double alpha) {
  cairo_t* cr = page_.cr();
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
  cairo_arc(cr, u(x), v(y), radius_px, 0, 2 * std::numbers::pi);
  cairo_fill(cr);
}

}  // namespace vtr::map
