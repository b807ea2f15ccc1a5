// Unit tests of the submaps table spelled once (submap_table.hpp): the generated statements,
// the schema against the frozen version-1 schema, and a store whose tables were made by the
// version-1 SQL (as every store written before) opening and loading exactly.
#include "vtr/map/submap_table.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "vtr/map/map_store.hpp"
#include "vtr/map/testing/synthetic_route.hpp"

namespace vtr::map {
namespace {

namespace fs = std::filesystem;
using testing::syntheticSubmap;

// The tables of format version 1 as the store created them before the column list was
// spelled once. Frozen: a change here or in kSubmapColumns is a format change.
constexpr const char* kVersion1Tables = R"sql(
CREATE TABLE submaps (
  id                    INTEGER PRIMARY KEY,
  path_length_m         REAL    NOT NULL,
  pose_count            INTEGER NOT NULL,
  landmark_count        INTEGER NOT NULL,
  descriptor_bytes      INTEGER NOT NULL,
  plane_method          INTEGER NOT NULL,
  plane_nx              REAL    NOT NULL,
  plane_ny              REAL    NOT NULL,
  plane_nz              REAL    NOT NULL,
  plane_b               REAL    NOT NULL,
  plane_weighted        INTEGER NOT NULL,
  plane_weight_sum      REAL    NOT NULL,
  T_m_p                 BLOB    NOT NULL,
  T_o_m                 BLOB    NOT NULL,
  poses                 BLOB    NOT NULL,
  landmark_positions    BLOB    NOT NULL,
  landmark_descriptors  BLOB    NOT NULL,
  landmark_observations BLOB    NOT NULL
);
CREATE TABLE edges (
  from_id   INTEGER NOT NULL REFERENCES submaps(id),
  to_id     INTEGER NOT NULL REFERENCES submaps(id),
  T_from_to BLOB    NOT NULL,
  PRIMARY KEY (from_id, to_id)
) WITHOUT ROWID;
CREATE INDEX edges_by_to ON edges(to_id);
)sql";

constexpr const char* kVersion1Columns =
    "id, path_length_m, pose_count, landmark_count, descriptor_bytes, plane_method, plane_nx, "
    "plane_ny, plane_nz, plane_b, plane_weighted, plane_weight_sum, T_m_p, T_o_m, poses, "
    "landmark_positions, landmark_descriptors, landmark_observations";

/// Runs `sql` on an open connection; fails the test with SQLite's message.
void exec(sqlite3* db, const std::string& sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  const std::string message = error ? error : "";
  sqlite3_free(error);
  ASSERT_EQ(rc, SQLITE_OK) << message << "\n" << sql;
}

/// PRAGMA table_info(submaps) as "cid name type notnull pk" lines.
std::vector<std::string> tableInfo(const std::string& create_sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(":memory:", &db), SQLITE_OK);
  exec(db, create_sql);
  sqlite3_stmt* stmt = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, "PRAGMA table_info(submaps)", -1, &stmt, nullptr), SQLITE_OK);
  std::vector<std::string> rows;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    std::string row = std::to_string(sqlite3_column_int(stmt, 0));
    for (int c : {1, 2}) row += std::string(" ") + (const char*)sqlite3_column_text(stmt, c);
    for (int c : {3, 5}) row += " " + std::to_string(sqlite3_column_int(stmt, c));
    rows.push_back(row);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

TEST(SubmapTable, SchemaIsTheFrozenVersion1Schema) {
  const std::vector<std::string> generated = tableInfo(createSubmapTableSql());
  ASSERT_EQ(generated.size(), 18u);
  EXPECT_EQ(generated.front(), "0 id INTEGER 0 1");
  EXPECT_EQ(generated[6], "6 plane_nx REAL 1 0");
  EXPECT_EQ(generated.back(), "17 landmark_observations BLOB 1 0");
  EXPECT_EQ(generated, tableInfo(kVersion1Tables));
}

