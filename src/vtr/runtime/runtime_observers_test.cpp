// Observers come and go (a browser tab, a ROS subscriber): removed through their id, never
// called again, their threads joined; and a blocked observer cannot hold the shutdown.
#include <thread>

#include "vtr/runtime/testing/runtime_fixture.hpp"

namespace vtr::runtime {
namespace {

using namespace std::chrono_literals;
using testing::BlockingObserver;
using testing::CountingObserver;
using testing::RuntimeTest;

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// Removes itself from the runtime on its first snapshot, from its own thread.
class LeavesOnFirst final : public Observer {
 public:
  LeavesOnFirst(Runtime& rt, ObserverDelivery d) : rt_(rt), delivery_(d) {}
  void onSnapshot(const SnapshotPtr&) override {
    ++calls;
    if (calls == 1) removed = rt_.removeObserver(id);
  }
  ObserverDelivery delivery() const override { return delivery_; }
  ObserverId id;
  std::atomic<int> calls{0};
  std::atomic<bool> removed{false};

 private:
  Runtime& rt_;
  ObserverDelivery delivery_;
};

TEST_F(RuntimeTest, RemovedObserversAreNeverCalledAgain) {
  Runtime rt(setup());
  auto on_thread = std::make_shared<CountingObserver>(ObserverDelivery::kLatest, 5ms, true);
  auto inline_one = std::make_shared<CountingObserver>(ObserverDelivery::kInline);
  const ObserverId a = rt.addObserver(on_thread);
  const ObserverId b = rt.addObserver(inline_one);
  EXPECT_NE(a, b);
  ASSERT_TRUE(rt.startTeach(teach("r")));
  for (int i = 1; i <= 10; ++i) rt.push(frame(0.1 * i));
  ASSERT_TRUE(rt.flush());
  EXPECT_TRUE(rt.removeObserver(a));
  EXPECT_TRUE(rt.removeObserver(b));
  EXPECT_FALSE(rt.removeObserver(b)) << "removed once";
  EXPECT_FALSE(rt.removeObserver(ObserverId{999}));
  const std::size_t seen_a = on_thread->frames(), seen_b = inline_one->frames();
  EXPECT_EQ(seen_b, 10u);
  for (int i = 11; i <= 30; ++i) rt.push(frame(0.1 * i));
  ASSERT_TRUE(rt.flush());
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(on_thread->frames(), seen_a);
  EXPECT_EQ(inline_one->frames(), seen_b);
  EXPECT_FALSE(rt.latest()->view) << "no observer wants images any more";
  // A hundred visitors come and go: each leaves nothing behind.
  for (int i = 0; i < 100; ++i)
    EXPECT_TRUE(rt.removeObserver(
        rt.addObserver(std::make_shared<CountingObserver>(ObserverDelivery::kLatest))));
}

// A source that wraps pixels it does not own (a ROS message) hands their owner along with
// the pair: the view an observer reads later keeps them alive, whatever the source does.
TEST_F(RuntimeTest, AViewKeepsABorrowedImageAliveAfterTheSourceLetItGo) {
  Runtime rt(setup());
  auto viewer = std::make_shared<CountingObserver>(ObserverDelivery::kLatest, 0ms, true);
  rt.addObserver(viewer);
  std::weak_ptr<std::vector<std::uint8_t>> released;
  {
    auto pixels = std::make_shared<std::vector<std::uint8_t>>(16, std::uint8_t{77});
    released = pixels;
    StereoInput in = frame(0.1);
    in.pair.left = cv::Mat(4, 4, CV_8U, pixels->data());  // borrowed: no reference count
    in.pair.owner = pixels;
    rt.push(std::move(in));
  }
  ASSERT_TRUE(rt.flush());
  for (int i = 0; i < 100 && viewer->frames() == 0; ++i) std::this_thread::sleep_for(5ms);
  const SnapshotPtr seen = viewer->last();
  ASSERT_TRUE(seen && seen->view);
  EXPECT_FALSE(released.expired()) << "the view holds the owner";
  EXPECT_EQ(seen->view->left.at<std::uint8_t>(3, 3), 77);
}

TEST_F(RuntimeTest, AnObserverMayRemoveItselfFromItsOwnCall) {
  Runtime rt(setup());
  for (ObserverDelivery d : {ObserverDelivery::kInline, ObserverDelivery::kLatest}) {
    auto leaver = std::make_shared<LeavesOnFirst>(rt, d);
    leaver->id = rt.addObserver(leaver);
    static double t = 0.0;
    for (int i = 0; i < 5; ++i) {
      rt.push(frame(t += 0.1));
      ASSERT_TRUE(rt.flush());
      std::this_thread::sleep_for(10ms);
    }
    EXPECT_TRUE(leaver->removed);
    EXPECT_EQ(leaver->calls.load(), 1);
  }
}

// The review's shutdown hang: an observer blocked forever (a socket that never drains) on
// its own thread, or inline on the processing thread itself.
TEST_F(RuntimeTest, ShutdownEndsWithin2SecondsWithAnObserverBlockedForever) {
  for (ObserverDelivery d : {ObserverDelivery::kLatest, ObserverDelivery::kInline}) {
    auto blocked = std::make_shared<BlockingObserver>(d);
    double elapsed = 0.0;
    {
      auto rt = std::make_unique<Runtime>(setup());
      rt->addObserver(blocked);
      ASSERT_TRUE(rt->startTeach(teach(d == ObserverDelivery::kLatest ? "a" : "b")));
      rt->push(frame(0.1));
      ASSERT_TRUE(blocked->waitEntered(2s));
      const auto start = std::chrono::steady_clock::now();
      rt.reset();
      elapsed = secondsSince(start);
    }
    blocked->release();  // let the thread that was given up on finish
    EXPECT_LT(elapsed, 2.0) << (d == ObserverDelivery::kLatest ? "kLatest" : "kInline");
    std::printf("shutdown with a blocked %s observer: %.2f s\n",
                d == ObserverDelivery::kLatest ? "kLatest" : "kInline", elapsed);
  }
  std::this_thread::sleep_for(100ms);
}

}  // namespace
}  // namespace vtr::runtime
