#include "vtr/navigation/start_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "vtr/navigation/testing/planar_poses.hpp"

namespace vtr::navigation {
namespace {

constexpr double kDeg = M_PI / 180.0;

using testing::distanceBetween;
using testing::planarPose;

/// A localizer whose estimate converges only from a prior inside a small basin around the
/// truth, and only on the submaps it "sees"; weak: inliers below the accept threshold,
/// with a fit (the truth plus a small error per call).
class BasinLocalizer final : public MapLocalizer {
 public:
  std::map<std::int64_t, geometry::Transform> T_w_m;  ///< submap frames in the world
  std::set<std::int64_t> visible;
  geometry::Transform T_w_c = geometry::Transform::Identity();  ///< the truth
  double basin_m = 0.15, basin_deg = 3.0;
  bool weak = false;
  double weak_error_m = 0.005;  ///< alternating sign per call
  double weak_drift_m = 0.0;    ///< times the call count
  int calls = 0;

  void setSubmap(std::shared_ptr<const map::Submap> submap) override { id_ = submap->id.value; }
  localization::LocalizationResult localize(
      const vision::StereoFrame&, const geometry::Transform& prior, bool,
      const std::vector<localization::CarriedMatch>&) override {
    ++calls;
    localization::LocalizationResult r;
    r.T_m_c = prior;
    const geometry::Transform truth = T_w_m.at(id_).inverse() * T_w_c;
    const geometry::Transform d = prior.inverse() * truth;
    if (!visible.count(id_) || d.translation().norm() > basin_m ||
        geometry::rotationAngle(d) > basin_deg * kDeg) {
      r.reason = "3 matches of 500 (need 40) candidate landmarks";
      r.matches = 3;
      return r;
    }
    geometry::Transform fit = truth;
    fit.translation().x() += (calls % 2 ? 1.0 : -1.0) * weak_error_m + weak_drift_m * calls;
    r.fit = fit;
    r.inliers = weak ? 30 : 80;
    r.matches = 100;
    if (weak) {
      r.reason = "30 inliers of 100 (need 40) matches";
      return r;
    }
    r.localized = true;
    r.T_m_c = fit;
    return r;
  }

 private:
  std::int64_t id_ = -1;
};

std::shared_ptr<const map::Submap> submap(std::int64_t id) {
  auto s = std::make_shared<map::Submap>();
  s->id = map::SubmapId{id};
  return s;
}

class StartSearchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fake_.T_w_m = {
        {0, planarPose(0, 0, 0)}, {1, planarPose(2.5, 0.2, 3)}, {2, planarPose(-2.5, -0.1, -2)}};
    fake_.visible = {0, 1, 2};
  }
  /// Start submap 0, neighbours 1 and 2, carried by the world poses (as edges would).
  std::vector<StartCandidate> candidates() const {
    std::vector<StartCandidate> out;
    for (std::int64_t id : {0, 1, 2})
      out.push_back({submap(id), fake_.T_w_m.at(0).inverse() * fake_.T_w_m.at(id)});
    return out;
  }
  StartOutcome run(StartSearch& search, const TrackedFrame& frame = {}) {
    StartOutcome out;
    while (out.state == StartOutcome::State::kSearching) out = search.step(frame, fake_);
    return out;
  }

  BasinLocalizer fake_;
  const geometry::Transform taught_ = planarPose(0.5, 0, 0);  // taught start camera in submap 0
  const geometry::Transform T_v_c_ = geometry::Transform::Identity();
};

TEST_F(StartSearchTest, FindsAnOffsetStartThroughItsHypotheses) {
  fake_.T_w_c = taught_ * planarPose(0, 0.35, 7);  // 0.35 m left, 7 deg: outside the basin
  // of the unmoved prior, inside that of the grid's (0.25 m, 5 deg)
  StartSearch search(candidates(), taught_, T_v_c_, StartSearchConfig{});
  EXPECT_EQ(search.hypothesisCount(), 189u);  // 3 submaps x 9 across x 7 turns
  const StartOutcome out = run(search);
  ASSERT_EQ(out.state, StartOutcome::State::kFound) << out.reason;
  EXPECT_LT(distanceBetween(out.T_ms_c, fake_.T_w_c), 0.006);
  EXPECT_LE(search.frames(), 2);  // the start submap's hypotheses come first
}

TEST_F(StartSearchTest, FindsAStartOneMetreAnd15DegreesOffEitherWay) {
  for (const auto& [left, turn] :
       {std::pair{1.0, 15.0}, {-1.0, -15.0}, {1.0, -15.0}, {-0.9, 14.0}}) {
    fake_.calls = 0;
    fake_.T_w_c = taught_ * planarPose(0, left, turn);
    StartSearch search(candidates(), taught_, T_v_c_, StartSearchConfig{});
    const StartOutcome out = run(search);
    ASSERT_EQ(out.state, StartOutcome::State::kFound)
        << left << " m, " << turn << " deg: " << out.reason;
    EXPECT_LT(distanceBetween(out.T_ms_c, fake_.T_w_c), 0.006);
    EXPECT_LE(search.frames(), 8) << "the start submap's 63 hypotheses, 9 a frame";
  }
}

