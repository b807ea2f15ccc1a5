#include "vtr/runtime/runtime.hpp"

#include <cmath>
#include <thread>

#include "vtr/runtime/testing/runtime_fixture.hpp"

namespace vtr::runtime {
namespace {

using namespace std::chrono_literals;
using testing::CountingObserver;
using testing::FakeBehaviour;
using testing::RuntimeTest;

TEST_F(RuntimeTest, RefusesEveryCommandThatDoesNotFitTheMode) {
  Runtime rt(setup());
  EXPECT_EQ(rt.mode(), Mode::kIdle);
  // Idle: nothing to end, cancel, pause, resume or stop; no such route to repeat.
  const auto refused = [](const CommandResult& r, Refusal code, const std::string& text) {
    EXPECT_FALSE(r.accepted);
    EXPECT_EQ(r.code, code) << toString(r.code) << ": " << r.reason;
    EXPECT_TRUE(has(r.reason, text)) << r.reason;
  };
  refused(rt.endTeach(), Refusal::kNotTeaching, "not teaching");
  refused(rt.cancelTeach(), Refusal::kNotTeaching, "not teaching");
  refused(rt.pause(), Refusal::kNothingToPause, "nothing to pause");
  refused(rt.resume(), Refusal::kNotPaused, "not paused");
  refused(rt.stop(), Refusal::kNothingToStop, "nothing to stop");
  refused(rt.startRepeat(repeat("nowhere")), Refusal::kNoSuchRoute, "no route 'nowhere'");
  refused(rt.startTeach(teach("bad/../name?")), Refusal::kInvalidName, "not valid");
  refused(rt.startTeach(teach("bad name")), Refusal::kInvalidName, "not valid");
  ASSERT_TRUE(rt.latest()->last_refusal);
  EXPECT_EQ(rt.latest()->last_refusal->command, "start teach");
  EXPECT_EQ(rt.latest()->last_refusal->code, Refusal::kInvalidName);
  // Teaching: no second pass, no resume; pause twice refused.
  const CommandResult started = rt.startTeach(teach("r1"));
  ASSERT_TRUE(started) << started.reason;
  EXPECT_EQ(started.pass, PassId{1});
  EXPECT_EQ(rt.mode(), Mode::kTeaching);
  refused(rt.startTeach(teach("r2")), Refusal::kBusy, "teaching route r1");
  refused(rt.startRepeat(repeat("r1")), Refusal::kBusy, "teaching route r1");
  refused(rt.resume(), Refusal::kNotPaused, "not paused");
  ASSERT_TRUE(rt.pause());
  refused(rt.pause(), Refusal::kAlreadyPaused, "already paused");
  refused(rt.startRepeat(repeat("r1")), Refusal::kBusy, "paused");
  ASSERT_TRUE(rt.resume());
  EXPECT_EQ(rt.mode(), Mode::kTeaching);
  const CommandResult ended = rt.endTeach();
  ASSERT_TRUE(ended);
  EXPECT_TRUE(ended.teach.has_value());
  EXPECT_EQ(rt.mode(), Mode::kIdle);
  EXPECT_EQ(rt.routes(), std::vector<std::string>{"r1"});
  refused(rt.startTeach(teach("r1")), Refusal::kRouteExists, "teach with replace");
  // Repeating: no teach, no end or cancel of a teach.
  ASSERT_TRUE(rt.startRepeat(repeat("r1")));
  refused(rt.startTeach(teach("r2")), Refusal::kBusy, "repeating route r1");
  refused(rt.endTeach(), Refusal::kNotTeaching, "not teaching");
  refused(rt.cancelTeach(false), Refusal::kNotTeaching, "not teaching");
  ASSERT_TRUE(rt.stop("test stop"));
  EXPECT_EQ(rt.mode(), Mode::kStopped);
  EXPECT_EQ(rt.latest()->stop_reason, "test stop");
  EXPECT_EQ(rt.latest()->stop_code, StopCode::kOperator);
  refused(rt.stop(), Refusal::kNothingToStop, "nothing to stop");
  // Stopped: a new pass may start.
  EXPECT_TRUE(rt.startRepeat(repeat("r1")));
}

TEST_F(RuntimeTest, CommandIsZeroOnPauseStopAndEndAndNeverNaN) {
  FakeBehaviour b;
  b.repeat_frames = 12;
  b.nan_at_frame = 3;
  Runtime rt(setup(b));
  ASSERT_TRUE(rt.startTeach(teach("r")));
  ASSERT_TRUE(rt.endTeach());
  EXPECT_TRUE(sink_->commands().empty()) << "a teach commands nothing";
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  double t = 0.0;
  for (int i = 0; i < 5; ++i) rt.push(frame(t += 0.1));
  ASSERT_TRUE(rt.flush());
  ASSERT_TRUE(rt.pause());
  EXPECT_EQ(sink_->commands().back().v, 0.0);
  rt.push(frame(t += 0.1));
  ASSERT_TRUE(rt.flush());
  EXPECT_EQ(sink_->commands().back().v, 0.0) << "paused frames command zero";
  ASSERT_TRUE(rt.resume());
  for (int i = 0; i < 10; ++i) rt.push(frame(t += 0.1));
  ASSERT_TRUE(rt.flush());
  EXPECT_EQ(rt.mode(), Mode::kIdle) << "the route completed";
  EXPECT_TRUE(has(rt.latest()->last_event, "complete"));
  const std::vector<control::VelocityCommand> sent = sink_->commands();
  ASSERT_GT(sent.size(), 14u);
  for (const auto& c : sent) EXPECT_TRUE(std::isfinite(c.v) && std::isfinite(c.omega));
  EXPECT_EQ(sent[0].v, 0.0) << "zero when the repeat starts";
  EXPECT_EQ(sent[3].v, 0.0) << "the NaN command went out as zero";
  EXPECT_EQ(sent[4].v, 0.4);
  EXPECT_EQ(sent.back().v, 0.0) << "zero at the end of the route";
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  rt.push(frame(t += 0.1));
  ASSERT_TRUE(rt.flush());
  EXPECT_EQ(sink_->commands().back().v, 0.4);
  ASSERT_TRUE(rt.stop());
  EXPECT_EQ(sink_->commands().back().v, 0.0) << "zero on stop";
}

TEST_F(RuntimeTest, WatchdogStopsARepeatWhoseFramesStop) {
  RuntimeSetup s = setup({}, FrameDelivery::kNewestWins);
  s.config.runtime.watchdog_s = 0.5;  // the default
  Runtime rt(s);
  ASSERT_TRUE(rt.startTeach(teach("r")));
  ASSERT_TRUE(rt.endTeach());
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  double t = 0.0;
  for (int i = 0; i < 10; ++i) {  // 20 Hz for 0.5 s: no stop
    rt.push(frame(t += 0.05));
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_EQ(rt.mode(), Mode::kRepeating);
  for (int i = 0; i < 150 && rt.mode() == Mode::kRepeating; ++i) std::this_thread::sleep_for(20ms);
  EXPECT_EQ(rt.mode(), Mode::kStopped);
  EXPECT_TRUE(has(rt.latest()->stop_reason, "watchdog: no camera frame"))
      << rt.latest()->stop_reason;
  EXPECT_EQ(sink_->commands().back().v, 0.0);
  // Not while paused, and not while idle.
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  ASSERT_TRUE(rt.pause());
  std::this_thread::sleep_for(1000ms);
  EXPECT_EQ(rt.mode(), Mode::kPaused);
}

TEST_F(RuntimeTest, LiveFramesArrivingDuringProcessingAreDroppedNotQueued) {
  FakeBehaviour b;
  b.work = 30ms;
  Runtime rt(setup(b, FrameDelivery::kNewestWins));
  ASSERT_TRUE(rt.startTeach(teach("r")));
  int replaced = 0;
  for (int i = 1; i <= 40; ++i)
    replaced += rt.push(frame(0.01 * i)) == PushResult::kReplacedWaiting;  // 100 Hz burst
  ASSERT_TRUE(rt.flush());
  const Counters c = rt.latest()->counters;
  EXPECT_EQ(c.received, 40u);
  EXPECT_EQ(c.dropped, static_cast<std::uint64_t>(replaced));
  EXPECT_GT(c.dropped, 10u);
  EXPECT_EQ(c.processed + c.dropped, 40u) << "every frame is processed or counted as dropped";
}

TEST_F(RuntimeTest, OfflineFramesAreEveryOneProcessedInOrder) {
  FakeBehaviour b;
  b.work = 2ms;
  Runtime rt(setup(b));
  auto seen = std::make_shared<CountingObserver>(ObserverDelivery::kInline);
  rt.addObserver(seen);
  ASSERT_TRUE(rt.startTeach(teach("r")));
  for (int i = 1; i <= 30; ++i) EXPECT_EQ(rt.push(frame(0.1 * i)), PushResult::kAccepted);
  ASSERT_TRUE(rt.flush());
  EXPECT_EQ(rt.latest()->counters.processed, 30u);
  EXPECT_EQ(rt.latest()->counters.dropped, 0u);
  EXPECT_EQ(seen->frames(), 30u);
  EXPECT_NEAR(rt.latest()->stamp, 3.0, 1e-12);
}

TEST_F(RuntimeTest, RejectsStampsThatDoNotIncrease) {
  Runtime rt(setup());
  ASSERT_TRUE(rt.startTeach(teach("r")));
  EXPECT_EQ(rt.push(frame(1.0)), PushResult::kAccepted);
  EXPECT_EQ(rt.push(frame(1.0)), PushResult::kRejectedStamp);
  EXPECT_EQ(rt.push(frame(0.5)), PushResult::kRejectedStamp);
  EXPECT_EQ(rt.push(frame(std::nan(""))), PushResult::kRejectedStamp);
  EXPECT_EQ(rt.push(frame(1.1)), PushResult::kAccepted);
  ASSERT_TRUE(rt.flush());
  EXPECT_EQ(rt.latest()->counters.rejected_stamps, 3u);
  EXPECT_EQ(rt.latest()->counters.processed, 2u);
}

TEST_F(RuntimeTest, ASlowObserverDoesNotSlowNavigation) {
  Runtime rt(setup());
  auto slow = std::make_shared<CountingObserver>(ObserverDelivery::kLatest, 100ms, true);
  auto inline_seen = std::make_shared<CountingObserver>(ObserverDelivery::kInline);
  rt.addObserver(slow);
  rt.addObserver(inline_seen);
  ASSERT_TRUE(rt.startTeach(teach("r")));
  for (int i = 1; i <= 50; ++i) rt.push(frame(0.1 * i));
  ASSERT_TRUE(rt.flush());
  EXPECT_EQ(inline_seen->frames(), 50u);
  EXPECT_LT(slow->frames(), 50u) << "the slow observer skips snapshots instead of queueing them";
  for (int i = 0; i < 100 && !(slow->last() && slow->last()->stamp == 5.0); ++i)
    std::this_thread::sleep_for(30ms);
  ASSERT_TRUE(slow->last());
  EXPECT_NEAR(slow->last()->stamp, 5.0, 1e-12) << "it catches up with the newest";
  ASSERT_TRUE(slow->last()->view);
  EXPECT_EQ(slow->last()->view->left.rows, 4) << "the image rides along, shared";
}

/// Stops the runtime from inside its own processing thread, as a safety monitor might.
class StopOnFrame final : public Observer {
 public:
  explicit StopOnFrame(Runtime*& rt) : rt_(rt) {}
  void onSnapshot(const SnapshotPtr& s) override {
    if (s->frame && s->mode == Mode::kRepeating) result = rt_->stop("observer saw enough");
  }
  CommandResult result;

 private:
  Runtime*& rt_;
};

TEST_F(RuntimeTest, AnInlineObserverMayCommandWithoutDeadlock) {
  Runtime* self = nullptr;
  auto monitor = std::make_shared<StopOnFrame>(self);
  Runtime rt(setup());
  self = &rt;
  rt.addObserver(monitor);
  ASSERT_TRUE(rt.startTeach(teach("r")));
  ASSERT_TRUE(rt.endTeach());
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  rt.push(frame(0.1));
  ASSERT_TRUE(rt.flush(5.0));
  EXPECT_TRUE(monitor->result) << monitor->result.reason;
  EXPECT_EQ(rt.mode(), Mode::kStopped);
  EXPECT_EQ(rt.latest()->stop_reason, "observer saw enough");
  EXPECT_EQ(sink_->commands().back().v, 0.0);
}

/// Every snapshot's mode, command and skipped-frame fault, in order.
class CommandLog final : public Observer {
 public:
  void onSnapshot(const SnapshotPtr& s) override { snapshots.push_back(s); }
  std::vector<SnapshotPtr> snapshots;
};

TEST_F(RuntimeTest, SkipsAFaultyFrameHoldingTheCommandThenStopsAfterTooMany) {
  Runtime rt(setup());
  auto log = std::make_shared<CommandLog>();
  rt.addObserver(log);
  ASSERT_TRUE(rt.startTeach(teach("r")));
  ASSERT_TRUE(rt.endTeach());
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  for (int i = 1; i <= 5; ++i) rt.push(frame(0.1 * i));
  StereoInput black = frame(0.6);
  black.pair.left.setTo(0);
  black.pair.right.setTo(0);
  rt.push(black);  // one black frame: skipped, the command held
  ASSERT_TRUE(rt.flush());
  EXPECT_EQ(rt.mode(), Mode::kRepeating);
  const SnapshotPtr skipped = rt.latest();
  EXPECT_EQ(skipped->frame_fault, "images black");
  EXPECT_DOUBLE_EQ(skipped->command.v, 0.4) << "held";
  EXPECT_EQ(skipped->faults.black, 1u);
  rt.push(frame(0.7));
  StereoInput frozen = frame(0.8);
  rt.push(frozen);
  for (int i = 9; i <= 12; ++i) {  // frames 9-12 repeat frame 8
    StereoInput again{
        {frozen.pair.left.clone(), frozen.pair.right.clone(), 0.1 * i, {}}, std::nullopt, 0.0};
    rt.push(again);
  }
  ASSERT_TRUE(rt.flush());
  EXPECT_EQ(rt.mode(), Mode::kStopped);
  EXPECT_EQ(rt.latest()->stop_reason,
            "camera frozen for 0.4 s (frames 9-12 identical to the one before)");
  EXPECT_EQ(sink_->commands().back().v, 0.0);
  EXPECT_EQ(sink_->commands().back().omega, 0.0);
  std::size_t held = 0;
  for (const SnapshotPtr& s : log->snapshots) {
    EXPECT_TRUE(std::isfinite(s->command.v) && std::isfinite(s->command.omega));
    if (s->mode == Mode::kStopped) {
      EXPECT_EQ(s->command.v, 0.0) << "zero from the stop on";
    }
    if (s->frame && !s->frame_fault.empty() && s->mode == Mode::kRepeating) {
      EXPECT_DOUBLE_EQ(s->command.v, 0.4);
      ++held;
    }
  }
  EXPECT_EQ(held, 4u) << "the black frame and frames 9-11";
  EXPECT_EQ(rt.latest()->faults.frozen, 4u);
}

TEST_F(RuntimeTest, StopsARepeatAfterTooManyStampsOutOfOrder) {
  RuntimeSetup s = setup();
  s.config.runtime.sensor_faults.max_bad_stamps = 2;
  Runtime rt(std::move(s));
  ASSERT_TRUE(rt.startTeach(teach("r")));
  ASSERT_TRUE(rt.endTeach());
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  for (int i = 1; i <= 5; ++i) rt.push(frame(0.1 * i));
  EXPECT_EQ(rt.push(frame(0.5)), PushResult::kRejectedStamp);  // repeated: one, tolerated
  EXPECT_EQ(rt.push(frame(0.6)), PushResult::kAccepted);
  ASSERT_TRUE(rt.flush());
  EXPECT_EQ(rt.mode(), Mode::kRepeating);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(rt.push(frame(0.2)), PushResult::kRejectedStamp);
  ASSERT_TRUE(rt.flush());
  EXPECT_EQ(rt.mode(), Mode::kStopped);
  EXPECT_EQ(rt.latest()->stop_reason,
            "timestamps out of order: 3 frames in a row refused (stamp 0.200 s not after 0.600 s)");
  EXPECT_EQ(rt.latest()->faults.stamps, 4u);
  EXPECT_EQ(sink_->commands().back().v, 0.0);
  EXPECT_EQ(rt.latest()->counters.processed, 6u) << "no refused frame reached the pass";
}

}  // namespace
}  // namespace vtr::runtime
