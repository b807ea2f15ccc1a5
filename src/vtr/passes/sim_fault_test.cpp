// Sensor faults in the closed-loop repeat (issue 11): the simulator renders, a
// sources::FaultInjector between it and the runtime breaks frames (black, saturated, frozen, a
// camera missing, stamps going back), and the runtime's checks (runtime/sensor_health.hpp) must
// carry the rover on through short faults and stop it with zero command, naming the fault, when one
// lasts. One short teach of paper-route is shared by every test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <iostream>

#include "vtr/passes/sim_passes.hpp"
#include "vtr/passes/testing/shared_teach.hpp"
#include "vtr/sim/world_file.hpp"
#include "vtr/sources/frame_faults.hpp"

namespace vtr::passes {
namespace {

using sources::FaultInjector;
using sources::FaultWindow;
using sources::InjectedFault;

namespace fs = std::filesystem;
constexpr double kTeachLength = 8.0;
constexpr std::size_t kFaultFrame = 50;    // short faults from here: after the start search
constexpr std::size_t kLastingFrame = 70;  // a lasting fault: rover at speed, 2 m along

/// Every snapshot, in order.
class SnapshotLog final : public runtime::Observer {
 public:
  void onSnapshot(const runtime::SnapshotPtr& s) override { all.push_back(s); }
  std::vector<runtime::SnapshotPtr> all;
};

struct FaultRun {
  observers::RepeatResult result;
  std::vector<runtime::SnapshotPtr> snapshots;
  std::size_t injected = 0;
  double max_lateral_after_3m = 0.0;
};

class SimFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    teach_ = new testing::SharedTeach(testing::sharedTeach(
        "paper-route", kTeachLength,
        fs::temp_directory_path() / ("vtr_sim_faults_" + std::to_string(::getpid()) + ".vtrmap")));
  }
  static void TearDownTestSuite() { delete teach_; }

  static FaultRun repeatWith(std::vector<sources::FaultWindow> windows) {
    SimRepeatOptions o;
    o.map = teach_->map;
    o.seed = 5;
    o.progress = false;
    o.config.repeat.experiences.record = false;  // every test repeats the same map
    auto injector = std::make_shared<sources::FaultInjector>(std::move(windows));
    o.filter = FaultInjector::filter(injector);
    auto log = std::make_shared<SnapshotLog>();
    FaultRun run;
    run.result = repeatInSim(sim::loadWorld("paper-route"), teach_->gt, o, {log});
    run.snapshots = log->all;
    run.injected = injector->injected();
    const eval::PassTrack& t = run.result.track;
    for (std::size_t i = 0; i < t.lateral.size(); ++i)
      if (t.distance[i] > 3.0)
        run.max_lateral_after_3m = std::max(run.max_lateral_after_3m, std::abs(t.lateral[i]));
    std::cout << run.result.summary.outcome << "; faults: " << runtime::describe(run.result.faults)
              << "; max lateral after 3 m " << run.max_lateral_after_3m << " m\n";
    return run;
  }

  static testing::SharedTeach* teach_;
};

testing::SharedTeach* SimFaults::teach_ = nullptr;

bool finite(const control::VelocityCommand& c) {
  return std::isfinite(c.v) && std::isfinite(c.omega);
}

/// Commands are never NaN, a skipped frame holds the last command, and from the first
/// stopped snapshot on the command is zero. Returns the first stopped snapshot (or null) and
/// in *before the command sent before it.
runtime::SnapshotPtr checkCommands(const FaultRun& run, control::VelocityCommand* before) {
  runtime::SnapshotPtr stopped;
  control::VelocityCommand previous;
  for (const runtime::SnapshotPtr& s : run.snapshots) {
    EXPECT_TRUE(finite(s->command)) << "at t = " << s->stamp;
    if (s->mode == runtime::Mode::kStopped && !stopped) {
      stopped = s;
      *before = previous;
    }
    if (stopped) {
      EXPECT_EQ(s->command.v, 0.0) << "at t = " << s->stamp;
      EXPECT_EQ(s->command.omega, 0.0) << "at t = " << s->stamp;
    } else if (s->frame && !s->frame_fault.empty()) {
      EXPECT_EQ(s->command.v, previous.v) << "held at t = " << s->stamp;
      EXPECT_EQ(s->command.omega, previous.omega) << "held at t = " << s->stamp;
    }
    if (s->frame) previous = s->command;
  }
  return stopped;
}

