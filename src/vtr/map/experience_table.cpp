#include "vtr/map/experience_table.hpp"

#include <cmath>
#include <stdexcept>

namespace vtr::map::experience_table {
namespace {

constexpr const char* kCreate = R"sql(
CREATE TABLE passes (
  id                 INTEGER PRIMARY KEY,
  kind               TEXT    NOT NULL CHECK (kind IN ('teach', 'repeat')),
  label              TEXT    NOT NULL,
  started_utc        TEXT    NOT NULL,
  finished_utc       TEXT    NOT NULL,
  changes            TEXT    NOT NULL,
  direction          TEXT    NOT NULL CHECK (direction IN ('forward', 'reverse')),
  length_m           REAL    NOT NULL,
  localized_fraction REAL    NOT NULL,
  state              TEXT    NOT NULL CHECK (state IN ('running', 'finished', 'aborted')),
  note               TEXT    NOT NULL
);
CREATE TABLE experiences (
  pass_id               INTEGER NOT NULL REFERENCES passes(id),
  submap_id             INTEGER NOT NULL REFERENCES submaps(id),
  created_utc           TEXT    NOT NULL,
  landmark_count        INTEGER NOT NULL,
  descriptor_bytes      INTEGER NOT NULL,
  first_frame           INTEGER NOT NULL,
  frame_count           INTEGER NOT NULL,
  localized_fraction    REAL    NOT NULL,
  times_selected        INTEGER NOT NULL,
  times_contributed     INTEGER NOT NULL,
  last_used_utc         TEXT    NOT NULL,
  landmark_positions    BLOB    NOT NULL,
  landmark_descriptors  BLOB    NOT NULL,
  landmark_observations BLOB    NOT NULL,
  PRIMARY KEY (pass_id, submap_id)
);
CREATE INDEX experiences_by_submap ON experiences(submap_id);
)sql";

constexpr const char* kPassColumns =
    "id, kind, label, started_utc, finished_utc, changes, direction, length_m, "
    "localized_fraction, state, note";

constexpr const char* kInfoColumns =
    "pass_id, submap_id, created_utc, landmark_count, first_frame, frame_count, "
    "localized_fraction, times_selected, times_contributed, last_used_utc, "
    "length(landmark_positions) + length(landmark_descriptors) + length(landmark_observations)";

constexpr const char* kExperienceColumns =
    "pass_id, submap_id, created_utc, landmark_count, first_frame, frame_count, "
    "localized_fraction, times_selected, times_contributed, last_used_utc, descriptor_bytes, "
    "landmark_positions, landmark_descriptors, landmark_observations";

bool isFraction(double f) { return std::isfinite(f) && f >= 0.0 && f <= 1.0; }

PassInfo readPass(SqliteDb& db, const SqliteStatement& s) {
  PassInfo p;
  p.id = PassId{s.columnInt(0)};
  const std::string what = "pass " + std::to_string(p.id.value) + ": ";
  const auto kind = parsePassKind(s.columnText(1));
  const auto direction = parsePassDirection(s.columnText(6));
  const auto state = parsePassState(s.columnText(9));
  if (!kind) db.fail(what + "kind is '" + s.columnText(1) + "'");
  if (!direction) db.fail(what + "direction is '" + s.columnText(6) + "'");
  if (!state) db.fail(what + "state is '" + s.columnText(9) + "'");
  p.kind = *kind;
  p.label = s.columnText(2);
  p.started_utc = s.columnText(3);
  p.finished_utc = s.columnText(4);
  p.changes = s.columnText(5);
  p.direction = *direction;
  p.length_m = s.columnDouble(7);
  p.localized_fraction = s.columnDouble(8);
  p.state = *state;
  p.note = s.columnText(10);
  if (!std::isfinite(p.length_m) || p.length_m < 0.0) db.fail(what + "length_m is invalid");
  if (!isFraction(p.localized_fraction)) db.fail(what + "localized_fraction is not in [0, 1]");
  return p;
}

/// Columns 0-9 of kInfoColumns / kExperienceColumns.
void readInfo(const SqliteStatement& s, ExperienceInfo& e) {
  e.pass = PassId{s.columnInt(0)};
  e.submap = SubmapId{s.columnInt(1)};
  e.created_utc = s.columnText(2);
  e.landmark_count = s.columnInt(3);
  e.first_frame = s.columnInt(4);
  e.frame_count = s.columnInt(5);
  e.localized_fraction = s.columnDouble(6);
  e.usage.times_selected = s.columnInt(7);
  e.usage.times_contributed = s.columnInt(8);
  e.usage.last_used_utc = s.columnText(9);
}

SubmapExperience readExperience(const SqliteStatement& s, int descriptor_bytes) {
  ExperienceInfo info;
  readInfo(s, info);
  if (info.frame_count < 0) throw std::invalid_argument("frame_count is negative");
  if (!isFraction(info.localized_fraction))
    throw std::invalid_argument("localized_fraction is not in [0, 1]");
  const LandmarkRecord record{info.landmark_count, s.columnInt(10), s.columnBlob(11),
                              s.columnBlob(12), s.columnBlob(13)};
  if (record.landmark_count > 0 && record.descriptor_bytes != descriptor_bytes)
    throw std::invalid_argument("descriptor_bytes differs from the store's");
  DecodedLandmarks d = decodeLandmarks(record);
  SubmapExperience e;
  e.pass = info.pass;
  e.submap = info.submap;
  e.created_utc = info.created_utc;
  e.landmarks_m = std::move(d.landmarks_m);
  e.descriptors = std::move(d.descriptors);
  e.observations = std::move(d.observations);
  e.first_frame = info.first_frame;
  e.frame_count = info.frame_count;
  e.localized_fraction = info.localized_fraction;
  e.usage = info.usage;
  return e;
}

}  // namespace

