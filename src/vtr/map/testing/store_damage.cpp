#include "vtr/map/testing/store_damage.hpp"

#include <sqlite3.h>

#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtr::map::testing {

void putNanInLandmarks(const std::filesystem::path& store, SubmapId id) {
  sqlite3* db = nullptr;
  if (sqlite3_open(store.c_str(), &db) != SQLITE_OK) {
    sqlite3_close(db);
    throw std::runtime_error("cannot open " + store.string());
  }
  std::vector<unsigned char> blob;
  sqlite3_stmt* select = nullptr;
  sqlite3_prepare_v2(db, "SELECT landmark_positions FROM submaps WHERE id = ?1", -1, &select,
                     nullptr);
  sqlite3_bind_int64(select, 1, id.value);
  if (sqlite3_step(select) == SQLITE_ROW) {
    const auto* data = static_cast<const unsigned char*>(sqlite3_column_blob(select, 0));
    blob.assign(data, data + sqlite3_column_bytes(select, 0));
  }
  sqlite3_finalize(select);
  if (blob.size() < sizeof(float)) {
    sqlite3_close(db);
    throw std::runtime_error(store.string() + ": submap " + std::to_string(id.value) +
                             " is missing or has no landmarks");
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(blob.data(), &nan, sizeof nan);
  sqlite3_stmt* update = nullptr;
  sqlite3_prepare_v2(db, "UPDATE submaps SET landmark_positions = ?1 WHERE id = ?2", -1, &update,
                     nullptr);
  sqlite3_bind_blob(update, 1, blob.data(), static_cast<int>(blob.size()), SQLITE_STATIC);
  sqlite3_bind_int64(update, 2, id.value);
  const int rc = sqlite3_step(update);
  sqlite3_finalize(update);
  sqlite3_close(db);
  if (rc != SQLITE_DONE) throw std::runtime_error("cannot update " + store.string());
}

}  // namespace vtr::map::testing
