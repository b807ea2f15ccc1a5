// The upgrade from format version 1 to 2 on a map taught by the release before version 2
// (testdata/v1-small.vtrmap, see testdata/README.md): every submap, edge and metadata row
// survives byte for byte, the teach pass appears, a second open changes nothing, a
// read-only open of a version-1 map leaves the file as it was, and a failed upgrade
// rolls back.
#include "vtr/map/map_migration.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <latch>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "vtr/map/map_store.hpp"
#include "vtr/map/submap_codec.hpp"
#include "vtr/map/testing/test_dir.hpp"

namespace vtr::map {
namespace {

namespace fs = std::filesystem;
using testing::storeErrorOf;

const fs::path kV1Map = fs::path(VTR_SOURCE_DIR) / "src/vtr/map/testdata/v1-small.vtrmap";

std::string fileBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// Every row of `sql` with every column's bytes, via a raw read-only connection.
std::vector<std::string> rawRows(const fs::path& file, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK) << sql;
  std::vector<std::string> rows;
  while (stmt && sqlite3_step(stmt) == SQLITE_ROW) {
    std::string row;
    for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
      const auto* data = static_cast<const char*>(sqlite3_column_blob(stmt, c));
      row +=
          std::to_string(sqlite3_column_type(stmt, c)) + ":" +
          std::string(data ? data : "", static_cast<std::size_t>(sqlite3_column_bytes(stmt, c))) +
          "|";
    }
    rows.push_back(row);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

std::int64_t rawInt(const fs::path& file, const std::string& sql) {
  const std::vector<std::string> rows = rawRows(file, sql);
  if (rows.empty()) return -1;
  return std::stoll(rows[0].substr(rows[0].find(':') + 1));
}

/// What a store holds of the teach, as bytes: raw rows and what the API loads.
struct TeachSnapshot {
  std::vector<std::string> submaps, edges, meta;
  std::vector<std::vector<std::uint8_t>> loaded;
  std::string metadata;
};

TeachSnapshot snapshot(const fs::path& file) {
  TeachSnapshot s;
  s.submaps = rawRows(file, "SELECT * FROM submaps ORDER BY id");
  s.edges = rawRows(file, "SELECT * FROM edges ORDER BY from_id, to_id");
  s.meta = rawRows(file, "SELECT * FROM meta WHERE key != 'format_version' ORDER BY key");
  const MapStore store = MapStore::open(file);
  for (const auto& [key, value] : toKeyValues(store.metadata())) s.metadata += key + "=" + value;
  for (const SubmapInfo& info : store.listSubmaps()) {
    const Submap submap = store.loadSubmap(info.id);
    const EncodedSubmap e = encodeSubmap(submap);
    std::vector<std::uint8_t> bytes;
    for (const auto* blob :
         {&e.T_m_p, &e.T_o_m, &e.poses, &e.positions, &e.descriptors, &e.observations})
      bytes.insert(bytes.end(), blob->begin(), blob->end());
    for (const SubmapEdge& edge : submap.edges) {
      const std::vector<std::uint8_t> T = encodeTransform(edge.T_from_to);
      bytes.insert(bytes.end(), T.begin(), T.end());
      bytes.push_back(static_cast<std::uint8_t>(edge.from.value));
      bytes.push_back(static_cast<std::uint8_t>(edge.to.value));
    }
    s.loaded.push_back(bytes);
  }
  return s;
}

void expectSameTeach(const TeachSnapshot& a, const TeachSnapshot& b) {
  EXPECT_EQ(a.submaps, b.submaps);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.meta, b.meta);
  EXPECT_EQ(a.metadata, b.metadata);
  EXPECT_EQ(a.loaded, b.loaded);
}

class MapMigrationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = dir_ / "route.vtrmap";
    ASSERT_TRUE(fs::exists(kV1Map)) << kV1Map;
    fs::copy_file(kV1Map, file_);
  }

  testing::TestDir dir_{"vtr_map_migration_test"};
  fs::path file_;
};

