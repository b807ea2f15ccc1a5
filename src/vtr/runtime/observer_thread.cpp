#include "vtr/runtime/observer_thread.hpp"

#include <cstdio>

namespace vtr::runtime {
namespace {

/// Delivers one item; false when the observer failed (it is not called again).
bool deliver(Observer& observer, const std::variant<SnapshotPtr, PassOutcome>& item) {
  try {
    if (const auto* s = std::get_if<SnapshotPtr>(&item))
      observer.onSnapshot(*s);
    else
      observer.onOutcome(std::get<PassOutcome>(item));
    return true;
  } catch (const std::exception& e) {
    // A viewer's failure must not touch navigation: say it once, stop calling it.
    std::fprintf(stderr, "vtr: an observer failed and is no longer called: %s\n", e.what());
    return false;
  }
}

void serve(const std::shared_ptr<ObserverThread::State>& state) {
  for (;;) {
    std::deque<std::variant<SnapshotPtr, PassOutcome>> items;
    {
      std::unique_lock lock(state->mutex);
      state->wake.wait_for(lock, std::chrono::milliseconds(200),
                           [&] { return state->quit || !state->waiting.empty(); });
      if (state->waiting.empty()) {
        if (state->quit) return;
        continue;
      }
      items.swap(state->waiting);
    }
    for (const auto& item : items)
      if (!deliver(*state->observer, item)) return;
  }
}

std::shared_ptr<ObserverThread::State> stateOf(std::shared_ptr<Observer> observer) {
  auto state = std::make_shared<ObserverThread::State>();
  state->observer = std::move(observer);
  return state;
}

}  // namespace

ObserverThread::ObserverThread(std::shared_ptr<Observer> observer)
    : state_(stateOf(std::move(observer))),
      thread_("vtr-observer", [state = state_] { serve(state); }) {}

ObserverThread::~ObserverThread() {
  requestStop();
  joinFor(std::chrono::milliseconds(500));
}

void ObserverThread::offer(SnapshotPtr snapshot) {
  {
    const std::lock_guard lock(state_->mutex);
    auto& q = state_->waiting;
    if (!q.empty() && std::holds_alternative<SnapshotPtr>(q.back())) {
      q.back() = std::move(snapshot);  // the newest wins
      ++state_->skipped;
    } else {
      q.emplace_back(std::move(snapshot));
    }
  }
  state_->wake.notify_one();
}

void ObserverThread::offerOutcome(PassOutcome outcome) {
  {
    const std::lock_guard lock(state_->mutex);
    state_->waiting.emplace_back(std::move(outcome));
  }
  state_->wake.notify_one();
}

void ObserverThread::requestStop() {
  {
    const std::lock_guard lock(state_->mutex);
    state_->quit = true;
  }
  state_->wake.notify_all();
}

bool ObserverThread::joinFor(std::chrono::duration<double> timeout) {
  return thread_.joinFor(timeout);
}

std::uint64_t ObserverThread::skipped() const {
  const std::lock_guard lock(state_->mutex);
  return state_->skipped;
}

}  // namespace vtr::runtime
