#include "vtr/map/route_poses.hpp"

#include <gtest/gtest.h>

#include "vtr/map/testing/route_graphs.hpp"
#include "vtr/map/testing/synthetic_route.hpp"
#include "vtr/map/testing/test_dir.hpp"

namespace vtr::map {
namespace {

using geometry::Transform;
using geometry::Vec3;

/// The vehicle's motion from one submap's first reference pose to the next: 2.5 m ahead,
/// 0.1 m up, turning 0.05 rad left.
Transform step() {
  return geometry::expSE3((geometry::Vec6() << 2.5, 0.0, 0.1, 0.0, 0.0, 0.05).finished());
}

TEST(RoutePoses, ChainsTheVehicleThroughTheEdges) {
  const testing::TestDir dir("vtr_route_poses_test");
  const std::filesystem::path file = dir.path() / "route.vtrmap";
  MapStore store = MapStore::create(file, testing::syntheticMetadata());
  std::vector<Submap> submaps;
  for (int i = 0; i < 5; ++i) {
    Submap s = testing::syntheticSubmap(SubmapId{i}, 40);  // each its own T_m_p
    if (i > 0)  // the edge that says the vehicle moved by step() between the two submaps
      s.edges.front().T_from_to = submaps.back().T_m_v(0) * step() * s.T_m_v(0).inverse();
    store.writeSubmap(s);
    submaps.push_back(s);
  }
  store.finish();
  const std::vector<ChainedSubmapPose> poses = chainedSubmapPoses(MapStore::open(file));
  ASSERT_EQ(poses.size(), 5u);
  Transform expected = Transform::Identity();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    EXPECT_EQ(poses[k].id.value, static_cast<std::int64_t>(k));
    EXPECT_EQ(poses[k].frame_index, 10 * static_cast<std::int64_t>(k));
    EXPECT_LT((poses[k].T_v0_v.matrix() - expected.matrix()).norm(), 1e-9) << k;
    expected = expected * step();
  }
  EXPECT_NEAR(poses.back().T_v0_v.translation().z(), 0.4, 1e-9);
}

TEST(RoutePoses, RefusesABrokenChainAsTheRepeatDoes) {
  const testing::TestDir dir("vtr_route_poses_gap_test");
  testing::writeRouteGraph(dir.path() / "gap.vtrmap", testing::RouteGraph::kGap);
  const MapStore store = MapStore::open(dir.path() / "gap.vtrmap");
  EXPECT_THROW(chainedSubmapPoses(store), MapStoreError);
}

}  // namespace
}  // namespace vtr::map
