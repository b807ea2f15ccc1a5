#pragma once
// Thin RAII wrappers over the SQLite C API for MapStore: a connection and a
// prepared statement. Every failure throws MapStoreError naming the store file
// and SQLite's message.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace vtr::map {

/// SQLite's unix VFS opens paths of at most 512 bytes, a sidecar's ("-journal") included.
inline constexpr std::size_t kMaxSqlitePathBytes = 512 - 8 - 1;

/// Throws MapStoreError naming `file` when its absolute path, plus `extra` bytes of a name
/// made from it, is longer than SQLite can open.
void checkPathLength(const std::filesystem::path& file, std::size_t extra = 0);

class SqliteDb {
 public:
  enum class Mode { kReadOnly, kReadWrite, kCreate };
  SqliteDb(const std::filesystem::path& file, Mode mode);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  /// Runs one or more statements without results.
  void exec(const std::string& sql);
  /// First column of the first row of a query as an integer / text.
  std::int64_t queryInt(const std::string& sql);
  std::string queryText(const std::string& sql);

  /// Throws MapStoreError "<store>: <what>: <sqlite message>" when rc is an error.
  void check(int rc, const std::string& what) const;
  [[noreturn]] void fail(const std::string& problem) const;
  /// ROLLBACK, ignoring any error (for cleanup after a failed statement).
  void rollbackQuietly() noexcept;

  sqlite3* handle() const { return db_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

/// Runs `f` inside BEGIN IMMEDIATE ... COMMIT; rolls back and rethrows when `f` or the
/// commit throws, so either everything `f` wrote is stored or nothing is.
template <typename F>
void inTransaction(SqliteDb& db, F&& f) {
  db.exec("BEGIN IMMEDIATE");
  try {
    f();
    db.exec("COMMIT");
  } catch (...) {
    db.rollbackQuietly();
    throw;
  }
}

/// Runs the reads of `f` inside BEGIN ... COMMIT: one consistent snapshot of the store, even
/// while another connection commits.
template <typename F>
void inReadTransaction(SqliteDb& db, F&& f) {
  db.exec("BEGIN");
  try {
    f();
    db.exec("COMMIT");
  } catch (...) {
    db.rollbackQuietly();
    throw;
  }
}

class SqliteStatement {
 public:
  SqliteStatement(SqliteDb& db, const std::string& sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  void bind(int index, std::int64_t value);
  void bind(int index, double value);
  void bind(int index, const std::string& value);
  void bind(int index, std::span<const std::uint8_t> blob);
  /// Steps once: true while a row is available, false when done.
  bool step();
  /// Steps a statement that returns no rows, then resets it.
  void run();
  void reset();

  std::int64_t columnInt(int column) const;
  double columnDouble(int column) const;
  std::string columnText(int column) const;
  std::span<const std::uint8_t> columnBlob(int column) const;
  bool columnIsNull(int column) const;

 private:
  SqliteDb& db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;
};

}  // namespace vtr::map
