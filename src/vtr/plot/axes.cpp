// Axes of axes.hpp.
#include "vtr/plot/axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace vtr::plot {
namespace {

/// A round tick step giving about `target` ticks over `span`.
double tickStep(double span, int target) {
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

std::string tickLabel(double value, double step) {
  char buf[32];
  if (std::abs(value) < 1e-9 * step) value = 0.0;  // no "-0"
  std::snprintf(buf, sizeof(buf), step >= 1 ? "%.0f" : (step >= 0.1 ? "%.1f" : "%.2f"), value);
  return buf;
}

}  // namespace

Axes::Axes(Page& page, double px, double py, double pw, double ph, double x0, double x1, double y0,
           double y1, bool equal)
    : page_(page), px_(px), py_(py), pw_(pw), ph_(ph), x0_(x0), x1_(x1), y0_(y0), y1_(y1) {
  if (!(x1_ > x0_)) x1_ = x0_ + 1;
  if (!(y1_ > y0_)) y1_ = y0_ + 1;
  sx_ = pw_ / (x1_ - x0_);
  sy_ = ph_ / (y1_ - y0_);
  if (!equal) return;
  const double s = std::min(sx_, sy_);
  const double cx = 0.5 * (x0_ + x1_), cy = 0.5 * (y0_ + y1_);
  x0_ = cx - 0.5 * pw_ / s, x1_ = cx + 0.5 * pw_ / s;
  y0_ = cy - 0.5 * ph_ / s, y1_ = cy + 0.5 * ph_ / s;
  sx_ = sy_ = s;
}

void Axes::clip(bool on) {
  cairo_t* cr = page_.cr();
  if (!on) {
    cairo_restore(cr);
    return;
  }
  cairo_save(cr);
  cairo_rectangle(cr, px_, py_, pw_, ph_);
  cairo_clip(cr);
}

void Axes::frame(const std::string& title, const std::string& x_label, const std::string& y_label,
                 bool x_ticks) {
  cairo_t* cr = page_.cr();
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, px_, py_, pw_, ph_);
  cairo_stroke(cr);
  const double xs = tickStep(x1_ - x0_, 8), ys = tickStep(y1_ - y0_, 6);
  for (double x = std::ceil(x0_ / xs) * xs; x_ticks && x <= x1_ + 1e-9; x += xs) {
    cairo_move_to(cr, u(x), py_ + ph_);
    cairo_line_to(cr, u(x), py_ + ph_ + 4);
    cairo_stroke(cr);
    page_.text(u(x) - 10, py_ + ph_ + 16, tickLabel(x, xs), 10);
  }
  for (double y = std::ceil(y0_ / ys) * ys; y <= y1_ + 1e-9; y += ys) {
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_move_to(cr, px_ - 4, v(y));
    cairo_line_to(cr, px_, v(y));
    cairo_stroke(cr);
    page_.text(px_ - 42, v(y) + 4, tickLabel(y, ys), 10);
  }
  page_.text(px_, py_ - 8, title, 14, true);
  page_.text(px_ + pw_ / 2 - 40, py_ + ph_ + 34, x_label, 12);
  page_.verticalText(px_ - 48, py_ + ph_ / 2 + 40, y_label, 12);
}

void Axes::polyline(const std::vector<double>& x, const std::vector<double>& y, const Colour& c,
                    double w) {
  cairo_t* cr = page_.cr();
  clip(true);
  setSource(cr, c);
  cairo_set_line_width(cr, w);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, u(x[i]), v(y[i]));
    else
      cairo_line_to(cr, u(x[i]), v(y[i]));
  }
  cairo_stroke(cr);
  clip(false);
}

void Axes::band(const std::vector<double>& x, const std::vector<double>& y, double width_m,
                const Colour& c) {
  cairo_set_line_cap(page_.cr(), CAIRO_LINE_CAP_BUTT);
  polyline(x, y, c, width_m * sx_);
}

void Axes::dots(const std::vector<double>& x, const std::vector<double>& y, double r,
                const Colour& c) {
  cairo_t* cr = page_.cr();
  clip(true);
  setSource(cr, c);
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, u(x[i]), v(y[i]), r, 0, 2 * std::numbers::pi);
  }
  cairo_fill(cr);
  clip(false);
}

void Axes::rect(double xa, double ya, double xb, double yb, const Colour& c) {
  cairo_t* cr = page_.cr();
  clip(true);
  setSource(cr, c);
  cairo_rectangle(cr, u(std::min(xa, xb)), v(std::max(ya, yb)), std::abs(xb - xa) * sx_,
                  std::abs(yb - ya) * sy_);
  cairo_fill(cr);
  clip(false);
}

void Axes::hline(double y, const Colour& c, double w) { polyline({x0_, x1_}, {y, y}, c, w); }

void Axes::legend(const std::vector<std::string>& names, const std::vector<Colour>& colours) {
  cairo_t* cr = page_.cr();
  for (std::size_t i = 0; i < names.size() && i < colours.size(); ++i) {
    const double y = py_ + 14 + 16 * double(i);
    setSource(cr, colours[i]);
    cairo_rectangle(cr, px_ + pw_ - 150, y - 8, 18, 8);
    cairo_fill(cr);
    page_.text(px_ + pw_ - 126, y, names[i], 11);
  }
}

}  // namespace vtr::plot