TEST(SubmapTable, StatementsNameEveryColumnInTableOrder) {
  EXPECT_EQ(insertSubmapSql(), std::string("INSERT INTO submaps (") + kVersion1Columns +
                                   ") VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, "
                                   "?13, ?14, ?15, ?16, ?17, ?18)");
  EXPECT_EQ(selectSubmapSql(),
            std::string("SELECT ") + kVersion1Columns + " FROM submaps WHERE id = ?1");
  EXPECT_EQ(submapScalarCount(), 12);
  EXPECT_EQ(listSubmapsSql(),
            "SELECT id, path_length_m, pose_count, landmark_count, descriptor_bytes, "
            "plane_method, plane_nx, plane_ny, plane_nz, plane_b, plane_weighted, "
            "plane_weight_sum, length(T_m_p) + length(T_o_m) + length(poses) + "
            "length(landmark_positions) + length(landmark_descriptors) + "
            "length(landmark_observations) FROM submaps ORDER BY id");
}

class SubmapTableStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vtr_submap_table_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static MapMetadata metadata() {
    MapMetadata m;
    m.rig = {500, 500, 320, 240, 0.12, 640, 480};
    m.source = "submap table test";
    return m;
  }
  fs::path dir_;
};

TEST_F(SubmapTableStoreTest, StoreWithTheVersion1TablesOpensAndLoadsExactly) {
  const fs::path current = dir_ / "current.vtrmap", old = dir_ / "version1.vtrmap";
  {
    MapStore store = MapStore::create(current, metadata());
    for (int i = 0; i < 3; ++i) store.writeSubmap(syntheticSubmap(SubmapId{i}, 100));
    store.finish();
    MapStore::create(old, metadata()).finish();
  }
  // Rebuild the second store's tables with the version-1 SQL, rows copied by column name.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(old.c_str(), &db), SQLITE_OK);
  exec(db, "DROP INDEX edges_by_to; DROP TABLE edges; DROP TABLE submaps;");
  exec(db, kVersion1Tables);
  exec(db, "ATTACH DATABASE '" + current.string() + "' AS c");
  exec(db, std::string("INSERT INTO submaps (") + kVersion1Columns + ") SELECT " +
               kVersion1Columns + " FROM c.submaps");
  exec(db,
       "INSERT INTO edges (from_id, to_id, T_from_to) SELECT from_id, to_id, T_from_to "
       "FROM c.edges");
  exec(db, "DETACH DATABASE c");
  sqlite3_close(db);

  const MapStore store = MapStore::open(old);
  EXPECT_EQ(store.submapCount(), 3u);
  const std::vector<SubmapInfo> list = store.listSubmaps();
  ASSERT_EQ(list.size(), 3u);
  const Submap expected = syntheticSubmap(SubmapId{1}, 100);
  EXPECT_EQ(list[1].id, SubmapId{1});
  EXPECT_EQ(list[1].landmark_count, 100);
  EXPECT_EQ(list[1].pose_count, 11);
  EXPECT_EQ(list[1].plane_n, expected.plane.n);
  EXPECT_EQ(list[1].bytes, 2 * 96 + 11 * 112 + 100 * (12 + 32 + 2));
  const Submap loaded = store.loadSubmap(SubmapId{1});
  EXPECT_EQ(loaded.T_m_p.matrix(), expected.T_m_p.matrix());
  EXPECT_EQ(loaded.plane.b, expected.plane.b);
  EXPECT_EQ(loaded.plane.weight_sum, expected.plane.weight_sum);
  EXPECT_EQ(loaded.path_length_m, expected.path_length_m);
  ASSERT_EQ(loaded.reference.size(), 11u);
  EXPECT_EQ(loaded.reference[5].T_p_v.matrix(), expected.reference[5].T_p_v.matrix());
  EXPECT_EQ(loaded.landmarks_m, expected.landmarks_m);
  EXPECT_EQ(cv::norm(loaded.descriptors, expected.descriptors, cv::NORM_L1), 0.0);
  EXPECT_EQ(loaded.observations, expected.observations);
  EXPECT_EQ(loaded.edges.size(), 2u);  // 0 -> 1 and 1 -> 2
}

}  // namespace
}  // namespace vtr::map
