#pragma once
// A named thread joined with a timeout (runtime.hpp: every wait has one, and the runtime
// shuts down in bounded time even when an observer is blocked forever). The body must own
// what it touches (capture shared_ptrs, not `this`): a thread that has not returned in time
// is detached and left to finish on its own, so nothing it uses may be destroyed under it.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace vtr::runtime {

class BoundedThread {
 public:
  BoundedThread() = default;
  /// Starts `body` on a thread named `name` (at most 15 characters are kept). An exception
  /// leaving the body is reported on stderr and ends the thread.
  BoundedThread(const std::string& name, std::function<void()> body);
  /// joinFor(1 s) if still joinable.
  ~BoundedThread();
  BoundedThread(const BoundedThread&) = delete;
  BoundedThread& operator=(const BoundedThread&) = delete;

  /// true: the body returned and the thread is joined; false: it was still running after
  /// `timeout` (or this is that thread) and is now detached.
  bool joinFor(std::chrono::duration<double> timeout);
  /// Called on this thread.
  bool isCurrent() const { return std::this_thread::get_id() == thread_.get_id(); }
  bool joinable() const { return thread_.joinable(); }

 private:
  struct Done {
    std::mutex mutex;
    std::condition_variable cv;
    bool done = false;
  };
  std::shared_ptr<Done> done_;
  std::thread thread_;
};

}  // namespace vtr::runtime
