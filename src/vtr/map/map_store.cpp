#include "vtr/map/map_store.hpp"

#include <sqlite3.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "vtr/map/experience_table.hpp"
#include "vtr/map/map_migration.hpp"
#include "vtr/map/map_schema.hpp"
#include "vtr/map/map_store_state.hpp"
#include "vtr/map/sqlite_db.hpp"
#include "vtr/map/submap_codec.hpp"
#include "vtr/map/submap_table.hpp"
#include "vtr/map/wal_guard.hpp"

namespace vtr::map {
namespace fs = std::filesystem;

namespace {

constexpr const char* kSelectEdges =
    "SELECT from_id, to_id, T_from_to FROM edges WHERE from_id = ?1 OR to_id = ?1 "
    "ORDER BY from_id, to_id";

bool hasRollbackJournal(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file.string() + "-journal", ec);
  return !ec && size > 0;
}

/// A write killed in journal_mode DELETE (an upgrade, say) leaves a hot journal that a
/// read-only connection cannot roll back; a writable one does, restoring the file to its
/// last commit, as any SQLite client would.
void rollBackInterruptedWrite(const fs::path& file) {
  try {
    SqliteDb db(file, SqliteDb::Mode::kReadWrite);
    db.queryInt("PRAGMA user_version");
  } catch (const MapStoreError& e) {
    throw MapStoreError(
        "map store " + file.string() + ": a write to it was interrupted and its rollback journal " +
        file.string() + "-journal cannot be applied here (" + e.what() +
        "); open it once where it is writable, e.g. `vtr map upgrade " + file.string() + "`");
  }
}

/// SQLite refused `file` (its view, WAL included): the refusal, said to be a truncation when
/// the file is shorter than its header says with nothing beside it holding the rest.
MapStoreError refusal(const fs::path& file, const MapStoreError& e) {
  const std::optional<std::string> cut = schema::truncation(file);
  if (!cut) return e;
  const std::string name = "map store " + file.string() + ": ";
  std::string problem = e.what();
  if (problem.starts_with(name)) problem.erase(0, name.size());
  return MapStoreError(name + *cut + " (SQLite: " + problem + ")");
}

}  // namespace

MapStore::MapStore(std::unique_ptr<State> state) : state_(std::move(state)) {}
MapStore::~MapStore() = default;
MapStore::MapStore(MapStore&&) noexcept = default;
MapStore& MapStore::operator=(MapStore&&) noexcept = default;

const fs::path& MapStore::file() const { return state_->file; }
const MapMetadata& MapStore::metadata() const { return state_->metadata; }
int MapStore::formatVersion() const { return state_->format_version; }

bool MapStore::writable() const { return state_->writable; }

MapStore MapStore::open(const fs::path& file) {
  schema::checkFileHeader(file);
  wal_guard::checkSidecars(file);
  const auto read = [&] {
    auto state = std::make_unique<State>();
    state->file = file;
    state->db = std::make_unique<SqliteDb>(file, SqliteDb::Mode::kReadOnly);
    inReadTransaction(*state->db, [&] {  // one snapshot: an upgrade may commit meanwhile
      state->format_version = schema::checkIdentity(*state->db);
      state->opened_version = state->format_version;
      state->metadata = schema::readMetadata(*state->db, state->format_version);
    });
    return MapStore(std::move(state));
  };
  try {
    return read();
  } catch (const MapStoreError& e) {
    if (!hasRollbackJournal(file)) throw refusal(file, e);
  }
  rollBackInterruptedWrite(file);
  try {
    return read();
  } catch (const MapStoreError& e) {
    throw refusal(file, e);
  }
}

MapStore MapStore::openForExperiences(const fs::path& file, const ExperienceStoreConfig& config) {
  const std::string problem = validationError(config);
  if (!problem.empty()) throw MapStoreError("map store " + file.string() + ": " + problem);
  schema::checkFileHeader(file);
  wal_guard::checkSidecars(file);
  auto state = std::make_unique<State>();
  state->file = file;
  state->lock = FileLock::tryLock(file, FileLock::Kind::kShared);
  if (!state->lock.locked())
    throw MapStoreError("map store " + file.string() +
                        ": is being written by a teach in another vtr process");
  state->db = std::make_unique<SqliteDb>(file, SqliteDb::Mode::kReadWrite);
  SqliteDb& db = *state->db;
  if (sqlite3_db_readonly(db.handle(), "main") == 1)
    db.fail("cannot open for writing (the file or its folder is read-only)");
  try {
    inReadTransaction(db, [&] {  // one snapshot: another upgrade may commit meanwhile
      state->opened_version = schema::checkIdentity(db);
      state->metadata = schema::readMetadata(db, state->opened_version);
    });
  } catch (const MapStoreError& e) {
    throw refusal(file, e);
  }
  // Another process may have upgraded it between our read and the write lock: then it was
  // not this call that upgraded it.
  if (state->opened_version < 2 && !migration::upgradeToVersion2(db, state->metadata))
    state->opened_version = kMapFormatVersion;
  state->format_version = kMapFormatVersion;
  db.exec("PRAGMA synchronous = FULL; PRAGMA foreign_keys = ON");
  state->writable = true;
  state->experience_config = config;
  return MapStore(std::move(state));
}

StoreUpgrade MapStore::upgrade(const fs::path& file) {
  const MapStore store = openForExperiences(file);
  return {store.state_->opened_version, store.state_->format_version};
}

void MapStore::writeSubmap(const Submap& submap) {
  const std::lock_guard lock(state_->mutex);
  SqliteDb& db = *state_->db;
  const std::string what = "submap " + std::to_string(submap.id.value);
  state_->requireWritable("write " + what);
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
    wal_guard::touch(db, state_->wal_token);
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

double MapStore::referenceLengthM() const {
  const std::lock_guard lock(state_->mutex);
  return migration::teachLengthM(*state_->db);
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
