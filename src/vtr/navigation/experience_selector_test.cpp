#include "vtr/navigation/experience_selector.hpp"

#include <gtest/gtest.h>

#include <random>

namespace vtr::navigation {
namespace {

constexpr int kBytes = 32;

cv::Mat randomDescriptors(int n, unsigned seed) {
  cv::Mat d(n, kBytes, CV_8UC1);
  std::mt19937 rng(seed);
  for (int i = 0; i < n; ++i)
    for (int b = 0; b < kBytes; ++b) d.at<std::uint8_t>(i, b) = static_cast<std::uint8_t>(rng());
  return d;
}

std::shared_ptr<map::Submap> teachSubmap(int n) {
  auto s = std::make_shared<map::Submap>();
  s->id = map::SubmapId{3};
  s->reference.resize(2);
  s->landmarks_m = Eigen::Matrix3Xf::Random(3, n);
  s->descriptors = randomDescriptors(n, 1);
  s->observations.assign(static_cast<std::size_t>(n), 2);
  return s;
}

std::shared_ptr<const map::SubmapExperience> experience(std::int64_t pass, const cv::Mat& d) {
  auto e = std::make_shared<map::SubmapExperience>();
  e->pass = map::PassId{pass};
  e->submap = map::SubmapId{3};
  e->landmarks_m = Eigen::Matrix3Xf::Random(3, d.rows);
  e->descriptors = d.clone();
  e->observations.assign(static_cast<std::size_t>(d.rows), 3);
  return e;
}

/// A frame whose descriptors are those of `like` with one bit flipped (Hamming 1).
vision::StereoFrame frameLike(const cv::Mat& like) {
  vision::StereoFrame f;
  f.features.resize(static_cast<std::size_t>(like.rows));
  f.descriptors = like.clone();
  for (int i = 0; i < like.rows; ++i) f.descriptors.at<std::uint8_t>(i, 0) ^= 1;
  return f;
}

ExperienceConfig selectTwo() {
  ExperienceConfig c;
  c.select = 2;
  return c;
}

TEST(ExperienceSelection, CombinedSubmapHasTheTeachFirstThenEachExperienceInOrder) {
  const auto teach = teachSubmap(10);
  const auto a = experience(4, randomDescriptors(5, 4));
  const auto b = experience(5, randomDescriptors(7, 5));
  std::vector<ExperienceBlock> blocks;
  const auto combined = combineLandmarks(*teach, {a.get(), b.get()}, &blocks);
  ASSERT_EQ(combined->landmarkCount(), 22u);
  EXPECT_EQ(combined->descriptors.rows, 22);
  EXPECT_EQ(combined->observations.size(), 22u);
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].pass, map::kTeachPass);
  EXPECT_EQ(blocks[1].begin, 10);
  EXPECT_EQ(blocks[2].begin, 15);
  EXPECT_EQ(blocks[2].end, 22);
  EXPECT_EQ(combined->landmarks_m.col(16), b->landmarks_m.col(1));
  EXPECT_EQ(cv::norm(combined->descriptors.row(16), b->descriptors.row(1), cv::NORM_HAMMING), 0.0);
  EXPECT_EQ(combined->reference.size(), teach->reference.size());
}

TEST(ExperienceSelection, VotesMeasureHowMuchAnExperienceLooksLikeTheFrame) {
  const cv::Mat now = randomDescriptors(200, 7);
  const vision::StereoFrame frame = frameLike(now);
  EXPECT_DOUBLE_EQ(appearanceVotes(frame, now, 40, 100), 1.0);
  EXPECT_DOUBLE_EQ(appearanceVotes(frame, randomDescriptors(200, 8), 40, 100), 0.0);
  cv::Mat half = randomDescriptors(200, 9);
  now.rowRange(0, 100).copyTo(half.rowRange(0, 100));  // the first half of the frame's
  EXPECT_NEAR(appearanceVotes(frame, half, 40, 100), 0.5, 0.02);
}