TEST_F(MapMigrationTest, TheTestMapIsVersion1) {
  EXPECT_EQ(rawInt(file_, "PRAGMA user_version"), 1);
  EXPECT_EQ(rawRows(file_, "SELECT name FROM sqlite_master WHERE name = 'passes'").size(), 0u);
  EXPECT_EQ(rawInt(file_, "SELECT count(*) FROM submaps"), 4);
  EXPECT_EQ(rawInt(file_, "SELECT count(*) FROM edges"), 3);
}

TEST_F(MapMigrationTest, ReadOnlyOpenOfVersion1LeavesTheFileByteIdentical) {
  const std::string before = fileBytes(file_);
  {
    const MapStore store = MapStore::open(file_);
    EXPECT_EQ(store.formatVersion(), 1);
    EXPECT_EQ(store.submapCount(), 4u);
    EXPECT_EQ(store.loadSubmap(SubmapId{2}).landmarkCount(), 1600u);
    EXPECT_TRUE(store.listExperiences().empty());
    EXPECT_TRUE(store.loadExperiences(SubmapId{0}).empty());
    const std::vector<PassInfo> passes = store.listPasses();
    ASSERT_EQ(passes.size(), 1u);
    EXPECT_EQ(passes[0].kind, PassKind::kTeach);
    EXPECT_EQ(passes[0].state, PassState::kFinished);
    const std::string error = storeErrorOf([&] { MapStore(MapStore::open(file_)).beginPass({}); });
    EXPECT_NE(error.find("opened read-only (format version 1: `vtr map upgrade"), std::string::npos)
        << error;
  }
  EXPECT_EQ(fileBytes(file_), before);
  EXPECT_FALSE(fs::exists(file_.string() + "-wal"));
  EXPECT_FALSE(fs::exists(file_.string() + "-journal"));
}

TEST_F(MapMigrationTest, UpgradeKeepsEverySubmapByteIdenticalAndAddsTheTeachPass) {
  const TeachSnapshot before = snapshot(file_);
  ASSERT_EQ(before.loaded.size(), 4u);
  const std::vector<PassInfo> v1_passes = MapStore::open(file_).listPasses();
  {
    const MapStore store = MapStore::openForExperiences(file_);
    EXPECT_EQ(store.formatVersion(), 2);
  }
  EXPECT_EQ(rawInt(file_, "PRAGMA user_version"), 2);
  EXPECT_EQ(rawRows(file_, "SELECT value FROM meta WHERE key = 'format_version'"),
            std::vector<std::string>{"3:2|"});
  EXPECT_EQ(rawRows(file_, "PRAGMA quick_check"), std::vector<std::string>{"3:ok|"});
  expectSameTeach(before, snapshot(file_));
  const MapStore store = MapStore::open(file_);
  const std::vector<PassInfo> passes = store.listPasses();
  ASSERT_EQ(passes.size(), 1u);
  EXPECT_EQ(passes[0].id, kTeachPass);
  EXPECT_EQ(passes[0].kind, PassKind::kTeach);
  EXPECT_EQ(passes[0].label, "teach");
  EXPECT_EQ(passes[0].state, PassState::kFinished);
  EXPECT_EQ(passes[0].started_utc, "2026-12-17T08:23:54Z");
  EXPECT_EQ(passes[0].finished_utc, "2026-12-17T08:24:20Z");
  EXPECT_EQ(passes[0].localized_fraction, 1.0);
  // The teach drove 12.3 m by odometry; along its reference poses (0.5 m apart, chords) a
  // little less. The read-only view of the version-1 map said the same.
  EXPECT_GT(passes[0].length_m, 11.0);
  EXPECT_LT(passes[0].length_m, 12.3);
  EXPECT_EQ(passes[0].length_m, v1_passes[0].length_m);
  EXPECT_TRUE(store.listExperiences().empty());
}