TEST_F(StartSearchTest, RefusesAfterMaxFramesWithTheBestTry) {
  fake_.T_w_c = taught_ * planarPose(0, 1.5, 30);  // no hypothesis reaches it
  StartSearchConfig config;
  config.max_frames = 12;
  StartSearch search(candidates(), taught_, T_v_c_, config);
  const StartOutcome out = run(search);
  ASSERT_EQ(out.state, StartOutcome::State::kRefused);
  EXPECT_EQ(search.frames(), 12);
  EXPECT_EQ(fake_.calls, 12 * config.hypotheses_per_frame);
  EXPECT_NE(out.reason.find("189 start hypotheses on 3 submaps"), std::string::npos) << out.reason;
  EXPECT_NE(out.reason.find("need 40"), std::string::npos) << out.reason;
}

TEST_F(StartSearchTest, ANeighbourSubmapIsCarriedIntoTheStartSubmap) {
  fake_.visible = {1};  // only the submap ahead sees the start
  fake_.T_w_c = taught_ * planarPose(0.1, 0.05, 1);
  StartSearch search(candidates(), taught_, T_v_c_, StartSearchConfig{});
  const StartOutcome out = run(search);
  ASSERT_EQ(out.state, StartOutcome::State::kFound) << out.reason;
  EXPECT_LT(distanceBetween(out.T_ms_c, fake_.T_w_c), 0.006);  // submap 0's frame is the world's
  EXPECT_GT(distanceBetween(out.result.T_m_c, fake_.T_w_c), 1.0);  // the result is in submap 1's
}

TEST_F(StartSearchTest, TwoFramesWhoseWeakFitsAgreeStart) {
  fake_.weak = true;
  fake_.visible = {0};
  fake_.T_w_c = taught_;
  StartSearchConfig config;
  config.neighbours = 0;
  StartSearch search({{submap(0), geometry::Transform::Identity()}}, taught_, T_v_c_, config);
  EXPECT_EQ(search.step({}, fake_).state, StartOutcome::State::kSearching);  // one frame: not yet
  const StartOutcome out = run(search);
  ASSERT_EQ(out.state, StartOutcome::State::kFound) << out.reason;
  EXPECT_EQ(search.frames(), 2);
  EXPECT_TRUE(out.result.localized);
  EXPECT_LT(distanceBetween(out.T_ms_c, fake_.T_w_c), 0.006);
}

TEST_F(StartSearchTest, WeakFitsThatDisagreeAreRefused) {
  fake_.weak = true;
  fake_.weak_error_m = 0.0;
  fake_.weak_drift_m = 0.2;  // successive fits 0.2 m apart
  fake_.basin_m = 1.0;       // each found again from the lead
  fake_.visible = {0};
  fake_.T_w_c = taught_;
  StartSearchConfig config;
  config.max_frames = 10;
  config.hypotheses_per_frame = 1;
  config.lateral_m = 0.0;
  config.heading_deg = 0.0;
  StartSearch search({{submap(0), geometry::Transform::Identity()}}, taught_, T_v_c_, config);
  const StartOutcome out = run(search);
  ASSERT_EQ(out.state, StartOutcome::State::kRefused);
  EXPECT_NE(out.reason.find("10 weak fits, no two frames agreeing"), std::string::npos)
      << out.reason;
}

TEST_F(StartSearchTest, VisualOdometryChainsFramesOfAVehicleThatCreeps) {
  fake_.weak = true;
  fake_.visible = {0};
  StartSearchConfig config;
  config.hypotheses_per_frame = 1;
  config.lateral_m = 0.0;
  config.heading_deg = 0.0;
  StartSearch search({{submap(0), geometry::Transform::Identity()}}, taught_, T_v_c_, config);
  TrackedFrame frame;
  frame.estimate.T_prev_c = planarPose(0.04, 0, 0);  // 4 cm per frame: more than agree_m
  fake_.T_w_c = taught_;
  EXPECT_EQ(search.step(frame, fake_).state, StartOutcome::State::kSearching);
  fake_.T_w_c = taught_ * frame.estimate.T_prev_c;
  const StartOutcome out = search.step(frame, fake_);
  ASSERT_EQ(out.state, StartOutcome::State::kFound) << out.reason;
  EXPECT_LT(distanceBetween(out.T_ms_c, fake_.T_w_c), 0.006);  // the pose of this frame
}

TEST(StartSearchConfigTest, NamesTheBadValue) {
  StartSearchConfig c;
  c.hypotheses_per_frame = 0;
  EXPECT_EQ(validationError(c).value_or(""), "hypotheses_per_frame must be >= 1, got 0");
  EXPECT_FALSE(validationError(StartSearchConfig{}).has_value());
}

}  // namespace
}  // namespace vtr::navigation
