#include "bag/testing/run_vtr.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#ifndef VTR_BINARY
#error "VTR_BINARY: the path of the vtr program (ros/bag/CMakeLists.txt)"
#endif

namespace vtr::rosbag_io::testing {

RunResult runVtr(const std::string& args, const std::filesystem::path& log, int timeout_s) {
  const std::string command = "timeout --kill-after=5 " + std::to_string(timeout_s) + " " +
                              VTR_BINARY + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  r.output = text.str();
  return r;
}

TempFolder::TempFolder() {
  std::string pattern = (std::filesystem::temp_directory_path() / "vtr_bag_XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempFolder::~TempFolder() {
  if (std::getenv("VTR_KEEP_TEST_FILES")) return;  // to look at a failed run's files
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace vtr::rosbag_io::testing
