#include "output_folder.hpp"

#include <fnmatch.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "output_paths.hpp"

namespace vtr::cli {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void refuse(const std::string& option, const fs::path& folder,
                         const std::string& why) {
  throw std::invalid_argument(option + " " + folder.string() + ": " + why);
}

/// The nearest folder that exists at or above `folder` (which the command creates below it).
fs::path existingAncestor(fs::path folder) {
  std::error_code ec;
  while (!fs::exists(folder, ec) && folder.has_parent_path() && folder != folder.parent_path())
    folder = folder.parent_path();
  return folder.empty() ? fs::path(".") : folder;
}

/// What `folder` holds, for the message ("'right' and 4 more"), or "" when it is empty.
std::string contents(const fs::path& folder) {
  std::error_code ec;
  std::string first;
  std::size_t n = 0;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec))
    if (n++ == 0) first = "'" + it->path().filename().string() + "'";
  return n > 1 ? first + " and " + std::to_string(n - 1) + " more" : first;
}

void clearOwned(const fs::path& folder, const OwnedFiles& owned, const std::string& option) {
  std::vector<fs::path> doomed;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_directory(ec) && !it->is_symlink(ec)) continue;
    const fs::path relative = it->path().lexically_relative(folder);
    if (isOwned(owned, relative)) doomed.push_back(it->path());
  }
  if (ec) refuse(option, folder, "cannot be listed (" + ec.message() + ")");
  for (const fs::path& file : doomed)
    if (!fs::remove(file, ec) && ec)
      refuse(option, folder, "cannot remove " + file.string() + " (" + ec.message() + ")");
  for (const std::string& sub : owned.folders)
    if (fs::is_directory(folder / sub, ec) && fs::is_empty(folder / sub, ec))
      fs::remove(folder / sub, ec);
}

}  // namespace

bool isOwned(const OwnedFiles& owned, const fs::path& relative) {
  const std::string name = relative.generic_string();
  for (const std::string& pattern : owned.files)
    if (::fnmatch(pattern.c_str(), name.c_str(), FNM_PATHNAME | FNM_PERIOD) == 0) return true;
  return false;
}

void prepareOutputFolder(const fs::path& folder, const OwnedFiles& owned, bool overwrite,
                         const std::string& option) {
  if (folder.empty()) throw std::invalid_argument(option + ": the path is empty");
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    refuse(option, folder, "is not a folder");
  const fs::path writable = existingAncestor(folder);
  if (!fs::is_directory(writable, ec))
    refuse(option, folder, writable.string() + " is not a folder");
  if (!writableFolder(writable))
    refuse(option, folder,
           "cannot be written (no file can be created in " + writable.string() + ": " +
               std::strerror(errno) + ")");
  const std::string held = contents(folder);
  if (held.empty()) return;
  if (!overwrite)
    refuse(option, folder,
           "the folder is not empty (it holds " + held +
               "); pass --overwrite to replace what this command wrote there (other files "
               "are kept), or choose another folder");
  clearOwned(folder, owned, option);
}

}  // namespace vtr::cli