TEST(ExperienceSelection, PicksTheExperiencesThatLookLikeNowAndAlwaysKeepsTheTeach) {
  const cv::Mat now = randomDescriptors(300, 11);
  std::vector<std::shared_ptr<const map::SubmapExperience>> stored;
  stored.push_back(experience(9, randomDescriptors(300, 12)));  // newest, unlike now
  stored.push_back(experience(8, now.rowRange(0, 150)));        // half like now
  stored.push_back(experience(7, randomDescriptors(300, 13)));
  stored.push_back(experience(6, now));  // like now
  ExperienceSelector selector(selectTwo());
  selector.setSubmap(teachSubmap(50), stored);
  const auto combined = selector.select(frameLike(now));
  ASSERT_TRUE(combined);
  ASSERT_EQ(selector.blocks().size(), 3u);
  EXPECT_EQ(selector.blocks()[0].pass, map::kTeachPass);
  // Stored order (newest first) is kept among the chosen: pass 8, then pass 6.
  EXPECT_EQ(selector.blocks()[1].pass.value, 8);
  EXPECT_EQ(selector.blocks()[2].pass.value, 6);
  EXPECT_EQ(combined->landmarkCount(), 50u + 150u + 300u);
  EXPECT_NEAR(selector.blocks()[2].score, 1.0, 1e-9);
  EXPECT_NEAR(selector.blocks()[1].score, 0.5, 0.05);
}

TEST(ExperienceSelection, RecentSuccessAlongThePassOutweighsAWeakVote) {
  const cv::Mat now = randomDescriptors(300, 21);
  cv::Mat part = randomDescriptors(300, 22);
  now.rowRange(0, 120).copyTo(part.rowRange(0, 120));  // votes 0.4
  cv::Mat more = randomDescriptors(300, 23);
  now.rowRange(0, 150).copyTo(more.rowRange(0, 150));  // votes 0.5
  ExperienceConfig c;
  c.select = 1;
  c.reselect_frames = 1;
  ExperienceSelector selector(c);
  selector.setSubmap(teachSubmap(20), {experience(5, more), experience(4, part)});
  ASSERT_TRUE(selector.select(frameLike(now)));
  EXPECT_EQ(selector.blocks()[1].pass.value, 5);
  // Pass 4's experience of the previous submap gave every inlier for several frames.
  // (Simulated: select pass 4 alone in another submap and credit it.)
  ExperienceSelector other(c);
  other.setSubmap(teachSubmap(20), {experience(4, part)});
  ASSERT_TRUE(other.select(frameLike(now)));
  localization::LocalizationResult r;
  r.localized = true;
  for (int j = 20; j < 60; ++j) r.inlier_landmarks.push_back(j);  // all in pass 4's block
  for (int k = 0; k < 5; ++k) other.observe(r);
  EXPECT_EQ(other.lastInliers().at(map::PassId{4}), 40);
  other.setSubmap(teachSubmap(20), {experience(5, more), experience(4, part)});
  ASSERT_TRUE(other.select(frameLike(now)));
  EXPECT_EQ(other.blocks()[1].pass.value, 4);  // 0.4 + success ~0.83 beats 0.5
  const std::vector<map::ExperienceUse> uses = other.takeUses();
  ASSERT_EQ(uses.size(), 1u);  // the first submap's: pass 4 selected and contributed
  EXPECT_EQ(uses[0].pass.value, 4);
  EXPECT_TRUE(uses[0].contributed);
}

TEST(ExperienceSelection,
     AllStoredAreUsedWhenThereAreNoMoreThanSelectAndSelectionIsKeptBetweenDueFrames) {
  const cv::Mat now = randomDescriptors(100, 31);
  ExperienceSelector selector(selectTwo());
  selector.setSubmap(teachSubmap(20), {experience(5, now), experience(4, now)});
  const vision::StereoFrame frame = frameLike(now);
  ASSERT_TRUE(selector.select(frame));
  EXPECT_EQ(selector.blocks().size(), 3u);
  for (int k = 0; k < 20; ++k) EXPECT_FALSE(selector.select(frame));  // same choice: no rebuild
  ExperienceConfig bad;
  bad.select = -1;
  EXPECT_THROW(ExperienceSelector{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace vtr::navigation
