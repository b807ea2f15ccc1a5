#include "vtr/map/map_schema.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "vtr/map/experience_table.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/map/submap_table.hpp"

namespace vtr::map::schema {
namespace {

constexpr const char* kMetaTable = R"sql(
CREATE TABLE meta (
  key   TEXT PRIMARY KEY NOT NULL,
  value TEXT NOT NULL
) WITHOUT ROWID;
)sql";

constexpr const char* kEdgeTable = R"sql(
CREATE TABLE edges (
  from_id   INTEGER NOT NULL REFERENCES submaps(id),
  to_id     INTEGER NOT NULL REFERENCES submaps(id),
  T_from_to BLOB    NOT NULL,
  PRIMARY KEY (from_id, to_id)
) WITHOUT ROWID;
CREATE INDEX edges_by_to ON edges(to_id);
)sql";

std::uint32_t bigEndian32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

/// A non-empty FILE-wal or FILE-journal beside the store.
bool hasSidecar(const std::filesystem::path& file, const char* suffix) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file.string() + suffix, ec);
  return !ec && size > 0;
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& problem) {
  throw MapStoreError("map store " + file.string() + ": " + problem);
}

}  // namespace

void createTables(SqliteDb& db) {
  db.exec("PRAGMA application_id = " + std::to_string(kMapApplicationId));
  db.exec("PRAGMA user_version = " + std::to_string(kMapFormatVersion));
  db.exec(kMetaTable);
  db.exec(createSubmapTableSql());
  db.exec(kEdgeTable);
  db.exec(experience_table::createSql());
}

void checkFileHeader(const std::filesystem::path& file) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(file, ec);
  if (ec) fail(file, "cannot be read: " + ec.message());  // a symlink loop, a folder denied
  if (!exists) {
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(file, ec)))
      fail(file, "is a symbolic link to " + std::filesystem::read_symlink(file, ec).string() +
                     ", which does not exist");
    fail(file, "does not exist");
  }
  if (!std::filesystem::is_regular_file(file, ec)) fail(file, "is not a regular file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) fail(file, "cannot read its size: " + ec.message());
  if (size == 0) fail(file, "is empty (not a vtr map store)");
  unsigned char header[100] = {};
  std::ifstream in(file, std::ios::binary);
  in.read(reinterpret_cast<char*>(header), sizeof(header));
  if (!in || std::memcmp(header, "SQLite format 3", 16) != 0)
    fail(file, "is not a vtr map store (not an SQLite database)");
}

std::optional<std::string> truncation(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  unsigned char header[100] = {};
  std::ifstream in(file, std::ios::binary);
  in.read(reinterpret_cast<char*>(header), sizeof(header));
  if (ec || !in) return std::nullopt;
  std::uint32_t page_size = (std::uint32_t{header[16]} << 8) | header[17];
  if (page_size == 1) page_size = 65536;
  const std::uint32_t pages = bigEndian32(header + 28);
  // The in-header page count is valid when "version-valid-for" equals the change counter.
  const bool count_valid = bigEndian32(header + 92) == bigEndian32(header + 24) && pages > 0;
  const std::uint64_t expected = std::uint64_t{pages} * page_size;
  // A write killed mid-checkpoint (WAL) or mid-commit (rollback journal), or a checkpoint
  // that hit a full disk, leaves a header ahead of the file's end with the rest in the WAL or
  // the journal: not truncated.
  if (!count_valid || size >= expected || hasSidecar(file, "-wal") || hasSidecar(file, "-journal"))
    return std::nullopt;
  return "is truncated (" + std::to_string(size) + " bytes, its header says " +
         std::to_string(expected) + ")";
}

int checkIdentity(SqliteDb& db) {
  const std::int64_t app = db.queryInt("PRAGMA application_id");
  if (app != kMapApplicationId) {
    char text[64];
    std::snprintf(text, sizeof(text), "0x%08llx", static_cast<unsigned long long>(app));
    db.fail(std::string("is not a vtr map store (application_id ") + text +
            ", expected 0x76747231)");
  }
  const std::int64_t version = db.queryInt("PRAGMA user_version");
  checkVersion(db, version);
  const std::string check = db.queryText("PRAGMA quick_check");
  if (check != "ok") db.fail("is corrupt (quick_check: " + check + ")");
  std::vector<std::string> tables = {"meta", "submaps", "edges"};
  if (version >= 2) tables.insert(tables.end(), {"passes", "experiences"});
  for (const std::string& table : tables) {
    const std::int64_t found = db.queryInt(
        "SELECT count(*) FROM sqlite_master WHERE type='table' AND name='" + table + "'");
    if (found != 1) db.fail("has no table '" + table + "'");
  }
  return static_cast<int>(version);
}

void checkVersion(SqliteDb& db, std::int64_t version) {
  const std::string readable = "versions " + std::to_string(kOldestReadableVersion) + " to " +
                               std::to_string(kMapFormatVersion);
  if (version > kMapFormatVersion)
    db.fail("has map format version " + std::to_string(version) +
            ", newer than this build reads (" + readable + "): open it with a newer vtr");
  if (version < kOldestReadableVersion)
    db.fail("has map format version " + std::to_string(version) + ", this build reads " + readable);
}

MapMetadata readMetadata(SqliteDb& db, int version) {
  std::map<std::string, std::string> rows;
  SqliteStatement select(db, "SELECT key, value FROM meta");
  while (select.step()) rows[select.columnText(0)] = select.columnText(1);
  if (rows["format"] != "vtr-map") db.fail("meta table has no format = 'vtr-map' row");
  if (rows["format_version"] != std::to_string(version))
    db.fail("meta format_version is '" + rows["format_version"] +
            "' but the schema is map format version " + std::to_string(version) +
            " (user_version); the two must agree");
  try {
    return fromKeyValues(rows);
  } catch (const std::invalid_argument& e) {
    db.fail(e.what());
  }
}

void writeMetadata(SqliteDb& db, const MapMetadata& metadata) {
  SqliteStatement insert(db, "INSERT OR REPLACE INTO meta (key, value) VALUES (?1, ?2)");
  auto rows = toKeyValues(metadata);
  rows["format"] = "vtr-map";
  rows["format_version"] = std::to_string(kMapFormatVersion);
  for (const auto& [key, value] : rows) {
    insert.bind(1, key);
    insert.bind(2, value);
    insert.run();
  }
}

}  // namespace vtr::map::schema
