#pragma once
// A session lives as long as the robot (design.md section 6): one Runtime and one frame
// source for the whole process. The source runs on a thread the session starts, names and
// joins ("vtr-source"): it takes the source's frames and pushes them to the runtime, and for a
// lockstep source (the simulator robot) waits for each to be processed and hands the snapshot
// back, so the robot drives by the runtime's command before the next frame is made.
//
//   source.next() ──> Runtime::push ──(lockstep: flush)──> hook(snapshot) ──> source.afterFrame
//        ^                                                                       │
//        └──────────────────────────── next frame ───────────────────────────────┘
//
// Operators (the console, a ROS node, a pass script) command the runtime at any time; the
// frames keep flowing between passes (the robot stands still, the page shows the camera).
// A pass script drives a whole pass through the same session: it halts the source where the
// pass ends (the hook), so `vtr teach --sim` and `vtr repeat --sim` run frame for frame what a
// live session runs.
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "vtr/runtime/bounded_thread.hpp"
#include "vtr/runtime/runtime.hpp"
#include "vtr/session/frame_source.hpp"

namespace vtr::session {

struct SessionSetup {
  std::filesystem::path maps = "maps";  ///< the map folder (must exist)
  runtime::Config config;
  /// Where commands go besides the snapshot (a motor driver, cmd_vel); may be null.
  std::shared_ptr<runtime::CommandSink> sink;
  /// The camera mount when the source does not know it (default: identity).
  std::optional<geometry::Transform> T_v_c;
  bool start_running = true;  ///< false: no frame until run()
  /// Tests: fake passes instead of the pipelines (runtime::RuntimeSetup::factory).
  std::shared_ptr<runtime::PassFactory> factory;
};

/// What the source thread is doing.
struct SourceStatus {
  std::uint64_t frames = 0;  ///< pushed since the session started
  bool running = false;      ///< frames flow (not halted, not ended)
  bool ended = false;        ///< the source has no more frames
  std::string error;         ///< the source failed with this (it is stopped)
};

class Session {
 public:
  /// Called on the source thread after each frame (lockstep: processed; else pushed), before
  /// afterFrame; false halts the source before its next frame.
  using FrameHook = std::function<bool(const runtime::Snapshot& snapshot)>;

  /// Builds the runtime on the source's camera and starts the source thread. Throws
  /// std::invalid_argument for a bad config or rig.
  Session(std::shared_ptr<FrameSource> source, SessionSetup setup);
  /// Stops the source thread (at most 10 s: the simulator's first frame builds its world),
  /// then the runtime (runtime.hpp).
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  runtime::Runtime& runtime();
  FrameSource& source();

  /// Frames flow again (after a halt, or a session set up halted).
  void run();
  /// Frames stop before the next one; returns once the source thread is between frames
  /// (false after `timeout_s`).
  bool halt(double timeout_s = 30.0);
  void setFrameHook(FrameHook hook);
  SourceStatus status() const;
  /// Waits until the source halts, ends or fails; throws std::runtime_error when no frame
  /// was pushed for `stall_s` meanwhile (a hung source or runtime) or the source failed.
  SourceStatus waitUntilStopped(double stall_s = 120.0);

  struct State;

 private:
  std::shared_ptr<State> state_;  ///< shared with the source thread (bounded join)
  std::optional<runtime::BoundedThread> thread_;
};

}  // namespace vtr::session
