#pragma once
// MapStore's private state, shared by map_store.cpp (teach, submaps) and
// map_store_experiences.cpp (passes, experiences). Internal to MapStore.
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "vtr/map/file_lock.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/map/sqlite_db.hpp"

namespace vtr::map {

struct MapStore::State {
  /// Held by every call that uses the connection or its cached statements: SQLite runs
  /// the connection in multi-thread mode (SQLITE_OPEN_NOMUTEX), which allows one thread
  /// at a time, and loadSubmap() shares two prepared statements between calls.
  std::mutex mutex;
  std::filesystem::path file;  ///< the file written (FILE.replacing while replacing FILE)
  std::optional<std::filesystem::path> replaces;  ///< the route finish() swaps this store into
  /// Declared before db, so released after it closes (file_lock.hpp): held on `file` while a
  /// teach writes it or a repeat stores experiences, and on the replaced route until the swap.
  FileLock lock;
  FileLock replaced_lock;
  std::unique_ptr<SqliteDb> db;
  MapMetadata metadata;
  int format_version = kMapFormatVersion;
  int opened_version = kMapFormatVersion;  ///< before an upgrade by openForExperiences
  bool writable = false;
  /// Written again by every transaction in WAL mode (wal_guard.hpp); empty in rollback mode.
  std::string wal_token;
  std::string checkpoint_problem;  ///< why finish() could not make the store one file
  ExperienceStoreConfig experience_config;
  std::unique_ptr<SqliteStatement> select_submap;
  std::unique_ptr<SqliteStatement> select_edges;

  /// Throws "cannot WHAT: opened read-only" unless writable (for a version-1 store, with
  /// how to upgrade it).
  void requireWritable(const std::string& what) const {
    if (writable) return;
    db->fail("cannot " + what + ": opened read-only" +
             (format_version < 2 ? std::string(" (format version 1: `vtr map upgrade ") +
                                       file.string() + "` or openForExperiences upgrades it)"
                                 : std::string()));
  }
};

}  // namespace vtr::map
