#pragma once
// Tests of the ROS nodes on a private ROS graph: a rosmaster on a free local port and the
// nodes as child processes, all stopped by process id when the graph goes (SIGINT, then
// SIGKILL after 5 s), whatever the test did.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace vtr::ros_edge::testing {

class RosGraph {
 public:
  /// Starts rosmaster --core on a free port of 127.0.0.1; logs go to `logs`.
  explicit RosGraph(std::filesystem::path logs);
  ~RosGraph();
  RosGraph(const RosGraph&) = delete;
  RosGraph& operator=(const RosGraph&) = delete;

  std::string masterUri() const;
  /// Starts `argv` with the graph's environment; its output goes to logs/NAME.log.
  pid_t start(const std::string& name, const std::vector<std::string>& argv);
  /// Whether a process it started still runs.
  bool running(pid_t pid) const;
  void stopAll();

 private:
  std::filesystem::path logs_;
  int port_ = 0;
  std::vector<pid_t> pids_;
};

/// A free TCP port of 127.0.0.1 (bound, then released).
int freePort();

}  // namespace vtr::ros_edge::testing
