#pragma once
// Observers and command sinks: the runtime's outputs (runtime.hpp).
//
// An observer is called with every snapshot. How it is called is its choice:
//   kInline  on the processing thread, right after the frame; it sees every snapshot in
//            order and delays the next frame by its own time, so it must be quick (a CSV
//            line, a few numbers). For loggers and metrics that must not miss a frame.
//   kLatest  on a thread of its own that the runtime starts: it gets the newest snapshot
//            when it is ready for one and skips those that came meanwhile (counted), so a
//            slow observer (a network link, a viewer) never slows navigation.
// Either way it is told of every pass's end (onOutcome), once and in order with its
// snapshots: outcomes are never skipped. An observer is removed with the id addObserver gave;
// one that throws is not called again.
#include <cstdint>

#include "vtr/control/velocity_command.hpp"
#include "vtr/core/strong_id.hpp"
#include "vtr/runtime/pass_outcome.hpp"
#include "vtr/runtime/snapshot.hpp"

namespace vtr::runtime {

enum class ObserverDelivery { kInline, kLatest };

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void onSnapshot(const SnapshotPtr& snapshot) = 0;
  /// A pass ended (completed, stopped with a code, cancelled).
  virtual void onOutcome(const PassOutcome& /*outcome*/) {}
  virtual ObserverDelivery delivery() const { return ObserverDelivery::kInline; }
  /// Whether snapshots should carry the left image (Snapshot::view).
  virtual bool wantsImages() const { return false; }
};

/// Names an added observer, to remove it (Runtime::removeObserver).
struct ObserverIdTag {};
using ObserverId = StrongId<ObserverIdTag, std::uint64_t>;

/// Where velocity commands go (a rover driver, the simulator, a ROS cmd_vel publisher).
/// Called on the processing thread: once per processed repeat frame, and with zero on every
/// stop, pause, end of route and error. Never called with a non-finite value.
class CommandSink {
 public:
  virtual ~CommandSink() = default;
  virtual void send(const control::VelocityCommand& command, double stamp) = 0;
};

}  // namespace vtr::runtime
