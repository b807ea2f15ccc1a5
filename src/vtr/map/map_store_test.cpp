#include "vtr/map/map_store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <limits>

#include "vtr/map/submap_builder.hpp"
#include "vtr/map/testing/route_graphs.hpp"
#include "vtr/map/testing/synthetic_route.hpp"
#include "vtr/map/testing/test_dir.hpp"

namespace vtr::map {
namespace {

using testing::SyntheticFrame;
using testing::SyntheticRoute;
using testing::SyntheticRouteConfig;
using testing::syntheticSubmap;

namespace fs = std::filesystem;
using testing::storeErrorOf;

class MapStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {}

  static MapMetadata metadata() {
    MapMetadata m;
    m.rig = {718.856, 718.8561, 607.1928, 185.2157, 0.5371657, 1241, 376};
    m.T_v_c = SyntheticRouteConfig::defaultMount();
    m.T_v_c.translation() = geometry::Vec3(1.0 / 3.0, -0.1, 1.65);
    m.config = R"({"min_spacing_m": 0.5})";
    m.source = "synthetic";
    return m;
  }

  fs::path writeStore(const std::string& name, int submaps, int landmarks = 500) {
    const fs::path file = dir_ / name;
    MapStore store = MapStore::create(file, metadata());
    for (int i = 0; i < submaps; ++i) store.writeSubmap(syntheticSubmap(SubmapId{i}, landmarks));
    store.finish();
    return file;
  }

  static void sql(const fs::path& file, const std::string& statement) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    char* error = nullptr;
    const int rc = sqlite3_exec(db, statement.c_str(), nullptr, nullptr, &error);
    const std::string message = error ? error : "";
    sqlite3_free(error);
    sqlite3_close(db);
    ASSERT_EQ(rc, SQLITE_OK) << message;
  }

  /// The message of the MapStoreError that `f` throws, or "" if none.
  testing::TestDir dir_{"vtr_map_store_test"};
};

void expectSameSubmap(const Submap& a, const Submap& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.T_o_m.matrix(), b.T_o_m.matrix());
  EXPECT_EQ(a.T_m_p.matrix(), b.T_m_p.matrix());
  EXPECT_EQ(a.plane.n, b.plane.n);
  EXPECT_EQ(a.plane.b, b.plane.b);
  EXPECT_EQ(a.plane.method, b.plane.method);
  EXPECT_EQ(a.plane.weighted_landmarks, b.plane.weighted_landmarks);
  EXPECT_EQ(a.plane.weight_sum, b.plane.weight_sum);
  EXPECT_EQ(a.path_length_m, b.path_length_m);
  ASSERT_EQ(a.reference.size(), b.reference.size());
  for (std::size_t k = 0; k < a.reference.size(); ++k) {
    EXPECT_EQ(a.reference[k].T_p_v.matrix(), b.reference[k].T_p_v.matrix());
    EXPECT_EQ(a.reference[k].frame_index, b.reference[k].frame_index);
    EXPECT_EQ(a.reference[k].timestamp, b.reference[k].timestamp);
  }
  ASSERT_EQ(a.landmarkCount(), b.landmarkCount());
  EXPECT_EQ(a.landmarks_m, b.landmarks_m);
  ASSERT_EQ(a.descriptors.size(), b.descriptors.size());
  EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_L1), 0.0);
  EXPECT_EQ(a.observations, b.observations);
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t e = 0; e < a.edges.size(); ++e) {
    EXPECT_EQ(a.edges[e].from, b.edges[e].from);
    EXPECT_EQ(a.edges[e].to, b.edges[e].to);
    EXPECT_EQ(a.edges[e].T_from_to.matrix(), b.edges[e].T_from_to.matrix());
  }
}

