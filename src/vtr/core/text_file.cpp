#include "vtr/core/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace vtr {
namespace {

std::string sizeText(std::uintmax_t bytes) {
  std::string out = std::to_string(bytes) + " bytes";
  if (bytes >= (std::uintmax_t{1} << 20) && bytes % (std::uintmax_t{1} << 20) == 0)
    out += " (" + std::to_string(bytes >> 20) + " MiB)";
  return out;
}

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/// Closes the descriptor on every way out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

[[noreturn]] void fail(const std::filesystem::path& file, TextFileProblem kind,
                       const std::string& problem) {
  throw TextFileError(file, kind, problem);
}

[[noreturn]] void failOpen(const std::filesystem::path& file, const std::string& what, int error) {
  if (error == ENOENT || error == ENOTDIR)
    fail(file, TextFileProblem::kNotFound, what + " file not found");
  fail(file, TextFileProblem::kUnreadable,
       "cannot open the " + what + " file: " + std::strerror(error));
}

[[noreturn]] void failTooLarge(const std::filesystem::path& file, const std::string& what,
                               std::uintmax_t size, std::uintmax_t max_bytes) {
  fail(file, TextFileProblem::kTooLarge,
       what + " file is " + sizeText(size) + ", more than the cap of " + sizeText(max_bytes));
}

}  // namespace

TextFileError::TextFileError(std::filesystem::path file, TextFileProblem kind, std::string problem)
    : std::runtime_error(file.string() + ": " + problem),
      file_(std::move(file)),
      kind_(kind),
      problem_(std::move(problem)) {}

std::string readTextFile(const std::filesystem::path& file, std::string_view what_view,
                         std::uintmax_t max_bytes) {
  const std::string what(what_view);
  // O_NONBLOCK: opening a FIFO without a writer returns at once instead of waiting for one.
  const Descriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) failOpen(file, what, errno);
  struct stat status {};
  if (::fstat(fd.get(), &status) != 0)
    fail(file, TextFileProblem::kUnreadable,
         "cannot look up the " + what + " file: " + std::strerror(errno));
  if (!S_ISREG(status.st_mode))
    fail(file, TextFileProblem::kNotRegular,
         std::string("is ") + kindOf(status.st_mode) + ", not a regular " + what + " file");
  const auto size = static_cast<std::uintmax_t>(status.st_size);
  if (size > max_bytes) failTooLarge(file, what, size, max_bytes);
  // The size is a hint (a file under /proc says 0, another may grow): read to the end, at
  // most max_bytes + 1 bytes.
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  std::size_t used = 0;
  for (;;) {
    if (used == text.size()) {
      if (used > max_bytes)
        fail(file, TextFileProblem::kTooLarge,
             what + " file is larger than the cap of " + sizeText(max_bytes));
      text.resize(static_cast<std::size_t>(std::min<std::uintmax_t>(2 * used, max_bytes + 1)));
    }
    const ssize_t n = ::read(fd.get(), text.data() + used, text.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      fail(file, TextFileProblem::kUnreadable,
           "cannot read the " + what + " file: " + std::strerror(errno));
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  text.resize(used);
  return text;
}

std::string quoteForError(std::string_view text) {
  constexpr std::size_t kShown = 80;
  if (text.size() <= kShown) return std::string(text);
  return std::string(text.substr(0, kShown)) + "... (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace vtr
