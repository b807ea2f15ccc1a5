#include "vtr/geometry/se3.hpp"

#include <cmath>

namespace vtr::geometry {
namespace {
constexpr double kSmallAngle = 1e-9;
}

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

Mat3 expSO3(const Vec3& phi) {
  const double angle = phi.norm();
  const Mat3 S = skew(phi);
  if (angle < kSmallAngle) return Mat3::Identity() + S + 0.5 * S * S;
  const double a = std::sin(angle) / angle;
  const double b = (1.0 - std::cos(angle)) / (angle * angle);
  return Mat3::Identity() + a * S + b * S * S;
}

Vec3 logSO3(const Mat3& C) {
  const Eigen::AngleAxisd aa(C);
  return aa.angle() * aa.axis();
}

Mat3 leftJacobianSO3(const Vec3& phi) {
  const double angle = phi.norm();
  const Mat3 S = skew(phi);
  if (angle < kSmallAngle) return Mat3::Identity() + 0.5 * S + S * S / 6.0;
  const double a2 = angle * angle;
  const double b = (1.0 - std::cos(angle)) / a2;
  const double c = (angle - std::sin(angle)) / (a2 * angle);
  return Mat3::Identity() + b * S + c * S * S;
}

Mat3 leftJacobianInvSO3(const Vec3& phi) {
  const double angle = phi.norm();
  const Mat3 S = skew(phi);
  if (angle < kSmallAngle) return Mat3::Identity() - 0.5 * S + S * S / 12.0;
  const double half = 0.5 * angle;
  const double cot = half / std::tan(half);
  const double d = (1.0 - cot) / (angle * angle);
  return Mat3::Identity() - 0.5 * S + d * S * S;
}

Transform expSE3(const Vec6& xi) {
  const Vec3 rho = xi.head<3>();
  const Vec3 phi = xi.tail<3>();
  return makeTransform(expSO3(phi), leftJacobianSO3(phi) * rho);
}

Vec6 logSE3(const Transform& T) {
  const Vec3 phi = logSO3(T.linear());
  Vec6 xi;
  xi.head<3>() = leftJacobianInvSO3(phi) * T.translation();
  xi.tail<3>() = phi;
  return xi;
}

Transform makeTransform(const Mat3& C, const Vec3& r) {
  Transform T = Transform::Identity();
  T.linear() = C;
  T.translation() = r;
  return T;
}

Transform normalized(const Transform& T) {
  const Eigen::Quaterniond q(T.linear());
  return makeTransform(q.normalized().toRotationMatrix(), T.translation());
}

double rotationAngle(const Transform& T) { return Eigen::AngleAxisd(T.linear()).angle(); }

double translationNorm(const Transform& T) { return T.translation().norm(); }

}  // namespace vtr::geometry
