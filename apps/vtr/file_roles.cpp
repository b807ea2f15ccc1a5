#include "file_roles.hpp"

#include <sys/stat.h>

#include <optional>
#include <stdexcept>

namespace vtr::cli {
namespace fs = std::filesystem;

namespace {

struct Identity {
  std::optional<std::pair<dev_t, ino_t>> node;  ///< when the path exists
  fs::path resolved;                            ///< symbolic links and dots resolved
  bool folder = false;
};

Identity identify(const fs::path& path) {
  Identity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.node = std::make_pair(st.st_dev, st.st_ino);
    id.folder = S_ISDIR(st.st_mode);
  }
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec).lexically_normal();
  id.resolved = fs::weakly_canonical(absolute, ec);
  if (ec) id.resolved = absolute;
  return id;
}

bool same(const Identity& a, const Identity& b) {
  if (a.node && b.node) return *a.node == *b.node;
  return !a.node && !b.node && a.resolved == b.resolved;
}

/// A file (existing or to be made) inside the folder `folder`, at any depth.
bool inside(const Identity& file, const Identity& folder) {
  if (file.folder || !folder.folder) return false;
  const fs::path relative = file.resolved.lexically_relative(folder.resolved);
  return !relative.empty() && *relative.begin() != "..";
}

}  // namespace

FileRoles& FileRoles::input(const std::string& option, const fs::path& path) {
  if (!path.empty()) inputs_.push_back({option, path, option + " " + path.string()});
  return *this;
}

FileRoles& FileRoles::inputFolderOpenForOutputs(const std::string& option, const fs::path& path) {
  if (!path.empty()) inputs_.push_back({option, path, option + " " + path.string(), true});
  return *this;
}

FileRoles& FileRoles::map(const std::string& option, const fs::path& path) {
  if (path.empty()) return *this;
  input(option, path);
  for (const char* suffix : {"-wal", "-shm", "-journal"})
    inputs_.push_back({option, path.string() + suffix,
                       option + " " + path.string() + " (its " + suffix + " file)"});
  return *this;
}

FileRoles& FileRoles::output(const std::string& option, const fs::path& path) {
  if (!path.empty()) outputs_.push_back({option, path, option + " " + path.string()});
  return *this;
}

void FileRoles::check() const {
  std::vector<Identity> in, out;
  for (const Role& r : inputs_) in.push_back(identify(r.path));
  for (const Role& r : outputs_) out.push_back(identify(r.path));
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    const std::string& output = outputs_[o].named;
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      const std::string& input = inputs_[i].named;
      if (same(out[o], in[i]))
        throw std::invalid_argument(output + " is the same file as " + input +
                                    ": refusing to overwrite an input (give another path)");
      if (!inputs_[i].outputs_inside && inside(out[o], in[i]))
        throw std::invalid_argument(output + " is inside the input folder " + input +
                                    ": refusing to write into an input (give a path outside it)");
    }
    for (std::size_t p = 0; p < o; ++p)
      if (same(out[o], out[p]))
        throw std::invalid_argument(output + " is the same file as " + outputs_[p].named +
                                    ": each output needs its own path");
  }
}

}  // namespace vtr::cli
