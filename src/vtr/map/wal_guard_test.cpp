// A store never reads a write-ahead log that is not its own (wal_guard.hpp). A killed
// writer is what a copy of its files taken while it is open leaves: the main file and the
// WAL, the WAL not checkpointed.
#include "vtr/map/wal_guard.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "vtr/map/map_store.hpp"
#include "vtr/map/testing/synthetic_route.hpp"
#include "vtr/map/testing/test_dir.hpp"

namespace vtr::map {
namespace {

namespace fs = std::filesystem;
using testing::storeErrorOf;
using testing::syntheticSubmap;
using testing::TestDir;

MapMetadata metadataOf(const std::string& source) {
  MapMetadata m;
  m.rig = {500, 500, 320, 240, 0.12, 640, 480};
  m.source = source;
  return m;
}

/// What a teach killed after `submaps` writes leaves, copied to `killed` (+ "-wal").
void killedTeach(const fs::path& work, const fs::path& killed, const std::string& source,
                 int submaps) {
  const fs::path live = work / ("live-" + source + ".vtrmap");
  MapStore store = MapStore::create(live, metadataOf(source));
  for (int i = 0; i < submaps; ++i) store.writeSubmap(syntheticSubmap(SubmapId{i}, 300));
  fs::copy_file(live, killed, fs::copy_options::overwrite_existing);
  fs::copy_file(live.string() + "-wal", killed.string() + "-wal",
                fs::copy_options::overwrite_existing);
}

TEST(WalGuard, AKilledTeachsOwnWalIsReplayed) {
  const TestDir dir("vtr_wal_guard");
  killedTeach(dir.path(), dir / "a.vtrmap", "A", 3);
  ASSERT_GT(fs::file_size(dir / "a.vtrmap-wal"), 0u);
  const MapStore store = MapStore::open(dir / "a.vtrmap");
  EXPECT_EQ(store.submapCount(), 3u);
  EXPECT_EQ(store.metadata().source, "A");
}

TEST(WalGuard, ANewRouteNeverReplaysTheWalOfADeletedOne) {
  const TestDir dir("vtr_wal_guard");
  const fs::path file = dir / "r.vtrmap";
  killedTeach(dir.path(), file, "old", 3);
  fs::remove(file);  // the user deletes the map, not its -wal
  ASSERT_TRUE(fs::exists(file.string() + "-wal"));
  {
    MapStore store = MapStore::create(file, metadataOf("new"));
    store.writeSubmap(syntheticSubmap(SubmapId{0}, 200, 11, 7));  // id 0 was in the old WAL
    store.writeSubmap(syntheticSubmap(SubmapId{1}, 200, 11, 7));
    store.finish();
  }
  const MapStore store = MapStore::open(file);
  EXPECT_EQ(store.metadata().source, "new");
  EXPECT_EQ(store.submapCount(), 2u);
  EXPECT_EQ(store.loadSubmap(SubmapId{0}).landmarkCount(), 200u);
  EXPECT_FALSE(fs::exists(file.string() + "-wal"));
}

TEST(WalGuard, AWalBesideAStoreClosedAsOneFileIsRefused) {
  const TestDir dir("vtr_wal_guard");
  const fs::path file = dir / "b.vtrmap";
  {
    MapStore store = MapStore::create(file, metadataOf("B"));
    store.writeSubmap(syntheticSubmap(SubmapId{0}, 200));
    store.finish();
  }
  killedTeach(dir.path(), dir / "other.vtrmap", "other", 3);
  fs::copy_file(dir / "other.vtrmap-wal", file.string() + "-wal");
  const std::string error = storeErrorOf([&] { MapStore::open(file); });
  EXPECT_NE(error.find("the write-ahead log " + file.string() + "-wal beside it is not its own"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("closed as a single file"), std::string::npos) << error;
  EXPECT_NE(storeErrorOf([&] { MapStore::openForExperiences(file); }), "");
  fs::remove(file.string() + "-wal");  // moved away, as the message says: the route is intact
  const MapStore store = MapStore::open(file);
  EXPECT_EQ(store.submapCount(), 1u);
  EXPECT_EQ(store.metadata().source, "B");
}

TEST(WalGuard, AnotherKilledStoresWalIsRefusedByItsToken) {
  const TestDir dir("vtr_wal_guard");
  killedTeach(dir.path(), dir / "a.vtrmap", "A", 2);
  killedTeach(dir.path(), dir / "b.vtrmap", "B", 3);
  fs::copy_file(dir / "b.vtrmap-wal", dir / "a.vtrmap-wal", fs::copy_options::overwrite_existing);
  const std::string error = storeErrorOf([&] { MapStore::open(dir / "a.vtrmap"); });
  EXPECT_NE(error.find("is not its own (it holds the token"), std::string::npos) << error;
  EXPECT_NE(error.find("of another store"), std::string::npos) << error;
}

TEST(WalGuard, ACheckpointAndACopyLeaveOneFileThatOpensAlone) {
  const TestDir dir("vtr_wal_guard");
  killedTeach(dir.path(), dir / "a.vtrmap", "A", 3);
  MapStore::copy(dir / "a.vtrmap", dir / "copy.vtrmap");
  EXPECT_FALSE(fs::exists(dir / "copy.vtrmap-wal"));
  EXPECT_EQ(MapStore::open(dir / "copy.vtrmap").submapCount(), 3u);
  EXPECT_NE(storeErrorOf([&] {
              MapStore::copy(dir / "a.vtrmap", dir / "copy.vtrmap");
            }).find("already exists"),
            std::string::npos);
  EXPECT_GT(MapStore::checkpoint(dir / "a.vtrmap"), 0);
  EXPECT_FALSE(fs::exists(dir / "a.vtrmap-wal"));
  fs::copy_file(dir / "a.vtrmap", dir / "plain-copy.vtrmap");  // now a plain copy is whole
  EXPECT_EQ(MapStore::open(dir / "plain-copy.vtrmap").submapCount(), 3u);
}

}  // namespace
}  // namespace vtr::map
