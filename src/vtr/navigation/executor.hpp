#pragma once
// Where a pipeline runs work that may overlap the frames (the repeat pipeline's preload of
// the next submap): the runtime hands in its own worker thread (runtime/task_worker.hpp), so
// every thread is started, named and joined by the runtime. An empty Executor runs the work
// at once on the caller's thread: the pipeline stays single-threaded (tests, benchmarks).
#include <functional>

namespace vtr::navigation {

using Executor = std::function<void(std::function<void()>)>;

/// Runs `work` on `executor`, or at once when it is empty.
inline void runOn(const Executor& executor, std::function<void()> work) {
  if (executor)
    executor(std::move(work));
  else
    work();
}

}  // namespace vtr::navigation
