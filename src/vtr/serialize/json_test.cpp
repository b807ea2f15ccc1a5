// The serializer: every field a client reads, text escaped whatever it holds, numbers rounded,
// and what it writes parses back.
#include "vtr/serialize/json.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtr::serialize {
namespace {

eval::RepeatSummary stopped() {
  eval::RepeatSummary s;
  s.name = "gravel \"2\"";
  s.outcome = "lost:\n\tno match \x01 after 3 m";
  s.frames = 80;
  s.distance_m = 12.34567;
  s.lateral = {0.041234, 0.07, 0.11111};
  s.heading_deg = {1.5, 2.0, 4.0004};
  s.localized_percent = 88.888;
  s.longest_dropout_m = 3.3333;
  s.median_ms = 20.125;
  s.p95_ms = 31.0;
  s.handoffs = 3;
  s.handoff_waits = 1;
  s.wall_s = 9.87;
  return s;
}

TEST(Json, SummaryJsonKeepsItsFieldsAndEscapesAnyText) {
  const std::string text = summaryJson({stopped()}, 12.54);
  const Json back = Json::parse(text);  // throws if the escaping were wrong
  EXPECT_DOUBLE_EQ(back["wall_s"].get<double>(), 12.5);
  const Json& r = back["repeats"].at(0);
  EXPECT_EQ(r["name"], "gravel \"2\"");
  EXPECT_EQ(r["outcome"], "lost:\n\tno match \x01 after 3 m");
  EXPECT_EQ(r["completed"], false);
  EXPECT_EQ(r["frames"], 80);
  EXPECT_DOUBLE_EQ(r["distance_m"].get<double>(), 12.346);
  EXPECT_DOUBLE_EQ(r["lateral_rms_m"].get<double>(), 0.0412);
  EXPECT_DOUBLE_EQ(r["lateral_max_m"].get<double>(), 0.1111);
  EXPECT_DOUBLE_EQ(r["heading_max_deg"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(r["localized_percent"].get<double>(), 88.89);
  EXPECT_DOUBLE_EQ(r["longest_dropout_m"].get<double>(), 3.333);
  EXPECT_DOUBLE_EQ(r["median_ms_per_frame"].get<double>(), 20.13);
  EXPECT_EQ(r["handoff_waits"], 1);
  const std::vector<std::string> fields = {"name",
                                           "completed",
                                           "outcome",
                                           "frames",
                                           "distance_m",
                                           "lateral_rms_m",
                                           "lateral_p95_m",
                                           "lateral_max_m",
                                           "heading_rms_deg",
                                           "heading_max_deg",
                                           "localized_percent",
                                           "longest_dropout_m",
                                           "median_ms_per_frame",
                                           "p95_ms_per_frame",
                                           "handoffs",
                                           "handoff_waits",
                                           "wall_s",
                                           "collisions",
                                           "obstacle_stops",
                                           "closest_approach_m",
                                           "detours",
                                           "rejoin_m",
                                           "vo_predicted_frames",
                                           "vo_lost_frames",
                                           "vo_tracked_heading_error_max_deg"};
  ASSERT_EQ(r.size(), fields.size());
  std::size_t i = 0;
  for (const auto& [key, value] : r.items()) EXPECT_EQ(key, fields[i++]) << "in the old order";
  EXPECT_TRUE(r["closest_approach_m"].is_null());  // no obstacle in the pass
  EXPECT_EQ(Json::parse(summaryJson({}, 0.0))["repeats"], Json::array());
}

TEST(Json, SummaryJsonOfTheLongRunAddsMemoryAndReconstructionAfterTheRepeats) {
  eval::PassProfile teach{"teach", {{0.0, 300.126, 12.5, 1, 0, 0}, {10.0, 301.5, 14.0, 51, 3, 0}}};
  eval::Reconstruction r;
  r.p_w_est.resize(4);
  r.length_m = 100.004;
  r.final_error_m = 1.23456;
  r.final_error_percent = 1.23456;
  r.final_height_error_m = -0.5;
  const Json back = Json::parse(summaryJson({stopped()}, 1.0, {teach}, r));
  std::vector<std::string> keys;
  for (const auto& [key, value] : back.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"wall_s", "repeats", "memory", "reconstruction"}));
  const Json& m = back["memory"].at(0);
  EXPECT_EQ(m["pass"], "teach");
  ASSERT_EQ(m["samples"].size(), 2u);
  EXPECT_DOUBLE_EQ(m["samples"][0]["rss_mb"].get<double>(), 300.13);
  EXPECT_DOUBLE_EQ(m["samples"][1]["distance_m"].get<double>(), 10.0);
  EXPECT_EQ(m["samples"][1]["submaps"], 3);
  EXPECT_DOUBLE_EQ(back["reconstruction"]["final_error_m"].get<double>(), 1.235);
  EXPECT_EQ(back["reconstruction"]["poses"], 4);
  EXPECT_FALSE(Json::parse(summaryJson({}, 0.0)).contains("memory"));
}

TEST(Json, RoundingDropsNoiseAndNonFiniteBecomesNull) {
  EXPECT_EQ(rounded(0.123456, 3).dump(), "0.123");
  EXPECT_EQ(rounded(-0.00004, 3).dump(), "0.0");
  EXPECT_TRUE(rounded(std::nan(""), 3).is_null());
  EXPECT_TRUE(rounded(INFINITY, 1).is_null());
}

TEST(Json, SnapshotHasTheStateTheConsoleShows) {
  runtime::Snapshot s;
  s.sequence = 42;
  s.mode = runtime::Mode::kRepeating;
  s.route = "paper-route";
  s.pass = runtime::PassId{3};
  s.command = {0.5, -0.02};
  auto r = std::make_shared<navigation::RepeatFrame>();
  r->route_distance = 12.5;
  r->route_to_go = 87.5;
  r->lateral_error = 0.0314159;
  r->heading_error = 0.1;
  r->localized = true;
  r->inliers = 120;
  r->route_index = 4;
  r->route_submaps = 40;
  s.repeat = r;
  runtime::PassOutcome o;
  o.pass = runtime::PassId{2};
  o.kind = runtime::PassKind::kTeach;
  o.outcome = runtime::OutcomeKind::kStopped;
  o.code = runtime::StopCode::kWatchdog;
  o.reason = "watchdog: no camera frame for 0.61 s";
  s.last_outcome = std::make_shared<const runtime::PassOutcome>(o);
  s.last_refusal = runtime::RefusalRecord{"start teach", runtime::Refusal::kBusy, "busy"};
  const Json j = toJson(s);
  EXPECT_EQ(j["mode"], "repeating");
  EXPECT_EQ(j["route"], "paper-route");
  EXPECT_EQ(j["pass_id"], 3);
  EXPECT_DOUBLE_EQ(j["command"]["v"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["command"]["omega"].get<double>(), -0.02);
  EXPECT_TRUE(j["teach"].is_null());
  const Json& rep = j["repeat"];
  EXPECT_DOUBLE_EQ(rep["route_distance_m"].get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(rep["route_to_go_m"].get<double>(), 87.5);
  EXPECT_DOUBLE_EQ(rep["lateral_error_m"].get<double>(), 0.0314);
  EXPECT_NEAR(rep["heading_error_deg"].get<double>(), 5.73, 1e-9);
  EXPECT_EQ(rep["localized"], true);
  EXPECT_EQ(rep["inliers"], 120);
  EXPECT_EQ(rep["submap"], 4);
  EXPECT_EQ(rep["submaps"], 40);
  EXPECT_EQ(j["last_outcome"]["pass_id"], 2);
  EXPECT_EQ(j["last_outcome"]["kind"], "stopped");
  EXPECT_EQ(j["last_outcome"]["code"], "watchdog");
  EXPECT_EQ(j["last_outcome"]["pass_kind"], "teach");
  EXPECT_EQ(j["last_refusal"]["code"], "busy");
  EXPECT_EQ(j["last_refusal"]["command"], "start teach");
  EXPECT_EQ(Json::parse(j.dump())["mode"], "repeating") << "what it writes parses back";
}

TEST(Json, TheRepeatCarriesTheObstacleCheckAndItsDetour) {
  navigation::RepeatFrame r;
  r.obstacle.state = navigation::ObstacleState::kDetouring;
  r.obstacle.distance_m = 3.14159;
  r.obstacle.points = 42;
  r.obstacle.speed_limit = 0.35;
  r.obstacle.stops = 1;
  r.obstacle.detour_offset = -0.81234;
  r.obstacle.detour_peak = -0.95;
  r.obstacle.detours = 2;
  r.obstacle.check_ms = 1.2345;
  r.obstacle.plan_ms = 0.9;
  const Json o = toJson(r)["obstacle"];
  EXPECT_EQ(o["state"], "detouring");
  EXPECT_DOUBLE_EQ(o["distance_m"].get<double>(), 3.142);
  EXPECT_EQ(o["points"], 42);
  EXPECT_DOUBLE_EQ(o["speed_limit_mps"].get<double>(), 0.35);
  EXPECT_EQ(o["stops"], 1);
  EXPECT_DOUBLE_EQ(o["detour_offset_m"].get<double>(), -0.812);  // + left: 0.81 m right
  EXPECT_DOUBLE_EQ(o["detour_peak_m"].get<double>(), -0.95);
  EXPECT_EQ(o["detours"], 2);
  EXPECT_EQ(o["no_room"], false);
  EXPECT_DOUBLE_EQ(o["check_ms"].get<double>(), 1.23);
  navigation::RepeatFrame blocked;
  blocked.obstacle.state = navigation::ObstacleState::kStopped;
  blocked.obstacle.no_room = true;
  const Json b = toJson(blocked)["obstacle"];
  EXPECT_EQ(b["no_room"], true);
  EXPECT_TRUE(b["distance_m"].is_null());
  EXPECT_TRUE(b["speed_limit_mps"].is_null()) << "unlimited";
  EXPECT_DOUBLE_EQ(b["detour_offset_m"].get<double>(), 0.0);
  EXPECT_EQ(b["detours"], 0);
}

TEST(Json, CommandResultsCarryTheirCode) {
  const Json refused =
      toJson(runtime::refusedResult(runtime::Refusal::kNoSuchRoute, "no route 'x'"));
  EXPECT_EQ(refused["accepted"], false);
  EXPECT_EQ(refused["code"], "no_such_route");
  const Json ok = toJson(runtime::acceptedResult("repeating route r", runtime::PassId{7}));
  EXPECT_EQ(ok["accepted"], true);
  EXPECT_EQ(ok["pass_id"], 7);
  EXPECT_EQ(ok["code"], "none");
}

TEST(Json, ARouteThatDoesNotOpenIsListedWithItsError) {
  map::RouteInfo bad;
  bad.name = "broken";
  bad.file = "/maps/broken.vtrmap";
  bad.error = "not a vtr map store";
  const Json j = toJson(bad);
  EXPECT_EQ(j["name"], "broken");
  EXPECT_EQ(j["error"], "not a vtr map store");
  EXPECT_FALSE(j.contains("passes"));
}

}  // namespace
}  // namespace vtr::serialize
