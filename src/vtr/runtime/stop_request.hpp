#pragma once
// A request to stop a pass from outside the loop that drives it (an operator, a signal
// thread in the CLI): the pass scripts (vtr/passes) check it between frames, stop the runtime
// with the reason (zero command, the current write finished or rolled back, the store
// closed) and throw Interrupted. Any thread; not for a signal handler (it takes a lock).
#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string>

namespace vtr::runtime {

class StopRequest {
 public:
  /// The first reason wins; later requests change nothing.
  void request(const std::string& reason) {
    const std::lock_guard lock(mutex_);
    if (requested_) return;
    reason_ = reason;
    requested_ = true;
  }
  bool requested() const { return requested_.load(); }
  std::string reason() const {
    const std::lock_guard lock(mutex_);
    return reason_;
  }

 private:
  mutable std::mutex mutex_;
  std::string reason_;
  std::atomic<bool> requested_{false};
};

/// Thrown by a driver whose pass was stopped by a StopRequest; what() is the reason.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vtr::runtime
