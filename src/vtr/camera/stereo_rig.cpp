#include "vtr/camera/stereo_rig.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtr::camera {
namespace {

std::string describe(const char* key, double value, const char* rule) {
  std::ostringstream os;
  os << key << " must be " << rule << ", got " << value;
  return os.str();
}

}  // namespace

std::optional<std::string> validationError(const StereoRig& rig) {
  auto finite = [](double x) { return std::isfinite(x); };
  if (!finite(rig.fx) || rig.fx <= 0.0) return describe("fx (focal length)", rig.fx, "> 0");
  if (!finite(rig.fy) || rig.fy <= 0.0) return describe("fy (focal length)", rig.fy, "> 0");
  if (rig.fx > kMaxFocalPx) return describe("fx (focal length)", rig.fx, "<= 100000 pixels");
  if (rig.fy > kMaxFocalPx) return describe("fy (focal length)", rig.fy, "<= 100000 pixels");
  if (!finite(rig.baseline) || rig.baseline <= 0.0)
    return describe("baseline", rig.baseline, "> 0 metres");
  if (rig.baseline < kMinBaselineM) return describe("baseline", rig.baseline, ">= 1 mm");
  if (rig.baseline > 10.0) return describe("baseline", rig.baseline, "<= 10 metres");
  if (rig.width <= 0 || rig.width > kMaxImageSidePx)
    return describe("width", rig.width, "1 to 100000 pixels");
  if (rig.height <= 0 || rig.height > kMaxImageSidePx)
    return describe("height", rig.height, "1 to 100000 pixels");
  if (!finite(rig.cx) || rig.cx < 0.0 || rig.cx > rig.width)
    return describe("cx (principal point)", rig.cx, "inside the image width");
  if (!finite(rig.cy) || rig.cy < 0.0 || rig.cy > rig.height)
    return describe("cy (principal point)", rig.cy, "inside the image height");
  return std::nullopt;
}

void validateOrThrow(const StereoRig& rig, const std::string& source) {
  if (auto err = validationError(rig)) {
    throw std::invalid_argument(source + ": invalid stereo calibration: " + *err);
  }
}

bool sameRig(const StereoRig& a, const StereoRig& b, double tol) {
  auto close = [tol](double x, double y) {
    return std::abs(x - y) <= tol * std::max({1.0, std::abs(x), std::abs(y)});
  };
  return a.width == b.width && a.height == b.height && close(a.fx, b.fx) && close(a.fy, b.fy) &&
         close(a.cx, b.cx) && close(a.cy, b.cy) && close(a.baseline, b.baseline);
}

StereoObservation project(const StereoRig& rig, const geometry::Vec3& p_c) {
  const double inv_z = 1.0 / p_c.z();
  return {rig.fx * p_c.x() * inv_z + rig.cx, rig.fy * p_c.y() * inv_z + rig.cy, rig.fb() * inv_z};
}

geometry::Vec3 triangulate(const StereoRig& rig, const StereoObservation& obs) {
  const double z = rig.fb() / obs.d;
  return {(obs.u - rig.cx) * z / rig.fx, (obs.v - rig.cy) * z / rig.fy, z};
}

geometry::Mat3 triangulationCovariance(const StereoRig& rig, const StereoObservation& obs,
                                       double sigma_px) {
  // p = [(u-cx) fb/(fx d), (v-cy) fb/(fy d), fb/d] as a function of (u, v, uR = u - d).
  const double z = rig.fb() / obs.d;
  const double dz_dd = -z / obs.d;
  const double x_over_z = (obs.u - rig.cx) / rig.fx;
  const double y_over_z = (obs.v - rig.cy) / rig.fy;
  Eigen::Matrix3d J_uvd;  // d p / d (u, v, d)
  J_uvd << z / rig.fx, 0, x_over_z * dz_dd, 0, z / rig.fy, y_over_z * dz_dd, 0, 0, dz_dd;
  Eigen::Matrix3d J_d;  // d (u, v, d) / d (u, v, uR)
  J_d << 1, 0, 0, 0, 1, 0, 1, 0, -1;
  const Eigen::Matrix3d J = J_uvd * J_d;
  return sigma_px * sigma_px * J * J.transpose();
}

}  // namespace vtr::camera
