#include "vtr/session/session.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace vtr::session {

struct Session::State {
  std::shared_ptr<FrameSource> source;
  std::unique_ptr<runtime::Runtime> runtime;
  mutable std::mutex mutex;
  std::condition_variable changed;
  bool run = true;
  bool quit = false;
  bool between = true;  ///< the source thread is not inside a frame
  SourceStatus status;
  FrameHook hook;

  bool mayRun() const { return run && !status.ended && status.error.empty(); }
};

namespace {

using Clock = std::chrono::steady_clock;

/// One frame from the source to the runtime and back; false: halt after it.
bool oneFrame(Session::State& s, const Session::FrameHook& hook) {
  std::optional<runtime::StereoInput> input = s.source->next();
  if (!input) {
    s.runtime->flush(120.0);  // what was pushed is processed before anyone hears "ended"
    const std::lock_guard lock(s.mutex);
    s.status.ended = true;
    return false;
  }
  const runtime::PushResult pushed = s.runtime->push(std::move(*input));
  if (pushed == runtime::PushResult::kTimedOut || pushed == runtime::PushResult::kShutDown)
    throw std::runtime_error("the runtime did not take a frame of " + s.source->describe());
  const bool lockstep = s.source->lockstep();
  if (lockstep && !s.runtime->flush(120.0))
    throw std::runtime_error("the runtime did not process a frame in 120 s");
  {
    const std::lock_guard lock(s.mutex);
    ++s.status.frames;
  }
  s.changed.notify_all();
  const runtime::SnapshotPtr snapshot = s.runtime->latest();
  if (hook && !hook(*snapshot)) return false;
  if (lockstep) s.source->afterFrame(*snapshot);
  return true;
}

void serve(const std::shared_ptr<Session::State>& s) {
  for (;;) {
    Session::FrameHook hook;
    {
      std::unique_lock lock(s->mutex);
      s->status.running = s->mayRun();
      s->changed.notify_all();
      s->changed.wait_for(lock, std::chrono::milliseconds(200),
                          [&] { return s->quit || s->mayRun(); });
      if (s->quit) break;
      if (!s->mayRun()) continue;
      s->between = false;
      s->status.running = true;
      hook = s->hook;
    }
    bool go_on = false;
    try {
      go_on = oneFrame(*s, hook);
    } catch (const std::exception& e) {
      const std::lock_guard lock(s->mutex);
      s->status.error = e.what();
    }
    {
      const std::lock_guard lock(s->mutex);
      s->between = true;
      if (!go_on) s->run = false;
    }
    s->changed.notify_all();
  }
  try {
    s->source->close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtr: closing %s failed: %s\n", s->source->describe().c_str(), e.what());
  }
}

runtime::RuntimeSetup runtimeSetup(const FrameSource& source, SessionSetup& setup) {
  runtime::RuntimeSetup r;
  r.maps = setup.maps;
  r.rig = source.rig();
  r.T_v_c = source.mount().value_or(setup.T_v_c.value_or(geometry::Transform::Identity()));
  r.config = setup.config;
  // Recorded frames move as they were driven, not as this pass commands.
  if (!source.executesCommands()) r.config.repeat.odometry.use_command = false;
  r.sink = setup.sink;
  r.factory = setup.factory;
  return r;
}

}  // namespace

Session::Session(std::shared_ptr<FrameSource> source, SessionSetup setup)
    : state_(std::make_shared<State>()) {
  if (!source) throw std::invalid_argument("Session: no frame source");
  state_->runtime = std::make_unique<runtime::Runtime>(runtimeSetup(*source, setup));
  state_->source = std::move(source);
  state_->run = setup.start_running;
  thread_.emplace("vtr-source", [state = state_] { serve(state); });
}

Session::~Session() {
  {
    const std::lock_guard lock(state_->mutex);
    state_->quit = true;
  }
  state_->changed.notify_all();
  state_->source->interrupt();
  // A frame is rendered or read in well under a second, but the simulator's first one builds
  // its world (seconds on a loaded machine): a source is given up on only after 10 s.
  if (thread_ && !thread_->joinFor(std::chrono::seconds(10)))
    std::fprintf(stderr,
                 "vtr: the frame source did not stop within 10 s; left to end on its own\n");
}

runtime::Runtime& Session::runtime() { return *state_->runtime; }
FrameSource& Session::source() { return *state_->source; }

void Session::run() {
  {
    const std::lock_guard lock(state_->mutex);
    state_->run = true;
  }
  state_->changed.notify_all();
}

bool Session::halt(double timeout_s) {
  std::unique_lock lock(state_->mutex);
  state_->run = false;
  if (thread_ && thread_->isCurrent()) return true;  // from a hook: after this frame
  return state_->changed.wait_for(lock, std::chrono::duration<double>(timeout_s),
                                  [this] { return state_->between; });
}

void Session::setFrameHook(FrameHook hook) {
  const std::lock_guard lock(state_->mutex);
  state_->hook = std::move(hook);
}

SourceStatus Session::status() const {
  const std::lock_guard lock(state_->mutex);
  SourceStatus s = state_->status;
  s.running = state_->mayRun();
  return s;
}

SourceStatus Session::waitUntilStopped(double stall_s) {
  std::unique_lock lock(state_->mutex);
  std::uint64_t frames = state_->status.frames;
  auto progress = Clock::now();
  for (;;) {
    if ((!state_->mayRun() && state_->between) || !state_->status.error.empty()) break;
    state_->changed.wait_for(lock, std::chrono::milliseconds(500));
    if (state_->status.frames != frames) {
      frames = state_->status.frames;
      progress = Clock::now();
    } else if (std::chrono::duration<double>(Clock::now() - progress).count() > stall_s) {
      throw std::runtime_error("no frame from " + state_->source->describe() + " for " +
                               std::to_string(static_cast<int>(stall_s)) + " s");
    }
  }
  if (!state_->status.error.empty())
    throw std::runtime_error(state_->source->describe() + ": " + state_->status.error);
  SourceStatus s = state_->status;
  s.running = state_->mayRun();
  return s;
}

}  // namespace vtr::session