TEST_F(MapStoreTest, RoundTripIsExact) {
  const fs::path file = dir_ / "route.vtrmap";
  SyntheticRouteConfig c;
  c.length_m = 20.0;
  c.noise_m = 0.01;
  const SyntheticRoute route(c);
  SubmapBuilder builder(c.T_v_c.inverse());
  std::vector<Submap> written;
  {
    MapStore store = MapStore::create(file, metadata());
    for (std::size_t k = 0; k < route.frameCount(); ++k) {
      const SyntheticFrame f = route.frame(k);
      if (auto s = builder.add(f.frame, f.estimate)) {
        store.writeSubmap(*s);
        written.push_back(std::move(*s));
      }
    }
    store.finish();
  }
  ASSERT_GE(written.size(), 5u);
  const MapStore store = MapStore::open(file);
  EXPECT_EQ(store.submapCount(), written.size());
  for (const Submap& expected : written) {
    Submap loaded = store.loadSubmap(expected.id);
    // Loading also returns the edge to the next submap; the builder only knew the previous.
    std::erase_if(loaded.edges, [&](const SubmapEdge& e) { return e.from == expected.id; });
    expectSameSubmap(expected, loaded);
  }
  const MapMetadata m = store.metadata();
  const MapMetadata w = metadata();
  EXPECT_EQ(m.rig.fx, w.rig.fx);
  EXPECT_EQ(m.rig.fy, w.rig.fy);
  EXPECT_EQ(m.rig.cx, w.rig.cx);
  EXPECT_EQ(m.rig.cy, w.rig.cy);
  EXPECT_EQ(m.rig.baseline, w.rig.baseline);
  EXPECT_EQ(m.rig.width, w.rig.width);
  EXPECT_EQ(m.rig.height, w.rig.height);
  EXPECT_EQ(m.T_v_c.matrix(), w.T_v_c.matrix());
  EXPECT_EQ(m.config, w.config);
  EXPECT_EQ(m.source, "synthetic");
  EXPECT_EQ(m.state, "complete");
  EXPECT_EQ(m.created_utc.size(), 20u);
  // The chain is explicit: n - 1 edges, each from i to i + 1.
  const std::vector<SubmapEdge> edges = store.edges();
  ASSERT_EQ(edges.size(), written.size() - 1);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    EXPECT_EQ(edges[i].from.value, static_cast<std::int64_t>(i));
    EXPECT_EQ(edges[i].to.value, static_cast<std::int64_t>(i + 1));
  }
  // A finished store is one file.
  EXPECT_FALSE(fs::exists(file.string() + "-wal"));
}

TEST_F(MapStoreTest, LoadReturnsEdgesToBothNeighbours) {
  const MapStore store = MapStore::open(writeStore("chain.vtrmap", 3));
  const Submap middle = store.loadSubmap(SubmapId{1});
  ASSERT_EQ(middle.edges.size(), 2u);
  EXPECT_EQ(middle.edges[0].from.value, 0);
  EXPECT_EQ(middle.edges[0].to.value, 1);
  EXPECT_EQ(middle.edges[1].from.value, 1);
  EXPECT_EQ(middle.edges[1].to.value, 2);
  const std::vector<SubmapInfo> list = store.listSubmaps();
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[1].landmark_count, 500);
  EXPECT_EQ(list[1].pose_count, 11);
  EXPECT_EQ(list[1].bytes, 96 * 2 + 11 * 112 + 500 * (12 + 32 + 2));
}

TEST_F(MapStoreTest, RefusesASecondTeachUnlessReplaceIsAsked) {
  const fs::path file = writeStore("route.vtrmap", 2);
  const std::string error = storeErrorOf([&] { MapStore::create(file, metadata()); });
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("already exists"), std::string::npos) << error;
  EXPECT_EQ(MapStore::open(file).submapCount(), 2u);  // untouched
  {
    MapStore replacement = MapStore::create(file, metadata(), /*replace=*/true);
    EXPECT_EQ(replacement.submapCount(), 0u);
    replacement.writeSubmap(syntheticSubmap(SubmapId{0}, 50));
    replacement.finish();
  }
  EXPECT_EQ(MapStore::open(file).submapCount(), 1u);
  // Never replaces a file that is not a map store.
  const fs::path precious = dir_ / "thesis.txt";
  std::ofstream(precious) << "do not delete";
  EXPECT_NE(storeErrorOf([&] {
              MapStore::create(precious, metadata(), true);
            }).find("not a vtr map store"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(precious));
}

TEST_F(MapStoreTest, AReplacementIsBuiltAsideAndSwappedInOnlyWhenFinished) {
  const fs::path file = writeStore("route.vtrmap", 3);
  const fs::path aside = file.string() + ".replacing";
  {
    MapStore replacement = MapStore::create(file, metadata(), /*replace=*/true);
    EXPECT_EQ(replacement.file(), aside);
    ASSERT_TRUE(replacement.replaces());
    EXPECT_EQ(*replacement.replaces(), file);
    replacement.writeSubmap(syntheticSubmap(SubmapId{0}, 50));
    const MapStore route = MapStore::open(file);  // meanwhile: the old route, whole
    EXPECT_EQ(route.submapCount(), 3u);
    EXPECT_EQ(route.metadata().state, "complete");
  }
  // Never finished (a failed or killed teach): the route stays as it was.
  EXPECT_EQ(MapStore::open(file).submapCount(), 3u);
  {
    MapStore replacement = MapStore::create(file, metadata(), /*replace=*/true);
    replacement.writeSubmap(syntheticSubmap(SubmapId{0}, 50));
    replacement.writeSubmap(syntheticSubmap(SubmapId{1}, 50));
    replacement.finish();
    EXPECT_EQ(replacement.file(), file);
    EXPECT_FALSE(replacement.replaces());
    EXPECT_EQ(replacement.submapCount(), 2u);
  }
  const MapStore swapped = MapStore::open(file);
  EXPECT_EQ(swapped.submapCount(), 2u);
  EXPECT_EQ(swapped.metadata().state, "complete");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir_.path()))
    names.push_back(entry.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"route.vtrmap"});  // nothing left beside it
}

