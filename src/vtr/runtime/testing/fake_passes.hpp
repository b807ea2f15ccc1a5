#pragma once
// Fake passes for runtime tests: no images are looked at, every frame is "processed" in a
// configurable time and a repeat commands a fixed (v, omega) until its last frame.
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include "vtr/runtime/observer.hpp"
#include "vtr/runtime/pass.hpp"

namespace vtr::runtime::testing {

struct FakeBehaviour {
  std::chrono::milliseconds work{0};  ///< processing time per frame
  control::VelocityCommand command{0.4, 0.1};
  std::size_t repeat_frames = 1000000;  ///< the repeat completes after this many frames
  std::size_t nan_at_frame = 0;         ///< > 0: this frame commands NaN
  double route_length = 100.0;          ///< m; a repeat drives 0.05 m per frame along it
  std::size_t turn_back_at_frame = 0;   ///< > 0: the repeat asks to turn back on this frame
};

class FakePass final : public Pass {
 public:
  FakePass(bool repeat, FakeBehaviour b) : repeat_(repeat), b_(b) {}
  PassFrame process(const StereoInput&, double) override {
    std::this_thread::sleep_for(b_.work);
    ++frames_;
    PassFrame f;
    if (!repeat_) {
      auto teach = std::make_shared<navigation::TeachFrame>();
      teach->submaps_written = frames_ / 10;
      teach->length_m = 0.05 * double(frames_);
      teach->vo_inliers = 100;
      f.teach = std::move(teach);
      return f;
    }
    f.sends_command = true;
    f.command = hold_ ? control::VelocityCommand{} : b_.command;
    if (frames_ == b_.nan_at_frame) f.command.v = std::nan("");
    auto repeat = std::make_shared<navigation::RepeatFrame>();
    repeat->localized = true;
    repeat->distance_step = 0.05;
    repeat->route_distance = 0.05 * double(frames_);
    repeat->route_to_go = b_.route_length - repeat->route_distance;
    if (frames_ == b_.turn_back_at_frame) {
      repeat->turn_back = true;
      f.turn_back = true;
      f.turn_back_reason = "returning home (fake)";
    }
    f.repeat = std::move(repeat);
    if (frames_ >= b_.repeat_frames) f.end = PassFrame::End::kComplete;
    return f;
  }
  void setHold(bool hold) override { hold_ = hold; }
  void stop(const std::string&) override {}
  std::string finish(std::optional<navigation::TeachSummary>& summary) override {
    summary = navigation::TeachSummary{};
    summary->frames = frames_;
    return "saved";
  }
  std::string abandon(bool discard) override { return discard ? "discarded" : "kept"; }

 private:
  bool repeat_;
  FakeBehaviour b_;
  std::size_t frames_ = 0;
  bool hold_ = false;
};

/// Makes fake passes, counting them; a repeat needs its store file to exist, as the real one
/// does.
class FakeFactory final : public PassFactory {
 public:
  explicit FakeFactory(FakeBehaviour b = {}) : b_(b) {}
  std::unique_ptr<Pass> makeTeach(const TeachRequest&, const std::filesystem::path& f) override {
    ++teaches;
    std::ofstream(f) << "fake";
    return std::make_unique<FakePass>(false, b_);
  }
  std::unique_ptr<Pass> makeRepeat(const RepeatRequest& r, const std::filesystem::path&) override {
    ++repeats;
    {
      const std::lock_guard lock(mutex_);
      repeat_requests_.push_back(r);
    }
    FakeBehaviour b = b_;
    if (repeats > 1) b.turn_back_at_frame = 0;  // the way back goes on
    return std::make_unique<FakePass>(true, b);
  }
  std::vector<RepeatRequest> repeatRequests() const {
    const std::lock_guard lock(mutex_);
    return repeat_requests_;
  }
  std::atomic<int> teaches{0}, repeats{0};  ///< passes made

 private:
  FakeBehaviour b_;
  mutable std::mutex mutex_;
  std::vector<RepeatRequest> repeat_requests_;
};

/// Records every command it is sent.
class RecordingSink final : public CommandSink {
 public:
  void send(const control::VelocityCommand& c, double) override {
    const std::lock_guard lock(mutex_);
    commands_.push_back(c);
  }
  std::vector<control::VelocityCommand> commands() const {
    const std::lock_guard lock(mutex_);
    return commands_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<control::VelocityCommand> commands_;
};

/// Counts snapshots; optionally slow, optionally on its own thread.
class CountingObserver final : public Observer {
 public:
  CountingObserver(ObserverDelivery d, std::chrono::milliseconds work = {}, bool images = false)
      : delivery_(d), work_(work), images_(images) {}
  void onSnapshot(const SnapshotPtr& s) override {
    std::this_thread::sleep_for(work_);
    const std::lock_guard lock(mutex_);
    if (s->frame) ++frames_;
    last_ = s;
  }
  ObserverDelivery delivery() const override { return delivery_; }
  bool wantsImages() const override { return images_; }
  std::size_t frames() const {
    const std::lock_guard lock(mutex_);
    return frames_;
  }
  SnapshotPtr last() const {
    const std::lock_guard lock(mutex_);
    return last_;
  }

