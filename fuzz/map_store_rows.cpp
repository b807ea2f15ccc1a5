// Fuzz target: a valid map store (format version 1 or 2, map_fixtures.hpp) with rows changed
// the way a stray write or a buggy tool would change them: a column of a row set to another
// value of any type, a BLOB cut, grown or with a byte changed, a row deleted, a meta row
// added, the version or application id set. The input drives the changes
// (FuzzedDataProvider). The store is then opened read-only and read (readEverything), and may
// be opened for experiences (upgrading a version-1 store) and driven through a repeat pass.
// A damaged store must be refused with a MapStoreError naming the file, never crash.
#include <fuzzer/FuzzedDataProvider.h>
#include <sqlite3.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

#include "fuzz_support.hpp"
#include "map_fixtures.hpp"

namespace {

namespace fs = std::filesystem;

struct Table {
  const char* name;
  const char* key;  ///< a column that picks rows
  std::vector<const char*> columns;
};

const std::array<Table, 5>& tables() {
  static const std::array<Table, 5> t{{
      {"meta", "key", {"key", "value"}},
      {"submaps",
       "id",
       {"id", "path_length_m", "pose_count", "landmark_count", "descriptor_bytes", "plane_method",
        "plane_nx", "plane_ny", "plane_nz", "plane_b", "plane_weighted", "plane_weight_sum",
        "T_m_p", "T_o_m", "poses", "landmark_positions", "landmark_descriptors",
        "landmark_observations"}},
      {"edges", "from_id", {"from_id", "to_id", "T_from_to"}},
      {"passes",
       "id",
       {"id", "kind", "label", "started_utc", "finished_utc", "changes", "direction", "length_m",
        "localized_fraction", "state", "note"}},
      {"experiences",
       "pass_id",
       {"pass_id", "submap_id", "created_utc", "landmark_count", "descriptor_bytes", "first_frame",
        "frame_count", "localized_fraction", "times_selected", "times_contributed", "last_used_utc",
        "landmark_positions", "landmark_descriptors", "landmark_observations"}},
  }};
  return t;
}

const std::array<const char*, 16> kMetaKeys = {
    "format",     "format_version", "rig.fx",       "rig.fy",
    "rig.cx",     "rig.cy",         "rig.baseline", "rig.width",
    "rig.height", "T_v_c",          "feature_type", "descriptor_bytes",
    "config",     "created_utc",    "state",        "completed_utc"};

/// Binds a value of a type the input picks to parameter `index`.
void bindValue(sqlite3_stmt* s, int index, FuzzedDataProvider& in) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  static const std::array<std::int64_t, 8> ints = {
      0,
      -1,
      1,
      2,
      32,
      std::numeric_limits<int>::max() + std::int64_t{1},
      std::numeric_limits<std::int64_t>::max(),
      std::numeric_limits<std::int64_t>::min()};
  static const std::array<double, 8> doubles = {std::nan(""), kInf,   -kInf,      1e308,
                                                -0.0,         5e-324, 1.0 + 1e-9, -1.0};
  switch (in.ConsumeIntegralInRange(0, 6)) {
    case 0:
      sqlite3_bind_int64(s, index, in.PickValueInArray(ints));
      break;
    case 1:
      sqlite3_bind_int64(s, index, in.ConsumeIntegral<std::int64_t>());
      break;
    case 2:
      sqlite3_bind_double(s, index, in.PickValueInArray(doubles));
      break;
    case 3:
      sqlite3_bind_double(s, index, in.ConsumeFloatingPoint<double>());
      break;
    case 4: {
      const std::string text = in.ConsumeRandomLengthString(64);
      sqlite3_bind_text(s, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
      break;
    }
    case 5: {
      const std::vector<std::uint8_t> bytes =
          in.ConsumeBytes<std::uint8_t>(in.ConsumeIntegralInRange<std::size_t>(0, 256));
      sqlite3_bind_blob(s, index, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
      break;
    }
    default:
      sqlite3_bind_null(s, index);
  }
}

/// Runs one statement; its failure (a constraint, a type) just leaves the store as it was.
template <class Bind>
void run(sqlite3* db, const std::string& sql, Bind&& bind) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK) {
    bind(s);
    while (sqlite3_step(s) == SQLITE_ROW) {
    }
  }
  sqlite3_finalize(s);
}

std::string rowOf(const Table& t, int offset) {
  return std::string(" WHERE ") + t.key + " IN (SELECT " + t.key + " FROM " + t.name +
         " ORDER BY " + t.key + " LIMIT 1 OFFSET " + std::to_string(offset) + ")";
}

