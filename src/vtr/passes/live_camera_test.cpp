// The runtime driven as a robot drives it: a "camera" thread renders the simulator at 20 Hz
// (wall clock) and pushes each frame with FrameDelivery::kNewestWins, while processing is
// forced to take longer than the frame period. Frames must be dropped and counted, none may
// queue, and the closed-loop repeat must still complete on the taught path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <thread>

#include "vtr/observers/repeat_observers.hpp"
#include "vtr/passes/sim_passes.hpp"
#include "vtr/runtime/runtime.hpp"
#include "vtr/runtime/testing/fake_passes.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/world_file.hpp"
#include "vtr/sources/latest_command.hpp"

namespace vtr::passes {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr double kTeachLength = 10.0;
constexpr auto kFramePeriod = 50ms;  // 20 Hz
constexpr auto kExtraWork = 150ms;   // processing is forced well above the frame period
constexpr double kSimStep = 0.05;    // simulated seconds per camera frame

TEST(LiveCamera, DropsFramesWhenProcessingIsSlowerThanTheCameraAndStillCompletes) {
  const fs::path map =
      fs::temp_directory_path() / ("vtr_live_camera_" + std::to_string(::getpid()) + ".vtrmap");
  const sim::WorldSpec world = sim::loadWorld("paper-route");
  SimTeachOptions teach;
  teach.max_length_m = kTeachLength;
  teach.progress = false;
  const SimTeachResult taught = teachInSim(world, map, teach);

  const sim::StereoCameraConfig camera_config;
  runtime::RuntimeSetup setup;
  setup.maps = map.parent_path();
  setup.rig = camera_config.rig;
  setup.T_v_c = camera_config.T_v_c;
  setup.config.runtime.delivery = runtime::FrameDelivery::kNewestWins;
  setup.config.runtime.watchdog_s = 2.0;  // this test is about drops: tolerate a loaded machine
  auto sink = std::make_shared<sources::LatestCommand>();
  setup.sink = sink;
  setup.factory = std::make_shared<runtime::testing::SlowFactory>(
      runtime::makePipelineFactory(setup.rig, setup.T_v_c, setup.config), kExtraWork);
  runtime::Runtime rt(setup);
  auto metrics = std::make_shared<observers::RepeatMetricsObserver>("live", taught.gt);
  rt.addObserver(metrics);
  runtime::RepeatRequest request;
  request.route = map.stem().string();  // a route is a name in the map folder

  std::atomic<std::size_t> replaced{0};
  runtime::CommandResult started;
  std::thread camera([&] {
    sim::Simulator sim(world);  // its GL context belongs to the thread that renders
    sim.placeAtStart({0.0, 0.1, 0.0});
    sim.render();                       // the first render compiles the shaders: not a camera frame
    started = rt.startRepeat(request);  // commands come from any thread
    auto next = std::chrono::steady_clock::now();
    for (int frame = 0; frame < 1200 && rt.mode() == runtime::Mode::kRepeating; ++frame) {
      const sim::StepResult r = sim.render();
      runtime::StereoInput in;
      in.pair.left = r.pair.left;
      in.pair.right = r.pair.right;
      in.pair.stamp = r.pair.stamp;
      in.truth = runtime::GroundTruth{r.T_w_v, r.T_w_c, r.collisions, r.obstacle_clearance_m,
                                      r.past_obstacle_m};
      replaced += rt.push(std::move(in)) == runtime::PushResult::kReplacedWaiting;
      next += kFramePeriod;
      std::this_thread::sleep_until(next);
      if (std::chrono::steady_clock::now() > next + kFramePeriod)
        next = std::chrono::steady_clock::now();  // rendering fell behind: do not burst
      const control::VelocityCommand c = sink->get();
      for (int k = 0; k < 5; ++k) sim.advance(c.v, c.omega, kSimStep / 5);
    }
  });
  camera.join();
  ASSERT_TRUE(started) << started.reason;
  ASSERT_TRUE(rt.flush(10.0));
  fs::remove(map);

  const runtime::SnapshotPtr last = rt.latest();
  const runtime::Counters& n = last->counters;
  const observers::RepeatResult result = metrics->result();
  std::cout << "live: " << n.received << " frames pushed, " << n.processed << " processed, "
            << n.dropped << " dropped; lateral RMS " << result.summary.lateral.rms << " m\n";
  EXPECT_TRUE(result.summary.completed) << result.summary.outcome << " / " << last->stop_reason;
  EXPECT_GT(n.dropped, n.received / 5) << "processing is slower than the camera";
  EXPECT_EQ(n.dropped, replaced.load());
  EXPECT_EQ(n.processed + n.dropped, n.received) << "every frame processed or counted, none queued";
  EXPECT_LT(result.summary.lateral.rms, 0.15);
  EXPECT_LT(result.summary.lateral.max, 0.3);
}

}  // namespace
}  // namespace vtr::passes
