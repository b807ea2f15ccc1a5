#include "vtr/sim/stereo_camera.hpp"

#include <cmath>

namespace vtr::sim {

camera::StereoRig defaultSimRig() {
  camera::StereoRig rig;
  rig.fx = 400.0;
  rig.fy = 400.0;
  rig.cx = 319.5;
  rig.cy = 239.5;
  rig.baseline = 0.24;
  rig.width = 640;
  rig.height = 480;
  return rig;
}

geometry::Transform cameraMount(double height, double forward, double tilt_down) {
  const double c = std::cos(tilt_down);
  const double s = std::sin(tilt_down);
  const geometry::Vec3 z_c(c, 0.0, -s);      // optical axis
  const geometry::Vec3 x_c(0.0, -1.0, 0.0);  // image right = vehicle right
  geometry::Transform T_v_c = geometry::Transform::Identity();
  T_v_c.linear().col(0) = x_c;
  T_v_c.linear().col(1) = z_c.cross(x_c);
  T_v_c.linear().col(2) = z_c;
  T_v_c.translation() = geometry::Vec3(forward, 0.0, height);
  return T_v_c;
}

}  // namespace vtr::sim
