#include "vtr/sources/frame_faults.hpp"

#include <memory>

namespace vtr::sources {

std::optional<InjectedFault> FaultInjector::faultAt(std::size_t index) const {
  for (const FaultWindow& w : windows_)
    if (index >= w.first && index < w.first + w.frames) return w.fault;
  return std::nullopt;
}

runtime::StereoInput FaultInjector::apply(runtime::StereoInput in, std::size_t index) {
  const std::optional<InjectedFault> fault = faultAt(index);
  if (fault) {
    ++injected_;
    switch (*fault) {
      case InjectedFault::kBlack:
        in.pair.left = cv::Mat::zeros(in.pair.left.size(), in.pair.left.type());
        in.pair.right = cv::Mat::zeros(in.pair.right.size(), in.pair.right.type());
        break;
      case InjectedFault::kSaturated:
        in.pair.left = cv::Mat(in.pair.left.size(), in.pair.left.type(), cv::Scalar::all(255));
        in.pair.right = cv::Mat(in.pair.right.size(), in.pair.right.type(), cv::Scalar::all(255));
        break;
      case InjectedFault::kFrozen:
        if (last_) {
          in.pair.left = last_->pair.left.clone();
          in.pair.right = last_->pair.right.clone();
        }
        break;
      case InjectedFault::kLeftMissing:
        in.pair.left = cv::Mat();
        break;
      case InjectedFault::kRightMissing:
        in.pair.right = cv::Mat();
        break;
      case InjectedFault::kStampBack:
        if (last_) in.pair.stamp = last_->pair.stamp - 1.0;
        break;
      case InjectedFault::kStampRepeat:
        if (last_) in.pair.stamp = last_->pair.stamp;
        break;
    }
  }
  // A refused stamp does not move the clock the next frames are compared with.
  const bool bad_stamp =
      fault && (*fault == InjectedFault::kStampBack || *fault == InjectedFault::kStampRepeat);
  if (!bad_stamp || !last_) last_ = in;
  return in;
}

FrameFilter FaultInjector::filter(std::shared_ptr<FaultInjector> injector) {
  return [injector](runtime::StereoInput in, std::size_t index) {
    return injector->apply(std::move(in), index);
  };
}

}  // namespace vtr::sources