const char* createSql() { return kCreate; }

PassId insertPass(SqliteDb& db, const PassInfo& p) {
  SqliteStatement insert(db, std::string("INSERT INTO passes (") + kPassColumns +
                                 ") VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
  // NULL for an unset id: SQLite assigns max(id) + 1; passes are never deleted.
  if (p.id.value > 0) insert.bind(1, p.id.value);
  insert.bind(2, std::string(toString(p.kind)));
  insert.bind(3, p.label);
  insert.bind(4, p.started_utc);
  insert.bind(5, p.finished_utc);
  insert.bind(6, p.changes);
  insert.bind(7, std::string(toString(p.direction)));
  insert.bind(8, p.length_m);
  insert.bind(9, p.localized_fraction);
  insert.bind(10, std::string(toString(p.state)));
  insert.bind(11, p.note);
  insert.run();
  return PassId{db.queryInt("SELECT last_insert_rowid()")};
}

void updatePass(SqliteDb& db, const PassInfo& p) {
  SqliteStatement update(db,
                         "UPDATE passes SET finished_utc = ?2, length_m = ?3, "
                         "localized_fraction = ?4, state = ?5, note = ?6 WHERE id = ?1");
  update.bind(1, p.id.value);
  update.bind(2, p.finished_utc);
  update.bind(3, p.length_m);
  update.bind(4, p.localized_fraction);
  update.bind(5, std::string(toString(p.state)));
  update.bind(6, p.note);
  update.run();
}

std::vector<PassInfo> selectPasses(SqliteDb& db) {
  SqliteStatement select(db, std::string("SELECT ") + kPassColumns + " FROM passes ORDER BY id");
  std::vector<PassInfo> out;
  while (select.step()) out.push_back(readPass(db, select));
  return out;
}

std::optional<PassInfo> selectPass(SqliteDb& db, PassId id) {
  SqliteStatement select(db, std::string("SELECT ") + kPassColumns + " FROM passes WHERE id = ?1");
  select.bind(1, id.value);
  if (!select.step()) return std::nullopt;
  return readPass(db, select);
}

void insertExperience(SqliteDb& db, const SubmapExperience& e, int descriptor_bytes,
                      const LandmarkBlobs& blobs) {
  SqliteStatement insert(db, std::string("INSERT INTO experiences (") + kExperienceColumns +
                                 ") VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, 0, 0, '', ?8, ?9, ?10, "
                                 "?11)");
  insert.bind(1, e.pass.value);
  insert.bind(2, e.submap.value);
  insert.bind(3, e.created_utc);
  insert.bind(4, static_cast<std::int64_t>(e.landmarkCount()));
  insert.bind(5, e.first_frame);
  insert.bind(6, e.frame_count);
  insert.bind(7, e.localized_fraction);
  insert.bind(8, static_cast<std::int64_t>(descriptor_bytes));
  insert.bind(9, std::span<const std::uint8_t>(blobs.positions));
  insert.bind(10, std::span<const std::uint8_t>(blobs.descriptors));
  insert.bind(11, std::span<const std::uint8_t>(blobs.observations));
  insert.run();
}

void deleteExperience(SqliteDb& db, SubmapId submap, PassId pass) {
  SqliteStatement erase(db, "DELETE FROM experiences WHERE submap_id = ?1 AND pass_id = ?2");
  erase.bind(1, submap.value);
  erase.bind(2, pass.value);
  erase.run();
}

std::vector<ExperienceInfo> selectInfos(SqliteDb& db, std::optional<SubmapId> submap) {
  SqliteStatement select(db, std::string("SELECT ") + kInfoColumns + " FROM experiences" +
                                 (submap ? " WHERE submap_id = ?1" : "") +
                                 " ORDER BY submap_id, pass_id DESC");
  if (submap) select.bind(1, submap->value);
  std::vector<ExperienceInfo> out;
  while (select.step()) {
    ExperienceInfo& e = out.emplace_back();
    readInfo(select, e);
    e.bytes = select.columnInt(10);
  }
  return out;
}

std::vector<SubmapExperience> selectExperiences(SqliteDb& db, SubmapId submap,
                                                std::optional<PassId> pass, int descriptor_bytes) {
  SqliteStatement select(db, std::string("SELECT ") + kExperienceColumns +
                                 " FROM experiences WHERE submap_id = ?1" +
                                 (pass ? " AND pass_id = ?2" : "") + " ORDER BY pass_id DESC");
  select.bind(1, submap.value);
  if (pass) select.bind(2, pass->value);
  std::vector<SubmapExperience> out;
  while (select.step()) {
    try {
      out.push_back(readExperience(select, descriptor_bytes));
    } catch (const std::invalid_argument& e) {
      const std::string what = "submap " + std::to_string(submap.value) + ": experience of pass " +
                               std::to_string(select.columnInt(0)) + ": " + e.what();
      select.reset();
      db.fail(what);
    }
  }
  return out;
}

bool addUse(SqliteDb& db, const ExperienceUse& use, const std::string& now_utc) {
  SqliteStatement update(db,
                         "UPDATE experiences SET times_selected = times_selected + 1, "
                         "times_contributed = times_contributed + ?3, last_used_utc = ?4 "
                         "WHERE submap_id = ?1 AND pass_id = ?2");
  update.bind(1, use.submap.value);
  update.bind(2, use.pass.value);
  update.bind(3, static_cast<std::int64_t>(use.contributed ? 1 : 0));
  update.bind(4, now_utc);
  update.run();
  return db.queryInt("SELECT changes()") > 0;
}

}  // namespace vtr::map::experience_table
