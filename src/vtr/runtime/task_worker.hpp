#pragma once
// The runtime's worker for work that overlaps the frames (the repeat pipeline's preload of
// the next submap, navigation/executor.hpp): one named thread, jobs run in order. Jobs own
// what they touch; a job posted after stop() is dropped at once (a promise it holds breaks,
// so whoever waits on it learns at once).
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "vtr/navigation/executor.hpp"
#include "vtr/runtime/bounded_thread.hpp"

namespace vtr::runtime {

class TaskWorker {
 public:
  explicit TaskWorker(const std::string& name);
  /// stop(1 s).
  ~TaskWorker();
  TaskWorker(const TaskWorker&) = delete;
  TaskWorker& operator=(const TaskWorker&) = delete;

  /// Never blocks.
  void post(std::function<void()> job);
  /// Posts to this worker (safe to call after the worker is gone: the job is dropped).
  navigation::Executor executor() const;
  /// Drops the jobs not begun, lets the running one finish for at most `timeout`; false if
  /// it had not (the thread is left to end on its own).
  bool stop(std::chrono::duration<double> timeout);

  struct Queue;  ///< shared by the worker and its thread

 private:
  static void post(Queue& queue, std::function<void()> job);
  std::shared_ptr<Queue> queue_;
  BoundedThread thread_;
};

/// The jobs waiting and the worker's quit flag (shared with its thread).
struct TaskWorker::Queue {
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<std::function<void()>> jobs;
  bool quit = false;
};

}  // namespace vtr::runtime
