// The session's source thread (session.hpp): frames flow between passes, a lockstep source
// hears of every processed frame before it makes the next, a hook halts it where a pass
// script wants, and the session stops a source blocked in next().
#include "vtr/session/session.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "vtr/runtime/testing/runtime_fixture.hpp"

namespace vtr::session {
namespace {

using namespace std::chrono_literals;
using runtime::testing::RuntimeTest;

/// Textured 4x4 frames at 10 Hz; `limit` frames, then it ends; optionally blocks in next().
class FakeSource final : public FrameSource {
 public:
  explicit FakeSource(bool lockstep, std::size_t limit = 1000000, bool block = false)
      : lockstep_(lockstep), limit_(limit), block_(block) {}
  std::string describe() const override { return "fake source"; }
  camera::StereoRig rig() const override { return camera::StereoRig{}; }
  std::optional<geometry::Transform> mount() const override { return std::nullopt; }
  std::optional<runtime::StereoInput> next() override {
    if (block_) {
      while (!interrupted_) std::this_thread::sleep_for(5ms);
      return std::nullopt;
    }
    if (made_ >= limit_) return std::nullopt;
    runtime::StereoInput in = RuntimeTest::frame(0.1 * double(++made_));
    return in;
  }
  bool lockstep() const override { return lockstep_; }
  void afterFrame(const runtime::Snapshot& s) override {
    seen_modes.push_back(s.mode);
    ++after_;
  }
  void interrupt() override { interrupted_ = true; }
  void close() override { closed_ = true; }

  std::size_t made() const { return made_; }
  std::size_t after() const { return after_; }
  bool closed() const { return closed_; }
  std::vector<runtime::Mode> seen_modes;  // source thread only, read after halt

 private:
  bool lockstep_;
  std::size_t limit_;
  bool block_;
  std::atomic<std::size_t> made_{0}, after_{0};
  std::atomic<bool> interrupted_{false}, closed_{false};
};

class SessionTest : public RuntimeTest {
 protected:
  SessionSetup sessionSetup(bool running) {
    const runtime::RuntimeSetup r = setup();
    SessionSetup s;
    s.maps = r.maps;
    s.config = r.config;
    s.sink = r.sink;
    s.factory = r.factory;
    s.start_running = running;
    return s;
  }
};

TEST_F(SessionTest, FramesFlowBetweenPassesAndALockstepSourceHearsOfEach) {
  auto source = std::make_shared<FakeSource>(true, 40);
  Session session(source, sessionSetup(true));
  const SourceStatus done = session.waitUntilStopped(10.0);
  EXPECT_TRUE(done.ended);
  EXPECT_EQ(done.frames, 40u);
  EXPECT_EQ(source->after(), 40u) << "every processed frame handed back";
  EXPECT_EQ(session.runtime().latest()->counters.processed, 40u);
  EXPECT_EQ(session.runtime().mode(), runtime::Mode::kIdle) << "no pass: frames still flow";
}

TEST_F(SessionTest, AHookHaltsTheSourceBeforeItsNextFrameAndRunResumesIt) {
  auto source = std::make_shared<FakeSource>(true);
  Session session(source, sessionSetup(false));
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(source->made(), 0u) << "set up halted: no frame before run()";
  ASSERT_TRUE(session.runtime().startTeach(teach("r")));
  std::size_t frames = 0;
  session.setFrameHook([&frames](const runtime::Snapshot&) { return ++frames < 10; });
  session.run();
  SourceStatus s = session.waitUntilStopped(10.0);
  EXPECT_FALSE(s.running);
  EXPECT_EQ(s.frames, 10u);
  EXPECT_EQ(source->after(), 9u) << "halted before the drive of the frame that said stop";
  for (runtime::Mode m : source->seen_modes) EXPECT_EQ(m, runtime::Mode::kTeaching);
  session.setFrameHook({});
  session.run();
  std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(session.halt(5.0));
  EXPECT_GT(session.status().frames, 10u);
}

TEST_F(SessionTest, ARecordingSourceIsFlushedBeforeItSaysEnded) {
  auto source = std::make_shared<FakeSource>(false, 25);
  Session session(source, sessionSetup(true));
  const SourceStatus s = session.waitUntilStopped(10.0);
  EXPECT_TRUE(s.ended);
  EXPECT_EQ(source->after(), 0u) << "not lockstep: no afterFrame";
  EXPECT_EQ(session.runtime().latest()->counters.processed, 25u);
}

TEST_F(SessionTest, StopsASourceBlockedInNextAndClosesItOnItsThread) {
  auto source = std::make_shared<FakeSource>(true, 1000, true);
  const auto start = std::chrono::steady_clock::now();
  {
    Session session(source, sessionSetup(true));
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, 1s) << "interrupt() wakes it";
  EXPECT_TRUE(source->closed());
}

}  // namespace
}  // namespace vtr::session
