#include "vtr/vision/hamming.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <random>

namespace vtr::vision {
namespace {

TEST(Hamming, PopcountMatchesStandard) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 10000; ++i) {
    const std::uint64_t x = rng();
    ASSERT_EQ(popcount64(x), std::popcount(x));
  }
  EXPECT_EQ(popcount64(0), 0);
  EXPECT_EQ(popcount64(~0ULL), 64);
}

TEST(Hamming, DistanceOfDescriptors) {
  std::uint8_t a[32] = {}, b[32] = {};
  b[0] = 0xFF;
  b[31] = 0x01;
  EXPECT_EQ(hammingDistance(a, b, 32), 9);
  EXPECT_EQ(hammingDistance(a, a, 32), 0);
}

}  // namespace
}  // namespace vtr::vision
