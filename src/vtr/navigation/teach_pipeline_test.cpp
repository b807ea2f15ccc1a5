#include "vtr/navigation/teach_pipeline.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "vtr/map/testing/synthetic_route.hpp"

namespace vtr::navigation {
namespace {

namespace fs = std::filesystem;

class TeachPipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vtr_teach_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

map::MapMetadata metadataFor(const map::testing::SyntheticRouteConfig& c) {
  map::MapMetadata m;
  m.rig = {500, 500, 320, 240, 0.24, 640, 480};
  m.T_v_c = c.T_v_c;
  m.source = "synthetic route";
  return m;
}

TEST_F(TeachPipelineTest, WritesEverySubmapAsItIsFinishedAndSumsUp) {
  map::testing::SyntheticRouteConfig c;
  c.length_m = 100.0;
  c.step_m = 0.25;
  c.landmark_spacing_m = 0.02;
  const map::testing::SyntheticRoute route(c);
  const fs::path file = dir_ / "route.vtrmap";
  TeachPipeline teach(file, metadataFor(c));
  std::size_t written = 0;
  double true_length = 0.0;
  geometry::Vec3 last = route.T_w_v(0.0).translation();
  for (std::size_t k = 0; k < route.frameCount(); ++k) {
    const map::testing::SyntheticFrame f = route.frame(k);
    true_length += (f.T_w_v.translation() - last).norm();
    last = f.T_w_v.translation();
    teach.recordStage("odometry", 1.0);
    if (const auto id = teach.process(f.frame, f.estimate)) {
      EXPECT_EQ(id->value, static_cast<std::int64_t>(written));
      ++written;
      // Written the moment it is finished: readable from another connection now.
      EXPECT_EQ(map::MapStore::open(file).submapCount(), written);
    }
  }
  const TeachSummary summary = teach.finish();
  EXPECT_EQ(summary.frames, route.frameCount());
  EXPECT_GE(summary.submaps, written);  // + the flushed last one, if it has new poses
  EXPECT_LE(summary.submaps, written + 1);
  EXPECT_NEAR(summary.length_m, true_length, 1e-6);  // exact odometry
  // One submap per ~2.5 m (less by the spacing rounding: steps of ~0.27 m).
  const double per_submap = summary.length_m / static_cast<double>(summary.submaps);
  EXPECT_GT(per_submap, 2.0);
  EXPECT_LE(per_submap, 2.6);
  const map::MapStore store = map::MapStore::open(file);
  EXPECT_EQ(store.submapCount(), summary.submaps);
  EXPECT_EQ(store.metadata().state, "complete");
  const auto config = nlohmann::json::parse(store.metadata().config);  // the builder's, as JSON
  EXPECT_DOUBLE_EQ(config.at("path_length_m").get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(config.at("plane").at("sigma_m").get<double>(),
                   map::SubmapBuilderConfig{}.plane.sigma_m);
  EXPECT_EQ(summary.bytes, static_cast<std::int64_t>(fs::file_size(file)));
  EXPECT_NEAR(summary.mb_per_km, summary.bytes / 1e6 / (summary.length_m / 1000.0), 1e-9);
  ASSERT_EQ(summary.stages.size(), 3u);
  EXPECT_EQ(summary.stages[0].name, "odometry");
  EXPECT_NEAR(summary.stages[0].median_ms, 1.0, 0.03);
  EXPECT_EQ(summary.stages[1].name, "submap builder");
  EXPECT_EQ(summary.stages[1].frames, route.frameCount());
  EXPECT_EQ(summary.fallback_planes, 0u);
}

TEST_F(TeachPipelineTest, RefusesToTeachIntoAnExistingRoute) {
  map::testing::SyntheticRouteConfig c;
  c.length_m = 8.0;
  const fs::path file = dir_ / "route.vtrmap";
  {
    TeachPipeline teach(file, metadataFor(c));
    const map::testing::SyntheticRoute route(c);
    for (std::size_t k = 0; k < route.frameCount(); ++k) {
      const map::testing::SyntheticFrame f = route.frame(k);
      teach.process(f.frame, f.estimate);
    }
    EXPECT_EQ(teach.finish().submaps, 3u);  // cuts at ~5.1 m and ~7.7 m of 8.5 m, then the flush
  }
  EXPECT_THROW(TeachPipeline(file, metadataFor(c)), map::MapStoreError);
  EXPECT_EQ(map::MapStore::open(file).submapCount(), 3u);
}

TEST_F(TeachPipelineTest, ATeachTooShortForASubmapSavesNothing) {
  map::testing::SyntheticRouteConfig c;
  c.length_m = 8.0;
  const map::testing::SyntheticRoute route(c);
  const fs::path file = dir_ / "short.vtrmap";
  TeachPipeline teach(file, metadataFor(c));
  const map::testing::SyntheticFrame f = route.frame(0);
  teach.process(f.frame, f.estimate);
  try {
    teach.finish();
    FAIL() << "a teach of one frame made a route";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the teach made no submap from its 1 frame, 0.0 m"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
  teach.abandon(false);  // as the runtime does after a failed finish: nothing more happens
}

TEST_F(TeachPipelineTest, AReplacementThatFailsLeavesTheRouteAsItWas) {
  map::testing::SyntheticRouteConfig c;
  c.length_m = 12.0;
  const map::testing::SyntheticRoute route(c);
  const fs::path file = dir_ / "route.vtrmap";
  const auto teachFrames = [&](TeachPipeline& teach, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {
      const map::testing::SyntheticFrame f = route.frame(k);
      teach.process(f.frame, f.estimate);
    }
  };
  {
    TeachPipeline teach(file, metadataFor(c));
    teachFrames(teach, route.frameCount());
    teach.finish();
  }
  const std::size_t taught = map::MapStore::open(file).submapCount();
  ASSERT_GE(taught, 4u);
  for (bool discard : {false, true}) {  // stopped by an error; cancelled
    TeachPipeline replacement(file, metadataFor(c), {}, /*replace=*/true);
    EXPECT_TRUE(replacement.replacing());
    teachFrames(replacement, route.frameCount() / 2);
    ASSERT_GE(replacement.submapsWritten(), 1u);
    replacement.abandon(discard);
    const map::MapStore kept = map::MapStore::open(file);
    EXPECT_EQ(kept.submapCount(), taught);
    EXPECT_EQ(kept.metadata().state, "complete");
    EXPECT_FALSE(fs::exists(file.string() + ".replacing"));
  }
  TeachPipeline replacement(file, metadataFor(c), {}, /*replace=*/true);
  teachFrames(replacement, route.frameCount() / 2);
  const TeachSummary summary = replacement.finish();
  EXPECT_EQ(summary.store, file);
  EXPECT_EQ(map::MapStore::open(file).submapCount(), summary.submaps);
  EXPECT_LT(summary.submaps, taught);
}

TEST(StageStats, QuantilesWithinABinOfTheTruth) {
  StageStats s;
  for (int i = 1; i <= 1000; ++i) s.add(0.01 * i);  // 0.01 .. 10 ms
  EXPECT_EQ(s.count(), 1000u);
  EXPECT_NEAR(s.meanMs(), 5.005, 1e-9);
  EXPECT_NEAR(s.quantileMs(0.5), 5.0, 5.0 * 0.06);
  EXPECT_NEAR(s.quantileMs(0.95), 9.5, 9.5 * 0.06);
  EXPECT_DOUBLE_EQ(s.maxMs(), 10.0);
}

}  // namespace
}  // namespace vtr::navigation
