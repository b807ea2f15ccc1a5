#pragma once
// Sensor faults at the runtime's frame intake (runtime.hpp), so that every frame source (a
// recording, the simulator, a live camera) is checked the same way before a pass sees a frame.
//
//   frame ──> classifyFrame ──> fault? ──no──> the pass (VO, localization, control)
//                                  │yes
//                                  └─> skipped (not fed to VO, the last command held)
//                                      ... more than max_bad_frames in a row, or bad for
//                                      longer than max_bad_s since the last good frame:
//                                      the pass stops (zero command), the reason names it
//
// A fault of one frame: an image missing (left or right empty), black (mean grey level below
// black_mean), saturated (mean above saturated_mean) or frozen (byte-identical to the
// previous frame's image of that camera: a real sensor's noise never repeats). Timestamps
// out of order are refused earlier, at push() (runtime.hpp); SensorHealth counts them and
// says when too many came in a row.
#include <cstdint>
#include <optional>
#include <string>

#include "vtr/runtime/stereo_input.hpp"

namespace vtr::runtime {

struct SensorFaultConfig {
  bool enabled = true;            ///< false: no frame is checked (stamps are still refused)
  double black_mean = 8.0;        ///< an image whose mean grey level is below this is black
  double saturated_mean = 250.0;  ///< ... above this, saturated
  bool detect_frozen = true;      ///< an image byte-identical to the previous one is frozen
  int max_bad_frames = 3;         ///< bad frames in a row skipped; one more stops the pass
  double max_bad_s = 0.5;         ///< the pass also stops once frames were bad this long (s)
  int max_bad_stamps = 3;         ///< out-of-order stamps in a row refused; one more stops
};

/// "KEY PROBLEM" (key relative to the section) when the config is not valid.
std::optional<std::string> validationError(const SensorFaultConfig& c);

enum class FrameFault {
  kNone,
  kLeftMissing,
  kRightMissing,
  kBothMissing,
  kBlack,
  kSaturated,
  kFrozen
};

/// One frame's fault and which camera (both when the pair is affected alike).
struct FrameVerdict {
  FrameFault fault = FrameFault::kNone;
  bool left = false, right = false;  ///< the cameras affected
  double mean = 0.0;                 ///< of the affected image (black, saturated)
  explicit operator bool() const { return fault != FrameFault::kNone; }
};

/// The fault of `input`, compared with the previous frame for frozen images (none: first).
FrameVerdict classifyFrame(const StereoInput& input, const StereoInput* previous,
                           const SensorFaultConfig& config);

/// "right camera missing", "images black", "left camera frozen", ...
std::string describe(const FrameVerdict& v);

/// Faults seen during one pass (skipped frames and refused stamps).
struct SensorFaultCounts {
  std::uint64_t missing = 0, black = 0, saturated = 0, frozen = 0;
  std::uint64_t stamps = 0;       ///< frames refused for their timestamp
  std::uint64_t longest_run = 0;  ///< most bad frames in a row
  std::uint64_t skipped() const { return missing + black + saturated + frozen; }
  bool any() const { return skipped() + stamps > 0; }
};

/// "3 frames skipped (2 black, 1 frozen; at most 2 in a row), 1 stamp refused"; "none".
std::string describe(const SensorFaultCounts& c);

/// What the runtime does with a frame.
struct FrameDecision {
  bool use = true;                  ///< hand it to the pass
  FrameVerdict verdict;             ///< its fault, when not used
  std::optional<std::string> stop;  ///< stop the pass, with this reason
};

/// The state of the checks over a pass: consecutive bad frames and the counts (frames are
/// numbered from 1 in each pass). Used on the runtime's processing thread only.
class SensorHealth {
 public:
  explicit SensorHealth(SensorFaultConfig config = {}) : config_(config) {}
  /// A new pass: counts and runs start again.
  void reset();
  FrameDecision check(const StereoInput& input);
  const SensorFaultCounts& counts() const { return counts_; }

 private:
  std::optional<std::string> stopReason(const FrameVerdict& v, double stamp) const;

  SensorFaultConfig config_;
  SensorFaultCounts counts_;
  std::optional<StereoInput> previous_;  ///< image headers only (shared buffers)
  std::optional<double> last_good_stamp_;
  std::uint64_t frames_ = 0;     ///< frames checked in this pass (1 = the first)
  std::uint64_t run_first_ = 0;  ///< first frame of the current run of bad frames
  double run_first_stamp_ = 0.0;
  SensorFaultCounts run_;  ///< the current run's bad frames
};

/// Runs of frames refused for their timestamp (not after the previous accepted frame's, or
/// not finite). Used by push() under the runtime's lock.
class StampCheck {
 public:
  explicit StampCheck(int max_bad_stamps = SensorFaultConfig{}.max_bad_stamps)
      : max_(max_bad_stamps) {}
  void reset() { run_ = refused_ = 0; }
  /// Counts a refused stamp (`last`: the previous accepted one); the reason to stop, once,
  /// when more than max_bad_stamps came in a row.
  std::optional<std::string> refused(double stamp, double last);
  void accepted() { run_ = 0; }
  std::uint64_t refusedCount() const { return refused_; }

 private:
  int max_;
  std::uint64_t run_ = 0, refused_ = 0;
};

}  // namespace vtr::runtime
