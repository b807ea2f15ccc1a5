#include "vtr/localization/submap_localizer.hpp"

#include <gtest/gtest.h>

#include "vtr/localization/testing/synthetic_map.hpp"

namespace vtr::localization {
namespace {

using namespace testing;

constexpr double kDeg = 180.0 / M_PI;

double positionError(const geometry::Transform& a, const geometry::Transform& b) {
  return (a.translation() - b.translation()).norm();
}
double rotationErrorDeg(const geometry::Transform& a, const geometry::Transform& b) {
  return geometry::rotationAngle(a.inverse() * b) * kDeg;
}

class SubmapLocalizerTest : public ::testing::Test {
 protected:
  SubmapLocalizerTest() : scene_(makeScene(3000, 11)), localizer_(testRig()) {
    localizer_.setSubmap(submapFromScene(scene_));
  }
  vision::StereoFrame frame(double sigma_px = 0.2) const {
    vision::StereoFrame f = observe(scene_, truePose(), sigma_px, 5);
    flipDescriptorBits(f, 8, 6);
    return f;
  }
  Scene scene_;
  SubmapLocalizer localizer_;
};

TEST_F(SubmapLocalizerTest, LocalizesFromAPriorOffBy20cmAnd2Degrees) {
  const geometry::Transform prior = offsetPose(truePose(), 0.2, 2.0);
  const LocalizationResult r = localizer_.localize(frame(), prior);
  ASSERT_TRUE(r.localized) << r.reason;
  EXPECT_TRUE(r.reason.empty());
  EXPECT_LT(positionError(r.T_m_c, truePose()), 0.01);
  EXPECT_LT(rotationErrorDeg(r.T_m_c, truePose()), 0.1);
  EXPECT_GT(r.inliers, 300);
  EXPECT_GE(r.matches, r.inliers);
  EXPECT_GE(r.candidates, r.matches);
  EXPECT_GT(r.quality, 0.9);
  EXPECT_LE(r.quality, 1.0);
  EXPECT_LT(r.rms_px, 0.6);
  EXPECT_NEAR(r.correction_m, 0.2, 0.01);
  EXPECT_NEAR(r.correction_deg, 2.0, 0.1);
  EXPECT_GT(r.time_ms, 0.0);
}

TEST_F(SubmapLocalizerTest, StillLocalizesWith40PercentOfDescriptorsChanged) {
  vision::StereoFrame f = frame();
  changeDescriptors(f, 0.4, 9);
  const LocalizationResult r = localizer_.localize(f, offsetPose(truePose(), 0.2, 2.0));
  ASSERT_TRUE(r.localized) << r.reason;
  EXPECT_LT(positionError(r.T_m_c, truePose()), 0.01);
  EXPECT_LT(rotationErrorDeg(r.T_m_c, truePose()), 0.1);
  const LocalizationResult full = localizer_.localize(frame(), offsetPose(truePose(), 0.2, 2.0));
  EXPECT_LT(r.inliers, 0.75 * full.inliers);
  EXPECT_GT(r.inliers, 0.45 * full.inliers);
}

TEST_F(SubmapLocalizerTest, AllDescriptorsChangedIsNotLocalized) {
  vision::StereoFrame f = frame();
  changeDescriptors(f, 1.0, 9);
  const geometry::Transform prior = offsetPose(truePose(), 0.2, 2.0);
  const LocalizationResult r = localizer_.localize(f, prior);
  EXPECT_FALSE(r.localized);
  EXPECT_NE(r.reason.find("matches"), std::string::npos) << r.reason;
  EXPECT_LT(r.matches, 20);
  EXPECT_GT(r.candidates, 1000);
  EXPECT_TRUE(r.T_m_c.isApprox(prior));
}

TEST_F(SubmapLocalizerTest, GateRejectsACorrectionOf1Metre) {
  // The matches agree on the true pose, 1 m from the (wrong) prior.
  const geometry::Transform prior = offsetPose(truePose(), 1.0, 0.0);
  const LocalizationResult r = localizer_.localize(frame(), prior);
  EXPECT_FALSE(r.localized);
  EXPECT_NE(r.reason.find("exceeds gate 0.40 m"), std::string::npos) << r.reason;
  EXPECT_NEAR(r.correction_m, 1.0, 0.02);
  EXPECT_GE(r.inliers, 20);
  EXPECT_TRUE(r.T_m_c.isApprox(prior));
}

// Matches every landmark in its first search (no candidate cap), so that the few
// features below all find theirs.
SubmapLocalizer allCandidates(const Scene& scene) {
  LocalizationConfig config;
  config.search_max_candidates = 0;
  SubmapLocalizer localizer(testRig(), config);
  localizer.setSubmap(submapFromScene(scene));
  return localizer;
}

// n features of a frame that the localizer matches as inliers from the true pose: as few
// landmarks in view as on re-laid gravel.
vision::StereoFrame fewInlierFeatures(const SubmapLocalizer& localizer,
                                      const vision::StereoFrame& f, int n) {
  const LocalizationResult all = localizer.localize(f, truePose());
  vision::StereoFrame out = f;
  out.features.clear();
  std::vector<int> rows;
  for (std::size_t i = 0; i < f.size() && static_cast<int>(rows.size()) < n; ++i)
    for (const MatchedFeature& m : all.features)
      if (m.inlier && m.u == static_cast<float>(f.features[i].obs.u) &&
          m.v == static_cast<float>(f.features[i].obs.v)) {
        rows.push_back(static_cast<int>(i));
        out.features.push_back(f.features[i]);
        break;
      }
  out.descriptors = cv::Mat(static_cast<int>(rows.size()), f.descriptors.cols, CV_8UC1);
  for (std::size_t j = 0; j < rows.size(); ++j)
    f.descriptors.row(rows[j]).copyTo(out.descriptors.row(static_cast<int>(j)));
  return out;
}

TEST_F(SubmapLocalizerTest, FewInliersAreAcceptedWhenTheyAgreeWithTheVoPrior) {
  // 15 features: under min_inliers (20), over close_min_inliers (12). A prior 5 cm and
  // 0.5 deg off, as VO is after a few metres, is within the close gates (0.10 m, 1.5 deg).
  const SubmapLocalizer localizer = allCandidates(scene_);
  const vision::StereoFrame f = fewInlierFeatures(localizer, frame(), 15);
  const LocalizationResult r = localizer.localize(f, offsetPose(truePose(), 0.05, 0.5));
  ASSERT_TRUE(r.localized) << r.reason;
  EXPECT_GE(r.inliers, 12);
  EXPECT_LT(r.inliers, 20);
  EXPECT_LT(positionError(r.T_m_c, truePose()), 0.02);
}

TEST_F(SubmapLocalizerTest, FewInliersFarFromTheVoPriorAreRefused) {
  // The same 15 features from a prior 0.3 m off: within the normal gate (0.4 m), outside
  // the close one, so the few inliers are not trusted.
  const SubmapLocalizer localizer = allCandidates(scene_);
  const vision::StereoFrame f = fewInlierFeatures(localizer, frame(), 15);
  const geometry::Transform prior = offsetPose(truePose(), 0.3, 0.0);
  const LocalizationResult r = localizer.localize(f, prior);
  EXPECT_FALSE(r.localized);
  EXPECT_NE(r.reason.find("or 12 with a correction within 0.10 m and 1.5 deg; it is 0.3"),
            std::string::npos)
      << r.reason;
  EXPECT_TRUE(r.T_m_c.isApprox(prior));
  // Off (close_min_inliers = min_inliers): refused for too few inliers, as before.
  LocalizationConfig config;
  config.search_max_candidates = 0;
  config.close_min_inliers = config.min_inliers;
  SubmapLocalizer strict(testRig(), config);
  strict.setSubmap(submapFromScene(scene_));
  const LocalizationResult s = strict.localize(f, offsetPose(truePose(), 0.05, 0.5));
  EXPECT_FALSE(s.localized);
  EXPECT_NE(s.reason.find("(need 20)"), std::string::npos) << s.reason;
}

TEST_F(SubmapLocalizerTest, FewMatchesAreSearchedAgainAmongAllCandidates) {
  // The first search matches 100 evenly spread candidates of ~2300 in view: of the 15
  // features left, it finds one or two. The retry with every candidate finds them all.
  LocalizationConfig config;
  config.search_max_candidates = 100;
  SubmapLocalizer capped(testRig(), config);
  capped.setSubmap(submapFromScene(scene_));
  const vision::StereoFrame f = fewInlierFeatures(allCandidates(scene_), frame(), 15);
  const LocalizationResult r = capped.localize(f, offsetPose(truePose(), 0.05, 0.5));
  ASSERT_TRUE(r.localized) << r.reason;
  EXPECT_GE(r.inliers, 12);
  EXPECT_GT(r.candidates, 1000);
  EXPECT_LT(positionError(r.T_m_c, truePose()), 0.02);
}

TEST_F(SubmapLocalizerTest, GateRejectsARotationCorrectionOf8Degrees) {
  // 8 degrees move the image by ~70 px: search wide enough to find the matches.
  LocalizationConfig config;
  config.match.search_radius_px = 100.0;
  SubmapLocalizer wide(testRig(), config);
  wide.setSubmap(submapFromScene(scene_));
  const geometry::Transform prior = offsetPose(truePose(), 0.0, 8.0);
  const LocalizationResult r = wide.localize(frame(), prior);
  EXPECT_FALSE(r.localized);
  EXPECT_NE(r.reason.find("deg exceeds gate 5.00 deg"), std::string::npos) << r.reason;
  EXPECT_NEAR(r.correction_deg, 8.0, 0.2);
}

TEST_F(SubmapLocalizerTest, RelocalizingAcceptsTheLargerCorrection) {
  const geometry::Transform prior = offsetPose(truePose(), 1.0, 8.0);
  const LocalizationResult r = localizer_.localize(frame(), prior, true);
  ASSERT_TRUE(r.localized) << r.reason;
  EXPECT_LT(positionError(r.T_m_c, truePose()), 0.01);
  EXPECT_LT(rotationErrorDeg(r.T_m_c, truePose()), 0.1);
  EXPECT_NEAR(r.correction_m, 1.0, 0.02);
  // Beyond even the relocalization gate (2 m): rejected.
  const LocalizationResult far =
      localizer_.localize(frame(), offsetPose(truePose(), 3.0, 0.0), true);
  EXPECT_FALSE(far.localized);
}

TEST_F(SubmapLocalizerTest, RelocalizingTriesTheTrackingRuleFirst) {
  // 25 features: too few for the relocalize rule (40), enough for the normal one (20) when
  // the dead-reckoned prior is still close, as VO is after a few metres.
  const SubmapLocalizer localizer = allCandidates(scene_);
  const vision::StereoFrame f = fewInlierFeatures(localizer, frame(), 25);
  const LocalizationResult r = localizer.localize(f, offsetPose(truePose(), 0.05, 0.5), true);
  ASSERT_TRUE(r.localized) << r.reason;
  EXPECT_GE(r.inliers, 20);
  EXPECT_LT(r.inliers, 40);
  EXPECT_LT(positionError(r.T_m_c, truePose()), 0.02);
  // 15 features: the close tier does not apply after a dropout.
  const vision::StereoFrame few = fewInlierFeatures(localizer, frame(), 15);
  EXPECT_FALSE(localizer.localize(few, offsetPose(truePose(), 0.05, 0.5), true).localized);
  EXPECT_TRUE(localizer.localize(few, offsetPose(truePose(), 0.05, 0.5)).localized);
}

TEST_F(SubmapLocalizerTest, RmsGateRejectsNoisyFit) {
  LocalizationConfig config;
  config.max_rms_px = 0.3;
  SubmapLocalizer strict(testRig(), config);
  strict.setSubmap(submapFromScene(scene_));
  const LocalizationResult r = strict.localize(frame(0.5), offsetPose(truePose(), 0.05, 0.5));
  EXPECT_FALSE(r.localized);
  EXPECT_NE(r.reason.find("rms"), std::string::npos) << r.reason;
  EXPECT_GT(r.rms_px, 0.3);
  const LocalizationResult normal =
      localizer_.localize(frame(0.5), offsetPose(truePose(), 0.05, 0.5));
  EXPECT_TRUE(normal.localized) << normal.reason;
}

TEST_F(SubmapLocalizerTest, EmptyFrameIsNotLocalized) {
  const LocalizationResult r = localizer_.localize(vision::StereoFrame{}, truePose());
  EXPECT_FALSE(r.localized);
  EXPECT_EQ(r.reason, "empty frame (no features)");
  EXPECT_TRUE(r.T_m_c.isApprox(truePose()));
}

TEST(SubmapLocalizer, NoSubmapIsNotLocalized) {
  const SubmapLocalizer localizer(testRig());
  const Scene scene = makeScene(200, 3);
  const LocalizationResult r = localizer.localize(observe(scene, truePose(), 0.2, 1), truePose());
  EXPECT_FALSE(r.localized);
  EXPECT_EQ(r.reason, "no submap loaded");
}

TEST(SubmapLocalizer, SwappingTheSubmapChangesTheLandmarks) {
  SubmapLocalizer localizer(testRig());
  const Scene a = makeScene(2000, 3), b = makeScene(2000, 4);
  localizer.setSubmap(submapFromScene(a, {1}));
  const vision::StereoFrame seen_in_b = observe(b, truePose(), 0.2, 1);
  EXPECT_FALSE(localizer.localize(seen_in_b, truePose()).localized);
  localizer.setSubmap(submapFromScene(b, {2}));
  EXPECT_EQ(localizer.submap()->id.value, 2);
  EXPECT_TRUE(localizer.localize(seen_in_b, truePose()).localized);
}

TEST(SubmapLocalizer, BadInputThrowsWithAMessage) {
  SubmapLocalizer localizer(testRig());
  const Scene scene = makeScene(500, 3);
  auto broken = submapFromScene(scene, {7});
  broken->descriptors = broken->descriptors.rowRange(0, 10).clone();
  try {
    localizer.setSubmap(broken);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("submap 7 has 500 landmarks"), std::string::npos)
        << e.what();
  }
  localizer.setSubmap(submapFromScene(scene));
  vision::StereoFrame f = observe(scene, truePose(), 0.2, 1);
  f.descriptors = cv::Mat(f.descriptors.rows, 16, CV_8U, cv::Scalar(0));
  EXPECT_THROW(localizer.localize(f, truePose()), std::invalid_argument);
  LocalizationConfig bad;
  bad.gate_m = -1.0;
  EXPECT_THROW(SubmapLocalizer(testRig(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace vtr::localization
