// MapStore's teach side (map_store.hpp): creating a route's store, or building its
// replacement beside it, and finishing it (swapping a replacement in).
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "vtr/map/experience_table.hpp"
#include "vtr/map/map_migration.hpp"
#include "vtr/map/map_schema.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/map/map_store_state.hpp"
#include "vtr/map/wal_guard.hpp"

namespace vtr::map {
namespace fs = std::filesystem;

namespace {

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

/// A name beside `file` that no other store being created uses (this process or another).
fs::path stagingName(const fs::path& file) {
  static std::atomic<int> counter{0};
  return file.string() + ".creating-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter++);
}

/// An empty store (schema, metadata, the teach pass) at `file`, committed.
void writeEmptyStore(const fs::path& file, const MapMetadata& metadata) {
  SqliteDb db(file, SqliteDb::Mode::kCreate);
  db.exec("BEGIN IMMEDIATE");
  schema::createTables(db);
  schema::writeMetadata(db, metadata);
  experience_table::insertPass(db, migration::teachPass(metadata, 0.0));
  db.exec("COMMIT");
}

/// Moves the staged store to `file`, refusing (and removing the staging) when a file
/// appeared there meanwhile (another teach of the same new route).
void placeNewStore(const fs::path& staging, const fs::path& file) {
  wal_guard::removeOrphans(file);
  if (::link(staging.c_str(), file.c_str()) == 0) {
    fs::remove(staging);
    // Ours since link() made it: whatever sidecar is beside it now is an orphan too.
    for (const char* suffix : {"-wal", "-shm", "-journal"}) fs::remove(file.string() + suffix);
    return;
  }
  const int error = errno;
  if (error != EEXIST && !fs::exists(file)) {  // no hard links here: a plain rename
    fs::rename(staging, file);
    for (const char* suffix : {"-wal", "-shm", "-journal"}) fs::remove(file.string() + suffix);
    return;
  }
  removeStoreFiles(staging);
  throw MapStoreError("map store " + file.string() +
                      (error == EEXIST ? ": was created by another teach meanwhile"
                                       : ": cannot create: " + std::string(std::strerror(error))));
}

/// Refuses, before anything is written, what create() could only fail at later with a
/// message about its staging file: a dangling symbolic link, a folder that is missing or
/// read-only, a path too long for SQLite.
void checkCreatable(const fs::path& file) {
  const std::string name = "map store " + file.string();
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(file, ec)) && !fs::exists(file, ec))
    throw MapStoreError(name + ": is a symbolic link to " + fs::read_symlink(file, ec).string() +
                        ", which does not exist (remove the link, or give its target's path)");
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (!fs::is_directory(folder, ec))
    throw MapStoreError(name + ": cannot create it: folder " + folder.string() +
                        (ec ? " cannot be read (" + ec.message() + ")" : " does not exist"));
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw MapStoreError(name + ": cannot create it in folder " + folder.string() + ": " +
                        std::strerror(errno));
  checkPathLength(file, std::string(".replacing.creating-0000000-000").size());
}

}  // namespace

