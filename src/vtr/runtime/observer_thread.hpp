#pragma once
// A kLatest observer on a thread of its own (observer.hpp): the processing thread offers
// each snapshot and returns at once; the observer's thread takes the newest one when it is
// ready, and snapshots it had no time for are skipped (counted). Outcomes are queued, never
// skipped, and delivered in order with the snapshots around them.
//
// The thread owns what it touches (the observer, the queue), so an observer blocked
// forever (a socket that never drains) costs only its own thread: joinFor() gives up on it
// and the runtime shuts down regardless.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <variant>

#include "vtr/runtime/bounded_thread.hpp"
#include "vtr/runtime/observer.hpp"

namespace vtr::runtime {

class ObserverThread {
 public:
  explicit ObserverThread(std::shared_ptr<Observer> observer);
  /// requestStop(), then joinFor(0.5 s).
  ~ObserverThread();
  ObserverThread(const ObserverThread&) = delete;
  ObserverThread& operator=(const ObserverThread&) = delete;

  /// Never blocks on the observer.
  void offer(SnapshotPtr snapshot);
  void offerOutcome(PassOutcome outcome);
  /// What waits is still delivered; then the thread ends.
  void requestStop();
  /// true: ended and joined; false: still inside the observer after `timeout`, left to end
  /// on its own (or called from the observer's own thread).
  bool joinFor(std::chrono::duration<double> timeout);
  std::uint64_t skipped() const;
  /// Called from the observer's own thread (from inside its onSnapshot).
  bool isCurrent() const { return thread_.isCurrent(); }
  const std::shared_ptr<Observer>& observer() const { return state_->observer; }

  /// The items waiting and the flags, shared with the thread.
  struct State {
    std::shared_ptr<Observer> observer;
    mutable std::mutex mutex;
    std::condition_variable wake;
    std::deque<std::variant<SnapshotPtr, PassOutcome>> waiting;  ///< consecutive snapshots merge
    std::uint64_t skipped = 0;
    bool quit = false;
  };

 private:
  std::shared_ptr<State> state_;
  BoundedThread thread_;
};

}  // namespace vtr::runtime
