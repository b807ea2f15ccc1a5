#include "vtr/runtime/task_worker.hpp"

namespace vtr::runtime {

namespace {

void serve(const std::shared_ptr<TaskWorker::Queue>& queue);

}  // namespace

TaskWorker::TaskWorker(const std::string& name)
    : queue_(std::make_shared<Queue>()), thread_(name, [queue = queue_] { serve(queue); }) {}

namespace {

void serve(const std::shared_ptr<TaskWorker::Queue>& queue) {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock lock(queue->mutex);
      queue->wake.wait_for(lock, std::chrono::milliseconds(500),
                           [&] { return queue->quit || !queue->jobs.empty(); });
      if (queue->quit) return;
      if (queue->jobs.empty()) continue;
      job = std::move(queue->jobs.front());
      queue->jobs.pop_front();
    }
    job();
  }
}

}  // namespace

TaskWorker::~TaskWorker() { stop(std::chrono::seconds(1)); }

void TaskWorker::post(Queue& queue, std::function<void()> job) {
  {
    const std::lock_guard lock(queue.mutex);
    if (queue.quit) return;  // dropped here, with what it holds
    queue.jobs.push_back(std::move(job));
  }
  queue.wake.notify_one();
}

void TaskWorker::post(std::function<void()> job) { post(*queue_, std::move(job)); }

navigation::Executor TaskWorker::executor() const {
  return [queue = queue_](std::function<void()> job) { post(*queue, std::move(job)); };
}

bool TaskWorker::stop(std::chrono::duration<double> timeout) {
  std::deque<std::function<void()>> dropped;
  {
    const std::lock_guard lock(queue_->mutex);
    queue_->quit = true;
    dropped.swap(queue_->jobs);
  }
  queue_->wake.notify_all();
  dropped.clear();  // outside the lock: a job's promise breaks here
  return thread_.joinFor(timeout);
}

}  // namespace vtr::runtime
