#include "vtr/map/map_store.hpp"

#include <sqlite3.h>

#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "vtr/map/map_schema.hpp"
#include "vtr/map/sqlite_db.hpp"
#include "vtr/map/submap_codec.hpp"
#include "vtr/map/submap_table.hpp"

namespace vtr::map {
namespace fs = std::filesystem;

namespace {

constexpr const char* kSelectEdges =
    "SELECT from_id, to_id, T_from_to FROM edges WHERE from_id = ?1 OR to_id = ?1 "
    "ORDER BY from_id, to_id";

void removeStoreFiles(const fs::path& file) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(file.string() + suffix);
}

/// A file we may replace: a vtr map store (whatever its state or version).
bool isReplaceableStore(const fs::path& file) {
  try {
    schema::checkFileHeader(file);
    SqliteDb db(file, SqliteDb::Mode::kReadOnly);
    return db.queryInt("PRAGMA application_id") == kMapApplicationId;
  } catch (const MapStoreError&) {
    return false;
  }
}

}  // namespace

struct MapStore::State {
  /// Held by every call that uses the connection or its cached statements: SQLite runs
  /// the connection in multi-thread mode (SQLITE_OPEN_NOMUTEX), which allows one thread
  /// at a time, and loadSubmap() shares two prepared statements between calls.
  std::mutex mutex;
  fs::path file;
  std::unique_ptr<SqliteDb> db;
  MapMetadata metadata;
  bool writable = false;
  std::unique_ptr<SqliteStatement> select_submap;
  std::unique_ptr<SqliteStatement> select_edges;
};

MapStore::MapStore(std::unique_ptr<State> state) : state_(std::move(state)) {}
MapStore::~MapStore() = default;
MapStore::MapStore(MapStore&&) noexcept = default;
MapStore& MapStore::operator=(MapStore&&) noexcept = default;

const fs::path& MapStore::file() const { return state_->file; }
const MapMetadata& MapStore::metadata() const { return state_->metadata; }

MapStore MapStore::create(const fs::path& file, MapMetadata metadata, bool replace) {
  const std::string name = "map store " + file.string();
  if (fs::exists(file)) {
    if (!replace)
      throw MapStoreError(name +
                          ": already exists (a route is taught once; pass --replace to "
                          "overwrite it)");
    if (!isReplaceableStore(file))
      throw MapStoreError(name + ": exists and is not a vtr map store; refusing to replace it");
  }
  if (metadata.created_utc.empty()) metadata.created_utc = utcNow();
  metadata.state = "teaching";
  metadata.completed_utc.clear();
  // Build the empty store beside the target and rename it into place, so the
  // route file only ever appears with its schema and metadata committed.
  const fs::path staging = file.string() + ".creating";
  removeStoreFiles(staging);
  {
    SqliteDb db(staging, SqliteDb::Mode::kCreate);
    db.exec("BEGIN IMMEDIATE");
    schema::createTables(db);
    schema::writeMetadata(db, metadata);
    db.exec("COMMIT");
  }
  removeStoreFiles(file);
  fs::rename(staging, file);
  auto state = std::make_unique<State>();
  state->file = file;
  state->db = std::make_unique<SqliteDb>(file, SqliteDb::Mode::kReadWrite);
  state->db->exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = FULL; PRAGMA foreign_keys = ON");
  state->metadata = std::move(metadata);
  state->writable = true;
  return MapStore(std::move(state));
}

MapStore MapStore::open(const fs::path& file) {
  schema::checkFileHeader(file);
  auto state = std::make_unique<State>();
  state->file = file;
  state->db = std::make_unique<SqliteDb>(file, SqliteDb::Mode::kReadOnly);
  schema::checkIdentity(*state->db);
  state->metadata = schema::readMetadata(*state->db);
  return MapStore(std::move(state));
}

