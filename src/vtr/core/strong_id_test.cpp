// Strong ids compare, order and hash by value, and ids of different tags are different types.
#include "vtr/core/strong_id.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <type_traits>
#include <unordered_set>

namespace vtr {
namespace {

struct ATag {};
struct BTag {};
using AId = StrongId<ATag, std::int64_t>;
using BId = StrongId<BTag, std::int64_t>;

TEST(StrongId, ComparesAndOrdersByValue) {
  EXPECT_EQ(AId{3}, AId{3});
  EXPECT_NE(AId{3}, AId{4});
  EXPECT_LT(AId{-1}, AId{2});
  EXPECT_EQ(AId{}.value, 0);
  const std::set<AId> ordered{AId{5}, AId{1}, AId{3}};
  EXPECT_EQ(ordered.begin()->value, 1);
  EXPECT_EQ(ordered.rbegin()->value, 5);
}

TEST(StrongId, HashesByValue) {
  std::unordered_set<AId> ids{AId{1}, AId{2}, AId{1}};
  EXPECT_EQ(ids.size(), 2u);
  EXPECT_EQ(std::hash<AId>{}(AId{42}), std::hash<std::int64_t>{}(42));
}

TEST(StrongId, TagsMakeDistinctTypes) {
  EXPECT_FALSE((std::is_same_v<AId, BId>));
  EXPECT_FALSE((std::is_convertible_v<AId, BId>));
  EXPECT_FALSE((std::is_convertible_v<std::int64_t, AId>));
}

}  // namespace
}  // namespace vtr
