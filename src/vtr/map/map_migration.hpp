#pragma once
// Upgrading a store in place from format version 1 (meta, submaps, edges) to version 2
// (adds passes and experiences), and the teach pass row both versions share. Internal to
// MapStore; docs/map-format.md describes the migration.
#include "vtr/map/experience.hpp"
#include "vtr/map/map_metadata.hpp"
#include "vtr/map/sqlite_db.hpp"

namespace vtr::map::migration {

/// The teach pass (pass 1) of a store with `metadata`: finished when the teach is complete,
/// else running; `length_m` along its reference path.
PassInfo teachPass(const MapMetadata& metadata, double length_m);

/// The teach's length along the stored reference paths: per submap (by id) the path up to
/// the first reference pose of the next submap (the overlap counted once), all of the last.
/// Malformed pose BLOBs count 0 (loadSubmap reports them).
double teachLengthM(SqliteDb& db);

/// Upgrades an open version-1 store to version 2 in one transaction: creates the passes
/// and experiences tables, inserts the teach pass, sets format_version and user_version
/// to 2. Returns false (and changes nothing) when the store is already version 2. On any
/// failure it rolls back, leaving the file as it was, and throws MapStoreError.
bool upgradeToVersion2(SqliteDb& db, const MapMetadata& metadata);

}  // namespace vtr::map::migration
