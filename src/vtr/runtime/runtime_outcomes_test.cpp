// Pass ids and typed outcomes (pass_outcome.hpp), told once to every observer, inline or on
// its own thread, and kept as the last outcome; snapshots carry a pass's state only while it
// runs.
#include <thread>

#include "vtr/runtime/testing/runtime_fixture.hpp"

namespace vtr::runtime {
namespace {

using namespace std::chrono_literals;
using testing::FakeBehaviour;
using testing::OutcomeLog;
using testing::RuntimeTest;

struct Expected {
  std::uint64_t pass;
  PassKind kind;
  OutcomeKind outcome;
  StopCode code;
};

void expectOutcomes(const std::vector<PassOutcome>& got, const std::vector<Expected>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].pass.value, want[i].pass) << i;
    EXPECT_EQ(got[i].kind, want[i].kind) << i;
    EXPECT_EQ(got[i].outcome, want[i].outcome) << i << ": " << got[i].reason;
    EXPECT_EQ(got[i].code, want[i].code) << i << ": " << got[i].reason;
    EXPECT_FALSE(got[i].reason.empty()) << i;
  }
}

TEST_F(RuntimeTest, EveryPassEndsWithOneTypedOutcome) {
  FakeBehaviour b;
  b.repeat_frames = 5;
  RuntimeSetup s = setup(b, FrameDelivery::kNewestWins);
  s.config.runtime.watchdog_s = 0.2;
  Runtime rt(std::move(s));
  auto inline_log = std::make_shared<OutcomeLog>();
  auto slow_log = std::make_shared<OutcomeLog>(ObserverDelivery::kLatest, 30ms);
  rt.addObserver(inline_log);
  rt.addObserver(slow_log);
  double t = 0.0;
  const auto frames = [&](int n) {
    for (int i = 0; i < n; ++i) {
      rt.push(frame(t += 0.1));
      ASSERT_TRUE(rt.flush());
    }
  };
  ASSERT_EQ(rt.startTeach(teach("r")).pass, PassId{1});
  frames(3);
  ASSERT_TRUE(rt.endTeach());
  ASSERT_EQ(rt.startRepeat(repeat("r")).pass, PassId{2});
  frames(6);  // completes on its 5th frame
  EXPECT_EQ(rt.mode(), Mode::kIdle);
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  frames(2);
  ASSERT_TRUE(rt.stop("enough"));
  ASSERT_TRUE(rt.startTeach(teach("t2")));
  ASSERT_TRUE(rt.cancelTeach());
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  frames(1);
  for (int i = 0; i < 100 && rt.mode() == Mode::kRepeating; ++i) std::this_thread::sleep_for(10ms);
  ASSERT_EQ(rt.mode(), Mode::kStopped) << "the watchdog stopped the last repeat";
  const std::vector<Expected> want = {
      {1, PassKind::kTeach, OutcomeKind::kCompleted, StopCode::kNone},
      {2, PassKind::kRepeat, OutcomeKind::kCompleted, StopCode::kNone},
      {3, PassKind::kRepeat, OutcomeKind::kStopped, StopCode::kOperator},
      {4, PassKind::kTeach, OutcomeKind::kCancelled, StopCode::kNone},
      {5, PassKind::kRepeat, OutcomeKind::kStopped, StopCode::kWatchdog},
  };
  expectOutcomes(inline_log->outcomes(), want);
  for (int i = 0; i < 100 && slow_log->outcomes().size() < want.size(); ++i)
    std::this_thread::sleep_for(20ms);
  expectOutcomes(slow_log->outcomes(), want);  // on its own thread, slow: none skipped
  const std::vector<PassOutcome> got = inline_log->outcomes();
  EXPECT_EQ(got[0].summary.frames, 3u);
  EXPECT_EQ(got[1].summary.frames, 5u);
  EXPECT_NEAR(got[1].summary.distance_m, 0.25, 1e-9) << "5 frames of 0.05 m";
  EXPECT_DOUBLE_EQ(got[1].summary.localized_fraction, 1.0);
  EXPECT_EQ(got[2].reason, "enough");
  EXPECT_EQ(got[0].route, "r");
  ASSERT_TRUE(rt.latest()->last_outcome);
  EXPECT_EQ(rt.latest()->last_outcome->pass, PassId{5});
  EXPECT_EQ(rt.latest()->stop_code, StopCode::kWatchdog);
}

TEST_F(RuntimeTest, SnapshotsCarryAPassOnlyWhileItRuns) {
  FakeBehaviour b;
  b.repeat_frames = 3;
  Runtime rt(setup(b));
  const SnapshotPtr idle = rt.latest();
  EXPECT_EQ(idle->mode, Mode::kIdle);
  EXPECT_FALSE(idle->repeat || idle->teach || idle->last_outcome);
  ASSERT_TRUE(rt.startTeach(teach("r")));
  rt.push(frame(0.1));
  ASSERT_TRUE(rt.flush());
  const SnapshotPtr teaching = rt.latest();
  EXPECT_EQ(teaching->pass, PassId{1});
  ASSERT_TRUE(teaching->teach);
  EXPECT_EQ(teaching->route, "r");
  EXPECT_FALSE(teaching->repeat);
  ASSERT_TRUE(rt.endTeach());
  const SnapshotPtr after = rt.latest();
  EXPECT_EQ(after->mode, Mode::kIdle);
  EXPECT_EQ(after->pass, PassId{});
  EXPECT_TRUE(after->route.empty());
  EXPECT_FALSE(after->teach || after->repeat) << "no stale pass state when idle";
  ASSERT_TRUE(after->last_outcome);
  EXPECT_EQ(after->last_outcome->kind, PassKind::kTeach);
  ASSERT_TRUE(rt.startRepeat(repeat("r")));
  for (double t : {0.2, 0.3, 0.4}) rt.push(frame(t));
  ASSERT_TRUE(rt.flush());
  const SnapshotPtr ended = rt.latest();  // the frame that completed the route
  EXPECT_EQ(ended->mode, Mode::kIdle);
  ASSERT_TRUE(ended->repeat) << "the last frame carries its repeat state";
  EXPECT_EQ(ended->last_outcome->outcome, OutcomeKind::kCompleted);
  rt.push(frame(0.5));
  ASSERT_TRUE(rt.flush());
  EXPECT_FALSE(rt.latest()->repeat) << "the next idle frame does not";
}

}  // namespace
}  // namespace vtr::runtime