TEST_F(MapMigrationTest, ASecondOpenIsANoOp) {
  EXPECT_EQ(MapStore::upgrade(file_).from_version, 1);
  const std::string upgraded = fileBytes(file_);
  const StoreUpgrade again = MapStore::upgrade(file_);
  EXPECT_EQ(again.from_version, 2);
  EXPECT_EQ(again.to_version, 2);
  EXPECT_FALSE(again.changed());
  { const MapStore store = MapStore::openForExperiences(file_); }
  { const MapStore store = MapStore::open(file_); }
  EXPECT_EQ(fileBytes(file_), upgraded);
  EXPECT_EQ(rawInt(file_, "SELECT count(*) FROM passes"), 1);
}

TEST_F(MapMigrationTest, AnUpgradedMapTakesExperiences) {
  MapStore store = MapStore::openForExperiences(file_);
  PassInfo info;
  info.label = "first repeat";
  const PassId pass = store.beginPass(info);
  EXPECT_EQ(pass, PassId{2});
  const Submap teach = store.loadSubmap(SubmapId{1});
  SubmapExperience e;
  e.pass = pass;
  e.submap = teach.id;
  e.landmarks_m = teach.landmarks_m.leftCols(100);
  e.descriptors = teach.descriptors.rowRange(0, 100).clone();
  e.observations.assign(teach.observations.begin(), teach.observations.begin() + 100);
  store.appendExperience(e);
  store.finishPass(pass, {12.0, 0.99});
  EXPECT_EQ(store.loadExperiences(SubmapId{1}).at(0).landmarks_m, e.landmarks_m);
}

TEST_F(MapMigrationTest, AFailedUpgradeRollsBackAndLeavesTheVersion1File) {
  // A table in the way of the upgrade's CREATE TABLE makes it fail halfway.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file_.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE experiences (x)", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  const std::string before = fileBytes(file_);
  const std::string error = storeErrorOf([&] { MapStore::openForExperiences(file_); });
  EXPECT_NE(error.find(file_.string()), std::string::npos) << error;
  EXPECT_NE(error.find("table experiences already exists"), std::string::npos) << error;
  EXPECT_NE(error.find("upgrading from format version 1 to 2; rolled back, the file is unchanged"),
            std::string::npos)
      << error;
  EXPECT_EQ(fileBytes(file_), before);
  EXPECT_EQ(rawInt(file_, "PRAGMA user_version"), 1);
  EXPECT_EQ(MapStore::open(file_).submapCount(), 4u);
}

TEST_F(MapMigrationTest, ANewerVersionIsRefusedClearly) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file_.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "PRAGMA user_version = 3", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  const std::string before = fileBytes(file_);
  const std::string expected =
      ": has map format version 3, newer than this build reads (versions 1 to 2): open it "
      "with a newer vtr";
  EXPECT_NE(storeErrorOf([&] { MapStore::open(file_); }).find(file_.string() + expected),
            std::string::npos);
  EXPECT_NE(storeErrorOf([&] { MapStore::openForExperiences(file_); }).find(expected),
            std::string::npos);
  EXPECT_NE(storeErrorOf([&] { MapStore::upgrade(file_); }).find(expected), std::string::npos);
  EXPECT_EQ(fileBytes(file_), before);
}

TEST_F(MapMigrationTest, TwoUpgradesAtOnceReportOneUpgrade) {
  // Both may read version 1 before either writes; the second must then say it did nothing.
  for (int trial = 0; trial < 30; ++trial) {
    const fs::path file = dir_ / ("race-" + std::to_string(trial) + ".vtrmap");
    fs::copy_file(kV1Map, file);
    std::latch start(2);
    std::atomic<int> upgraded{0};
    const auto upgrade = [&] {
      start.arrive_and_wait();
      if (MapStore::upgrade(file).changed()) ++upgraded;
    };
    std::thread a(upgrade), b(upgrade);
    a.join();
    b.join();
    EXPECT_EQ(upgraded.load(), 1) << "trial " << trial;
    EXPECT_EQ(MapStore::open(file).formatVersion(), kMapFormatVersion);
  }
}

}  // namespace
}  // namespace vtr::map
