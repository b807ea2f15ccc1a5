#pragma once
// Test helper: runs the vtr program (VTR_BINARY) as a process under coreutils `timeout`, so a
// hung run is killed and never outlives its test, and returns its exit code and output.
#include <filesystem>
#include <string>

namespace vtr::rosbag_io::testing {

struct RunResult {
  int exit_code = -1;  ///< the process's exit code; 124 / 137: killed by the timeout
  std::string output;  ///< stdout and stderr
};

/// `vtr ARGS` (words separated by spaces, no quoting), output kept in `log`.
RunResult runVtr(const std::string& args, const std::filesystem::path& log, int timeout_s = 300);

/// A fresh folder under the system's temporary folder; removed by ~TempFolder unless the
/// environment has VTR_KEEP_TEST_FILES (to look at the files of a failed run).
class TempFolder {
 public:
  TempFolder();
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace vtr::rosbag_io::testing
