#pragma once
// An advisory lock on a store file between vtr processes (flock(2), independent of SQLite's
// own locks): a teach holds it exclusively while it writes a store, a repeat storing
// experiences holds it shared, so `vtr teach --replace` cannot swap a route out from under
// either. Released when destroyed (or release()). Closing the lock's descriptor releases this
// process's POSIX locks on the file too, so a store releases it only after closing its
// SQLite connection, or when that connection holds no lock (between transactions, journal
// mode DELETE).
#include <filesystem>

namespace vtr::map {

class FileLock {
 public:
  enum class Kind { kShared, kExclusive };

  FileLock() = default;
  ~FileLock();
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  /// Takes the lock without waiting; an unlocked FileLock when another holds a conflicting
  /// one. Throws MapStoreError when the file cannot be opened.
  static FileLock tryLock(const std::filesystem::path& file, Kind kind);

  bool locked() const { return fd_ >= 0; }
  void release();

 private:
  int fd_ = -1;
};

}  // namespace vtr::map
