#pragma once
// The lateral offset o(s) of a detour from the taught path, as a function of the distance s
// along the route of the vehicle origin (+ left): knots (s_i, o_i, o'_i) joined by cubic
// Hermite segments, constant before the first knot and 0 after the last (which has o = 0).
// The path tracker follows the offset path by taking, at the vehicle's s,
//
//   e_y - o(s),   e_theta - atan(o'(s)),   kappa + o''(s)
//
// (the last to first order in kappa o, which a 1 m offset on a path of radius > 5 m keeps
// small; the feedback takes the rest).
//
//   o |        ____________
//     |       /            \         knots: where the vehicle is, full offset from the front
//   0 |______/              \______  of the obstacle to past its back, back on the path
//          k0  k1          k2  k3
#include <vector>

namespace vtr::navigation {

struct DetourKnot {
  double s = 0.0;       ///< m along the route
  double offset = 0.0;  ///< m, + left of the taught path
  double slope = 0.0;   ///< d offset / ds
};

class DetourProfile {
 public:
  DetourProfile() = default;  ///< no detour: o = 0 everywhere
  /// Knots in increasing s, the last with offset 0. Throws std::invalid_argument otherwise.
  explicit DetourProfile(std::vector<DetourKnot> knots);

  bool empty() const { return knots_.empty(); }
  double offsetAt(double s) const;
  double slopeAt(double s) const;
  double curvatureAt(double s) const;  ///< o''(s)
  /// min and max of o over [a, b] (sampled every 0.1 m and at the knots inside).
  std::pair<double, double> range(double a, double b) const;
  double begin() const { return knots_.empty() ? 0.0 : knots_.front().s; }
  double end() const { return knots_.empty() ? 0.0 : knots_.back().s; }
  /// The offset at its widest (signed), 0 for none.
  double peak() const;
  const std::vector<DetourKnot>& knots() const { return knots_; }

 private:
  struct Local {
    const DetourKnot* a = nullptr;
    const DetourKnot* b = nullptr;
    double t = 0.0;  ///< in [0, 1] along the segment
    double h = 0.0;  ///< its length
  };
  /// The segment holding s; a == nullptr outside all (before: first knot, after: zero).
  Local segment(double s) const;

  std::vector<DetourKnot> knots_;
};

}  // namespace vtr::navigation
