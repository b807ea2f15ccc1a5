#include "bag/stamp_pairing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtr::rosbag_io {
namespace {

TEST(StampPairing, PairsEqualStampsOneToOne) {
  const std::vector<double> t{1.0, 1.1, 1.2, 1.3};
  const auto pairs = pairByStamp(t, t, 0.005);
  ASSERT_EQ(pairs.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(pairs[i].left, i);
    EXPECT_EQ(pairs[i].right, i);
    EXPECT_DOUBLE_EQ(pairs[i].stamp, t[i]);
  }
}

TEST(StampPairing, SkipsImagesWithoutPartnerWithinTolerance) {
  const std::vector<double> left{1.0, 1.1, 1.2, 1.3};
  const std::vector<double> right{1.002, 1.098, 1.31};  // 1.2 has none, 1.3 is 10 ms off
  const auto pairs = pairByStamp(left, right, 0.005);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].right, 0u);
  EXPECT_EQ(pairs[1].left, 1u);
  EXPECT_EQ(pairs[1].right, 1u);
  EXPECT_EQ(pairByStamp(left, right, 0.011).size(), 3u);
}

TEST(StampPairing, EachImageUsedOnceAndStrayImageStealsNothing) {
  // A right image 1.101 close to left 1.1 and a stray left 1.103: 1.1 keeps its partner,
  // the stray pairs with nothing.
  const std::vector<double> left{1.0, 1.1, 1.103, 1.2};
  const std::vector<double> right{1.0, 1.101, 1.2};
  const auto pairs = pairByStamp(left, right, 0.005);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[1].left, 1u);
  EXPECT_EQ(pairs[1].right, 1u);
  EXPECT_EQ(pairs[2].left, 3u);
}

TEST(StampPairing, RepeatedStampsPairOnceWithStrictlyIncreasingStamps) {
  const std::vector<double> left{1.0, 1.0, 1.1};
  const std::vector<double> right{1.0, 1.0, 1.1};
  const auto pairs = pairByStamp(left, right, 0.005);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_LT(pairs[0].stamp, pairs[1].stamp);
}

TEST(StampPairing, StreamsThatNeverMeetGiveNoPairAndTheirGap) {
  const std::vector<double> left{1.0, 1.1, 1.2};
  const std::vector<double> right{1.05, 1.15, 1.25};
  EXPECT_TRUE(pairByStamp(left, right, 0.005).empty());
  EXPECT_NEAR(closestGap(left, right), 0.05, 1e-12);
  EXPECT_TRUE(pairByStamp(left, {}, 0.005).empty());
  EXPECT_TRUE(std::isinf(closestGap(left, {})));
}

}  // namespace
}  // namespace vtr::rosbag_io
