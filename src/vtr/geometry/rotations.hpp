#pragma once
// Elementary rotations and Euler-angle decompositions.
//
// Passive ("frame") convention as in the paper: C1(a), C2(a), C3(a) are the
// principal rotations about x, y, z with +sin above the diagonal for C1 and
// C3, e.g. C1(a) = [1 0 0; 0 c s; 0 -s c]. The active rotation by the same
// angle is the transpose. With these, C1(gamma) C2(beta) C3(alpha) has third
// column [-sin(beta), cos(beta) sin(gamma), cos(beta) cos(gamma)]^T, the
// constraint of the paper's eq. (6)-(8) (design.md section 3.6).
#include "vtr/geometry/se3.hpp"

namespace vtr::geometry {

/// Passive elementary rotations (principal-axis rotations of a frame).
Mat3 rotX(double angle);  // C1
Mat3 rotY(double angle);  // C2
Mat3 rotZ(double angle);  // C3

/// Yaw-pitch-roll of a vehicle attitude C_a_v (x forward, y left, z up):
/// C_a_v = Rz(yaw) * Ry(pitch) * Rx(roll) with active rotations R.
struct YawPitchRoll {
  double yaw = 0.0;
  double pitch = 0.0;
  double roll = 0.0;
};
YawPitchRoll toYawPitchRoll(const Mat3& C_a_v);
Mat3 fromYawPitchRoll(const YawPitchRoll& ypr);

/// Wraps an angle to (-pi, pi].
double wrapAngle(double angle);

}  // namespace vtr::geometry
