// Runtime overhead benchmark: what the runtime itself costs per frame (issue 9's budget is
// 0.5 ms), with passes that do no work (runtime/testing/fake_passes.hpp), so every
// millisecond measured is hand-over between threads, the snapshot, the observers and the
// command sink.
//
//  * offline (kEveryFrame, as the simulator and recordings drive it): push() then flush(),
//    wall time per frame, with 3 inline observers and 1 own-thread observer that asks for the
//    image; and the runtime's own figures per frame (handover_ms, runtime_ms of the snapshot).
//  * live (kNewestWins, as a camera driver pushes): time of one push() call.
//
//   vtr_bench_runtime_overhead [FRAMES]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "vtr/eval/repeat_metrics.hpp"
#include "vtr/runtime/runtime.hpp"
#include "vtr/runtime/testing/fake_passes.hpp"

namespace {

using namespace vtr;
using Clock = std::chrono::steady_clock;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

void print(const char* what, std::vector<double> v) {
  std::printf("  %-44s median %7.4f  p95 %7.4f  max %7.4f ms\n", what, eval::quantile(v, 0.5),
              eval::quantile(v, 0.95), eval::quantile(v, 1.0));
}

/// Keeps the runtime's own per-frame figures from the snapshots.
class Figures final : public runtime::Observer {
 public:
  void onSnapshot(const runtime::SnapshotPtr& s) override {
    if (!s->frame) return;
    handover.push_back(s->times.handover_ms);
    own.push_back(s->times.runtime_ms);
  }
  std::vector<double> handover, own;
};

runtime::RuntimeSetup setup(const std::filesystem::path& dir, runtime::FrameDelivery d) {
  runtime::RuntimeSetup s;
  s.maps = dir;
  s.config.runtime.delivery = d;
  s.config.runtime.watchdog_s = 0.0;
  s.sink = std::make_shared<runtime::testing::RecordingSink>();
  s.factory = std::make_shared<runtime::testing::FakeFactory>();
  return s;
}

runtime::StereoInput frame(const cv::Mat& left, const cv::Mat& right, double t) {
  runtime::StereoInput in;
  in.pair.left = left;  // shared, as a camera driver hands over its buffers
  in.pair.right = right;
  in.pair.stamp = t;
  return in;
}

/// Textured pairs, a different one every frame as from a real sensor (the runtime skips a
/// frame identical to the one before as a frozen camera, runtime/sensor_health.hpp).
struct Pairs {
  cv::Mat left[2], right[2];
  Pairs() {
    for (int k = 0; k < 2; ++k) {
      left[k] = cv::Mat(375, 1242, CV_8U);
      right[k] = cv::Mat(375, 1242, CV_8U);
      cv::randu(left[k], 20, 200);
      cv::randu(right[k], 20, 200);
    }
  }
};

void offline(const std::filesystem::path& dir, int frames, const Pairs& p) {
  const cv::Mat& l = p.left[0];
  runtime::Runtime rt(setup(dir, runtime::FrameDelivery::kEveryFrame));
  auto figures = std::make_shared<Figures>();
  rt.addObserver(figures);
  using runtime::testing::CountingObserver;
  rt.addObserver(std::make_shared<CountingObserver>(runtime::ObserverDelivery::kInline));
  rt.addObserver(std::make_shared<CountingObserver>(runtime::ObserverDelivery::kInline));
  rt.addObserver(std::make_shared<CountingObserver>(runtime::ObserverDelivery::kLatest,
                                                    std::chrono::milliseconds(0), true));
  runtime::TeachRequest teach;
  teach.route = "bench";
  rt.startTeach(teach);
  rt.endTeach();
  runtime::RepeatRequest repeat;
  repeat.route = "bench";
  rt.startRepeat(repeat);
  std::vector<double> per_frame;
  for (int i = 1; i <= frames; ++i) {
    const auto start = Clock::now();
    rt.push(frame(p.left[i % 2], p.right[i % 2], 0.05 * i));
    rt.flush();
    per_frame.push_back(ms(Clock::now() - start));
  }
  std::printf("offline (every frame), %d frames of %dx%d, 3 inline + 1 own-thread observer:\n",
              frames, l.cols, l.rows);
  print("push + flush (all the runtime does per frame)", per_frame);
  print("hand-over, push to the processing thread", figures->handover);
  print("snapshot, observers and sink", figures->own);
  const runtime::SnapshotPtr last = rt.latest();
  std::printf("  still repeating after the last frame: %s; sensor faults: %s\n",
              last->mode == runtime::Mode::kRepeating ? "yes" : "NO",
              runtime::describe(last->faults).c_str());
}

void live(const std::filesystem::path& dir, int frames, const Pairs& p) {
  runtime::Runtime rt(setup(dir, runtime::FrameDelivery::kNewestWins));
  runtime::TeachRequest teach;
  teach.route = "bench-live";
  rt.startTeach(teach);
  std::vector<double> push_ms;
  for (int i = 1; i <= frames; ++i) {
    const auto start = Clock::now();
    rt.push(frame(p.left[i % 2], p.right[i % 2], 0.05 * i));
    push_ms.push_back(ms(Clock::now() - start));
  }
  rt.flush();
  const runtime::Counters c = rt.latest()->counters;
  std::printf("live (newest wins), %d frames pushed back to back: %llu processed, %llu dropped\n",
              frames, static_cast<unsigned long long>(c.processed),
              static_cast<unsigned long long>(c.dropped));
  print("push() call in the camera thread", push_ms);
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 2000;
  const auto dir = std::filesystem::temp_directory_path() / "vtr_bench_runtime";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Pairs pairs;
  offline(dir, frames, pairs);
  live(dir, frames, pairs);
  std::filesystem::remove_all(dir);
  return 0;
}
