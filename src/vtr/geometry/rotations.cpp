#include "vtr/geometry/rotations.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vtr::geometry {

Mat3 rotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 C;
  C << 1, 0, 0, 0, c, s, 0, -s, c;
  return C;
}

Mat3 rotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 C;
  C << c, 0, -s, 0, 1, 0, s, 0, c;
  return C;
}

Mat3 rotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 C;
  C << c, s, 0, -s, c, 0, 0, 0, 1;
  return C;
}

YawPitchRoll toYawPitchRoll(const Mat3& C) {
  YawPitchRoll ypr;
  ypr.pitch = std::asin(std::clamp(-C(2, 0), -1.0, 1.0));
  ypr.yaw = std::atan2(C(1, 0), C(0, 0));
  ypr.roll = std::atan2(C(2, 1), C(2, 2));
  return ypr;
}

Mat3 fromYawPitchRoll(const YawPitchRoll& ypr) {
  // Active rotations are the transposes of the passive ones.
  return rotZ(ypr.yaw).transpose() * rotY(ypr.pitch).transpose() * rotX(ypr.roll).transpose();
}

double wrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  angle = std::fmod(angle + std::numbers::pi, kTwoPi);
  if (angle <= 0.0) angle += kTwoPi;
  return angle - std::numbers::pi;
}

}  // namespace vtr::geometry
