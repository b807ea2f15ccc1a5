#include "vtr/runtime/bounded_thread.hpp"

#include <pthread.h>

#include <cstdio>
#include <exception>

namespace vtr::runtime {

BoundedThread::BoundedThread(const std::string& name, std::function<void()> body)
    : done_(std::make_shared<Done>()) {
  thread_ = std::thread([done = done_, name, body = std::move(body)] {
    try {
      body();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vtr: thread %s ended by an error: %s\n", name.c_str(), e.what());
    }
    {
      const std::lock_guard lock(done->mutex);
      done->done = true;
    }
    done->cv.notify_all();
  });
  pthread_setname_np(thread_.native_handle(), name.substr(0, 15).c_str());
}

BoundedThread::~BoundedThread() {
  if (thread_.joinable()) joinFor(std::chrono::seconds(1));
}

bool BoundedThread::joinFor(std::chrono::duration<double> timeout) {
  if (!thread_.joinable()) return true;
  if (isCurrent()) {  // a thread cannot join itself: it ends on its own
    thread_.detach();
    return false;
  }
  std::unique_lock lock(done_->mutex);
  const bool done = done_->cv.wait_for(lock, timeout, [this] { return done_->done; });
  lock.unlock();
  if (done) {
    thread_.join();  // the body has returned: only the thread's exit is left
    return true;
  }
  thread_.detach();
  return false;
}

}  // namespace vtr::runtime
