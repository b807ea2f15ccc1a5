#include "vtr/runtime/observer_thread.hpp"

#include <pthread.h>

#include <chrono>
#include <cstdio>

namespace vtr::runtime {

ObserverThread::ObserverThread(std::shared_ptr<Observer> observer)
    : observer_(std::move(observer)), thread_([this] { run(); }) {
  pthread_setname_np(thread_.native_handle(), "vtr-observer");
}

ObserverThread::~ObserverThread() {
  {
    const std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void ObserverThread::offer(SnapshotPtr snapshot) {
  {
    const std::lock_guard lock(mutex_);
    if (waiting_) ++skipped_;
    waiting_ = std::move(snapshot);
  }
  wake_.notify_one();
}

std::uint64_t ObserverThread::skipped() const {
  const std::lock_guard lock(mutex_);
  return skipped_;
}

void ObserverThread::run() {
  for (;;) {
    SnapshotPtr next;
    {
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(200), [this] { return quit_ || waiting_; });
      if (!waiting_ && quit_) return;
      next = std::move(waiting_);
      waiting_.reset();
    }
    if (!next) continue;
    try {
      observer_->onSnapshot(next);
    } catch (const std::exception& e) {
      // A viewer's failure must not touch navigation: say it once, stop calling it.
      std::fprintf(stderr, "vtr: an observer failed and is no longer called: %s\n", e.what());
      return;
    }
  }
}

}  // namespace vtr::runtime
