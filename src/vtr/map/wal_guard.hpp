#pragma once
// Keeps a store from ever reading a write-ahead log that is not its own (MapStore,
// docs/map-format.md "Sidecar files"). SQLite replays any FILE-wal it finds beside FILE: left
// by a killed teach whose FILE was then deleted, such a log would be replayed into the next
// route of that name. So:
//  * a new store's name is cleared of sidecars before its file appears (removeOrphans);
//  * a store that goes to WAL mode first writes a fresh token into its main file (begin,
//    in rollback mode, so the main file itself holds it), and every transaction it commits
//    in WAL mode writes it again (touch), so the newest copy of that page is in the WAL;
//  * opening, a WAL beside a file is refused unless the file is in WAL mode (its header) and
//    the token read with the WAL equals the token of the main file alone (checkSidecars).
#include <filesystem>
#include <string>

#include "vtr/map/sqlite_db.hpp"

namespace vtr::map::wal_guard {

/// Removes FILE-wal, FILE-shm and FILE-journal when FILE does not exist (orphans of a file
/// deleted or renamed by hand): they belong to no store.
void removeOrphans(const std::filesystem::path& file);

/// Before `db` switches to WAL mode (still in rollback mode): stores and returns a new token.
std::string begin(SqliteDb& db);

/// Inside a write transaction in WAL mode: writes the token again. No-op for an empty token.
void touch(SqliteDb& db, const std::string& token);

/// Throws MapStoreError naming the files when a non-empty FILE-wal beside `file` is not its
/// own: `file` is not in WAL mode, or the WAL holds another store's token. A store made before
/// tokens (no token in its main file) is not checked beyond its header.
void checkSidecars(const std::filesystem::path& file);

}  // namespace vtr::map::wal_guard
