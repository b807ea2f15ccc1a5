#pragma once
// The store's schema (version kMapFormatVersion) and the checks made when a
// store is opened. Internal to MapStore; docs/map-format.md documents it.
// Version 1: meta, submaps, edges. Version 2 adds passes and experiences
// (experience_table.hpp); map_migration.hpp upgrades a version-1 store.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "vtr/map/map_metadata.hpp"
#include "vtr/map/sqlite_db.hpp"

namespace vtr::map::schema {

/// Creates the tables of kMapFormatVersion and sets application_id and user_version; call
/// inside a transaction.
void createTables(SqliteDb& db);

/// The oldest format version this build opens (read-only, or upgraded for writing).
inline constexpr int kOldestReadableVersion = 1;

/// Throws MapStoreError when `file` is missing, empty or not an SQLite database. Whether it
/// is whole is SQLite's to judge (checkIdentity), WAL included.
void checkFileHeader(const std::filesystem::path& file);

/// Why SQLite may refuse `file`: "is truncated (N bytes, its header says M)" when it is
/// shorter than its header says and no WAL or rollback journal beside it holds the rest.
std::optional<std::string> truncation(const std::filesystem::path& file);

/// Throws MapStoreError when the database is not ours, of a version this build does not
/// read, missing a table of its version, or fails SQLite's quick_check. Returns the
/// version (kOldestReadableVersion to kMapFormatVersion).
int checkIdentity(SqliteDb& db);

/// Throws MapStoreError naming the version when this build does not read `version`.
void checkVersion(SqliteDb& db, std::int64_t version);

/// The metadata rows; throws MapStoreError when they are not a vtr map's of format `version`
/// (the meta format_version row must repeat the schema's user_version).
MapMetadata readMetadata(SqliteDb& db, int version);
void writeMetadata(SqliteDb& db, const MapMetadata& metadata);

}  // namespace vtr::map::schema
