#include "output_paths.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace vtr::cli {
namespace fs = std::filesystem;

bool writableFolder(const fs::path& folder) {
  const fs::path f = folder.empty() ? fs::path(".") : folder;
  std::error_code ec;
  if (!fs::is_directory(f, ec) || ::access(f.c_str(), W_OK | X_OK) != 0) return false;
  // access() says yes to root everywhere, /proc included: a file made and removed at once
  // says whether one can be created there.
  std::string probe = (f / ".vtr-write-check-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) return false;
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

void requireWritable(const fs::path& file, const std::string& option, bool creates_folders) {
  const auto refuse = [&](const std::string& why) {
    throw std::invalid_argument(option + " " + file.string() + ": cannot be written (" + why + ")");
  };
  if (file.empty()) throw std::invalid_argument(option + ": the path is empty");
  if (!file.has_filename()) refuse("a file name is needed, not a folder");
  std::error_code ec;
  if (fs::exists(file, ec)) {
    if (fs::is_directory(file, ec)) refuse("it is a folder");
    if (::access(file.c_str(), W_OK) != 0) refuse(std::strerror(errno));
    return;
  }
  fs::path folder = file.parent_path();
  if (folder.empty()) folder = ".";
  if (creates_folders)
    while (!fs::exists(folder, ec) && folder.has_parent_path() && folder != folder.parent_path())
      folder = folder.parent_path();
  if (!fs::exists(folder, ec)) refuse("folder " + folder.string() + " does not exist");
  if (!fs::is_directory(folder, ec)) refuse(folder.string() + " is not a folder");
  if (!writableFolder(folder))
    refuse("no file can be created in folder " + folder.string() + ": " + std::strerror(errno));
}

}  // namespace vtr::cli