/// The BLOB of a row changed: cut, grown, or one byte set.
void damageBlob(sqlite3* db, const Table& t, const char* column, int offset,
                FuzzedDataProvider& in) {
  std::vector<std::uint8_t> blob;
  run(db, std::string("SELECT ") + column + " FROM " + t.name + rowOf(t, offset),
      [&](sqlite3_stmt* s) {
        if (sqlite3_step(s) != SQLITE_ROW) return;
        const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(s, 0));
        blob.assign(p, p + sqlite3_column_bytes(s, 0));
        sqlite3_reset(s);
      });
  switch (in.ConsumeIntegralInRange(0, 2)) {
    case 0:
      blob.resize(in.ConsumeIntegralInRange<std::size_t>(0, blob.size()));
      break;
    case 1: {
      const auto more = in.ConsumeBytes<std::uint8_t>(in.ConsumeIntegralInRange(1, 64));
      blob.insert(blob.end(), more.begin(), more.end());
      break;
    }
    default:
      if (!blob.empty())
        blob[in.ConsumeIntegralInRange<std::size_t>(0, blob.size() - 1)] =
            in.ConsumeIntegral<std::uint8_t>();
  }
  run(db, std::string("UPDATE ") + t.name + " SET " + column + " = ?1" + rowOf(t, offset),
      [&](sqlite3_stmt* s) {
        sqlite3_bind_blob(s, 1, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
      });
}

void change(sqlite3* db, FuzzedDataProvider& in) {
  const Table& t = tables()[in.ConsumeIntegralInRange<std::size_t>(0, tables().size() - 1)];
  const char* column = t.columns[in.ConsumeIntegralInRange<std::size_t>(0, t.columns.size() - 1)];
  const int offset = in.ConsumeIntegralInRange(0, 3);
  switch (in.ConsumeIntegralInRange(0, 5)) {
    case 0:
    case 1:
      run(db, std::string("UPDATE ") + t.name + " SET " + column + " = ?1" + rowOf(t, offset),
          [&](sqlite3_stmt* s) { bindValue(s, 1, in); });
      break;
    case 2:
      damageBlob(db, t, column, offset, in);
      break;
    case 3:
      run(db, std::string("DELETE FROM ") + t.name + rowOf(t, offset), [](sqlite3_stmt*) {});
      break;
    case 4:
      run(db, "INSERT OR REPLACE INTO meta (key, value) VALUES (?1, ?2)", [&](sqlite3_stmt* s) {
        const std::string key = in.ConsumeBool() ? std::string(in.PickValueInArray(kMetaKeys))
                                                 : in.ConsumeRandomLengthString(16);
        sqlite3_bind_text(s, 1, key.data(), static_cast<int>(key.size()), SQLITE_TRANSIENT);
        bindValue(s, 2, in);
      });
      break;
    default:
      run(db,
          std::string(in.ConsumeBool() ? "PRAGMA user_version = " : "PRAGMA application_id = ") +
              std::to_string(in.ConsumeIntegralInRange(-1, 3) +
                             (in.ConsumeBool() ? 0 : vtr::map::kMapApplicationId)),
          [](sqlite3_stmt*) {});
  }
}

// The two fixture stores' bytes, made once. Each input starts from a fresh copy, written
// with a stream (std::filesystem::copy_file gives up on EINTR, which libFuzzer's timer
// signal causes now and then).
const std::string& fixtureBytes(int version) {
  auto make = [](int v) {
    const fs::path file = vtr::fuzz::scratchDir() / ("fixture-v" + std::to_string(v) + ".vtrmap");
    vtr::fuzz::makeFixtureStore(file, v, 1024);
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  static const std::string v1 = make(1), v2 = make(2);
  return version == 1 ? v1 : v2;
}

void repeatPass(const fs::path& file) {
  vtr::map::MapStore store = vtr::map::MapStore::openForExperiences(file);
  vtr::fuzz::readEverything(store);
  const vtr::map::PassId pass = store.beginPass({});
  for (const vtr::map::SubmapInfo& info : store.listSubmaps())
    store.appendExperience(vtr::fuzz::fixtureExperience(info.id, pass));
  store.recordUse(vtr::map::SubmapId{1}, vtr::map::PassId{2}, true);
  store.finishPass(pass, {1.0, 0.5});
  vtr::fuzz::readEverything(store);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const fs::path file =
      vtr::fuzz::writeScratchFile("store.vtrmap", fixtureBytes(in.ConsumeBool() ? 1 : 2));
  sqlite3* db = nullptr;
  if (sqlite3_open(file.c_str(), &db) != SQLITE_OK) vtr::fuzz::finding("cannot open the copy");
  sqlite3_exec(db, "PRAGMA ignore_check_constraints = ON", nullptr, nullptr, nullptr);
  for (int n = in.ConsumeIntegralInRange(1, 4); n > 0; --n) change(db, in);
  sqlite3_close(db);
  const bool repeat = in.ConsumeBool();
  vtr::fuzz::readsOrRefuses<vtr::map::MapStoreError>(
      [&] { vtr::fuzz::readEverything(vtr::map::MapStore::open(file)); }, file.string());
  if (repeat)
    vtr::fuzz::readsOrRefuses<vtr::map::MapStoreError>([&] { repeatPass(file); }, file.string());
  return 0;
}
