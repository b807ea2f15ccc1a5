#pragma once
// A kLatest observer on a thread of its own (observer.hpp): the processing thread offers
// each snapshot and returns at once; the observer's thread takes the newest one when it is
// ready, and snapshots it had no time for are skipped (counted).
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

#include "vtr/runtime/observer.hpp"

namespace vtr::runtime {

class ObserverThread {
 public:
  explicit ObserverThread(std::shared_ptr<Observer> observer);
  /// Delivers what is waiting, then joins.
  ~ObserverThread();
  ObserverThread(const ObserverThread&) = delete;
  ObserverThread& operator=(const ObserverThread&) = delete;

  /// Never blocks on the observer.
  void offer(SnapshotPtr snapshot);
  std::uint64_t skipped() const;

 private:
  void run();

  std::shared_ptr<Observer> observer_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  SnapshotPtr waiting_;
  std::uint64_t skipped_ = 0;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace vtr::runtime
