#include "vtr/config/suggest.hpp"

#include <gtest/gtest.h>

namespace vtr::config {
namespace {

TEST(Suggest, EditDistanceCountsSingleCharacterEdits) {
  EXPECT_EQ(editDistance("", ""), 0u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
  EXPECT_EQ(editDistance("max_featres", "max_features"), 1u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("Gate_M", "gate_m"), 0u);
}

TEST(Suggest, ClosestNameOnlyWhenItLooksLikeATypo) {
  const std::vector<std::string> names{"gate_m", "gate_deg", "relocalize_gate_m", "min_inliers"};
  EXPECT_EQ(closestName("gate_n", names), "gate_m");
  EXPECT_EQ(closestName("min_inlier", names), "min_inliers");
  EXPECT_EQ(closestName("relocalise_gate_m", names), "relocalize_gate_m");
  EXPECT_EQ(closestName("relocalize", names), "relocalize_gate_m");
  EXPECT_FALSE(closestName("banana", names).has_value());
  EXPECT_FALSE(closestName("x", names).has_value());
}

}  // namespace
}  // namespace vtr::config
