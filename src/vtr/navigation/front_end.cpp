#include "vtr/navigation/front_end.hpp"

#include <chrono>

namespace vtr::navigation {

FrontEnd::FrontEnd(const camera::StereoRig& rig, const FrontEndConfig& config)
    : extractor_(rig, config.extractor), vo_(rig, config.odometry) {}

TrackedFrame FrontEnd::process(const cv::Mat& left, const cv::Mat& right, double timestamp,
                               const odometry::MotionPrior* prior) {
  using Clock = std::chrono::steady_clock;
  TrackedFrame out;
  vision::ExtractionTimes times;
  out.frame = extractor_.extract(left, right, timestamp, &times);
  out.extract_ms = times.detect_ms + times.stereo_ms;
  out.image_noise = times.noise_sigma;
  out.image_gain = times.denoised || times.gain != 1.0 ? times.gain : 1.0;
  out.denoised = times.denoised;
  const auto start = Clock::now();
  out.estimate = vo_.process(out.frame, prior);
  out.odometry_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return out;
}

}  // namespace vtr::navigation
