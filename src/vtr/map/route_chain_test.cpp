#include "vtr/map/route_chain.hpp"

#include <gtest/gtest.h>

#include "vtr/map/testing/route_graphs.hpp"
#include "vtr/map/testing/test_dir.hpp"

namespace vtr::map {
namespace {

using testing::RouteGraph;

class RouteChainTest : public ::testing::Test {
 protected:
  /// The message routeChain() throws for a store of 5 submaps with `graph` ("" for none).
  std::string problemOf(RouteGraph graph) {
    const std::filesystem::path file = dir_ / "route.vtrmap";
    std::filesystem::remove(file);
    testing::writeRouteGraph(file, graph);
    const MapStore store = MapStore::open(file);
    return testing::storeErrorOf([&] { routeChain(store); });
  }
  std::string name() const { return "map " + (dir_ / "route.vtrmap").string() + ": "; }

  testing::TestDir dir_{"vtr_route_chain_test"};
};

TEST_F(RouteChainTest, FollowsTheChainATeachWrites) {
  testing::writeRouteGraph(dir_ / "route.vtrmap", RouteGraph::kChain);
  const MapStore store = MapStore::open(dir_ / "route.vtrmap");
  const std::vector<SubmapId> chain = routeChain(store);
  ASSERT_EQ(chain.size(), 5u);
  for (std::size_t i = 0; i < chain.size(); ++i)
    EXPECT_EQ(chain[i].value, static_cast<std::int64_t>(i));
}

TEST_F(RouteChainTest, RefusesAGapACycleAndABranchNamingTheStore) {
  EXPECT_EQ(problemOf(RouteGraph::kGap),
            name() +
                "the route has a gap: the submaps do not form one chain (2 starts: "
                "submaps 0, 2)");
  EXPECT_EQ(problemOf(RouteGraph::kCycle),
            name() + "the edges make a cycle: no submap starts the route");
  EXPECT_EQ(problemOf(RouteGraph::kBranch),
            name() + "the route branches at submap 0 (two edges leave it)");
}

TEST_F(RouteChainTest, RefusesAStoreWithoutSubmaps) {
  MapStore::create(dir_ / "empty.vtrmap", testing::syntheticMetadata()).finish();
  const MapStore store = MapStore::open(dir_ / "empty.vtrmap");
  EXPECT_EQ(testing::storeErrorOf([&] { routeChain(store); }),
            "map " + (dir_ / "empty.vtrmap").string() + " holds no submap");
}

}  // namespace
}  // namespace vtr::map