TEST_F(SimFaults, CarriesOnThroughShortFaultsAndCountsThem) {
  const std::size_t f = kFaultFrame;
  const FaultRun run = repeatWith({{InjectedFault::kBlack, f, 1},
                                   {InjectedFault::kFrozen, f + 10, 2},
                                   {InjectedFault::kSaturated, f + 20, 1},
                                   {InjectedFault::kRightMissing, f + 30, 1},
                                   {InjectedFault::kLeftMissing, f + 40, 2},
                                   {InjectedFault::kStampBack, f + 50, 1},
                                   {InjectedFault::kStampRepeat, f + 60, 2}});
  const eval::RepeatSummary& s = run.result.summary;
  EXPECT_TRUE(s.completed) << s.outcome;
  EXPECT_GT(s.distance_m, kTeachLength - 1.5);
  EXPECT_EQ(run.injected, 10u);
  const runtime::SensorFaultCounts& n = run.result.faults;
  EXPECT_EQ(n.black, 1u);
  EXPECT_EQ(n.frozen, 2u);
  EXPECT_EQ(n.saturated, 1u);
  EXPECT_EQ(n.missing, 3u);
  EXPECT_EQ(n.stamps, 3u);
  EXPECT_EQ(n.longest_run, 2u);
  control::VelocityCommand unused;
  EXPECT_FALSE(checkCommands(run, &unused)) << "never stopped";
  EXPECT_LT(run.max_lateral_after_3m, 0.12) << "VO carries on over the skipped frames";
  EXPECT_GT(s.localized_percent, 90.0);
}

struct LastingFault {
  sources::InjectedFault fault;
  const char* reason;  ///< the stop reason begins with this
};

class SimLastingFault : public SimFaults, public ::testing::WithParamInterface<LastingFault> {};

TEST_P(SimLastingFault, StopsWithZeroCommandNamingTheFault) {
  const FaultRun run = repeatWith({{GetParam().fault, kLastingFrame, 20}});
  const eval::RepeatSummary& s = run.result.summary;
  EXPECT_FALSE(s.completed);
  EXPECT_EQ(s.outcome.rfind(GetParam().reason, 0), 0u) << s.outcome;
  control::VelocityCommand before;
  const runtime::SnapshotPtr stopped = checkCommands(run, &before);
  ASSERT_TRUE(stopped);
  EXPECT_EQ(stopped->stop_reason, s.outcome);
  EXPECT_GT(before.v, 0.3) << "driving when the fault came";
  EXPECT_GT(s.distance_m, 1.5);
  // The 4th bad frame stops (max_bad_frames 3): frame kLastingFrame + 3 at 10 Hz.
  const double first_bad_t = 0.1 * kLastingFrame;
  const bool stamps = GetParam().fault == InjectedFault::kStampBack;
  EXPECT_LE(stopped->stamp, first_bad_t + (stamps ? 0.0 : 0.3) + 1e-6)
      << "a refused stamp is not processed: the stop comes after the last good frame";
  EXPECT_GE(stopped->stamp, first_bad_t - (stamps ? 0.1 : 0.0) - 1e-6);
  EXPECT_EQ(run.injected, 4u) << "no frame rendered after the stop";
  EXPECT_LT(s.lateral.max, 0.35) << "from the 0.3 m offset start, converging";
}

std::string faultName(const ::testing::TestParamInfo<LastingFault>& info) {
  static const char* const kNames[] = {"Black",        "Saturated", "Frozen",     "LeftMissing",
                                       "RightMissing", "StampBack", "StampRepeat"};
  return kNames[static_cast<int>(info.param.fault)];
}

INSTANTIATE_TEST_SUITE_P(
    Faults, SimLastingFault,
    ::testing::Values(LastingFault{InjectedFault::kBlack, "images black for 0.4 s"},
                      LastingFault{InjectedFault::kSaturated, "images saturated for 0.4 s"},
                      LastingFault{InjectedFault::kFrozen, "camera frozen for 0.4 s"},
                      LastingFault{InjectedFault::kRightMissing, "right camera missing for 0.4 s"},
                      LastingFault{InjectedFault::kStampBack,
                                   "timestamps out of order: 4 frames in a row refused"}),
    faultName);

}  // namespace
}  // namespace vtr::passes
