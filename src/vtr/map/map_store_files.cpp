// MapStore's whole-file operations (map_store.hpp): checkpoint() and copy().
#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <string>

#include "vtr/map/file_lock.hpp"
#include "vtr/map/map_schema.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/map/map_store_state.hpp"
#include "vtr/map/sqlite_db.hpp"
#include "vtr/map/wal_guard.hpp"

namespace vtr::map {
namespace fs = std::filesystem;

namespace {

std::int64_t sizeOf(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  return ec ? 0 : static_cast<std::int64_t>(size);
}

void removeWithSidecars(const fs::path& file) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    fs::remove(file.string() + suffix, ec);
}

}  // namespace

std::int64_t MapStore::checkpoint(const fs::path& file) {
  open(file);  // ours, whole, its WAL its own (and closed again: DELETE mode needs us alone)
  const std::string name = "map store " + file.string();
  const FileLock lock = FileLock::tryLock(file, FileLock::Kind::kExclusive);
  if (!lock.locked())
    throw MapStoreError(name + ": is being written by another vtr process; not checkpointing it");
  const std::int64_t wal_bytes = sizeOf(file.string() + "-wal");
  SqliteDb db(file, SqliteDb::Mode::kReadWrite);
  if (sqlite3_db_readonly(db.handle(), "main") == 1)
    db.fail("cannot checkpoint: the file or its folder is read-only");
  try {
    db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
    db.exec("PRAGMA journal_mode = DELETE");
  } catch (const MapStoreError& e) {
    throw MapStoreError(std::string(e.what()) + " (checkpointing; the route is still whole in " +
                        file.string() + " and " + file.string() + "-wal together)");
  }
  return wal_bytes;
}

void MapStore::copy(const fs::path& from, const fs::path& to, bool replace) {
  const MapStore source = open(from);
  const std::string name = "map store " + to.string();
  std::error_code ec;
  if (fs::exists(from, ec) && fs::exists(to, ec) && fs::equivalent(from, to, ec))
    throw MapStoreError(name + ": is the same file as " + from.string());
  FileLock replaced;
  if (fs::exists(fs::symlink_status(to, ec))) {
    if (!replace) throw MapStoreError(name + ": already exists (pass --replace to overwrite it)");
    try {
      open(to);
    } catch (const MapStoreError& e) {
      throw MapStoreError(name + ": exists and does not open as a vtr map store; refusing to " +
                          "replace it (" + e.what() + ")");
    }
    replaced = FileLock::tryLock(to, FileLock::Kind::kExclusive);
    if (!replaced.locked())
      throw MapStoreError(name + ": is in use by another vtr process; not replacing it");
  }
  static std::atomic<int> counter{0};
  const fs::path staging =
      to.string() + ".copying-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  removeWithSidecars(staging);
  try {
    SqliteDb target(staging, SqliteDb::Mode::kCreate);
    sqlite3_backup* backup =
        sqlite3_backup_init(target.handle(), "main", source.state_->db->handle(), "main");
    if (!backup) target.fail("cannot copy " + from.string() + " here");
    const int rc = sqlite3_backup_step(backup, -1);
    sqlite3_backup_finish(backup);
    if (rc != SQLITE_DONE)
      target.check(rc == SQLITE_OK ? SQLITE_ERROR : rc, "copying " + from.string());
    target.exec("PRAGMA journal_mode = DELETE");
    const std::string check = target.queryText("PRAGMA quick_check");
    if (check != "ok") target.fail("the copy is not valid (quick_check: " + check + ")");
  } catch (...) {
    removeWithSidecars(staging);
    throw;
  }
  wal_guard::removeOrphans(to);
  fs::rename(staging, to, ec);
  if (ec) {
    removeWithSidecars(staging);
    throw MapStoreError(name + ": cannot put the copy in place: " + ec.message());
  }
  for (const char* suffix : {"-wal", "-shm", "-journal"}) fs::remove(to.string() + suffix, ec);
}

}  // namespace vtr::map
