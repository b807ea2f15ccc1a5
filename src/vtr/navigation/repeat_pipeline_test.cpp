#include "vtr/navigation/repeat_pipeline.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "vtr/map/route_catalog.hpp"
#include "vtr/map/testing/route_graphs.hpp"
#include "vtr/map/testing/store_damage.hpp"
#include "vtr/map/testing/synthetic_route.hpp"
#include "vtr/navigation/teach_pipeline.hpp"

namespace vtr::navigation {
namespace {

namespace fs = std::filesystem;
const camera::StereoRig kRig{500, 500, 320, 240, 0.24, 640, 480};

class RepeatPipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vtr_repeat_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    config_.length_m = 30.0;
    config_.landmark_spacing_m = 0.05;
    route_ = std::make_unique<map::testing::SyntheticRoute>(config_);
    map::MapMetadata m;
    m.rig = kRig;
    m.T_v_c = config_.T_v_c;
    TeachPipeline teach(store(), m);
    for (std::size_t k = 0; k < route_->frameCount(); ++k) {
      const map::testing::SyntheticFrame f = route_->frame(k);
      teach.process(f.frame, f.estimate);
    }
    teach.finish();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path store() const { return dir_ / "route.vtrmap"; }

  fs::path dir_;
  map::testing::SyntheticRouteConfig config_;
  std::unique_ptr<map::testing::SyntheticRoute> route_;
};

TEST_F(RepeatPipelineTest, FollowsTheTaughtFramesOpenLoopWithHandoffs) {
  RepeatPipeline repeat(openRepeatStore(store()), kRig, control::Direction::kForward);
  ASSERT_GE(repeat.route().size(), 5u);
  geometry::Transform T_o_prev = geometry::Transform::Identity();
  std::size_t localized = 0, frames = 0, handoffs = 0;
  for (std::size_t k = 0; k < route_->frameCount() && !repeat.finished(); ++k) {
    map::testing::SyntheticFrame f = route_->observedFrame(k, kRig);
    f.estimate.T_prev_c = T_o_prev.inverse() * f.estimate.T_o_c;
    T_o_prev = f.estimate.T_o_c;
    const RepeatFrame r = repeat.process({f.frame, f.estimate}, 0.1);
    ++frames;
    localized += r.localized;
    handoffs += r.handoff;
    // A due handoff happens on the frame it falls due (no frame lost at a handoff).
    EXPECT_NE(r.state, RouteState::kHandoffDue) << "frame " << k;
    // Driving exactly the taught path: estimated 2D errors stay at zero across handoffs.
    EXPECT_LT(std::abs(r.lateral_error), 0.02) << "frame " << k << " submap " << r.submap.value;
    EXPECT_LT(std::abs(r.heading_error), 0.01) << "frame " << k;
  }
  EXPECT_EQ(localized, frames);
  EXPECT_EQ(handoffs, repeat.handoffs());
  EXPECT_GE(handoffs, repeat.route().size() - 2);
}

/// Open loop over frames `ks` of the route (exact odometry between them); returns the records.
std::vector<RepeatFrame> driveFrames(RepeatPipeline& repeat,
                                     const map::testing::SyntheticRoute& route,
                                     const std::vector<std::size_t>& ks) {
  std::vector<RepeatFrame> out;
  geometry::Transform T_o_prev = geometry::Transform::Identity();
  for (std::size_t k : ks) {
    if (repeat.finished()) break;
    map::testing::SyntheticFrame f = route.observedFrame(k, kRig);
    f.estimate.T_prev_c = T_o_prev.inverse() * f.estimate.T_o_c;
    T_o_prev = f.estimate.T_o_c;
    out.push_back(repeat.process({f.frame, f.estimate}, 0.1));
  }
  return out;
}

TEST_F(RepeatPipelineTest, HandsOverAsOftenAsALongStepNeeds) {
  // 3 m between frames, submaps every 2.5 m: some frames pass the middle of the submap they
  // were just handed to, and must be handed on again in the same frame.
  std::vector<std::size_t> ks;
  for (std::size_t k = 0; k < route_->frameCount(); k += 10) ks.push_back(k);
  ks.push_back(route_->frameCount() - 1);
  RepeatPipeline repeat(openRepeatStore(store()), kRig, control::Direction::kForward);
  const std::vector<RepeatFrame> records = driveFrames(repeat, *route_, ks);
  ASSERT_FALSE(records.empty());
  EXPECT_EQ(records.back().state, RouteState::kComplete) << records.back().message;
  EXPECT_EQ(records.back().submap, repeat.route().back());
  EXPECT_EQ(repeat.handoffs(), repeat.route().size() - 1);
  for (const RepeatFrame& r : records) EXPECT_TRUE(r.localized) << "frame " << r.index;
}

/// A localizer whose tracking fits land 0.5 m to the side of the prior, as after a start on
/// a false fit: refused by the tracking gate, accepted by the relocalizing one.
class WrongPriorLocalizer final : public MapLocalizer {
 public:
  void setSubmap(std::shared_ptr<const map::Submap>) override {}
  localization::LocalizationResult localize(
      const vision::StereoFrame&, const geometry::Transform& prior, bool relocalizing,
      const std::vector<localization::CarriedMatch>&) override {
    relocalizing_calls.push_back(relocalizing);
    localization::LocalizationResult r;
    geometry::Transform side = geometry::Transform::Identity();
    side.translation().x() = 0.5;
    r.fit = prior * side;
    r.inliers = r.matches = 300;
    r.correction_m = 0.5;
    r.localized = relocalizing;
    r.T_m_c = r.localized ? *r.fit : prior;
    if (!r.localized) r.reason = "correction 0.50 m exceeds gate 0.40 m";
    return r;
  }
  localization::LocalizationResult search(const vision::StereoFrame&,
                                          const geometry::Transform& prior) override {
    localization::LocalizationResult r;  // the start: found where it was put
    r.localized = true;
    r.fit = r.T_m_c = prior;
    r.inliers = r.matches = 300;
    return r;
  }
  std::vector<bool> relocalizing_calls;
};

TEST_F(RepeatPipelineTest, AWrongPriorRefusedFrameAfterFrameRelocalizesAtOnce) {
  auto owned = std::make_unique<WrongPriorLocalizer>();
  WrongPriorLocalizer* localizer = owned.get();
  RepeatConfig config;  // relocalize_after_refusals = 3
  RepeatPipeline repeat(openRepeatStore(store()), kRig, control::Direction::kForward, config, {},
                        std::move(owned));
  const std::vector<RepeatFrame> records = driveFrames(repeat, *route_, {0, 1, 2, 3, 4, 5});
  ASSERT_EQ(records.size(), 6u);
  ASSERT_EQ(localizer->relocalizing_calls.size(), 5u);  // frame 0 was the start
  EXPECT_EQ(localizer->relocalizing_calls, (std::vector<bool>{false, false, false, true, false}));
  EXPECT_FALSE(records[3].localized);
  EXPECT_TRUE(records[4].localized);   // moved 0.5 m in one step, after three refusals
  EXPECT_FALSE(records[5].localized);  // the fake keeps its 0.5 m offset: refused again

  config.relocalize_after_refusals = 0;  // off: the tracking gate holds until 5 m on VO
  auto never = std::make_unique<WrongPriorLocalizer>();
  WrongPriorLocalizer* second = never.get();
  RepeatPipeline held(openRepeatStore(store()), kRig, control::Direction::kForward, config, {},
                      std::move(never));
  driveFrames(held, *route_, {0, 1, 2, 3, 4, 5});
  for (bool r : second->relocalizing_calls) EXPECT_FALSE(r);
}

TEST_F(RepeatPipelineTest, StopsAtASubmapThatCannotBeLoadedAndNamesIt) {
  std::vector<map::SubmapId> chain;
  {
    const map::MapStore s = map::MapStore::open(store());
    chain = routeChain(s);
  }
  ASSERT_GE(chain.size(), 6u);
  const map::SubmapId bad = chain[4];
  map::testing::putNanInLandmarks(store(), bad);
  RepeatPipeline repeat(openRepeatStore(store()), kRig, control::Direction::kForward);
  std::vector<std::size_t> ks(route_->frameCount());
  for (std::size_t k = 0; k < ks.size(); ++k) ks[k] = k;
  const std::vector<RepeatFrame> records = driveFrames(repeat, *route_, ks);
  ASSERT_FALSE(records.empty());
  const RepeatFrame& last = records.back();
  EXPECT_EQ(last.state, RouteState::kStopped);
  EXPECT_EQ(last.stop_reason, StopReason::kMapUnusable);
  EXPECT_NE(last.message.find("cannot load submap " + std::to_string(bad.value)), std::string::npos)
      << last.message;
  EXPECT_NE(last.message.find("landmark_positions holds a non-finite number"), std::string::npos)
      << last.message;
  EXPECT_EQ(last.submap, chain[3]);  // stopped before it, never drove on without it
  EXPECT_EQ(last.command.v, 0.0);
  EXPECT_EQ(last.command.omega, 0.0);
  EXPECT_LT(records.size(), route_->frameCount() / 2);
}

TEST_F(RepeatPipelineTest, HandoffCarriesThePoseThroughTheEdge) {
  const map::MapStore s = map::MapStore::open(store());
  const std::vector<map::SubmapId> chain = routeChain(s);
  const map::Submap a = s.loadSubmap(chain[1]), b = s.loadSubmap(chain[2]);
  const std::optional<geometry::Transform> T_b_a = edgeTransform(a, b);
  const std::optional<geometry::Transform> T_a_b = edgeTransform(b, a);
  ASSERT_TRUE(T_b_a && T_a_b);
  EXPECT_LT(geometry::logSE3(*T_b_a * *T_a_b).norm(), 1e-9);
  // The same vehicle pose, expressed in a through the edge, matches b's own reference:
  // b's first reference pose lies at the middle of a's path (50% overlap).
  const geometry::Transform T_b_v0 = b.T_m_v(0);
  const geometry::Transform T_a_v0 = *T_a_b * T_b_v0;
  double best = 1e9;
  for (std::size_t k = 0; k < a.reference.size(); ++k)
    best = std::min(best, (a.T_m_v(k).translation() - T_a_v0.translation()).norm());
  EXPECT_LT(best, 1e-3);
  EXPECT_FALSE(edgeTransform(a, s.loadSubmap(chain[4])).has_value());
}

TEST_F(RepeatPipelineTest, RefusesAMissingMap) {
  EXPECT_THROW(
      RepeatPipeline(openRepeatStore(dir_ / "nope.vtrmap"), kRig, control::Direction::kForward),
      RepeatRefused);
}

TEST_F(RepeatPipelineTest, RefusesACorruptMap) {
  const fs::path bad = dir_ / "bad.vtrmap";
  std::ofstream(bad) << "this is not an sqlite file, just text pretending to be a map";
  try {
    RepeatPipeline repeat(openRepeatStore(bad), kRig, control::Direction::kForward);
    FAIL() << "a corrupt map was accepted";
  } catch (const RepeatRefused& e) {
    EXPECT_NE(std::string(e.what()).find("bad.vtrmap"), std::string::npos) << e.what();
  }
}

TEST_F(RepeatPipelineTest, RefusesARouteWhoseEdgesAreNotOneChainAsMapInfoSays) {
  const fs::path gap = dir_ / "gap.vtrmap";
  map::testing::writeRouteGraph(gap, map::testing::RouteGraph::kGap);
  try {
    RepeatPipeline repeat(openRepeatStore(gap), kRig, control::Direction::kForward);
    FAIL() << "a route with a gap was accepted";
  } catch (const RepeatRefused& e) {
    EXPECT_EQ(std::string(e.what()), map::describeRoute(gap).unusable);
    EXPECT_NE(std::string(e.what()).find("the route has a gap"), std::string::npos) << e.what();
  }
}

TEST_F(RepeatPipelineTest, RefusesAMetaFormatVersionThatDisagreesWithTheSchema) {
  map::testing::setMetaRow(store(), "format_version", "1");
  try {
    openRepeatStore(store());
    FAIL() << "a map whose meta and schema versions disagree was accepted";
  } catch (const RepeatRefused& e) {
    EXPECT_NE(std::string(e.what()).find("meta format_version is '1' but the schema is map "
                                         "format version 2"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(RepeatPipelineTest, RefusesAMapTaughtWithAnotherRig) {
  camera::StereoRig other = kRig;
  other.baseline = 0.12;
  try {
    RepeatPipeline repeat(openRepeatStore(store()), other, control::Direction::kForward);
    FAIL() << "another rig was accepted";
  } catch (const RepeatRefused& e) {
    EXPECT_NE(std::string(e.what()).find("another camera rig"), std::string::npos) << e.what();
  }
}

TEST_F(RepeatPipelineTest, RefusesAStartFarFromTheRoute) {
  RepeatPipeline repeat(openRepeatStore(store()), kRig, control::Direction::kForward);
  const std::size_t far = route_->frameCount() / 2;  // 15 m along the route
  map::testing::SyntheticFrame f = route_->observedFrame(far, kRig);
  // Refused within start.max_frames frames, and no motion commanded before.
  bool refused = false;
  int frames = 0;
  for (int attempt = 0; attempt < RepeatConfig{}.start.max_frames && !refused; ++attempt) {
    ++frames;
    try {
      const RepeatFrame r = repeat.process({f.frame, f.estimate}, 0.1);
      EXPECT_TRUE(r.starting);
      EXPECT_EQ(r.command.v, 0.0);
      EXPECT_EQ(r.command.omega, 0.0);
    } catch (const RepeatRefused& e) {
      refused = true;
      EXPECT_NE(std::string(e.what()).find("start hypotheses"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(refused);
  EXPECT_EQ(frames, RepeatConfig{}.start.max_frames);
}

TEST_F(RepeatPipelineTest, AcceptsAStartAtTheRoute) {
  RepeatPipeline repeat(openRepeatStore(store()), kRig, control::Direction::kForward);
  const map::testing::SyntheticFrame f = route_->observedFrame(0, kRig);
  const RepeatFrame r = repeat.process({f.frame, f.estimate}, 0.1);
  EXPECT_TRUE(r.localized);
  EXPECT_LT(std::abs(r.pose_p.x) + std::abs(r.pose_p.y), 0.01);
  EXPECT_GT(r.command.v, 0.0);
}

TEST_F(RepeatPipelineTest, FramesOfAnotherFeatureTypeAreRefusedNamingTheConfigKey) {
  RepeatPipeline repeat(openRepeatStore(store()), kRig, control::Direction::kForward);
  map::testing::SyntheticFrame f = route_->observedFrame(0, kRig);
  ASSERT_EQ(f.frame.feature_type, vision::FeatureType::kOrbUpright);  // as the map was taught
  f.frame.feature_type = vision::FeatureType::kOrb;
  try {
    repeat.process({f.frame, f.estimate}, 0.1);
    FAIL() << "a frame of another feature type was accepted";
  } catch (const RepeatRefused& e) {
    EXPECT_EQ(std::string(e.what()),
              "map " + store().string() +
                  " was taught with 'orb-upright' features, the front end makes 'orb' (set "
                  "extractor.feature_type in the config to repeat it)");
  }
}

TEST_F(RepeatPipelineTest, ReverseStartsAtTheEndAndDrivesBackwards) {
  RepeatPipeline repeat(openRepeatStore(store()), kRig, control::Direction::kReverse);
  const map::testing::SyntheticFrame f = route_->observedFrame(route_->frameCount() - 1, kRig);
  const RepeatFrame r = repeat.process({f.frame, f.estimate}, 0.1);
  EXPECT_TRUE(r.localized);
  EXPECT_EQ(r.submap, repeat.route().back());
  EXPECT_LT(r.command.v, 0.0);
}

TEST_F(RepeatPipelineTest, StartsPartWayAlongTheRoute) {
  // True arc length of the (curving, hilly) route up to each frame.
  std::vector<double> arc{0.0};
  for (std::size_t i = 1; i < route_->frameCount(); ++i)
    arc.push_back(
        arc.back() +
        (route_->frame(i).T_w_v.translation() - route_->frame(i - 1).T_w_v.translation()).norm());
  const std::size_t k = route_->frameCount() / 2;
  const map::testing::SyntheticFrame f = route_->observedFrame(k, kRig);
  RepeatStart start;
  start.distance_m = arc[k];
  RepeatPipeline repeat(openRepeatStore(store()), kRig, control::Direction::kForward, {}, start);
  EXPECT_NEAR(repeat.geometry().length(), arc.back(), 0.3);
  const RepeatFrame r = repeat.process({f.frame, f.estimate}, 0.1);
  ASSERT_TRUE(r.localized) << r.localization_reason;
  EXPECT_NEAR(r.route_distance, arc[k], 0.1);
  EXPECT_NEAR(r.route_distance + r.route_to_go, repeat.geometry().length(), 1e-9);
  EXPECT_GT(r.route_index, 3u);
  EXPECT_GT(r.command.v, 0.0);
  RepeatStart past;
  past.distance_m = 1000.0;
  EXPECT_THROW(
      RepeatPipeline(openRepeatStore(store()), kRig, control::Direction::kForward, {}, past),
      RepeatRefused);
  RepeatStart index;
  index.submap_index = 99;
  EXPECT_THROW(
      RepeatPipeline(openRepeatStore(store()), kRig, control::Direction::kForward, {}, index),
      RepeatRefused);
}

}  // namespace
}  // namespace vtr::navigation

namespace vtr::navigation {
namespace {

/// Drives the synthetic route through a pipeline; returns the records. changed: every
/// descriptor 24 bits away from the teach's (a new appearance, still matched by the teach).
std::vector<RepeatFrame> driveRoute(RepeatPipeline& repeat,
                                    const map::testing::SyntheticRoute& route,
                                    bool changed = false) {
  std::vector<RepeatFrame> out;
  geometry::Transform T_o_prev = geometry::Transform::Identity();
  for (std::size_t k = 0; k < route.frameCount() && !repeat.finished(); ++k) {
    map::testing::SyntheticFrame f = route.observedFrame(k, kRig);
    if (changed)
      for (int i = 0; i < f.frame.descriptors.rows; ++i)
        for (int b = 0; b < 3; ++b) f.frame.descriptors.at<std::uint8_t>(i, b) ^= 0xFF;
    f.estimate.T_prev_c = T_o_prev.inverse() * f.estimate.T_o_c;
    T_o_prev = f.estimate.T_o_c;
    out.push_back(repeat.process({f.frame, f.estimate}, 0.1));
  }
  return out;
}

TEST_F(RepeatPipelineTest, StoresItsExperiencesInTheSubmapFramesAndTheNextPassUsesThem) {
  {
    RepeatPipeline first(openRepeatStore(store(), true), kRig, control::Direction::kForward);
    first.describePass("first", "none");
    driveRoute(first, *route_, true);
    ASSERT_TRUE(first.finished());
    EXPECT_TRUE(first.experienceReport().errors.empty());
    EXPECT_GE(first.experienceReport().stored, first.route().size() - 1);
  }
  const map::MapStore s = map::MapStore::open(store());
  const std::vector<map::PassInfo> passes = s.listPasses();
  ASSERT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[1].state, map::PassState::kFinished);
  EXPECT_EQ(passes[1].label, "first");
  EXPECT_GT(passes[1].localized_fraction, 0.99);
  EXPECT_GT(passes[1].length_m, 25.0);
  // Every stored landmark lies on a taught one: the experience is in the submap's frame m.
  std::size_t checked = 0;
  for (const map::ExperienceInfo& info : s.listExperiences()) {
    const map::Submap teach = s.loadSubmap(info.submap);
    const map::SubmapExperience e = s.loadExperience(info.submap, info.pass);
    ASSERT_GE(e.landmarkCount(), 100u);
    for (std::size_t j = 0; j < e.landmarkCount(); j += 25, ++checked) {
      const Eigen::Vector3f p = e.landmarks_m.col(static_cast<Eigen::Index>(j));
      const float nearest = (teach.landmarks_m.colwise() - p).colwise().norm().minCoeff();
      EXPECT_LT(nearest, 0.01f) << "submap " << info.submap.value << " landmark " << j;
    }
  }
  EXPECT_GT(checked, 100u);
  RepeatPipeline second(openRepeatStore(store(), false), kRig, control::Direction::kForward);
  const std::vector<RepeatFrame> records = driveRoute(second, *route_, true);
  std::size_t with_experience = 0, driving = 0;
  for (const RepeatFrame& r : records) {
    if (r.starting) continue;
    ++driving;
    EXPECT_TRUE(r.localized);
    // Under the new appearance the experience's descriptors match better than the teach's.
    with_experience += r.experiences_selected == 1 && r.experience_inliers > r.inliers / 2;
  }
  EXPECT_GT(with_experience, driving * 9 / 10);
  EXPECT_FALSE(second.experienceReport().recording);  // opened read-only
}

}  // namespace
}  // namespace vtr::navigation
