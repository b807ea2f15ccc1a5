// MapStore: passes and experiences (format version 2). The teach and submap calls are in
// map_store.cpp.
#include <sqlite3.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "vtr/map/experience_table.hpp"
#include "vtr/map/map_migration.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/map/map_store_state.hpp"
#include "vtr/map/submap_codec.hpp"
#include "vtr/map/wal_guard.hpp"

namespace vtr::map {
namespace {

bool isFraction(double f) { return std::isfinite(f) && f >= 0.0 && f <= 1.0; }

std::string experienceName(const SubmapExperience& e) {
  return "experience of pass " + std::to_string(e.pass.value) + " in submap " +
         std::to_string(e.submap.value);
}

/// WAL while a pass writes (readers in other processes are not blocked), a single file
/// again after it. Best effort both ways: the switch needs the file to itself, and with
/// another connection open it fails and the store keeps its mode, which is as crash-safe.
void setWal(SqliteDb& db, bool wal) {
  sqlite3_exec(db.handle(),
               wal ? "PRAGMA journal_mode = WAL"
                   : "PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode = DELETE",
               nullptr, nullptr, nullptr);
}

/// The running repeat pass `id`; throws naming `what` otherwise.
PassInfo runningPass(SqliteDb& db, PassId id, const std::string& what) {
  const std::optional<PassInfo> pass = experience_table::selectPass(db, id);
  const std::string name = "pass " + std::to_string(id.value);
  if (!pass) db.fail("cannot " + what + ": there is no " + name);
  if (pass->kind != PassKind::kRepeat) db.fail("cannot " + what + ": " + name + " is the teach");
  if (pass->state != PassState::kRunning)
    db.fail("cannot " + what + ": " + name + " is " + toString(pass->state));
  return *pass;
}

/// Drops the least useful experiences of the submap beyond `cap`, never `keep`.
std::vector<PassId> dropBeyondCap(SqliteDb& db, SubmapId submap, PassId keep, int cap) {
  std::vector<ExperienceInfo> others = experience_table::selectInfos(db, submap);
  std::erase_if(others, [&](const ExperienceInfo& e) { return e.pass == keep; });
  std::vector<PassId> dropped;
  while (static_cast<int>(others.size()) + 1 > cap) {
    const std::optional<PassId> worst = leastUseful(others);
    if (!worst) break;
    experience_table::deleteExperience(db, submap, *worst);
    std::erase_if(others, [&](const ExperienceInfo& e) { return e.pass == *worst; });
    dropped.push_back(*worst);
  }
  return dropped;
}

/// Encoded landmarks of `e`, checked as the store will read them back.
LandmarkBlobs encodeChecked(const SqliteDb& db, const SubmapExperience& e, int descriptor_bytes) {
  const std::string what = "cannot store " + experienceName(e) + ": ";
  if (e.pass == kTeachPass) db.fail(what + "the teach's landmarks are the submap's own");
  if (e.landmarkCount() > 0 && e.descriptors.cols != descriptor_bytes)
    db.fail(what + "descriptors of " + std::to_string(e.descriptors.cols) +
            " bytes, the store holds " + std::to_string(descriptor_bytes));
  if (!isFraction(e.localized_fraction)) db.fail(what + "localized_fraction is not in [0, 1]");
  if (e.frame_count < 0) db.fail(what + "frame_count is negative");
  try {
    LandmarkBlobs blobs = encodeLandmarks(e.landmarks_m, e.descriptors, e.observations);
    decodeLandmarks({static_cast<std::int64_t>(e.landmarkCount()), descriptor_bytes,
                     blobs.positions, blobs.descriptors, blobs.observations});
    return blobs;
  } catch (const std::invalid_argument& error) {
    db.fail(what + error.what());
  }
}

}  // namespace

PassId MapStore::beginPass(PassInfo pass) {
  const std::lock_guard lock(state_->mutex);
  SqliteDb& db = *state_->db;
  state_->requireWritable("begin a pass");
  if (pass.kind != PassKind::kRepeat)
    db.fail("cannot begin a teach pass: a route has one, pass 1, made with the store");
  pass.id = PassId{};
  pass.state = PassState::kRunning;
  if (pass.started_utc.empty()) pass.started_utc = utcNow();
  pass.finished_utc.clear();
  pass.note.clear();
  pass.length_m = 0.0;
  pass.localized_fraction = 0.0;
  state_->wal_token = wal_guard::begin(db);
  setWal(db, true);
  PassId id;
  inTransaction(db, [&] {
    wal_guard::touch(db, state_->wal_token);
    id = experience_table::insertPass(db, pass);
  });
  return id;
}

std::vector<PassId> MapStore::appendExperience(const SubmapExperience& experience) {
  const std::lock_guard lock(state_->mutex);
  SqliteDb& db = *state_->db;
  const std::string name = experienceName(experience);
  state_->requireWritable("store " + name);
  const int descriptor_bytes = state_->metadata.descriptor_bytes;
  const LandmarkBlobs blobs = encodeChecked(db, experience, descriptor_bytes);
  SubmapExperience row_of = experience;
  if (row_of.created_utc.empty()) row_of.created_utc = utcNow();
  std::vector<PassId> dropped;
  inTransaction(db, [&] {
    wal_guard::touch(db, state_->wal_token);
    runningPass(db, experience.pass, "store " + name);
    const std::string submap = std::to_string(experience.submap.value);
    if (db.queryInt("SELECT count(*) FROM submaps WHERE id = " + submap) == 0)
      db.fail("cannot store " + name + ": there is no submap " + submap);
    if (db.queryInt("SELECT count(*) FROM experiences WHERE submap_id = " + submap +
                    " AND pass_id = " + std::to_string(experience.pass.value)) > 0)
      db.fail("cannot store " + name + ": it is already stored");
    experience_table::insertExperience(db, row_of, descriptor_bytes, blobs);
    dropped = dropBeyondCap(db, experience.submap, experience.pass,
                            state_->experience_config.max_per_submap);
  });
  return dropped;
}

void MapStore::finishPass(PassId id, const PassSummary& summary) {
  closePass(id, PassState::kFinished, {}, summary);
}

void MapStore::abortPass(PassId id, const std::string& reason, const PassSummary& summary) {
  closePass(id, PassState::kAborted, reason, summary);
}

void MapStore::closePass(PassId id, PassState state, const std::string& reason,
                         const PassSummary& summary) {
  const std::lock_guard lock(state_->mutex);
  SqliteDb& db = *state_->db;
  const std::string what = std::string(state == PassState::kFinished ? "finish" : "abort") +
                           " pass " + std::to_string(id.value);
  state_->requireWritable(what);
  if (!std::isfinite(summary.length_m) || summary.length_m < 0.0)
    db.fail("cannot " + what + ": length_m is invalid");
  if (!isFraction(summary.localized_fraction))
    db.fail("cannot " + what + ": localized_fraction is not in [0, 1]");
  inTransaction(db, [&] {
    wal_guard::touch(db, state_->wal_token);
    PassInfo pass = runningPass(db, id, what);
    pass.state = state;
    pass.finished_utc = utcNow();
    pass.note = reason;
    pass.length_m = summary.length_m;
    pass.localized_fraction = summary.localized_fraction;
    experience_table::updatePass(db, pass);
  });
  setWal(db, false);
}

std::vector<PassInfo> MapStore::listPasses() const {
  const std::lock_guard lock(state_->mutex);
  SqliteDb& db = *state_->db;
  if (state_->format_version < 2)
    return {migration::teachPass(state_->metadata, migration::teachLengthM(db))};
  return experience_table::selectPasses(db);
}

std::vector<SubmapExperience> MapStore::loadExperiences(SubmapId submap) const {
  const std::lock_guard lock(state_->mutex);
  if (state_->format_version < 2) return {};
  return experience_table::selectExperiences(*state_->db, submap, std::nullopt,
                                             state_->metadata.descriptor_bytes);
}

SubmapExperience MapStore::loadExperience(SubmapId submap, PassId pass) const {
  const std::lock_guard lock(state_->mutex);
  std::vector<SubmapExperience> found;
  if (state_->format_version >= 2)
    found = experience_table::selectExperiences(*state_->db, submap, pass,
                                                state_->metadata.descriptor_bytes);
  if (found.empty())
    state_->db->fail("has no experience of pass " + std::to_string(pass.value) + " in submap " +
                     std::to_string(submap.value));
  return std::move(found.front());
}

std::vector<ExperienceInfo> MapStore::listExperiences(SubmapId submap) const {
  const std::lock_guard lock(state_->mutex);
  if (state_->format_version < 2) return {};
  return experience_table::selectInfos(*state_->db, submap);
}

std::vector<ExperienceInfo> MapStore::listExperiences() const {
  const std::lock_guard lock(state_->mutex);
  if (state_->format_version < 2) return {};
  return experience_table::selectInfos(*state_->db, std::nullopt);
}

std::size_t MapStore::recordUse(std::span<const ExperienceUse> uses) {
  const std::lock_guard lock(state_->mutex);
  SqliteDb& db = *state_->db;
  state_->requireWritable("record experience uses");
  std::size_t counted = 0;
  const std::string now = utcNow();
  inTransaction(db, [&] {
    wal_guard::touch(db, state_->wal_token);
    for (const ExperienceUse& use : uses)
      if (use.pass != kTeachPass && experience_table::addUse(db, use, now)) ++counted;
  });
  return counted;
}

void MapStore::recordUse(SubmapId submap, PassId experience, bool contributed) {
  const ExperienceUse use{submap, experience, contributed};
  recordUse(std::span<const ExperienceUse>(&use, 1));
}

}  // namespace vtr::map
