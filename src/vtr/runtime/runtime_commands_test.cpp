// The runtime's command contract (runtime.hpp): a command runs if and only if it was
// answered accepted, also when the processing thread is busy past the timeout; the
// non-blocking submit; stop and pause never lost; route names that cannot leave the map
// folder.
#include <atomic>
#include <future>
#include <thread>

#include "vtr/runtime/route_name.hpp"
#include "vtr/runtime/testing/runtime_fixture.hpp"

namespace vtr::runtime {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::FakeBehaviour;
using testing::RuntimeTest;

/// Holds the processing thread busy for `work` on every frame snapshot (an inline observer).
class BusyObserver final : public Observer {
 public:
  explicit BusyObserver(std::chrono::milliseconds work) : work_(work) {}
  void onSnapshot(const SnapshotPtr& s) override {
    if (!s->frame) return;
    ++busy_;
    std::this_thread::sleep_for(work_);
  }
  /// Waits until the processing thread is inside the n-th frame's call.
  void waitBusy(int n) const {
    for (int i = 0; i < 2000 && busy_.load() < n; ++i) std::this_thread::sleep_for(1ms);
  }

 private:
  std::chrono::milliseconds work_;
  std::atomic<int> busy_{0};
};

/// A runtime whose commands wait at most `timeout_s`, with route "r" taught.
class CommandsTest : public RuntimeTest {
 protected:
  std::unique_ptr<Runtime> withRoute(double timeout_s) {
    RuntimeSetup s = setup();
    s.config.runtime.command_timeout_s = timeout_s;
    auto rt = std::make_unique<Runtime>(std::move(s));
    EXPECT_TRUE(rt->startTeach(teach("r")));
    EXPECT_TRUE(rt->endTeach());
    return rt;
  }
};

TEST_F(CommandsTest, ACommandTheBusyThreadTakesTooLateNeverRuns) {
  const auto runtime = withRoute(0.1);
  Runtime& rt = *runtime;
  auto busy = std::make_shared<BusyObserver>(400ms);
  rt.addObserver(busy);
  rt.push(frame(1.0));
  busy->waitBusy(1);  // the processing thread is 400 ms in the observer
  const CommandResult r = rt.startRepeat(repeat("r"));
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.code, Refusal::kTimedOut) << r.reason;
  EXPECT_TRUE(has(r.reason, "will not run")) << r.reason;
  ASSERT_TRUE(rt.flush(5.0));
  EXPECT_EQ(factory_->repeats.load(), 0) << "the refused repeat was never made";
  EXPECT_EQ(rt.mode(), Mode::kIdle);
  EXPECT_TRUE(sink_->commands().empty()) << "nothing commanded the vehicle";
}

// The race of the review: a command begun just before the caller's timeout. Over many tries
// around the boundary, accepted must mean it ran and refused that it did not.
TEST_F(CommandsTest, AcceptedIfAndOnlyIfItRanAcrossTheTimeoutBoundary) {
  const auto runtime = withRoute(0.05);
  Runtime& rt = *runtime;
  auto busy = std::make_shared<BusyObserver>(50ms);  // as long as the timeout
  rt.addObserver(busy);
  int accepted = 0, refused = 0;
  double t = 0.0;
  for (int i = 0; i < 40; ++i) {
    const int before = factory_->repeats.load();
    rt.push(frame(t += 0.1));
    busy->waitBusy(i + 1);
    std::this_thread::sleep_for(std::chrono::microseconds(500 * (i % 8)));
    const CommandResult r = rt.startRepeat(repeat("r"));
    ASSERT_TRUE(rt.flush(5.0));
    const bool ran = factory_->repeats.load() == before + 1;
    EXPECT_EQ(r.accepted, ran) << "try " << i << ": " << r.reason;
    EXPECT_EQ(rt.mode() == Mode::kRepeating, r.accepted) << "try " << i;
    if (r.accepted) {
      ++accepted;
      rt.stop("next try");
      EXPECT_EQ(sink_->commands().back().v, 0.0);
    } else {
      ++refused;
      EXPECT_EQ(r.code, Refusal::kTimedOut);
    }
  }
  std::printf("across the boundary: %d accepted, %d refused\n", accepted, refused);
}

TEST_F(RuntimeTest, SubmitAnswersWithoutBlockingAndDropsWhatItTakesTooLate) {
  RuntimeSetup s = setup();
  s.config.runtime.command_timeout_s = 0.1;
  Runtime rt(std::move(s));
  std::promise<CommandResult> first;
  rt.submit(teach("r"), [&first](const CommandResult& r) { first.set_value(r); });
  const CommandResult taught = first.get_future().get();
  ASSERT_TRUE(taught) << taught.reason;
  EXPECT_EQ(taught.pass, PassId{1});
  ASSERT_TRUE(rt.endTeach());
  auto busy = std::make_shared<BusyObserver>(300ms);
  rt.addObserver(busy);
  rt.push(frame(1.0));
  busy->waitBusy(1);
  std::promise<CommandResult> late;
  const auto asked = std::chrono::steady_clock::now();
  rt.submit(repeat("r"), [&late](const CommandResult& r) { late.set_value(r); });
  EXPECT_LT(std::chrono::steady_clock::now() - asked, 50ms) << "submit does not wait";
  const CommandResult r = late.get_future().get();
  EXPECT_EQ(r.code, Refusal::kTimedOut) << r.reason;
  EXPECT_EQ(factory_->repeats.load(), 0);
  EXPECT_EQ(rt.latest()->last_refusal->code, Refusal::kTimedOut);
}

