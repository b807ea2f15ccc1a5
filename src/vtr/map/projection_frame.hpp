#pragma once
// The projection frame p of a submap (paper eqs. 6-11, design.md 3.6-3.7 and 4).
//
// C_m_p = C1(gamma) C2(beta) C3(alpha) in the passive convention (the paper's
// printed matrix (6) has typos; this product is what it means). Its third
// column is the ground-plane normal n = [n1 n2 n3]:
//
//     beta  = asin(-n1)
//     gamma = atan2(cos(beta) n2, cos(beta) n3)
//     alpha : the x axis of the first vehicle frame v_0 lies in the x-z plane
//             of p, pointing to +x (so the first reference heading is 0).
//
// The origin of p is the first reference vehicle position r_m_v0, so
// T_m_p = (C_m_p, r_m_v0) and a vehicle pose maps to p as
//
//     r_p_v = C_m_p^T (r_m_v - r_m_v0),   C_p_v = C_m_p^T C_m_v   (eqs. 9-11)
//
//        z_p = n
//         ^   x_v0 (in the x-z plane of p)
//         |  /
//         | /
//         +-------> x_p        (y_p = z_p x x_p)
//       r_m_v0
#include <vector>

#include "vtr/geometry/pose2d.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::map {

struct ProjectionAngles {
  double alpha = 0.0;
  double beta = 0.0;
  double gamma = 0.0;
};

/// The angles of eqs. (7)-(8) for unit normal n (in m) and first vehicle attitude C_m_v0.
ProjectionAngles projectionAngles(const geometry::Vec3& n_m, const geometry::Mat3& C_m_v0);

/// C_m_p = C1(gamma) C2(beta) C3(alpha).
geometry::Mat3 projectionRotation(const ProjectionAngles& angles);

/// T_m_p: rotation C_m_p from n and v_0, origin at r_m_v0.
geometry::Transform projectionFrame(const geometry::Vec3& n_m, const geometry::Transform& T_m_v0);

/// Vehicle pose in p: T_p_v = T_m_p^-1 T_m_v, i.e. eqs. (9)-(11).
geometry::Transform toProjectionFrame(const geometry::Transform& T_m_p,
                                      const geometry::Transform& T_m_v);

/// (x, y, theta) of vehicle pose T_m_v in the p frame T_m_p (design.md section 4).
geometry::Pose2D projectTo2d(const geometry::Transform& T_m_p, const geometry::Transform& T_m_v);

/// (x, y, theta) of a pose already in p.
geometry::Pose2D toPose2(const geometry::Transform& T_p_v);

}  // namespace vtr::map
