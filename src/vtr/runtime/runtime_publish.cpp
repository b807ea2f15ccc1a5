// The runtime's outputs (runtime.hpp): snapshots built once, immutable from then on, handed
// to every observer; pass outcomes told once; observers added and removed.
#include <algorithm>
#include <cstdio>

#include "vtr/runtime/runtime_impl.hpp"

namespace vtr::runtime {

SnapshotPtr Runtime::Impl::makeSnapshot(bool frame, double stamp, const StereoInput* input,
                                        const PassFrame* pass_frame) {
  auto s = std::make_shared<Snapshot>();
  s->sequence = ++sequence_;
  s->stamp = stamp;
  s->frame = frame;
  s->processed = pass_frame != nullptr;
  s->mode = mode_;
  s->paused_from = mode_ == Mode::kPaused ? paused_from_ : Mode::kIdle;
  const bool running = passRunning();
  s->route = running ? route_ : std::string();
  s->pass = running ? pass_id_ : PassId{};
  // The pass's record of this frame even when the frame ended it; between frames the latest.
  s->repeat = pass_frame && pass_frame->repeat ? pass_frame->repeat : repeat_frame_;
  s->teach = pass_frame && pass_frame->teach ? pass_frame->teach : teach_frame_;
  s->command = last_sent_;
  s->times = last_times_;
  s->last_refusal = last_refusal_;
  s->last_outcome = last_outcome_;
  s->stop_code = mode_ == Mode::kStopped ? stop_code_ : StopCode::kNone;
  s->stop_reason = mode_ == Mode::kStopped ? stop_reason_ : std::string();
  s->last_event = last_event_;
  s->faults = health_.counts();
  s->frame_fault = frame ? frame_fault_ : std::string();
  if (input) {
    s->truth = input->truth;
    if (wants_images_)
      s->view = std::make_shared<const FrameView>(FrameView{input->pair.left, input->pair.owner});
  }
  {
    const std::lock_guard lock(mutex_);
    s->counters = counters_;
    s->faults.stamps = stamps_.refusedCount();
  }
  return s;
}

void Runtime::Impl::publishEvent() { publish(makeSnapshot(false, last_stamp_.value_or(0.0))); }

void Runtime::Impl::publish(const SnapshotPtr& snapshot) {
  setLatest(snapshot);
  deliver(snapshot);
}

void Runtime::Impl::setLatest(const SnapshotPtr& snapshot) {
  mode_seen_ = mode_;
  const std::lock_guard lock(latest_mutex_);
  latest_ = snapshot;
}

void Runtime::Impl::deliver(const SnapshotPtr& snapshot) {
  // Observers are called without observers_mutex_ held: one may add or remove observers or
  // send commands.
  std::vector<std::pair<ObserverId, std::shared_ptr<Observer>>> inline_observers;
  {
    const std::lock_guard lock(observers_mutex_);
    for (const ObserverEntry& e : observers_) {
      if (e.thread)
        e.thread->offer(snapshot);
      else
        inline_observers.emplace_back(e.id, e.observer);
    }
  }
  std::string failure;
  {
    beginDelivery();
    for (const auto& [id, o] : inline_observers) {
      try {
        o->onSnapshot(snapshot);
      } catch (const std::exception& e) {
        failure = e.what();
        const std::lock_guard lock(observers_mutex_);  // it will not be called again
        std::erase_if(observers_, [id = id](const ObserverEntry& x) { return x.id == id; });
      }
    }
    endDelivery();
  }
  if (outcome_to_tell_) {
    const PassOutcome outcome = std::move(*outcome_to_tell_);
    outcome_to_tell_.reset();
    deliverOutcome(outcome);
  }
  if (!failure.empty() && passRunning()) {
    stopWith(StopCode::kError, "an observer failed: " + failure);
    publishEvent();
  }
}

void Runtime::Impl::deliverOutcome(const PassOutcome& outcome) {
  std::vector<std::shared_ptr<Observer>> inline_observers;
  {
    const std::lock_guard lock(observers_mutex_);
    for (const ObserverEntry& e : observers_) {
      if (e.thread)
        e.thread->offerOutcome(outcome);
      else
        inline_observers.push_back(e.observer);
    }
  }
  beginDelivery();
  for (const auto& o : inline_observers) {
    try {
      o->onOutcome(outcome);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vtr: an observer failed on a pass outcome: %s\n", e.what());
    }
  }
  endDelivery();
}

void Runtime::Impl::beginDelivery() {
  const std::lock_guard lock(delivery_mutex_);
  ++delivery_depth_;
}

void Runtime::Impl::endDelivery() {
  {
    const std::lock_guard lock(delivery_mutex_);
    if (--delivery_depth_ == 0) ++delivery_rounds_;
  }
  delivery_done_.notify_all();
}

ObserverId Runtime::Impl::addObserver(std::shared_ptr<Observer> observer) {
  if (!observer) throw std::invalid_argument("Runtime::addObserver: null observer");
  const std::lock_guard lock(observers_mutex_);
  ObserverEntry e;
  e.id = ObserverId{next_observer_++};
  if (observer->wantsImages()) wants_images_ = true;
  if (observer->delivery() == ObserverDelivery::kLatest)
    e.thread = std::make_unique<ObserverThread>(std::move(observer));
  else
    e.observer = std::move(observer);
  observers_.push_back(std::move(e));
  return observers_.back().id;
}

bool Runtime::Impl::removeObserver(ObserverId id) {
  std::optional<ObserverEntry> removed;
  {
    const std::lock_guard lock(observers_mutex_);
    const auto it = std::find_if(observers_.begin(), observers_.end(),
                                 [id](const ObserverEntry& e) { return e.id == id; });
    if (it == observers_.end()) return false;
    removed = std::move(*it);
    observers_.erase(it);
    bool images = false;
    for (const ObserverEntry& e : observers_)
      images |= (e.thread ? e.thread->observer() : e.observer)->wantsImages();
    wants_images_ = images;
  }
  if (removed->thread) {
    removed->thread->requestStop();
    const bool itself = removed->thread->isCurrent();  // it ends when its call returns
    if (!removed->thread->joinFor(std::chrono::milliseconds(500)) && !itself)
      std::fprintf(stderr, "vtr: a removed observer did not return in time; left to end\n");
  } else if (!(worker_ && worker_->isCurrent())) {
    // A call to it may be under way on the processing thread: wait for that round to end.
    std::unique_lock lock(delivery_mutex_);
    const std::uint64_t round = delivery_rounds_;
    if (delivery_depth_ > 0)
      delivery_done_.wait_for(lock, std::chrono::seconds(2),
                              [&] { return delivery_rounds_ != round; });
  }
  return true;
}

}  // namespace vtr::runtime
