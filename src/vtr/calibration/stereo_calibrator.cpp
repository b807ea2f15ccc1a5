#include "vtr/calibration/stereo_calibrator.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "vtr/calibration/calibration_error.hpp"

namespace vtr::calibration {
namespace {

constexpr double kDeg = 180.0 / M_PI;

struct MonoCalibration {
  cv::Mat K, distortion;
  std::vector<cv::Mat> rvecs, tvecs;
  double rms = 0.0;
};

struct Inputs {
  std::vector<std::vector<cv::Point3f>> board;
  std::vector<std::vector<cv::Point2f>> left, right;
};

Inputs split(const std::vector<PairObservation>& pairs) {
  Inputs in;
  for (const PairObservation& p : pairs) {
    in.board.push_back(p.board);
    in.left.push_back(p.left);
    in.right.push_back(p.right);
  }
  return in;
}

int distortionFlags(const CalibrationConfig& config) {
  return config.distortion_coefficients == 4 ? cv::CALIB_FIX_K3 : 0;
}

MonoCalibration calibrateMono(const Inputs& in, const std::vector<std::vector<cv::Point2f>>& image,
                              cv::Size size, const CalibrationConfig& config) {
  MonoCalibration m;
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-9);
  m.rms = cv::calibrateCamera(in.board, image, size, m.K, m.distortion, m.rvecs, m.tvecs,
                              distortionFlags(config), stop);
  return m;
}

cv::Point3f centreOf(const std::vector<cv::Point3f>& board) {
  cv::Point3f c(0, 0, 0);
  for (const cv::Point3f& p : board) c += p;
  return c * (1.0f / static_cast<float>(board.size()));
}

/// Transform from a 3x3 rotation matrix and a translation (CV_64F).
geometry::Transform transformOf(const cv::Mat& R, const cv::Mat& t) {
  geometry::Mat3 C;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) C(r, c) = R.at<double>(r, c);
  }
  return geometry::makeTransform(C, {t.at<double>(0), t.at<double>(1), t.at<double>(2)});
}

/// Board pose from cv::calibrateCamera's rotation vector and translation.
geometry::Transform poseOf(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  return transformOf(R, tvec);
}

camera::RawCamera rawCamera(const cv::Mat& K, const cv::Mat& distortion) {
  camera::RawCamera cam;
  cam.K = cv::Matx33d(K);
  distortion.reshape(1, 1).copyTo(cam.distortion);
  return cam;
}

void checkPairGeometry(const geometry::Transform& T_r_l, const CalibrationConfig& config) {
  const Eigen::AngleAxisd turn(T_r_l.linear());
  std::ostringstream os;
  os.precision(3);
  if (T_r_l.translation().x() >= 0.0) {
    os << "the right camera came out " << T_r_l.translation().norm() * 1000.0
       << " mm to the LEFT of the left camera: left and right images are swapped";
    throw CalibrationError(os.str());
  }
  if (std::abs(turn.angle()) * kDeg > config.max_rotation_deg) {
    os << "the two cameras point " << std::abs(turn.angle()) * kDeg << " deg apart (limit "
       << config.max_rotation_deg << "): not a stereo pair, or a pair mismatched";
    throw CalibrationError(os.str());
  }
}

StereoCalibration calibrate(const std::vector<PairObservation>& pairs, cv::Size size,
                            const CalibrationConfig& config) {
  StereoCalibration out;
  out.spread.views = pairs.size();
  if (pairs.size() < config.limits.min_views)
    throw CalibrationError(*spreadProblem(out.spread, config.limits));
  const Inputs in = split(pairs);
  MonoCalibration left = calibrateMono(in, in.left, size, config);
  MonoCalibration right = calibrateMono(in, in.right, size, config);
  out.mono_rms_left = left.rms;
  out.mono_rms_right = right.rms;
  out.spread =
      measureSpread(in.left, in.right, size, left.rvecs, left.tvecs, centreOf(pairs.front().board));
  if (auto problem = spreadProblem(out.spread, config.limits)) throw CalibrationError(*problem);

  cv::Mat R, T, E, F, per_view;
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-9);
  out.rms = cv::stereoCalibrate(in.board, in.left, in.right, left.K, left.distortion, right.K,
                                right.distortion, size, R, T, E, F, per_view,
                                cv::CALIB_USE_INTRINSIC_GUESS | distortionFlags(config), stop);
  camera::RawStereo raw;
  raw.size = size;
  raw.left = rawCamera(left.K, left.distortion);
  raw.right = rawCamera(right.K, right.distortion);
  raw.T_r_l = transformOf(R, T);
  checkPairGeometry(raw.T_r_l, config);
  try {
    out.rectified = camera::rectify(raw, "stereo calibration", config.alpha);
  } catch (const std::invalid_argument& e) {
    throw CalibrationError(e.what());
  }
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const geometry::Transform T_r_l_i =
        poseOf(right.rvecs[i], right.tvecs[i]) * poseOf(left.rvecs[i], left.tvecs[i]).inverse();
    out.pairs.push_back({pairs[i].name, per_view.at<double>(static_cast<int>(i), 0),
                         per_view.at<double>(static_cast<int>(i), 1),
                         T_r_l_i.translation().norm()});
  }
  return out;
}

}  // namespace

StereoCalibration calibrateStereo(const std::vector<PairObservation>& pairs, cv::Size size,
                                  const CalibrationConfig& config) {
  try {
    return calibrate(pairs, size, config);
  } catch (const cv::Exception& e) {
    throw CalibrationError(std::string("OpenCV could not calibrate these views: ") + e.what());
  }
}

}  // namespace vtr::calibration
