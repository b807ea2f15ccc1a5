#include "ros_graph.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace vtr::ros_edge::testing {

int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t n = sizeof a;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) != 0)
    throw std::runtime_error("no free port");
  ::close(fd);
  return ntohs(a.sin_port);
}

RosGraph::RosGraph(std::filesystem::path logs) : logs_(std::move(logs)), port_(freePort()) {
  std::filesystem::create_directories(logs_);
  ::setenv("ROS_MASTER_URI", masterUri().c_str(), 1);
  ::setenv("ROS_IP", "127.0.0.1", 1);
  ::setenv("ROS_HOSTNAME", "127.0.0.1", 1);
  ::setenv("ROS_HOME", logs_.c_str(), 1);
  ::setenv("ROS_LOG_DIR", logs_.c_str(), 1);
  ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  const std::string path = std::string("/usr/bin:") + (::getenv("PATH") ? ::getenv("PATH") : "");
  ::setenv("PATH", path.c_str(), 1);  // Debian's Python for rosmaster
  start("rosmaster", {"/usr/bin/rosmaster", "--core", "-p", std::to_string(port_)});
  for (int i = 0; i < 100; ++i) {  // up within 10 s
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(port_));
    const bool up = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    ::close(fd);
    if (up) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  stopAll();
  throw std::runtime_error("rosmaster did not start on port " + std::to_string(port_));
}

RosGraph::~RosGraph() { stopAll(); }

std::string RosGraph::masterUri() const { return "http://127.0.0.1:" + std::to_string(port_); }

pid_t RosGraph::start(const std::string& name, const std::vector<std::string>& argv) {
  const std::string log = (logs_ / (name + ".log")).string();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  pids_.push_back(pid);
  return pid;
}

bool RosGraph::running(pid_t pid) const {
  int status = 0;
  return ::waitpid(pid, &status, WNOHANG) == 0;
}

void RosGraph::stopAll() {
  for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) ::kill(*it, SIGINT);
  for (pid_t pid : pids_) {
    int status = 0;
    bool ended = false;
    for (int i = 0; i < 50 && !ended; ++i) {
      ended = ::waitpid(pid, &status, WNOHANG) != 0;
      if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (!ended) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
  }
  pids_.clear();
}

}  // namespace vtr::ros_edge::testing
