#pragma once
// What the sun sees for shadow mapping: an orthographic box in the light frame l
// (x level and across the sun's azimuth, z towards the sun, y = z x x, tilted up)
// around a focus on the ground ahead of the camera. The box covers the ground disc
// of `radius` around the focus (+- height_range in height) as seen from the sun,
// and reaches `reach` metres towards the sun for casters:
//
//        sun                          half_u = radius
//          \ z_l                      half_v = radius sin(el) + height_range cos(el)
//           \   _ y_l                 |w|   <= reach
//            \ /
//   camera -> o-----> focus (ahead)   the box centre is snapped to whole texels in steps
//                                     of about `snap` metres (a world-fixed texel grid:
//                                     no crawling shadow edges as the camera moves)
//
// The rover's own shadow comes from three boxes (body, mast up to the camera, stereo
// head) in the vehicle frame v (x forward, y left, z up, origin on the ground between the
// wheels); the scene shader traces the sun's ray from each ground point against them.
#include <Eigen/Core>
#include <array>
#include <optional>

#include "vtr/geometry/se3.hpp"

namespace vtr::sim {

/// The rover as a shadow caster (never seen by the camera): vehicle frame v.
/// Simulator sets mast_forward and mast_top from its camera mount.
struct RoverShape {
  geometry::Vec3 body_size{1.0, 0.7, 0.5};  ///< length, width, height, metres
  double body_clearance = 0.15;             ///< body bottom above the ground
  double mast_forward = 0.3;                ///< mast (and camera) ahead of the axle centre
  double mast_width = 0.08;
  double mast_top = 1.0;                      ///< top of the mast: the camera height
  geometry::Vec3 head_size{0.1, 0.34, 0.08};  ///< stereo head on the mast
};

struct ShadowConfig {
  int map_size = 1024;                ///< texels per side of the sun's depth map; 0: no shadows
  double radius = 30.0;               ///< metres of ground covered around the focus
  double ahead = 10.0;                ///< focus this far ahead of the camera, horizontally
  double height_range = 12.0;         ///< receivers within +- this of the camera height
  double reach = 100.0;               ///< casters up to this far towards the sun, metres
  double snap = 4.0;                  ///< the box moves in steps of about this, metres
  double rover_penumbra = 0.03;       ///< the rover's shadow fades in over this chord, m
  int pcf_taps = 1;                   ///< bilinear depth comparisons per pixel, 1 or 4 (each
                                      ///< of 2x2 texels; 4 are softer and cost ~20 % more)
  double pcf_texels = 0.75;           ///< offset of the 4 taps
  double normal_offset_texels = 0.0;  ///< receivers lifted along their normal (against acne;
                                      ///< shortens shadows by lift / tan(elevation))
  double slope_bias = 2.5;            ///< glPolygonOffset factor of the casters
  double constant_bias = 2.0;         ///< glPolygonOffset units of the casters
  RoverShape rover;
};

struct LightView {
  geometry::Mat3 R_l_w = geometry::Mat3::Identity();  ///< rows: light x, y, z in world
  geometry::Vec3 origin_w = geometry::Vec3::Zero();   ///< box centre (snapped)
  double half_u = 1.0, half_v = 1.0, reach = 1.0;     ///< box half extents, metres
  int size = 1;                                       ///< texels per side

  /// Light coordinates (u, v, w) of a world point, relative to the box centre.
  geometry::Vec3 toLight(const geometry::Vec3& p_w) const { return R_l_w * (p_w - origin_w); }
  /// Clip coordinates of the depth pass (x, y, z in [-1, 1], z = -1 nearest the sun).
  Eigen::Matrix4d clipFromWorld() const;
  /// Shadow-map texture coordinates (s, t, depth in [0, 1]) from world coordinates.
  Eigen::Matrix4d textureFromWorld() const;
  /// Whether a sphere may cast into (or receive from) the box.
  bool touches(const geometry::Vec3& centre_w, double radius) const;
  double texelSize() const { return 2.0 * std::max(half_u, half_v) / size; }
  bool operator==(const LightView& other) const;
};

/// The sun's view for a camera at T_w_c; nullopt when the sun is below ~1 degree of
/// elevation (shadows are then left out) or the map size is 0.
std::optional<LightView> lightView(const geometry::Vec3& sun_w, const geometry::Transform& T_w_c,
                                   const ShadowConfig& config);

/// An axis-aligned box in the vehicle frame: corners lo and hi.
struct RoverBox {
  geometry::Vec3 lo = geometry::Vec3::Zero();
  geometry::Vec3 hi = geometry::Vec3::Zero();
};

/// The rover's casters: body, mast (empty when the body reaches the mast top), head.
std::array<RoverBox, 3> roverBoxes(const RoverShape& shape);

}  // namespace vtr::sim
