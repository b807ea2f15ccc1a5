#pragma once
// Sensor faults injected into a frame source: a wrapper between the source and
// Runtime::push, for the closed-loop fault tests and demonstrations of the runtime's checks
// (runtime/sensor_health.hpp). Each window turns frames [first, first + frames) of the source
// (numbered from 0 as pushed) into what a faulty camera or clock would deliver; the ground
// truth rides along unchanged.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "vtr/runtime/stereo_input.hpp"

namespace vtr::sources {

enum class InjectedFault {
  kBlack,         ///< both images all 0
  kSaturated,     ///< both images all 255
  kFrozen,        ///< the last delivered pair again, byte-identical (new stamp)
  kLeftMissing,   ///< the left image empty
  kRightMissing,  ///< the right image empty
  kStampBack,     ///< the stamp 1 s before the last delivered one
  kStampRepeat,   ///< the last delivered stamp again
};

struct FaultWindow {
  InjectedFault fault = InjectedFault::kBlack;
  std::size_t first = 0;   ///< first source frame affected
  std::size_t frames = 1;  ///< how many
};

/// What a frame source hands on: the frame as delivered, given its index (0 = first).
using FrameFilter = std::function<runtime::StereoInput(runtime::StereoInput, std::size_t)>;

class FaultInjector {
 public:
  explicit FaultInjector(std::vector<FaultWindow> windows) : windows_(std::move(windows)) {}
  runtime::StereoInput apply(runtime::StereoInput input, std::size_t index);
  /// Frames changed so far.
  std::size_t injected() const { return injected_; }
  /// A FrameFilter calling apply() on a shared injector.
  static FrameFilter filter(std::shared_ptr<FaultInjector> injector);

 private:
  std::optional<InjectedFault> faultAt(std::size_t index) const;

  std::vector<FaultWindow> windows_;
  std::optional<runtime::StereoInput> last_;  ///< the last delivered frame
  std::size_t injected_ = 0;
};

}  // namespace vtr::sources