TEST_F(CommandsTest, StopIsNeverLostToABusyThread) {
  const auto runtime = withRoute(0.05);
  Runtime& rt = *runtime;
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  auto busy = std::make_shared<BusyObserver>(300ms);
  rt.addObserver(busy);
  rt.push(frame(1.0));
  busy->waitBusy(1);
  rt.push(frame(1.1));  // waits behind the first: the stop must come before it
  const CommandResult r = rt.stop("operator pressed stop");
  EXPECT_TRUE(r.accepted);
  EXPECT_TRUE(r.pending) << r.reason;
  ASSERT_TRUE(rt.flush(5.0));
  EXPECT_EQ(rt.mode(), Mode::kStopped);
  EXPECT_EQ(sink_->commands().back().v, 0.0);
  EXPECT_EQ(rt.latest()->counters.processed, 2u);
}

TEST_F(RuntimeTest, RouteNamesCannotLeaveTheMapFolder) {
  Runtime rt(setup());
  const std::vector<std::string> bad = {
      "../x",  "/tmp/vtr-abs-x",      "a/b", ".x", "..", "x.vtrmap", "", "a b",
      "c:\\x", std::string(101, 'a'), "x\n"};
  for (const std::string& name : bad) {
    EXPECT_EQ(rt.startTeach(teach(name)).code, Refusal::kInvalidName) << name;
    EXPECT_EQ(rt.startRepeat(repeat(name)).code, Refusal::kInvalidName) << name;
    EXPECT_TRUE(routeNameError(name)) << name;
    EXPECT_THROW(rt.routeFile(name), std::invalid_argument) << name;
  }
  EXPECT_EQ(factory_->teaches.load(), 0);
  EXPECT_TRUE(fs::is_empty(dir_));
  EXPECT_FALSE(fs::exists(dir_.parent_path() / "x.vtrmap"));
  EXPECT_FALSE(fs::exists("/tmp/vtr-abs-x.vtrmap"));
  for (const std::string& good :
       std::vector<std::string>{"paper-route", "r1", "a.b_c-9", std::string(100, 'z')})
    EXPECT_FALSE(routeNameError(good)) << good;
  EXPECT_EQ(rt.routeFile("r1"), dir_ / "r1.vtrmap");
}

TEST_F(RuntimeTest, TurnBackEndsTheRepeatAndRepeatsTheRouteBackFromWhereItStands) {
  Runtime rt(setup());
  ASSERT_TRUE(rt.startTeach(teach("r")));
  ASSERT_TRUE(rt.endTeach());
  EXPECT_EQ(rt.turnBack().code, Refusal::kNotRepeating);  // idle
  RepeatRequest forward = repeat("r");
  forward.label = "plain";
  const CommandResult started = rt.startRepeat(forward);
  ASSERT_TRUE(started);
  for (int i = 1; i <= 400; ++i) rt.push(frame(0.1 * i));  // 20 m of 100
  ASSERT_TRUE(rt.flush());
  const CommandResult back = rt.turnBack();
  ASSERT_TRUE(back) << back.reason;
  EXPECT_NE(back.pass, started.pass);
  const SnapshotPtr s = rt.latest();
  EXPECT_EQ(s->mode, Mode::kRepeating);
  EXPECT_EQ(s->pass, back.pass);
  ASSERT_TRUE(s->last_outcome);
  EXPECT_EQ(s->last_outcome->pass, started.pass);
  EXPECT_EQ(s->last_outcome->outcome, OutcomeKind::kStopped);
  EXPECT_EQ(s->last_outcome->code, StopCode::kTurnedBack);
  EXPECT_TRUE(has(s->last_outcome->reason, "at 20.0 m of 100.0 m")) << s->last_outcome->reason;
  const std::vector<RepeatRequest> made = factory_->repeatRequests();
  ASSERT_EQ(made.size(), 2u);
  EXPECT_TRUE(made[1].reverse);
  ASSERT_TRUE(made[1].start.distance_m.has_value());
  EXPECT_NEAR(*made[1].start.distance_m, 80.0, 1e-9);  // what was left ahead is the way back
  EXPECT_EQ(made[1].label, "plain (back)");
  EXPECT_EQ(sink_->commands().back().v, 0.0) << "the turn stops the rover first";
}

TEST_F(RuntimeTest, APassThatAsksToTurnBackIsRepeatedBack) {
  FakeBehaviour b;
  b.turn_back_at_frame = 300;  // 15 m
  Runtime rt(setup(b));
  ASSERT_TRUE(rt.startTeach(teach("r")));
  ASSERT_TRUE(rt.endTeach());
  RepeatRequest reverse = repeat("r");
  reverse.reverse = true;
  ASSERT_TRUE(rt.startRepeat(reverse));
  for (int i = 1; i <= 310; ++i) rt.push(frame(0.1 * i));
  ASSERT_TRUE(rt.flush());
  const SnapshotPtr s = rt.latest();
  EXPECT_EQ(s->mode, Mode::kRepeating);
  ASSERT_TRUE(s->last_outcome);
  EXPECT_EQ(s->last_outcome->code, StopCode::kTurnedBack);
  EXPECT_TRUE(has(s->last_outcome->reason, "returning home")) << s->last_outcome->reason;
  const std::vector<RepeatRequest> made = factory_->repeatRequests();
  ASSERT_EQ(made.size(), 2u);
  EXPECT_FALSE(made[1].reverse);  // a reverse repeat turns back forward
  EXPECT_NEAR(*made[1].start.distance_m, 85.0, 1e-9);
}

}  // namespace
}  // namespace vtr::runtime
