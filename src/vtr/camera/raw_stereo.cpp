#include "vtr/camera/raw_stereo.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace vtr::camera {
namespace {

cv::Matx33d toCv(const geometry::Mat3& C) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out(r, c) = C(r, c);
  }
  return out;
}

geometry::Mat3 toEigen(const cv::Mat& C) {
  geometry::Mat3 out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out(r, c) = C.at<double>(r, c);
  }
  return out;
}

bool isRotation(const geometry::Mat3& C, double tolerance) {
  return C.allFinite() && (C * C.transpose() - geometry::Mat3::Identity()).norm() < tolerance &&
         C.determinant() > 0.0;
}

std::optional<std::string> cameraError(const RawCamera& cam, const cv::Size& size,
                                       const char* name) {
  const cv::Matx33d& K = cam.K;
  std::ostringstream os;
  os << name << " camera: ";
  if (!(std::isfinite(K(0, 0)) && K(0, 0) > 0 && std::isfinite(K(1, 1)) && K(1, 1) > 0)) {
    os << "focal length must be > 0, got fx " << K(0, 0) << " fy " << K(1, 1);
    return os.str();
  }
  if (!(K(0, 2) >= 0 && K(0, 2) <= size.width && K(1, 2) >= 0 && K(1, 2) <= size.height)) {
    os << "principal point (" << K(0, 2) << ", " << K(1, 2) << ") outside the " << size.width << "x"
       << size.height << " image";
    return os.str();
  }
  const std::size_t n = cam.distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
    os << "distortion needs 0, 4, 5, 8, 12 or 14 coefficients, has " << n;
    return os.str();
  }
  for (double d : cam.distortion) {
    if (!std::isfinite(d)) return os.str() + "distortion coefficient is not finite";
  }
  return std::nullopt;
}

/// Both rectified cameras: the rig's intrinsics (a pure rotation maps raw rays to
/// rectified ones, so the right camera's -fx b column plays no part in a remap).
cv::Matx33d rectifiedK(const StereoRig& rig) {
  return {rig.fx, 0.0, rig.cx, 0.0, rig.fy, rig.cy, 0.0, 0.0, 1.0};
}

/// For every pixel of the raw image, where it lands in the rectified image.
void rawToRectified(const RawCamera& cam, const cv::Size& size, const geometry::Mat3& C_rect_raw,
                    const cv::Mat& P, cv::Mat* map_x, cv::Mat* map_y) {
  std::vector<cv::Point2f> grid;
  grid.reserve(static_cast<std::size_t>(size.area()));
  for (int v = 0; v < size.height; ++v) {
    for (int u = 0; u < size.width; ++u) grid.emplace_back(static_cast<float>(u), v);
  }
  std::vector<cv::Point2f> rect;
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-10);
  cv::undistortPoints(grid, rect, cv::Mat(cam.K), cam.distortion, cv::Mat(toCv(C_rect_raw)), P,
                      stop);
  *map_x = cv::Mat(size, CV_32FC1);
  *map_y = cv::Mat(size, CV_32FC1);
  for (int v = 0; v < size.height; ++v) {
    for (int u = 0; u < size.width; ++u) {
      const cv::Point2f& p = rect[static_cast<std::size_t>(v * size.width + u)];
      map_x->at<float>(v, u) = p.x;
      map_y->at<float>(v, u) = p.y;
    }
  }
}

}  // namespace

std::optional<std::string> validationError(const RawStereo& raw) {
  if (raw.size.width <= 0 || raw.size.height <= 0) {
    std::ostringstream os;
    os << "raw image size must be > 0, got " << raw.size.width << "x" << raw.size.height;
    return os.str();
  }
  if (auto err = cameraError(raw.left, raw.size, "left")) return err;
  if (auto err = cameraError(raw.right, raw.size, "right")) return err;
  if (!isRotation(raw.T_r_l.linear(), 1e-6) || !raw.T_r_l.translation().allFinite())
    return std::string("extrinsics T_r_l are not a rigid transform");
  if (raw.T_r_l.translation().norm() <= 0.0)
    return std::string("extrinsics T_r_l: the cameras are at the same place (baseline 0)");
  return std::nullopt;
}

