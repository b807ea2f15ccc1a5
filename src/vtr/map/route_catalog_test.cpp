#include "vtr/map/route_catalog.hpp"

#include <gtest/gtest.h>

#include "vtr/map/map_store.hpp"
#include "vtr/map/submap_builder.hpp"
#include "vtr/map/testing/route_graphs.hpp"
#include "vtr/map/testing/synthetic_route.hpp"
#include "vtr/map/testing/test_dir.hpp"

namespace vtr::map {
namespace {

namespace fs = std::filesystem;
using testing::RouteGraph;

/// Teaches a straight, flat synthetic route of 49.8 m (167 frames 0.3 m apart) into `file`
/// with the submap builder's defaults (overlapping submaps); finished or not.
void teachStraightRoute(const fs::path& file, bool finish) {
  testing::SyntheticRouteConfig c;
  c.curve_amplitude_m = 0.0;
  c.hill_amplitude_m = 0.0;
  const testing::SyntheticRoute route(c);
  SubmapBuilder builder(c.T_v_c.inverse());
  MapStore store = MapStore::create(file, testing::syntheticMetadata());
  for (std::size_t k = 0; k < route.frameCount(); ++k) {
    const testing::SyntheticFrame f = route.frame(k);
    if (auto s = builder.add(f.frame, f.estimate)) store.writeSubmap(*s);
  }
  if (auto last = builder.flush()) store.writeSubmap(*last);
  if (finish) store.finish();
}

double summedSubmapPaths(const fs::path& file) {
  double sum = 0.0;
  for (const SubmapInfo& s : MapStore::open(file).listSubmaps()) sum += s.path_length_m;
  return sum;
}

TEST(RouteCatalog, LengthIsAlongTheRouteWithOverlapsCountedOnce) {
  const testing::TestDir dir("vtr_route_catalog_test");
  for (const bool finished : {true, false}) {
    const fs::path file = dir / (finished ? "done.vtrmap" : "interrupted.vtrmap");
    teachStraightRoute(file, finished);
    const RouteInfo r = describeRoute(file);
    ASSERT_TRUE(r.error.empty()) << r.error;
    EXPECT_EQ(r.complete, finished);
    EXPECT_GE(r.submaps, 5u);
    EXPECT_NEAR(r.length_m, 49.8, 0.6) << (finished ? "finished" : "interrupted");
    // The submaps overlap: their summed paths (halved) are not the route's length.
    EXPECT_GT(std::abs(summedSubmapPaths(file) / 2.0 - 49.8), 3.0);
    EXPECT_TRUE(r.unusable.empty()) << r.unusable;
  }
}

TEST(RouteCatalog, SaysWhyARepeatRefusesARouteWhoseEdgesAreNotOneChain) {
  const testing::TestDir dir("vtr_route_catalog_test");
  const fs::path file = dir / "gap.vtrmap";
  testing::writeRouteGraph(file, RouteGraph::kGap);
  const RouteInfo r = describeRoute(file);
  EXPECT_TRUE(r.error.empty()) << r.error;  // it opens...
  EXPECT_EQ(r.submaps, 5u);
  EXPECT_EQ(r.unusable, "map " + file.string() +
                            ": the route has a gap: the submaps do not form one chain (2 "
                            "starts: submaps 0, 2)");  // ...but is no route
}

}  // namespace
}  // namespace vtr::map