MapStore MapStore::create(const fs::path& file, MapMetadata metadata, bool replace) {
  const std::string name = "map store " + file.string();
  checkCreatable(file);
  FileLock replaced;
  if (fs::exists(file)) {
    if (!replace)
      throw MapStoreError(name +
                          ": already exists (a route is taught once; pass --replace to "
                          "overwrite it)");
    if (!isReplaceableStore(file))
      throw MapStoreError(name + ": exists and is not a vtr map store; refusing to replace it");
    replaced = FileLock::tryLock(file, FileLock::Kind::kExclusive);
    if (!replaced.locked())
      throw MapStoreError(name +
                          ": is in use by another vtr process (a teach, or a repeat storing "
                          "experiences); not replacing it");
  }
  if (metadata.created_utc.empty()) metadata.created_utc = utcNow();
  metadata.state = "teaching";
  metadata.completed_utc.clear();
  try {  // never write a store that open() would refuse
    fromKeyValues(toKeyValues(metadata));
  } catch (const std::invalid_argument& e) {
    throw MapStoreError(name + ": cannot create it: " + e.what());
  }
  // A new route's file only ever appears with its schema and metadata committed (built
  // beside it, then put in place). A replacement is built beside the route, FILE.replacing,
  // and finish() swaps it in once complete and valid: until then the route stays as it was.
  const bool replacing = replaced.locked();
  const fs::path building = replacing ? fs::path(file.string() + ".replacing") : file;
  const fs::path staging = stagingName(building);
  removeStoreFiles(staging);
  writeEmptyStore(staging, metadata);
  if (replacing) {
    removeStoreFiles(building);  // left by a killed replacement; ours under the lock
    fs::rename(staging, building);
  } else {
    placeNewStore(staging, file);
  }
  auto state = std::make_unique<State>();
  state->file = building;
  state->lock = FileLock::tryLock(building, FileLock::Kind::kExclusive);
  state->replaced_lock = std::move(replaced);
  if (replacing) state->replaces = file;
  state->db = std::make_unique<SqliteDb>(building, SqliteDb::Mode::kReadWrite);
  state->wal_token = wal_guard::begin(*state->db);  // in the main file, before the WAL
  state->db->exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = FULL; PRAGMA foreign_keys = ON");
  state->metadata = std::move(metadata);
  state->writable = true;
  return MapStore(std::move(state));
}

const std::optional<fs::path>& MapStore::replaces() const { return state_->replaces; }

const std::string& MapStore::checkpointProblem() const { return state_->checkpoint_problem; }

void MapStore::finish() {
  const std::lock_guard lock(state_->mutex);
  SqliteDb& db = *state_->db;
  state_->requireWritable("finish");
  state_->metadata.state = "complete";
  state_->metadata.completed_utc = utcNow();
  inTransaction(db, [&] {
    wal_guard::touch(db, state_->wal_token);
    schema::writeMetadata(db, state_->metadata);
    experience_table::updatePass(
        db, migration::teachPass(state_->metadata, migration::teachLengthM(db)));
  });
  // Complete from here on: committed to the WAL with synchronous = FULL. Making it one file
  // can still fail (a full disk: the checkpoint grows the main file while the WAL holds the
  // same pages); the route is then whole in FILE and FILE-wal together, and says so.
  state_->checkpoint_problem.clear();
  try {
    db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
    db.exec("PRAGMA journal_mode = DELETE");
  } catch (const MapStoreError& e) {
    if (state_->replaces)
      throw MapStoreError("map store " + state_->file.string() +
                          ": complete, but it cannot be made a single file to replace " +
                          state_->replaces->string() + " (" + e.what() + "); " +
                          state_->replaces->string() + " was kept as it was");
    state_->checkpoint_problem = e.what();
  }
  if (state_->replaces) swapIn();
  // Complete: nothing more is written by the teach, and in journal mode DELETE the idle
  // connection holds no SQLite lock that closing the lock's descriptor could drop.
  state_->lock.release();
}

void MapStore::swapIn() {
  State& s = *state_;
  const fs::path route = *s.replaces;
  const std::string kept = "; " + route.string() + " was kept as it was";
  const std::string check = s.db->queryText("PRAGMA quick_check");
  if (check != "ok") s.db->fail("the new route is not valid (quick_check: " + check + ")" + kept);
  s.select_submap.reset();
  s.select_edges.reset();
  s.db.reset();
  std::error_code ec;
  fs::rename(s.file, route, ec);
  if (ec) {
    s.db = std::make_unique<SqliteDb>(s.file, SqliteDb::Mode::kReadWrite);
    throw MapStoreError("map store " + s.file.string() + ": complete, but cannot replace " +
                        route.string() + " with it: " + ec.message() + kept);
  }
  s.file = route;
  s.replaces.reset();
  s.db = std::make_unique<SqliteDb>(route, SqliteDb::Mode::kReadWrite);
  s.replaced_lock.release();  // its file is gone
}

}  // namespace vtr::map
