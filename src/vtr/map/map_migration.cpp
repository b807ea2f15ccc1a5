#include "vtr/map/map_migration.hpp"

#include <sqlite3.h>

#include <Eigen/Core>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "vtr/map/experience_table.hpp"
#include "vtr/map/map_store_error.hpp"
#include "vtr/map/submap_codec.hpp"

namespace vtr::map::migration {
namespace {

struct PoseSample {
  Eigen::Vector3d r_p_v;
  std::int64_t frame_index = 0;
};

/// The positions and frame indices of a `poses` BLOB (docs/map-format.md); empty when its
/// size is not a whole number of poses.
std::vector<PoseSample> poseSamples(std::span<const std::uint8_t> blob) {
  std::vector<PoseSample> out;
  if (blob.size() % kPoseRecordBytes != 0) return out;
  for (std::size_t at = 0; at < blob.size(); at += kPoseRecordBytes) {
    PoseSample& p = out.emplace_back();
    double r[3];
    std::memcpy(r, blob.data() + at + 9 * 8, sizeof(r));
    p.r_p_v = Eigen::Vector3d(r[0], r[1], r[2]);
    std::memcpy(&p.frame_index, blob.data() + at + 13 * 8, 8);
  }
  return out;
}

/// Path along `poses` up to the pose with frame index `until` (all of it when none).
double pathUntil(const std::vector<PoseSample>& poses, std::int64_t until) {
  double length = 0.0;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    if (poses[k - 1].frame_index >= until) break;
    const double step = (poses[k].r_p_v - poses[k - 1].r_p_v).norm();
    if (std::isfinite(step)) length += step;
  }
  return length;
}

}  // namespace

PassInfo teachPass(const MapMetadata& metadata, double length_m) {
  PassInfo p;
  p.id = kTeachPass;
  p.kind = PassKind::kTeach;
  p.label = "teach";
  p.started_utc = metadata.created_utc;
  p.finished_utc = metadata.completed_utc;
  p.direction = PassDirection::kForward;
  p.length_m = length_m;
  p.localized_fraction = 1.0;
  p.state = metadata.state == "complete" ? PassState::kFinished : PassState::kRunning;
  return p;
}

double teachLengthM(SqliteDb& db) {
  SqliteStatement select(db, "SELECT poses FROM submaps ORDER BY id");
  std::vector<std::vector<PoseSample>> submaps;
  while (select.step()) submaps.push_back(poseSamples(select.columnBlob(0)));
  double length = 0.0;
  for (std::size_t i = 0; i < submaps.size(); ++i) {
    const bool has_next = i + 1 < submaps.size() && !submaps[i + 1].empty();
    length += pathUntil(submaps[i], has_next ? submaps[i + 1].front().frame_index
                                             : std::numeric_limits<std::int64_t>::max());
  }
  return length;
}

bool upgradeToVersion2(SqliteDb& db, const MapMetadata& metadata) {
  db.exec("BEGIN IMMEDIATE");
  try {
    // Checked again under the write lock: another process may have upgraded it meanwhile.
    if (db.queryInt("PRAGMA user_version") != 1) {
      db.exec("ROLLBACK");
      return false;
    }
    db.exec(experience_table::createSql());
    experience_table::insertPass(db, teachPass(metadata, teachLengthM(db)));
    db.exec("UPDATE meta SET value = '2' WHERE key = 'format_version'");
    db.exec("PRAGMA user_version = 2");
    db.exec("COMMIT");
    return true;
  } catch (const MapStoreError& e) {
    sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
    throw MapStoreError(std::string(e.what()) +
                        " (upgrading from format version 1 to 2; rolled back, the file is "
                        "unchanged)");
  }
}

}  // namespace vtr::map::migration
