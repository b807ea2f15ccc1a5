// The rules behind the localizer, one at a time, with a scripted localizer: the start search
// sets the estimate; a fit is the estimate, an unlocalized frame is dead-reckoned on VO; the
// localizer is told to relocalize after too far unlocalized and not while it localizes; a
// close-tier fit far from VO is refused; a handoff carries the estimate over the edge; VO's
// prior is the command once started, and a refused VO frame counts as predicted.
#include "vtr/navigation/localization_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "vtr/navigation/testing/planar_poses.hpp"

namespace vtr::navigation {
namespace {

const camera::StereoRig kRig{500, 500, 320, 240, 0.24, 640, 480};

using testing::distanceBetween;
using testing::planarPose;

/// Answers each localize() with the next scripted result (T_m_c; localized with `inliers`,
/// or not), noting the prior and the relocalizing flag it was given; search() always fits
/// `found` with 200 inliers.
class ScriptedLocalizer final : public MapLocalizer {
 public:
  struct Answer {
    bool localized = true;
    geometry::Transform T_m_c = geometry::Transform::Identity();
    int inliers = 200;
  };
  std::deque<Answer> answers;
  geometry::Transform found = geometry::Transform::Identity();
  std::vector<bool> relocalizing;
  std::vector<geometry::Transform> priors;

  void setSubmap(std::shared_ptr<const map::Submap>) override {}
  localization::LocalizationResult localize(
      const vision::StereoFrame&, const geometry::Transform& prior, bool reloc,
      const std::vector<localization::CarriedMatch>&) override {
    relocalizing.push_back(reloc);
    priors.push_back(prior);
    const Answer a = answers.empty() ? Answer{false} : answers.front();
    if (!answers.empty()) answers.pop_front();
    localization::LocalizationResult r;
    r.T_m_c = prior;
    r.matches = 250;
    if (!a.localized) {
      r.reason = "scripted: not localized";
      return r;
    }
    r.localized = true;
    r.inliers = a.inliers;
    r.fit = a.T_m_c;
    r.T_m_c = a.T_m_c;
    return r;
  }
  localization::LocalizationResult search(const vision::StereoFrame&,
                                          const geometry::Transform&) override {
    localization::LocalizationResult r;
    r.localized = true;
    r.inliers = r.matches = 200;
    r.fit = found;
    r.T_m_c = found;
    return r;
  }
};

/// A frame that moved `T_prev_c` (the camera) since the last one.
TrackedFrame frameMoving(const geometry::Transform& T_prev_c,
                         odometry::TrackingStatus status = odometry::TrackingStatus::kTracked) {
  TrackedFrame f;
  f.estimate.T_prev_c = T_prev_c;
  f.estimate.status = status;
  return f;
}

class LocalizationPolicyTest : public ::testing::Test {
 protected:
  LocalizationPolicyTest() {
    auto scripted = std::make_unique<ScriptedLocalizer>();
    localizer_ = scripted.get();
    localizer_->found = planarPose(0.2, -0.1, 4.0);
    policy_ = std::make_unique<LocalizationPolicy>(config_, kRig, geometry::Transform::Identity(),
                                                   std::move(scripted));
  }
  /// Starts at localizer_->found on an empty submap 0.
  void start() {
    auto submap = std::make_shared<map::Submap>();
    policy_->beginStart({{submap, geometry::Transform::Identity()}},
                        geometry::Transform::Identity());
    ASSERT_TRUE(policy_->searching());
    StartOutcome o;
    for (int k = 0; k < 5 && o.state == StartOutcome::State::kSearching; ++k)
      o = policy_->startStep(frameMoving(geometry::Transform::Identity()));
    ASSERT_EQ(o.state, StartOutcome::State::kFound) << o.reason;
    policy_->enterSubmap(submap, {});
  }

