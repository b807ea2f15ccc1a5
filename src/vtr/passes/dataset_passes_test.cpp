// Passes over a real recording (KITTI raw 0001) through the runtime, as `vtr teach --dataset`
// and `vtr repeat --dataset` run them, with damaged maps and bad options.
#include "vtr/passes/dataset_passes.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "vtr/io/test_folder.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/map/testing/store_damage.hpp"

namespace vtr::passes {
namespace {

namespace fs = std::filesystem;
const fs::path kKitti = VTR_SHARED_DATA_DIR "/kitti-raw-2011_09_26_drive_0001";

class DatasetPassesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kKitti)) GTEST_SKIP() << kKitti << " not found";
    dir_ = fs::temp_directory_path() / ("vtr_dataset_driver_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Teaches the first `frames` frames of the recording into dir_/name.
  fs::path teach(const std::string& name, std::size_t frames) {
    DatasetTeachOptions o;
    o.max_frames = frames;
    o.progress = false;
    const fs::path map = dir_ / name;
    teachDataset(kKitti, map, o);
    return map;
  }
  LocalizeOptions localize(const fs::path& map) const {
    LocalizeOptions o;
    o.map = map;
    o.dataset = kKitti;
    o.first = 1;
    o.every = 2;
    o.progress = false;
    o.log = dir_ / "log.csv";
    return o;
  }

  fs::path dir_;
};

TEST_F(DatasetPassesTest, RepeatStopsAtAnUnloadableSubmapNamingIt) {
  const fs::path map = teach("route.vtrmap", 60);
  ASSERT_GT(map::MapStore::open(map).submapCount(), 12u);
  map::testing::putNanInLandmarks(map, map::SubmapId{10});
  try {
    localizeDataset(localize(map));
    FAIL() << "the repeat went past a submap it could not load";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot load submap 10 of the route"), std::string::npos) << what;
    EXPECT_NE(what.find("landmark_positions holds a non-finite number"), std::string::npos) << what;
  }
}

TEST_F(DatasetPassesTest, RepeatEveryOtherFrameOfAFullTeachCompletes) {
  // Two frames per localization (~2.6 m) on submaps every ~2.5 m: handoffs chain.
  const fs::path map = teach("route.vtrmap", 60);
  const LocalizeResult r = localizeDataset(localize(map));
  EXPECT_GE(r.summary.frames, 29u);  // to the end of the 60 taught frames
  EXPECT_LE(r.summary.frames, 32u);
  EXPECT_GT(r.summary.localized_percent, 95.0);
  EXPECT_LT(r.summary.error_median_m, 0.1);
}

TEST_F(DatasetPassesTest, TwoRecordingsOfARouteAreComparedInOneFrame) {
  // Even and odd frames of drive 0001 as two separate recordings (each renumbered from 0,
  // their own timestamps and oxts): teach one, localize the other. Their ground truths must
  // be put in one frame (one Mercator origin), as within the one recording.
  io::testing::TestFolder even("kitti_even"), odd("kitti_odd");
  std::vector<std::size_t> evens, odds;
  for (std::size_t i = 0; i < 60; ++i) (i % 2 ? odds : evens).push_back(i);
  io::testing::writeKittiSubset(even.path(), evens);
  io::testing::writeKittiSubset(odd.path(), odds);
  DatasetTeachOptions t;
  t.progress = false;
  const fs::path map = dir_ / "even.vtrmap";
  teachDataset(even.path(), map, t);
  LocalizeOptions o = localize(map);
  o.dataset = odd.path();
  o.teach_dataset = even.path();
  o.first = 0;
  o.every = 1;
  const LocalizeResult r = localizeDataset(o);
  ASSERT_TRUE(r.have_truth) << r.truth_note;
  EXPECT_GT(r.summary.localized_percent, 90.0);
  EXPECT_GT(r.summary.errors, 20u);
  EXPECT_LT(r.summary.error_median_m, 0.1);
  EXPECT_LT(r.summary.error_p95_m, 0.2);
}

}  // namespace
}  // namespace vtr::passes
