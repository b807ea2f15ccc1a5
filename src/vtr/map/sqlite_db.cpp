#include "vtr/map/sqlite_db.hpp"

#include <sqlite3.h>

#include "vtr/map/map_store_error.hpp"

namespace vtr::map {

SqliteDb::SqliteDb(const std::filesystem::path& file, Mode mode) : file_(file) {
  checkPathLength(file);
  int flags = SQLITE_OPEN_READONLY;
  if (mode == Mode::kReadWrite) flags = SQLITE_OPEN_READWRITE;
  if (mode == Mode::kCreate) flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  const int rc = sqlite3_open_v2(file.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw MapStoreError("map store " + file.string() + ": cannot open: " + message);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 5000);
}

void checkPathLength(const std::filesystem::path& file, std::size_t extra) {
  std::error_code ec;
  const std::size_t length = std::filesystem::absolute(file, ec).string().size();
  if (length + extra > kMaxSqlitePathBytes)
    throw MapStoreError("map store " + file.string() + ": cannot be opened: its full path is " +
                        std::to_string(length) + " bytes long, SQLite opens at most " +
                        std::to_string(kMaxSqlitePathBytes - extra) +
                        " here (use a shorter folder or name)");
}

SqliteDb::~SqliteDb() { sqlite3_close_v2(db_); }

void SqliteDb::check(int rc, const std::string& what) const {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  fail(what + ": " + sqlite3_errmsg(db_));
}

void SqliteDb::fail(const std::string& problem) const {
  throw MapStoreError("map store " + file_.string() + ": " + problem);
}

void SqliteDb::rollbackQuietly() noexcept {
  sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

void SqliteDb::exec(const std::string& sql) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
  if (rc != SQLITE_OK) {
    const std::string text = message ? message : sqlite3_errstr(rc);
    sqlite3_free(message);
    fail(text);
  }
}

std::int64_t SqliteDb::queryInt(const std::string& sql) {
  SqliteStatement statement(*this, sql);
  if (!statement.step()) fail("no result for \"" + sql + "\"");
  return statement.columnInt(0);
}

std::string SqliteDb::queryText(const std::string& sql) {
  SqliteStatement statement(*this, sql);
  if (!statement.step()) fail("no result for \"" + sql + "\"");
  return statement.columnText(0);
}

SqliteStatement::SqliteStatement(SqliteDb& db, const std::string& sql) : db_(db), sql_(sql) {
  db_.check(sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &stmt_, nullptr),
            "cannot prepare \"" + sql + "\"");
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

void SqliteStatement::bind(int index, std::int64_t value) {
  db_.check(sqlite3_bind_int64(stmt_, index, value), "bind");
}

void SqliteStatement::bind(int index, double value) {
  db_.check(sqlite3_bind_double(stmt_, index, value), "bind");
}

void SqliteStatement::bind(int index, const std::string& value) {
  db_.check(sqlite3_bind_text(stmt_, index, value.c_str(), static_cast<int>(value.size()),
                              SQLITE_TRANSIENT),
            "bind");
}

void SqliteStatement::bind(int index, std::span<const std::uint8_t> blob) {
  // A zero-length BLOB, not NULL, for an empty span.
  db_.check(
      sqlite3_bind_blob64(stmt_, index, blob.empty() ? "" : static_cast<const void*>(blob.data()),
                          blob.size(), SQLITE_STATIC),
      "bind");
}

bool SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc != SQLITE_ROW && rc != SQLITE_DONE) {
    const std::string message = sqlite3_errmsg(db_.handle());
    sqlite3_reset(stmt_);
    db_.fail("\"" + sql_ + "\": " + message);
  }
  return rc == SQLITE_ROW;
}

void SqliteStatement::run() {
  step();
  reset();
}

void SqliteStatement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t SqliteStatement::columnInt(int column) const {
  return sqlite3_column_int64(stmt_, column);
}

double SqliteStatement::columnDouble(int column) const {
  return sqlite3_column_double(stmt_, column);
}

std::string SqliteStatement::columnText(int column) const {
  const auto* text = sqlite3_column_text(stmt_, column);
  return text ? std::string(reinterpret_cast<const char*>(text)) : std::string();
}

std::span<const std::uint8_t> SqliteStatement::columnBlob(int column) const {
  const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, column));
  const int bytes = sqlite3_column_bytes(stmt_, column);
  return data ? std::span<const std::uint8_t>(data, static_cast<std::size_t>(bytes))
              : std::span<const std::uint8_t>();
}

bool SqliteStatement::columnIsNull(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

}  // namespace vtr::map
