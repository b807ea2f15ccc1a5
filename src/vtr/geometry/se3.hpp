#pragma once
// Rigid-body transforms and their Lie-group maps.
//
// A transform T_a_b (Eigen::Isometry3d) is the pose of frame b in frame a: it
// maps a point expressed in b to a, p_a = T_a_b * p_b. Tangent vectors are
// xi = [rho; phi] (translation first, rotation second) and perturbations are
// applied on the left: T' = exp(xi) * T.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vtr::geometry {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Transform = Eigen::Isometry3d;

/// Skew-symmetric matrix with skew(a) * b == a.cross(b).
Mat3 skew(const Vec3& a);

/// SO(3) exponential (Rodrigues), exact near zero.
Mat3 expSO3(const Vec3& phi);
/// SO(3) logarithm, the inverse of expSO3 for angles in [0, pi].
Vec3 logSO3(const Mat3& C);
/// Left Jacobian of SO(3) and its inverse.
Mat3 leftJacobianSO3(const Vec3& phi);
Mat3 leftJacobianInvSO3(const Vec3& phi);

/// SE(3) exponential of xi = [rho; phi].
Transform expSE3(const Vec6& xi);
/// SE(3) logarithm, the inverse of expSE3.
Vec6 logSE3(const Transform& T);

/// Builds a transform from a rotation and translation.
Transform makeTransform(const Mat3& C, const Vec3& r);

/// Re-orthonormalises the rotation part (after many compositions).
Transform normalized(const Transform& T);

/// Rotation angle of T in radians and translation norm.
double rotationAngle(const Transform& T);
double translationNorm(const Transform& T);

}  // namespace vtr::geometry