void MapStore::writeSubmap(const Submap& submap) {
  const std::lock_guard lock(state_->mutex);
  SqliteDb& db = *state_->db;
  const std::string what = "submap " + std::to_string(submap.id.value);
  if (!state_->writable) db.fail("cannot write " + what + ": opened read-only");
  if (submap.landmarkCount() > 0 && submap.descriptors.cols != state_->metadata.descriptor_bytes)
    db.fail("cannot write " + what + ": descriptors of " + std::to_string(submap.descriptors.cols) +
            " bytes, the store holds " + std::to_string(state_->metadata.descriptor_bytes));
  EncodedSubmap encoded;
  try {
    encoded = encodeSubmap(submap);
    decodeSubmap(encoded.record);  // never store what could not be read back
  } catch (const std::invalid_argument& e) {
    db.fail("cannot write " + what + ": " + e.what());
  }
  db.exec("BEGIN IMMEDIATE");
  try {
    SqliteStatement insert(db, insertSubmapSql());
    bindSubmapRecord(insert, encoded.record);
    insert.run();
    SqliteStatement insert_edge(
        db, "INSERT INTO edges (from_id, to_id, T_from_to) VALUES (?1, ?2, ?3)");
    for (const SubmapEdge& edge : submap.edges) {
      const std::vector<std::uint8_t> T = encodeTransform(edge.T_from_to);
      insert_edge.bind(1, edge.from.value);
      insert_edge.bind(2, edge.to.value);
      insert_edge.bind(3, std::span<const std::uint8_t>(T));
      insert_edge.run();
    }
    db.exec("COMMIT");
  } catch (const MapStoreError&) {
    sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void MapStore::finish() {
  const std::lock_guard lock(state_->mutex);
  SqliteDb& db = *state_->db;
  if (!state_->writable) db.fail("cannot finish: opened read-only");
  state_->metadata.state = "complete";
  state_->metadata.completed_utc = utcNow();
  db.exec("BEGIN IMMEDIATE");
  schema::writeMetadata(db, state_->metadata);
  db.exec("COMMIT");
  db.exec("PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode = DELETE");
}

Submap MapStore::loadSubmap(SubmapId id) const {
  const std::lock_guard lock(state_->mutex);
  SqliteDb& db = *state_->db;
  const std::string what = "submap " + std::to_string(id.value);
  if (!state_->select_submap) {
    state_->select_submap = std::make_unique<SqliteStatement>(db, selectSubmapSql());
    state_->select_edges = std::make_unique<SqliteStatement>(db, kSelectEdges);
  }
  SqliteStatement& select = *state_->select_submap;
  select.bind(1, id.value);
  if (!select.step()) {
    select.reset();
    db.fail("has no " + what);
  }
  Submap submap;
  try {
    submap = decodeSubmap(readSubmapRecord(select));
    if (submap.landmarkCount() > 0 && submap.descriptors.cols != state_->metadata.descriptor_bytes)
      throw std::invalid_argument("descriptor_bytes differs from the store's");
  } catch (const std::invalid_argument& e) {
    select.reset();
    db.fail(what + ": " + e.what());
  }
  select.reset();
  SqliteStatement& edges = *state_->select_edges;
  edges.bind(1, id.value);
  try {
    while (edges.step())
      submap.edges.push_back({SubmapId{edges.columnInt(0)}, SubmapId{edges.columnInt(1)},
                              decodeTransform(edges.columnBlob(2), "T_from_to")});
  } catch (const std::invalid_argument& e) {
    edges.reset();
    db.fail(what + ": edge " + e.what());
  }
  edges.reset();
  return submap;
}

std::vector<SubmapInfo> MapStore::listSubmaps() const {
  const std::lock_guard lock(state_->mutex);
  SqliteStatement select(*state_->db, listSubmapsSql());
  std::vector<SubmapInfo> out;
  while (select.step()) {
    const SubmapRecord r = readSubmapScalars(select);
    SubmapInfo info;
    info.id = SubmapId{r.id};
    info.path_length_m = r.path_length_m;
    info.pose_count = r.pose_count;
    info.landmark_count = r.landmark_count;
    info.plane_n = {r.plane_n[0], r.plane_n[1], r.plane_n[2]};
    info.plane_b = r.plane_b;
    info.plane_method = static_cast<PlaneMethod>(r.plane_method);
    info.plane_weighted = r.plane_weighted;
    info.bytes = select.columnInt(submapScalarCount());
    out.push_back(info);
  }
  return out;
}

std::vector<SubmapEdge> MapStore::edges() const {
  const std::lock_guard lock(state_->mutex);
  SqliteStatement select(*state_->db,
                         "SELECT from_id, to_id, T_from_to FROM edges ORDER BY from_id, to_id");
  std::vector<SubmapEdge> out;
  while (select.step()) {
    try {
      out.push_back({SubmapId{select.columnInt(0)}, SubmapId{select.columnInt(1)},
                     decodeTransform(select.columnBlob(2), "T_from_to")});
    } catch (const std::invalid_argument& e) {
      state_->db->fail(std::string("edge ") + e.what());
    }
  }
  return out;
}

std::size_t MapStore::submapCount() const {
  const std::lock_guard lock(state_->mutex);
  return static_cast<std::size_t>(state_->db->queryInt("SELECT count(*) FROM submaps"));
}

std::int64_t MapStore::fileBytes() const {
  std::int64_t bytes = 0;
  for (const char* suffix : {"", "-wal"}) {
    std::error_code ec;
    const auto size = fs::file_size(state_->file.string() + suffix, ec);
    if (!ec) bytes += static_cast<std::int64_t>(size);
  }
  return bytes;
}

}  // namespace vtr::map
