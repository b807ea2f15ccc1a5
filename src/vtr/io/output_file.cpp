#include "vtr/io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace vtr::io {
namespace fs = std::filesystem;

namespace {

fs::path temporaryBeside(const fs::path& destination) {
  static std::atomic<int> counter{0};
  return destination.parent_path() / ("." + destination.filename().string() + ".partial-" +
                                      std::to_string(::getpid()) + "-" + std::to_string(counter++));
}

/// fsync(2) of a file by name: its data is on disk before it replaces the destination.
bool syncFile(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

OutputFile::OutputFile(fs::path destination) : destination_(std::move(destination)) {
  std::error_code ec;
  const fs::file_status status = fs::status(destination_, ec);
  if (fs::is_directory(status))
    throw std::runtime_error("cannot write " + destination_.string() + ": it is a folder");
  // /dev/null, /dev/stdout, a FIFO: written as they are, never renamed over.
  direct_ = fs::exists(status) && !fs::is_regular_file(status);
  // Through a symbolic link: the file it names is replaced, not the link.
  const fs::path target = fs::is_symlink(fs::symlink_status(destination_, ec))
                              ? fs::weakly_canonical(destination_, ec)
                              : destination_;
  temporary_ = direct_ ? destination_ : temporaryBeside(target.empty() ? destination_ : target);
  target_ = target.empty() ? destination_ : target;
  out_.open(temporary_, std::ios::binary | (direct_ ? std::ios::out : std::ios::trunc));
  if (!out_)
    throw std::runtime_error("cannot write " + destination_.string() + ": " + std::strerror(errno) +
                             " (writing " + temporary_.string() + ")");
}

OutputFile::~OutputFile() {
  if (committed_ || direct_) return;
  out_.close();
  std::error_code ec;
  fs::remove(temporary_, ec);
}

void OutputFile::checkWritten() const {
  if (!out_)
    throw std::runtime_error("cannot write " + destination_.string() +
                             " (disk full?); it was left as it was");
}

void OutputFile::commit() {
  if (committed_) return;
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  std::error_code ec;
  if (direct_) {
    if (!written || out_.fail()) throw std::runtime_error("cannot write " + destination_.string());
    committed_ = true;
    return;
  }
  if (!written || out_.fail() || !syncFile(temporary_)) {
    fs::remove(temporary_, ec);
    throw std::runtime_error("cannot write " + destination_.string() +
                             " (disk full?); it was left as it was");
  }
  fs::rename(temporary_, target_, ec);
  if (ec) {
    fs::remove(temporary_, ec);
    throw std::runtime_error("cannot write " + destination_.string() + ": " + ec.message());
  }
  committed_ = true;
}

void writeFileAtomically(const fs::path& destination, const std::string& text) {
  OutputFile file(destination);
  file.stream() << text;
  file.commit();
}

}  // namespace vtr::io
