// The simulator robot in a live session (sim_robot.hpp): it stands still between passes while
// its frames flow, the teach pilot drives while teaching, teleop drives for a moment, a reset
// puts it on the route with an offset, and changes take effect at the next reset without the
// stamps ever going back. The passes here are fakes: this is about the robot, not navigation.
#include "vtr/sources/sim_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "vtr/runtime/testing/runtime_fixture.hpp"
#include "vtr/session/session.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::sources {
namespace {

using namespace std::chrono_literals;
using runtime::testing::RuntimeTest;

/// Stamps of every frame, to check they increase.
class StampLog final : public runtime::Observer {
 public:
  void onSnapshot(const runtime::SnapshotPtr& s) override {
    if (s->frame) stamps.push_back(s->stamp);
  }
  std::vector<double> stamps;  // processing thread; read while halted
};

class SimRobotTest : public RuntimeTest {
 protected:
  /// Runs `frames` more frames, then halts.
  void frames(session::Session& session, std::size_t n) {
    const std::uint64_t until = session.status().frames + n;
    session.setFrameHook(
        [&session, until](const runtime::Snapshot&) { return session.status().frames < until; });
    session.run();
    session.waitUntilStopped(60.0);
  }
};

TEST_F(SimRobotTest, StandsStillWhileIdleDrivesByPilotOrTeleopAndResets) {
  SimRobotConfig config;
  auto robot = std::make_shared<SimRobot>(sim::loadWorld("paper-route"), config);
  session::SessionSetup s;
  s.maps = dir_;
  s.factory = setup().factory;
  s.start_running = false;
  session::Session session(robot, s);
  auto stamps = std::make_shared<StampLog>();
  session.runtime().addObserver(stamps);

  frames(session, 5);
  const SimRobotStatus idle = robot->status();
  EXPECT_EQ(idle.frames, 5u);
  EXPECT_NEAR(idle.route_s, 0.0, 0.05) << "idle: it stands at the start";
  EXPECT_EQ(idle.driver, "still");

  ASSERT_TRUE(session.runtime().startTeach(teach("t")));
  frames(session, 20);  // 2 s of the pilot at 0.5 m/s
  const SimRobotStatus taught = robot->status();
  EXPECT_EQ(taught.driver, "pilot");
  EXPECT_GT(taught.route_s, 0.3);
  EXPECT_LT(std::abs(taught.route_lateral), 0.15) << "the pilot follows the route";
  ASSERT_TRUE(session.runtime().cancelTeach());

  frames(session, 15);  // idle again: it comes to rest and stays
  const double rest_s = robot->status().route_s;
  frames(session, 5);
  EXPECT_NEAR(robot->status().route_s, rest_s, 0.01) << "stands still while idle";

  robot->teleop({0.4, 0.0});
  frames(session, 3);
  EXPECT_EQ(robot->status().driver, "teleop");
  EXPECT_GT(robot->status().route_s, rest_s + 0.02);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // past teleop_timeout_s
  frames(session, 2);
  EXPECT_EQ(robot->status().driver, "still");

  EXPECT_THROW(robot->setChanges("lighting,sunburn", 1), std::invalid_argument);
  robot->setChanges("lighting", 3);
  EXPECT_EQ(robot->status().pending_changes, "lighting");
  robot->reset({false, 0.0, 0.5, 10.0});
  frames(session, 3);
  const SimRobotStatus reset = robot->status();
  EXPECT_EQ(reset.changes, "lighting");
  EXPECT_TRUE(reset.pending_changes.empty());
  EXPECT_NEAR(reset.route_s, 0.0, 0.1);
  EXPECT_NEAR(reset.route_lateral, 0.5, 0.05) << "0.5 m to the left of the route";

  robot->reset({true, 0.0, 0.0, 0.0});  // the end, facing back
  frames(session, 2);
  EXPECT_NEAR(robot->status().route_s, robot->status().route_length, 0.1);

  ASSERT_TRUE(session.halt());
  const runtime::Counters n = session.runtime().latest()->counters;
  EXPECT_EQ(stamps->stamps.size(), session.status().frames)
      << n.received << " received, " << n.processed << " processed, " << n.rejected_stamps
      << " rejected, " << n.dropped << " dropped";
  EXPECT_EQ(session.status().frames, robot->status().frames);
  ASSERT_GE(stamps->stamps.size(), 50u);
  for (std::size_t i = 1; i < stamps->stamps.size(); ++i)
    EXPECT_GT(stamps->stamps[i], stamps->stamps[i - 1])
        << "frame " << i << ", also across a rebuild";
  EXPECT_EQ(session.runtime().latest()->counters.rejected_stamps, 0u);
}

}  // namespace
}  // namespace vtr::sources
