#pragma once
// What the runtime tells its observers after every frame and every change of mode: one
// immutable, typed snapshot (shared as std::shared_ptr<const Snapshot>, never copied per
// observer). The pass's own record of the frame rides in it as the pipeline made it
// (navigation::RepeatFrame, navigation::TeachFrame, with the features matched), shared, not
// copied; the left image comes only when an observer asks for it (Observer::wantsImages).
// Between passes a snapshot carries no pass state: the last pass is in last_outcome.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "vtr/control/velocity_command.hpp"
#include "vtr/navigation/repeat_types.hpp"
#include "vtr/navigation/teach_frame.hpp"
#include "vtr/runtime/command.hpp"
#include "vtr/runtime/pass_outcome.hpp"
#include "vtr/runtime/sensor_health.hpp"
#include "vtr/runtime/stereo_input.hpp"

namespace vtr::runtime {

enum class Mode { kIdle, kTeaching, kRepeating, kPaused, kStopped };
/// "idle", "teaching", "repeating", "paused", "stopped".
std::string_view toString(Mode mode);

/// The frame's left image, for viewers. It may point into a buffer the source borrowed (a
/// ROS message): `owner` keeps that alive as long as the view lives.
struct FrameView {
  cv::Mat left;
  std::shared_ptr<const void> owner;  ///< the pair's (camera::StereoPair::owner); may be null
};

/// Milliseconds per stage on this frame.
struct StageTimes {
  double extract_ms = 0.0, odometry_ms = 0.0, localize_ms = 0.0, control_ms = 0.0;
  double teach_ms = 0.0;     ///< submap builder and store
  double pipeline_ms = 0.0;  ///< all of the above
  double handover_ms = 0.0;  ///< from push() to the processing thread taking the frame
  /// The runtime's own work on the last frame (snapshot, observers, sink).
  double runtime_ms = 0.0;
  double source_ms = 0.0;  ///< what the frame source says producing the frame took (render, read)
};

struct Counters {
  std::uint64_t received = 0;         ///< frames pushed
  std::uint64_t processed = 0;        ///< frames processed
  std::uint64_t dropped = 0;          ///< replaced by a newer frame before processing
  std::uint64_t rejected_stamps = 0;  ///< stamp not after the last one (or not finite)
};

/// The last command refused, and why.
struct RefusalRecord {
  std::string command;  ///< commandName(): "start repeat", ...
  Refusal code = Refusal::kNone;
  std::string reason;
};

struct Snapshot {
  std::uint64_t sequence = 0;  ///< increases with every snapshot
  double stamp = 0.0;          ///< of the frame (the last one, for a mode change)
  bool frame = true;           ///< false: published for a change of mode or a command
  /// The pass ran this frame (repeat/teach are its record of it); false for a frame skipped
  /// for a fault (frame_fault), one between passes, and a snapshot that is not a frame.
  bool processed = false;
  Mode mode = Mode::kIdle;
  Mode paused_from = Mode::kIdle;  ///< kTeaching or kRepeating while kPaused
  std::string route;               ///< route of the pass (empty when none runs)
  PassId pass;                     ///< the pass running or paused (0: none)
  /// The repeat pass's latest frame: while a repeat runs, and on the frame that ends it.
  std::shared_ptr<const navigation::RepeatFrame> repeat;
  /// The teach pass's latest frame: while a teach runs.
  std::shared_ptr<const navigation::TeachFrame> teach;
  control::VelocityCommand command;  ///< as sent to the sink on this frame (zero if none)
  StageTimes times;
  Counters counters;
  SensorFaultCounts faults;  ///< of the current (or last) pass
  std::string frame_fault;   ///< this frame was skipped, for this fault ("images black")
  std::optional<RefusalRecord> last_refusal;
  /// How the last pass ended (none before the first ends).
  std::shared_ptr<const PassOutcome> last_outcome;
  StopCode stop_code = StopCode::kNone;  ///< why the runtime is stopped (kStopped)
  std::string stop_reason;
  std::string last_event;  ///< e.g. "repeat of route r complete", "teach of route r saved"
  std::optional<GroundTruth> truth;       ///< from the frame source, for evaluation only
  std::shared_ptr<const FrameView> view;  ///< only when an observer wants images
};

using SnapshotPtr = std::shared_ptr<const Snapshot>;

}  // namespace vtr::runtime