std::optional<std::string> rectificationError(const RawStereo& raw, const StereoRig& rig) {
  if (auto err = validationError(raw)) return err;
  if (auto err = validationError(rig)) return "rectified rig: " + *err;
  if (!isRotation(raw.C_lr_l, 1e-6) || !isRotation(raw.C_rr_r, 1e-6))
    return std::string("rectifying rotations are not rotation matrices");
  if (rig.width != raw.size.width || rig.height != raw.size.height) {
    std::ostringstream os;
    os << "rectified size " << rig.width << "x" << rig.height << " differs from the raw size "
       << raw.size.width << "x" << raw.size.height;
    return os.str();
  }
  const geometry::Mat3 C = raw.C_rr_r * raw.T_r_l.linear() * raw.C_lr_l.transpose();
  if ((C - geometry::Mat3::Identity()).norm() > 1e-6)
    return std::string("rectified cameras are not parallel (C_rr_r C_r_l C_lr_l^T != I)");
  const geometry::Vec3 t = raw.C_rr_r * raw.T_r_l.translation();
  if ((t - geometry::Vec3(-rig.baseline, 0.0, 0.0)).norm() > 1e-6 * rig.baseline) {
    std::ostringstream os;
    os << "rectified right camera at (" << -t.x() << ", " << -t.y() << ", " << -t.z()
       << ") m of the left, expected (" << rig.baseline << ", 0, 0) from the baseline";
    return os.str();
  }
  return std::nullopt;
}

RectifiedStereo rectify(const RawStereo& raw, const std::string& source, double alpha) {
  if (auto err = validationError(raw)) {
    throw std::invalid_argument(source + ": invalid raw stereo calibration: " + *err);
  }
  if (raw.T_r_l.translation().x() >= 0.0) {
    throw std::invalid_argument(source +
                                ": the right camera is not to the right of the left one "
                                "(are left and right swapped?)");
  }
  const cv::Vec3d t(raw.T_r_l.translation().x(), raw.T_r_l.translation().y(),
                    raw.T_r_l.translation().z());
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(cv::Mat(raw.left.K), raw.left.distortion, cv::Mat(raw.right.K),
                    raw.right.distortion, raw.size, cv::Mat(toCv(raw.T_r_l.linear())), t, R1, R2,
                    P1, P2, Q, cv::CALIB_ZERO_DISPARITY, alpha, raw.size);
  RectifiedStereo out;
  out.raw = raw;
  out.raw.C_lr_l = toEigen(R1);
  out.raw.C_rr_r = toEigen(R2);
  out.rig = {P1.at<double>(0, 0), P1.at<double>(1, 1), P1.at<double>(0, 2), P1.at<double>(1, 2),
             cv::norm(t),         raw.size.width,      raw.size.height};
  validateOrThrow(out.rig, source);
  return out;
}

void StereoRemap::apply(const cv::Mat& left_in, const cv::Mat& right_in, cv::Mat* left_out,
                        cv::Mat* right_out) const {
  cv::remap(left_in, *left_out, left_x, left_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::remap(right_in, *right_out, right_x, right_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

StereoRemap rectifyMaps(const RawStereo& raw, const StereoRig& rig) {
  StereoRemap m;
  m.in_size = raw.size;
  m.out_size = cv::Size(rig.width, rig.height);
  const cv::Mat K(rectifiedK(rig));
  cv::initUndistortRectifyMap(cv::Mat(raw.left.K), raw.left.distortion, cv::Mat(toCv(raw.C_lr_l)),
                              K, m.out_size, CV_32FC1, m.left_x, m.left_y);
  cv::initUndistortRectifyMap(cv::Mat(raw.right.K), raw.right.distortion, cv::Mat(toCv(raw.C_rr_r)),
                              K, m.out_size, CV_32FC1, m.right_x, m.right_y);
  return m;
}

StereoRemap distortMaps(const RawStereo& raw, const StereoRig& rig) {
  StereoRemap m;
  m.in_size = cv::Size(rig.width, rig.height);
  m.out_size = raw.size;
  rawToRectified(raw.left, raw.size, raw.C_lr_l, cv::Mat(rectifiedK(rig)), &m.left_x, &m.left_y);
  rawToRectified(raw.right, raw.size, raw.C_rr_r, cv::Mat(rectifiedK(rig)), &m.right_x, &m.right_y);
  return m;
}

}  // namespace vtr::camera
