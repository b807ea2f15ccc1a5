#include "vtr/navigation/front_end.hpp"

#include <chrono>

namespace vtr::navigation {

FrontEnd::FrontEnd(const camera::StereoRig& rig, const FrontEndConfig& config)
    : extractor_(rig, config.extractor), vo_(rig, config.odometry) {}

TrackedFrame FrontEnd::process(const cv::Mat& left, const cv::Mat& right, double timestamp) {
  using Clock = std::chrono::steady_clock;
  TrackedFrame out;
  vision::ExtractionTimes times;
  out.frame = extractor_.extract(left, right, timestamp, &times);
  out.extract_ms = times.detect_ms + times.stereo_ms;
  const auto start = Clock::now();
  out.estimate = vo_.process(out.frame);
  out.odometry_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return out;
}

}  // namespace vtr::navigation
