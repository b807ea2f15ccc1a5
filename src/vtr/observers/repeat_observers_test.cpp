// Unit tests of the repeat observers on hand-made snapshots of a straight 20 m teach track:
// the summary's obstacle counts, where the track says the pass detoured, stopped for an
// obstacle and turned back, and the CSV log's obstacle columns.
#include "vtr/observers/repeat_observers.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "vtr/io/test_folder.hpp"

namespace vtr::observers {
namespace {

using navigation::ObstacleState;

std::vector<io::StampedPose> straightTeach() {
  std::vector<io::StampedPose> gt;
  for (int k = 0; k <= 40; ++k) {
    io::StampedPose p;
    p.t = 0.1 * k;
    p.T.translation() = geometry::Vec3(0.5 * k, 0.0, 0.0);
    gt.push_back(p);
  }
  return gt;
}

/// A processed repeat frame of pass 1 with the vehicle at (x, y) and the obstacle status o.
runtime::SnapshotPtr repeatFrame(double x, double y, const navigation::ObstacleStatus& o) {
  auto s = std::make_shared<runtime::Snapshot>();
  s->processed = true;
  s->mode = runtime::Mode::kRepeating;
  s->pass = runtime::PassId{1};
  s->stamp = x;
  s->truth = runtime::GroundTruth{};
  s->truth->T_w_v.translation() = geometry::Vec3(x, y, 0.0);
  auto r = std::make_shared<navigation::RepeatFrame>();
  r->obstacle = o;
  s->repeat = r;
  return s;
}

navigation::ObstacleStatus status(ObstacleState state, std::size_t stops, std::size_t detours,
                                  double offset = 0.0) {
  navigation::ObstacleStatus o;
  o.state = state;
  o.stops = stops;
  o.detours = detours;
  o.detour_offset = offset;
  return o;
}

std::vector<std::string> lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(RepeatMetricsObserver, TheSummaryCountsTheObstacleStopsAndDetoursOfThePass) {
  RepeatMetricsObserver observer("plain", straightTeach());
  observer.onSnapshot(repeatFrame(0.0, 0.0, status(ObstacleState::kClear, 0, 0)));
  observer.onSnapshot(repeatFrame(2.0, 0.3, status(ObstacleState::kDetouring, 0, 1, 0.3)));
  observer.onSnapshot(repeatFrame(4.0, 0.0, status(ObstacleState::kClear, 0, 1)));
  observer.onSnapshot(repeatFrame(6.0, 0.0, status(ObstacleState::kStopped, 1, 1)));
  observer.onSnapshot(repeatFrame(8.0, -0.5, status(ObstacleState::kDetouring, 1, 2, -0.5)));
  const eval::RepeatSummary s = observer.result().summary;
  EXPECT_EQ(s.obstacle_stops, 1u);
  EXPECT_EQ(s.detours, 2u);
}

TEST(RepeatMetricsObserver, TheTrackHasTheDetoursObstacleStopsAndTurnBacksAlongTheDistance) {
  RepeatMetricsObserver observer("plain", straightTeach());
  const auto frame = [&](double x, const navigation::ObstacleStatus& o) {
    observer.onSnapshot(repeatFrame(x, 0.0, o));
  };
  frame(0.0, status(ObstacleState::kClear, 0, 0));
  frame(1.0, status(ObstacleState::kDetouring, 0, 1));  // the detour begins ahead, offset 0
  frame(2.0, status(ObstacleState::kDetouring, 0, 1, 0.4));
  frame(3.0, status(ObstacleState::kSlowing, 0, 1, 0.2));  // still off the path
  frame(4.0, status(ObstacleState::kClear, 0, 1));
  frame(5.0, status(ObstacleState::kStopped, 1, 1));
  frame(5.0, status(ObstacleState::kStopped, 1, 1));  // standing: one stop
  frame(6.0, status(ObstacleState::kClear, 1, 1));
  auto asks = std::make_shared<runtime::Snapshot>(
      *repeatFrame(7.0, 0.0, status(ObstacleState::kStopped, 2, 1)));
  auto r = std::make_shared<navigation::RepeatFrame>(*asks->repeat);
  r->turn_back = true;  // timed out: the pass asks to turn back
  asks->repeat = r;
  observer.onSnapshot(asks);
  // The repeat back (pass 2) carries the outcome of pass 1: marked once, at the request.
  runtime::PassOutcome turned;
  turned.pass = runtime::PassId{1};
  turned.code = runtime::StopCode::kTurnedBack;
  const auto back = [&](double x) {
    auto s = std::make_shared<runtime::Snapshot>(
        *repeatFrame(x, 0.0, status(ObstacleState::kOff, 0, 0)));
    s->pass = runtime::PassId{2};
    s->last_outcome = std::make_shared<const runtime::PassOutcome>(turned);
    observer.onSnapshot(s);
  };
  back(6.5);
  back(6.0);
  const eval::PassTrack t = observer.result().track;
  EXPECT_EQ(t.detouring, (std::vector<bool>{false, true, true, true, false, false, false, false,
                                            false, false, false}));
  ASSERT_EQ(t.obstacle_stops_m.size(), 2u);
  EXPECT_NEAR(t.obstacle_stops_m[0], 5.0, 1e-9);
  EXPECT_NEAR(t.obstacle_stops_m[1], 7.0, 1e-9);
  ASSERT_EQ(t.turn_backs_m.size(), 1u);
  EXPECT_NEAR(t.turn_backs_m[0], 7.0, 1e-9);
  EXPECT_NEAR(t.distance.back(), 8.0, 1e-9);

  // A turn back by command shows only in the outcome: the repeat back's own track starts there.
  RepeatMetricsObserver repeat_back("plain (back)", straightTeach());
  auto first = std::make_shared<runtime::Snapshot>(
      *repeatFrame(10.0, 0.0, status(ObstacleState::kOff, 0, 0)));
  first->pass = runtime::PassId{2};
  first->last_outcome = std::make_shared<const runtime::PassOutcome>(turned);
  repeat_back.onSnapshot(first);
  auto second = std::make_shared<runtime::Snapshot>(*first);
  second->truth->T_w_v.translation().x() = 9.0;
  repeat_back.onSnapshot(second);
  EXPECT_EQ(repeat_back.result().track.turn_backs_m, std::vector<double>{0.0});
  EXPECT_TRUE(repeat_back.result().track.obstacle_stops_m.empty());
}

TEST(RepeatLogObserver, TheLogEndsWithTheDetourColumns) {
  const io::testing::TestFolder dir("repeat_log");
  const std::filesystem::path file = dir.path() / "repeat.csv";
  {
    RepeatLogObserver log(file, straightTeach());
    navigation::ObstacleStatus o = status(ObstacleState::kDetouring, 0, 1, -0.8);
    o.distance_m = 2.5;
    o.points = 17;
    o.check_ms = 1.25;
    o.plan_ms = 0.375;
    log.onSnapshot(repeatFrame(1.0, -0.8, o));
    auto skipped = std::make_shared<runtime::Snapshot>(*repeatFrame(1.5, -0.8, o));
    skipped->processed = false;
    skipped->frame_fault = "images black";
    log.onSnapshot(skipped);
  }
  const std::vector<std::string> csv = lines(file);
  ASSERT_EQ(csv.size(), 3u);
  const std::vector<std::string> header = fields(csv[0]);
  ASSERT_GE(header.size(), 12u);
  EXPECT_EQ(std::vector<std::string>(header.end() - 12, header.end()),
            (std::vector<std::string>{"obstacle_points", "true_obstacle_clearance",
                                      "true_collisions", "detour_offset", "obstacle_check_ms",
                                      "detour_plan_ms", "vo_state", "predicted_distance",
                                      "vo_reason", "image_noise", "image_gain", "denoised"}));
  const std::vector<std::string> row = fields(csv[1]);
  ASSERT_EQ(row.size(), header.size());
  EXPECT_EQ(std::vector<std::string>(row.end() - 14, row.end()),
            (std::vector<std::string>{"detouring", "2.500000", "17", "", "0", "-0.800", "1.250",
                                      "0.375", "tracked", "0.000", "\"\"", "0.00", "1.00", "0"}));
  const std::vector<std::string> skipped = fields(csv[2]);
  ASSERT_EQ(skipped.size(), header.size()) << "a skipped frame has every column, empty";
  EXPECT_EQ(std::vector<std::string>(skipped.end() - 14, skipped.end()),
            (std::vector<std::string>{"", "", "0", "", "0", "", "", "", "", "", "", "", "", ""}));
}

}  // namespace
}  // namespace vtr::observers