  RepeatConfig config_;
  ScriptedLocalizer* localizer_ = nullptr;
  std::unique_ptr<LocalizationPolicy> policy_;
};

TEST_F(LocalizationPolicyTest, TheStartSearchSetsTheEstimateAndStartsThePass) {
  EXPECT_FALSE(policy_->started());
  EXPECT_FALSE(policy_->motionPrior(0.1).has_value());  // not before the start
  start();
  EXPECT_TRUE(policy_->started());
  EXPECT_FALSE(policy_->searching());
  EXPECT_LT(distanceBetween(policy_->T_m_c(), localizer_->found), 1e-9);
  EXPECT_TRUE(policy_->motionPrior(0.1).has_value());
}

TEST_F(LocalizationPolicyTest, AFitIsTheEstimateAndAnUnlocalizedFrameIsDeadReckonedOnVo) {
  start();
  const geometry::Transform step = planarPose(0.05, 0.0, 0.0);  // camera frame: 5 cm ahead
  const geometry::Transform fit = localizer_->found * step * planarPose(0.01, 0.0, 0.0);
  localizer_->answers = {{true, fit}, {false}};
  PolicyFrame f = policy_->localize(frameMoving(step), 0.0, 0.1);
  EXPECT_TRUE(f.result.localized);
  EXPECT_LT(distanceBetween(f.T_m_c, fit), 1e-9);
  EXPECT_LT(distanceBetween(localizer_->priors[0], localizer_->found * step), 1e-9);  // VO's prior
  EXPECT_NEAR(f.distance_step, 0.05, 1e-9);
  f = policy_->localize(frameMoving(step), 0.0, 0.1);
  EXPECT_FALSE(f.result.localized);
  EXPECT_LT(distanceBetween(f.T_m_c, fit * step), 1e-9);  // VO alone
  EXPECT_EQ(f.vo_state, VoState::kTracked);
}

TEST_F(LocalizationPolicyTest, RelocalizesOnlyAfterTooFarUnlocalized) {
  start();
  const geometry::Transform step = planarPose(0.05, 0.0, 0.0);
  localizer_->answers = {{false}, {false}, {false}};
  const double far = config_.relocalize_after_m + 0.1;
  policy_->localize(frameMoving(step), far, 0.1);  // the start localized: not yet
  policy_->localize(frameMoving(step), 0.5, 0.1);  // unlocalized, but not far
  policy_->localize(frameMoving(step), far, 0.1);  // unlocalized and far: relocalize
  ASSERT_EQ(localizer_->relocalizing.size(), 3u);
  EXPECT_FALSE(localizer_->relocalizing[0]);
  EXPECT_FALSE(localizer_->relocalizing[1]);
  EXPECT_TRUE(localizer_->relocalizing[2]);
}

TEST_F(LocalizationPolicyTest, ACloseTierFitFarFromVoIsRefused) {
  start();
  const geometry::Transform step = planarPose(0.05, 0.0, 0.0);
  const int few = config_.localization.min_inliers - 1;  // a close-tier fit
  const geometry::Transform off =
      localizer_->found * step * planarPose(0.0, 0.5, 0.0);  // 0.5 m off
  localizer_->answers = {{true, off, few}};
  const PolicyFrame f = policy_->localize(frameMoving(step), 0.0, 0.1);
  EXPECT_FALSE(f.result.localized);
  EXPECT_NE(f.result.reason.find("from VO since the last fit"), std::string::npos)
      << f.result.reason;
  EXPECT_LT(distanceBetween(f.T_m_c, localizer_->found * step), 1e-9);  // VO's estimate kept
}

TEST_F(LocalizationPolicyTest, AHandoffCarriesTheEstimateOverTheEdge) {
  start();
  const geometry::Transform T_mnew_mold = planarPose(-2.5, 0.3, -10.0);
  policy_->moveTo(T_mnew_mold);
  EXPECT_LT(distanceBetween(policy_->T_m_c(), T_mnew_mold * localizer_->found), 1e-9);
  localizer_->answers = {{false}};
  const geometry::Transform step = planarPose(0.05, 0.0, 0.0);
  policy_->localize(frameMoving(step), 0.0, 0.1);
  EXPECT_LT(distanceBetween(localizer_->priors.back(), T_mnew_mold * localizer_->found * step),
            1e-9);
}

TEST_F(LocalizationPolicyTest, ARefusedVoFrameCountsAsPredictedAndThePriorIsTheCommand) {
  start();
  control::VelocityCommand command;
  command.v = 0.5;
  command.omega = 0.0;
  policy_->commanded(command);
  const std::optional<odometry::MotionPrior> prior = policy_->motionPrior(0.1);
  ASSERT_TRUE(prior.has_value());
  EXPECT_NEAR(prior->along_m, 0.05, 1e-9);  // v dt
  localizer_->answers = {{false}};
  const PolicyFrame f = policy_->localize(
      frameMoving(planarPose(0.05, 0.0, 0.0), odometry::TrackingStatus::kPredicted), 0.0, 0.1);
  EXPECT_EQ(f.vo_state, VoState::kPredicted);
  EXPECT_NEAR(f.predicted_distance, 0.05, 1e-6);
}

TEST_F(LocalizationPolicyTest, NoCommandPriorWhenTheSourceDoesNotExecuteCommands) {
  config_.odometry.use_command = false;
  policy_ = std::make_unique<LocalizationPolicy>(config_, kRig, geometry::Transform::Identity(),
                                                 std::make_unique<ScriptedLocalizer>());
  EXPECT_FALSE(policy_->motionPrior(0.1).has_value());
}

}  // namespace
}  // namespace vtr::navigation
