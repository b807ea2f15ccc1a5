#pragma once
// The store's schema (version kMapFormatVersion) and the checks made when a
// store is opened. Internal to MapStore; docs/map-format.md documents it.
#include <filesystem>

#include "vtr/map/map_metadata.hpp"
#include "vtr/map/sqlite_db.hpp"

namespace vtr::map::schema {

/// Creates the tables and sets application_id and user_version ; call inside a transaction.
void createTables(SqliteDb& db);

/// Throws MapStoreError when `file` is missing, empty, not an SQLite database or
/// shorter than its header says (truncated).
void checkFileHeader(const std::filesystem::path& file);

/// Throws MapStoreError when the database is not ours, of another version,
/// missing a table, or fails SQLite's quick_check.
void checkIdentity(SqliteDb& db);

MapMetadata readMetadata(SqliteDb& db);
void writeMetadata(SqliteDb& db, const MapMetadata& metadata);

}  // namespace vtr::map::schema
