#include "vtr/map/file_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "vtr/map/map_store_error.hpp"

namespace vtr::map {

FileLock::~FileLock() { release(); }

FileLock::FileLock(FileLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

FileLock FileLock::tryLock(const std::filesystem::path& file, Kind kind) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw MapStoreError("map store " + file.string() + ": cannot open: " + std::strerror(errno));
  FileLock lock;
  if (::flock(fd, (kind == Kind::kExclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) == 0) {
    lock.fd_ = fd;
  } else {
    ::close(fd);
  }
  return lock;
}

void FileLock::release() {
  if (fd_ < 0) return;
  ::close(fd_);  // releases the flock
  fd_ = -1;
}

}  // namespace vtr::map