TEST_F(MapStoreTest, RefusesToReplaceARouteThatIsBeingWritten) {
  const fs::path file = dir_ / "route.vtrmap";
  MapStore teaching = MapStore::create(file, metadata());
  teaching.writeSubmap(syntheticSubmap(SubmapId{0}, 50));
  const std::string error = storeErrorOf([&] { MapStore::create(file, metadata(), true); });
  EXPECT_NE(error.find(file.string() + ": is in use by another vtr process"), std::string::npos)
      << error;
  // The first teach goes on undisturbed.
  teaching.writeSubmap(syntheticSubmap(SubmapId{1}, 50));
  teaching.finish();
  EXPECT_EQ(MapStore::open(file).submapCount(), 2u);
  {  // A repeat storing experiences holds it too.
    const MapStore repeating = MapStore::openForExperiences(file);
    EXPECT_NE(storeErrorOf([&] { MapStore::create(file, metadata(), true); }).find("is in use"),
              std::string::npos);
  }
  MapStore replacement = MapStore::create(file, metadata(), true);  // free again
  EXPECT_EQ(replacement.submapCount(), 0u);
}

TEST_F(MapStoreTest, RejectsFilesThatAreNotOurs) {
  const fs::path missing = dir_ / "missing.vtrmap";
  EXPECT_NE(
      storeErrorOf([&] { MapStore::open(missing); }).find(missing.string() + ": does not exist"),
      std::string::npos);
  const fs::path empty = dir_ / "empty.vtrmap";
  std::ofstream(empty).close();
  EXPECT_NE(storeErrorOf([&] { MapStore::open(empty); }).find("is empty"), std::string::npos);
  const fs::path text = dir_ / "text.vtrmap";
  std::ofstream(text) << std::string(4096, 'x');
  EXPECT_NE(storeErrorOf([&] {
              MapStore::open(text);
            }).find("not a vtr map store (not an SQLite database)"),
            std::string::npos);
  const fs::path other = dir_ / "other.db";
  sql(other, "CREATE TABLE photos (id INTEGER PRIMARY KEY, data BLOB)");
  const std::string error = storeErrorOf([&] { MapStore::open(other); });
  EXPECT_NE(error.find(other.string()), std::string::npos) << error;
  EXPECT_NE(error.find("is not a vtr map store (application_id 0x00000000"), std::string::npos)
      << error;
}

TEST_F(MapStoreTest, RejectsAnotherFormatVersion) {
  const fs::path file = writeStore("old.vtrmap", 1);
  sql(file, "PRAGMA user_version = 7");
  const std::string error = storeErrorOf([&] { MapStore::open(file); });
  EXPECT_NE(error.find(file.string() +
                       ": has map format version 7, newer than this build reads (versions 1 to "
                       "2): open it with a newer vtr"),
            std::string::npos)
      << error;
}

TEST_F(MapStoreTest, RejectsAMetaFormatVersionThatDisagreesWithTheSchema) {
  const fs::path file = writeStore("disagree.vtrmap", 2);
  testing::setMetaRow(file, "format_version", "3");
  const std::string expected = "map store " + file.string() +
                               ": meta format_version is '3' but the schema is map format "
                               "version 2 (user_version); the two must agree";
  EXPECT_EQ(storeErrorOf([&] { MapStore::open(file); }), expected);
  EXPECT_EQ(storeErrorOf([&] { MapStore::openForExperiences(file); }), expected);
  testing::setMetaRow(file, "format_version", "2");
  EXPECT_EQ(MapStore::open(file).submapCount(), 2u);
}

TEST_F(MapStoreTest, RejectsATruncatedFile) {
  const fs::path file = writeStore("cut.vtrmap", 4, 2000);
  const auto size = fs::file_size(file);
  fs::resize_file(file, size / 2);
  const std::string error = storeErrorOf([&] { MapStore::open(file); });
  EXPECT_NE(error.find(file.string() + ": is truncated"), std::string::npos) << error;
}

/// Page count in the header of an SQLite file, set as a checkpoint does when it writes page 1.
void setHeaderPageCount(const fs::path& file, std::uint32_t pages) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  unsigned char be[4] = {static_cast<unsigned char>(pages >> 24),
                         static_cast<unsigned char>(pages >> 16),
                         static_cast<unsigned char>(pages >> 8), static_cast<unsigned char>(pages)};
  f.seekp(28);
  f.write(reinterpret_cast<const char*>(be), 4);
}

