#pragma once
// The files a command reads and writes, checked before it does any work: no output may be
// the same file as an input or as another output, and no output may be written inside an
// input folder (a dataset, which may read what appears in it). "Same" is by identity, not spelling:
// what a path resolves to (device and inode), so symbolic links, "./", ".." and hard links all
// count; outputs that do not exist yet are compared by their resolved path.
#include <filesystem>
#include <string>
#include <vector>

namespace vtr::cli {

class FileRoles {
 public:
  /// A file or folder the command reads (empty paths are ignored).
  FileRoles& input(const std::string& option, const std::filesystem::path& path);
  /// A folder the command reads whose other files it ignores (calibration images): outputs
  /// may be written inside it, only not over what it reads.
  FileRoles& inputFolderOpenForOutputs(const std::string& option,
                                       const std::filesystem::path& path);
  /// A map store the command reads (or adds experiences to): its sidecars (-wal, -shm,
  /// -journal) are inputs too.
  FileRoles& map(const std::string& option, const std::filesystem::path& path);
  /// A file the command writes.
  FileRoles& output(const std::string& option, const std::filesystem::path& path);
  /// Throws std::invalid_argument naming both options and paths for the first clash.
  void check() const;

 private:
  struct Role {
    std::string option;
    std::filesystem::path path;
    std::string named;  ///< how a message names it
    bool outputs_inside = false;
  };
  std::vector<Role> inputs_, outputs_;
};

}  // namespace vtr::cli
