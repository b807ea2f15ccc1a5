// Panel of panel.hpp.
#include "vtr/plot/panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace vtr::plot {

Panel::Panel(Page& page, double px, double py, double pw, double ph, double x0, double x1,
             double y0, double y1)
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

bool Panel::inside(double x, double y) const {
  return x >= x0_ && x <= x1_ && y >= y0_ && y <= y1_;
}

void Panel::frame(const std::string& title, const std::string& x_label,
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
  page_.verticalText(px_ - 38, py_ + ph_ / 2 + 30, y_label, 12);
}

void Panel::clip() {
  cairo_save(page_.cr());
  cairo_rectangle(page_.cr(), px_, py_, pw_, ph_);
  cairo_clip(page_.cr());
}

void Panel::unclip() { cairo_restore(page_.cr()); }

void Panel::line(double xa, double ya, double xb, double yb, const Colour& c, double width) {
  cairo_t* cr = page_.cr();
  setSource(cr, c);
  cairo_set_line_width(cr, width);
  cairo_move_to(cr, u(xa), v(ya));
  cairo_line_to(cr, u(xb), v(yb));
  cairo_stroke(cr);
}

void Panel::arrow(double xa, double ya, double xb, double yb, const Colour& c, double width) {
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

void Panel::dot(double x, double y, double radius_px, const Colour& c, double alpha) {
  cairo_t* cr = page_.cr();
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a * alpha);
  cairo_arc(cr, u(x), v(y), radius_px, 0, 2 * std::numbers::pi);
  cairo_fill(cr);
}

}  // namespace vtr::plot