TEST_F(MapStoreTest, ATeachStoppedByAFullDiskOpensWithEveryFinishedSubmap) {
  // A teach on a full disk: its submaps are in the WAL, and the checkpoint on close wrote
  // page 1 (saying the store's full size) but could not grow the file. SQLite reads the
  // store through the WAL: it is whole.
  const fs::path live = dir_ / "live.vtrmap", left = dir_ / "full.vtrmap";
  {
    MapStore store = MapStore::create(live, metadata());
    for (int i = 0; i < 7; ++i) store.writeSubmap(syntheticSubmap(SubmapId{i}, 500));
    fs::copy_file(live, left);
    fs::copy_file(live.string() + "-wal", left.string() + "-wal");
  }
  const auto wal_pages = fs::file_size(left.string() + "-wal") / 4096;
  setHeaderPageCount(left, static_cast<std::uint32_t>(fs::file_size(left) / 4096 + wal_pages));
  {
    const MapStore store = MapStore::open(left);
    EXPECT_EQ(store.submapCount(), 7u);
    EXPECT_EQ(store.metadata().state, "teaching");
    for (int i = 0; i < 7; ++i) EXPECT_EQ(store.loadSubmap(SubmapId{i}).landmarkCount(), 500u);
  }
  // Without its WAL the same file is truncated, and said to be.
  fs::remove(left.string() + "-wal");
  fs::remove(left.string() + "-shm");
  setHeaderPageCount(left, static_cast<std::uint32_t>(fs::file_size(left) / 4096 + 20));
  const std::string error = storeErrorOf([&] { MapStore::open(left); });
  EXPECT_NE(error.find(left.string() + ": is truncated ("), std::string::npos) << error;
}

TEST_F(MapStoreTest, RejectsCorruptRowsNamingTheSubmapAndColumn) {
  const fs::path file = writeStore("bad.vtrmap", 3);
  sql(file, "UPDATE submaps SET landmark_positions = zeroblob(100) WHERE id = 1");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  unsigned char bytes[4];
  std::memcpy(bytes, &nan, 4);
  char hex[16];
  std::snprintf(hex, sizeof(hex), "%02X%02X%02X%02X", bytes[0], bytes[1], bytes[2], bytes[3]);
  // Overwrite the first x coordinate of submap 2 with NaN, keeping the size.
  sql(file, std::string("UPDATE submaps SET landmark_positions = X'") + hex +
                "' || substr(landmark_positions, 5) WHERE id = 2");
  sql(file, "UPDATE submaps SET plane_nz = 5.0 WHERE id = 0");
  const MapStore store = MapStore::open(file);
  std::string error = storeErrorOf([&] { store.loadSubmap(SubmapId{1}); });
  EXPECT_NE(
      error.find(file.string() + ": submap 1: landmark_positions has 100 bytes, expected 6000"),
      std::string::npos)
      << error;
  error = storeErrorOf([&] { store.loadSubmap(SubmapId{2}); });
  EXPECT_NE(error.find("submap 2: landmark_positions holds a non-finite number"), std::string::npos)
      << error;
  error = storeErrorOf([&] { store.loadSubmap(SubmapId{0}); });
  EXPECT_NE(error.find("submap 0: plane normal is not a finite unit vector"), std::string::npos)
      << error;
  error = storeErrorOf([&] { store.loadSubmap(SubmapId{42}); });
  EXPECT_NE(error.find(file.string() + ": has no submap 42"), std::string::npos) << error;
}

TEST_F(MapStoreTest, ReadOnlyStoreRefusesWrites) {
  MapStore store = MapStore::open(writeStore("ro.vtrmap", 1));
  EXPECT_NE(
      storeErrorOf([&] { store.writeSubmap(syntheticSubmap(SubmapId{5}, 10)); }).find("read-only"),
      std::string::npos);
}

TEST_F(MapStoreTest, DuplicateIdIsRejectedAndLeavesTheStoreConsistent) {
  const fs::path file = dir_ / "dup.vtrmap";
  MapStore store = MapStore::create(file, metadata());
  store.writeSubmap(syntheticSubmap(SubmapId{0}, 50));
  EXPECT_FALSE(storeErrorOf([&] { store.writeSubmap(syntheticSubmap(SubmapId{0}, 50)); }).empty());
  // An edge to a submap that is not stored is refused too (foreign key), atomically.
  Submap orphan = syntheticSubmap(SubmapId{9}, 50);
  orphan.edges = {{SubmapId{8}, SubmapId{9}, geometry::Transform::Identity()}};
  EXPECT_FALSE(storeErrorOf([&] { store.writeSubmap(orphan); }).empty());
  store.writeSubmap(syntheticSubmap(SubmapId{1}, 50));
  EXPECT_EQ(store.submapCount(), 2u);
  EXPECT_EQ(store.edges().size(), 1u);
}

}  // namespace
}  // namespace vtr::map