 private:
  ObserverDelivery delivery_;
  std::chrono::milliseconds work_;
  bool images_;
  mutable std::mutex mutex_;
  std::size_t frames_ = 0;
  SnapshotPtr last_;
};

/// Keeps every pass outcome, in order; optionally on its own thread and slow.
class OutcomeLog final : public Observer {
 public:
  explicit OutcomeLog(ObserverDelivery d = ObserverDelivery::kInline,
                      std::chrono::milliseconds work = {})
      : delivery_(d), work_(work) {}
  void onSnapshot(const SnapshotPtr&) override { std::this_thread::sleep_for(work_); }
  void onOutcome(const PassOutcome& o) override {
    const std::lock_guard lock(mutex_);
    outcomes_.push_back(o);
  }
  ObserverDelivery delivery() const override { return delivery_; }
  std::vector<PassOutcome> outcomes() const {
    const std::lock_guard lock(mutex_);
    return outcomes_;
  }

 private:
  ObserverDelivery delivery_;
  std::chrono::milliseconds work_;
  mutable std::mutex mutex_;
  std::vector<PassOutcome> outcomes_;
};

/// Blocks in onSnapshot of a frame until released: an observer stuck on a socket that never
/// drains.
class BlockingObserver final : public Observer {
 public:
  explicit BlockingObserver(ObserverDelivery d) : delivery_(d) {}
  void onSnapshot(const SnapshotPtr& s) override {
    if (!s->frame) return;
    std::unique_lock lock(mutex_);
    entered_ = true;
    entered_cv_.notify_all();
    release_cv_.wait(lock, [this] { return released_; });
  }
  ObserverDelivery delivery() const override { return delivery_; }
  /// Waits until a call is blocked in it (at most `timeout`).
  bool waitEntered(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    return entered_cv_.wait_for(lock, timeout, [this] { return entered_; });
  }
  void release() {
    const std::lock_guard lock(mutex_);
    released_ = true;
    release_cv_.notify_all();
  }

 private:
  ObserverDelivery delivery_;
  std::mutex mutex_;
  std::condition_variable entered_cv_, release_cv_;
  bool entered_ = false, released_ = false;
};

}  // namespace vtr::runtime::testing

namespace vtr::runtime::testing {

/// Wraps the passes of another factory so each frame takes at least `work` longer: to force
/// processing slower than the camera.
class SlowFactory final : public PassFactory {
 public:
  SlowFactory(std::shared_ptr<PassFactory> inner, std::chrono::milliseconds work)
      : inner_(std::move(inner)), work_(work) {}
  std::unique_ptr<Pass> makeTeach(const TeachRequest& r, const std::filesystem::path& f) override {
    return std::make_unique<Slow>(inner_->makeTeach(r, f), work_);
  }
  std::unique_ptr<Pass> makeRepeat(const RepeatRequest& r,
                                   const std::filesystem::path& f) override {
    return std::make_unique<Slow>(inner_->makeRepeat(r, f), work_);
  }

 private:
  class Slow final : public Pass {
   public:
    Slow(std::unique_ptr<Pass> inner, std::chrono::milliseconds work)
        : inner_(std::move(inner)), work_(work) {}
    PassFrame process(const StereoInput& input, double dt) override {
      std::this_thread::sleep_for(work_);
      return inner_->process(input, dt);
    }
    void setHold(bool hold) override { inner_->setHold(hold); }
    void stop(const std::string& why) override { inner_->stop(why); }
    std::string finish(std::optional<navigation::TeachSummary>& s) override {
      return inner_->finish(s);
    }
    std::string abandon(bool discard) override { return inner_->abandon(discard); }

   private:
    std::unique_ptr<Pass> inner_;
    std::chrono::milliseconds work_;
  };
  std::shared_ptr<PassFactory> inner_;
  std::chrono::milliseconds work_;
};

}  // namespace vtr::runtime::testing
