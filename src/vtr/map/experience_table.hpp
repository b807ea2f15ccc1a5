#pragma once
// The `passes` and `experiences` tables of format version 2 (docs/map-format.md): their SQL
// and the reading and writing of their rows. Internal to MapStore; every function runs on
// the caller's connection (and inside the caller's transaction when it writes). Rows read
// back are checked: a bad one throws MapStoreError naming the file, the row and the column.
#include <optional>
#include <string>
#include <vector>

#include "vtr/map/experience.hpp"
#include "vtr/map/sqlite_db.hpp"
#include "vtr/map/submap_codec.hpp"

namespace vtr::map::experience_table {

/// CREATE TABLE passes, CREATE TABLE experiences and its index by submap.
const char* createSql();

/// Inserts `pass` (its id when set, else the next one) and returns the id.
PassId insertPass(SqliteDb& db, const PassInfo& pass);
/// Rewrites the mutable columns of an existing pass (finished_utc, length, localized
/// fraction, state, note).
void updatePass(SqliteDb& db, const PassInfo& pass);
std::vector<PassInfo> selectPasses(SqliteDb& db);
std::optional<PassInfo> selectPass(SqliteDb& db, PassId id);

/// Inserts one experience row; `blobs` are its encoded landmarks.
void insertExperience(SqliteDb& db, const SubmapExperience& experience, int descriptor_bytes,
                      const LandmarkBlobs& blobs);
void deleteExperience(SqliteDb& db, SubmapId submap, PassId pass);
/// Rows without BLOBs: of one submap, or of every submap when `submap` is empty; by submap,
/// then newest (highest pass id) first.
std::vector<ExperienceInfo> selectInfos(SqliteDb& db, std::optional<SubmapId> submap);
/// Full rows of one submap, newest first, or the one of `pass` when given; checked against
/// `descriptor_bytes`.
std::vector<SubmapExperience> selectExperiences(SqliteDb& db, SubmapId submap,
                                                std::optional<PassId> pass, int descriptor_bytes);
/// Adds one use to an experience; false when there is no such experience.
bool addUse(SqliteDb& db, const ExperienceUse& use, const std::string& now_utc);

}  // namespace vtr::map::experience_table
