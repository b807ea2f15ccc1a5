#include "vtr/navigation/detour_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vtr::navigation {

DetourProfile::DetourProfile(std::vector<DetourKnot> knots) : knots_(std::move(knots)) {
  for (std::size_t k = 0; k < knots_.size(); ++k) {
    const DetourKnot& n = knots_[k];
    if (!std::isfinite(n.s) || !std::isfinite(n.offset) || !std::isfinite(n.slope))
      throw std::invalid_argument("DetourProfile: a knot is not finite");
    if (k > 0 && !(n.s > knots_[k - 1].s))
      throw std::invalid_argument("DetourProfile: knots must increase in s");
  }
  if (!knots_.empty() && (knots_.back().offset != 0.0 || knots_.back().slope != 0.0))
    throw std::invalid_argument("DetourProfile: the last knot must be back on the path");
}

DetourProfile::Local DetourProfile::segment(double s) const {
  Local out;
  if (knots_.size() < 2 || s < knots_.front().s || s >= knots_.back().s) return out;
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), s,
                                   [](double v, const DetourKnot& k) { return v < k.s; });
  out.b = &*it;
  out.a = &*(it - 1);
  out.h = out.b->s - out.a->s;
  out.t = (s - out.a->s) / out.h;
  return out;
}

double DetourProfile::offsetAt(double s) const {
  if (knots_.empty() || s >= knots_.back().s) return 0.0;
  if (s < knots_.front().s) return knots_.front().offset;
  const Local l = segment(s);
  const double t = l.t, t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * l.a->offset + (t3 - 2 * t2 + t) * l.h * l.a->slope +
         (-2 * t3 + 3 * t2) * l.b->offset + (t3 - t2) * l.h * l.b->slope;
}

double DetourProfile::slopeAt(double s) const {
  const Local l = segment(s);
  if (!l.a) return 0.0;
  const double t = l.t, t2 = t * t;
  return ((6 * t2 - 6 * t) * l.a->offset + (-6 * t2 + 6 * t) * l.b->offset) / l.h +
         (3 * t2 - 4 * t + 1) * l.a->slope + (3 * t2 - 2 * t) * l.b->slope;
}

double DetourProfile::curvatureAt(double s) const {
  const Local l = segment(s);
  if (!l.a) return 0.0;
  const double t = l.t;
  return ((12 * t - 6) * l.a->offset + (-12 * t + 6) * l.b->offset) / (l.h * l.h) +
         ((6 * t - 4) * l.a->slope + (6 * t - 2) * l.b->slope) / l.h;
}

std::pair<double, double> DetourProfile::range(double a, double b) const {
  double lo = offsetAt(a), hi = lo;
  const auto take = [&](double s) {
    const double o = offsetAt(s);
    lo = std::min(lo, o);
    hi = std::max(hi, o);
  };
  take(b);
  if (knots_.empty() || b < knots_.front().s || a >= knots_.back().s) return {lo, hi};
  for (const DetourKnot& k : knots_)
    if (k.s > a && k.s < b) take(k.s);
  const double from = std::max(a, knots_.front().s), to = std::min(b, knots_.back().s);
  constexpr double kStep = 0.1;
  for (double s = from + kStep; s < to; s += kStep) take(s);
  return {lo, hi};
}

double DetourProfile::peak() const {
  double out = 0.0;
  for (const DetourKnot& k : knots_)
    if (std::abs(k.offset) > std::abs(out)) out = k.offset;
  return out;
}

}  // namespace vtr::navigation
