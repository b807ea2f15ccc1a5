#include "vtr/map/wal_guard.hpp"

#include <sqlite3.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <optional>
#include <random>

#include "vtr/map/map_store_error.hpp"

namespace vtr::map::wal_guard {
namespace fs = std::filesystem;

namespace {

constexpr const char* kSelectToken = "SELECT value FROM meta WHERE key = 'wal_token'";

bool nonEmpty(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  return !ec && size > 0;
}

/// Bytes 18 and 19 of the database header: 2 and 2 in WAL mode, 1 and 1 in rollback mode.
bool headerSaysWal(const fs::path& file) {
  std::array<char, 20> header{};
  std::ifstream in(file, std::ios::binary);
  in.read(header.data(), header.size());
  return in && header[18] == 2 && header[19] == 2;
}

std::string newToken() {
  std::random_device random;
  std::uniform_int_distribution<unsigned> byte(0, 255);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string token;
  for (int i = 0; i < 16; ++i) {
    const unsigned b = byte(random);
    token += kHex[b >> 4];
    token += kHex[b & 15];
  }
  return token;
}

/// The token as one connection sees it: empty when there is none, nullopt when the store
/// cannot be read.
std::optional<std::string> readToken(sqlite3* db) {
  sqlite3_stmt* statement = nullptr;
  std::optional<std::string> token;
  if (sqlite3_prepare_v2(db, kSelectToken, -1, &statement, nullptr) == SQLITE_OK) {
    const int rc = sqlite3_step(statement);
    if (rc == SQLITE_DONE) token = std::string();
    const unsigned char* text = rc == SQLITE_ROW ? sqlite3_column_text(statement, 0) : nullptr;
    if (text) {
      const std::string value = reinterpret_cast<const char*>(text);
      token = value.substr(0, value.find(':'));  // the token, without touch()'s count
    }
  }
  sqlite3_finalize(statement);
  return token;
}

/// `file` as a URI path: the characters a URI gives a meaning to, percent-encoded.
std::string uriPath(const fs::path& file) {
  std::string out;
  for (const char c : fs::absolute(file).string()) {
    if (c == '%' || c == '?' || c == '#') {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(c));
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

/// The token of the main file alone: opened immutable, SQLite reads neither WAL nor journal.
std::optional<std::string> mainFileToken(const fs::path& file) {
  const std::string uri = "file:" + uriPath(file) + "?immutable=1";
  sqlite3* db = nullptr;
  std::optional<std::string> token;
  if (sqlite3_open_v2(uri.c_str(), &db,
                      SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX,
                      nullptr) == SQLITE_OK)
    token = readToken(db);
  sqlite3_close_v2(db);
  return token;
}

/// The token as SQLite sees the store, its WAL applied (read-only: nothing is written).
std::optional<std::string> storeToken(const fs::path& file) {
  sqlite3* db = nullptr;
  std::optional<std::string> token;
  if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, nullptr) ==
      SQLITE_OK) {
    sqlite3_busy_timeout(db, 5000);
    token = readToken(db);
  }
  sqlite3_close_v2(db);
  return token;
}

[[noreturn]] void refuse(const fs::path& file, const std::string& why) {
  const std::string wal = file.string() + "-wal";
  throw MapStoreError("map store " + file.string() + ": the write-ahead log " + wal +
                      " beside it is not its own (" + why +
                      "); it is left by an earlier file of the same name and was not replayed. "
                      "Move " +
                      wal + " and " + file.string() + "-shm away (or delete them) to open the map");
}

}  // namespace

void removeOrphans(const fs::path& file) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(file, ec))) return;
  for (const char* suffix : {"-wal", "-shm", "-journal"}) fs::remove(file.string() + suffix, ec);
}

std::string begin(SqliteDb& db) {
  const std::string token = newToken();
  SqliteStatement insert(db, "INSERT OR REPLACE INTO meta (key, value) VALUES ('wal_token', ?1)");
  insert.bind(1, token);
  insert.run();
  return token;
}

void touch(SqliteDb& db, const std::string& token) {
  if (token.empty()) return;
  // SQLite leaves a page alone when a row is rewritten with the same bytes: a new count each
  // time puts the page in this transaction's frames.
  static std::atomic<std::uint64_t> count{0};
  SqliteStatement update(db, "UPDATE meta SET value = ?1 WHERE key = 'wal_token'");
  update.bind(1, token + ":" + std::to_string(++count));
  update.run();
}

void checkSidecars(const fs::path& file) {
  if (!nonEmpty(file.string() + "-wal")) return;
  if (!headerSaysWal(file)) refuse(file, "the map was closed as a single file, not in WAL mode");
  const std::optional<std::string> own = mainFileToken(file);
  // No token: a store from before tokens; unreadable: one being checkpointed right now.
  if (!own || own->empty()) return;
  const std::optional<std::string> seen = storeToken(file);
  if (!seen || *seen == *own) return;  // unreadable: open() says why
  refuse(file,
         seen->empty()
             ? std::string("it holds no token, its main file holds ") + own->substr(0, 8) + "..."
             : "it holds the token " + seen->substr(0, 8) + "... of another store, its main file " +
                   own->substr(0, 8) + "...");
}

}  // namespace vtr::map::wal_guard
