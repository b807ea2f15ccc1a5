#pragma once
// `vtr console`'s web server (cpp-httplib, Debian's libcpp-httplib-dev): the page and its
// JSON API (console_api.hpp) on the session of the process, and a live stream of server-sent
// events (state, frames with features, pass outcomes; live_feed.hpp). An edge: it translates
// HTTP to the runtime's and the robot's commands and nothing more.
//
// Safety: loopback by default; a token, when set (required for any other address), is
// needed by every /api and /reports request (header "Authorization: Bearer T" or ?token=T),
// else 401; --read-only refuses every command (403); request bodies are bounded (413); a
// stream whose client does not read is dropped after write_timeout_s; at most max_streams
// streams at once (503 beyond), served by a pool of `threads`.
#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "console/console_api.hpp"
#include "console/live_feed.hpp"
#include "vtr/runtime/bounded_thread.hpp"

namespace httplib {
class Server;
}

namespace vtr::console {

struct ConsoleOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;    ///< 0: any free port
  std::string token;  ///< empty: none (loopback only)
  bool read_only = false;
  std::size_t max_body_bytes = 64 * 1024;
  int max_streams = 32;
  int threads = 48;
  double write_timeout_s = 2.0;
  /// Kernel send buffer per connection: a client that stops reading blocks the writes to it
  /// once ~this much waits (a few camera frames), and is dropped write_timeout_s later.
  int send_buffer_bytes = 256 * 1024;
  LiveFeedConfig feed;
};

/// Whether `address` is a loopback address (127.x.x.x, ::1, localhost).
bool isLoopback(const std::string& address);

class ConsoleServer {
 public:
  /// Adds its observers to the session's runtime. Throws std::invalid_argument for a
  /// non-loopback bind without a token.
  ConsoleServer(ConsoleContext context, std::vector<io::StampedPose> world_track,
                ConsoleOptions options);
  /// stop(), then removes its observers.
  ~ConsoleServer();
  ConsoleServer(const ConsoleServer&) = delete;
  ConsoleServer& operator=(const ConsoleServer&) = delete;

  /// Binds and serves on a thread of its own; returns the port. Throws std::runtime_error
  /// naming the address when it cannot bind.
  int start();
  /// Ends every stream and stops serving (bounded).
  void stop();
  int port() const { return port_; }
  const ConsoleApi& api() const { return *api_; }

 private:
  void routes();
  void streamRoute();
  bool authorized(const std::string& header, const std::string& query_token) const;

  ConsoleOptions options_;
  std::shared_ptr<PassHistory> history_;
  std::unique_ptr<ConsoleApi> api_;
  std::shared_ptr<LiveFeed> feed_;
  std::vector<runtime::ObserverId> observers_;
  runtime::Runtime* runtime_ = nullptr;
  std::unique_ptr<httplib::Server> server_;
  std::optional<runtime::BoundedThread> thread_;
  std::atomic<int> streams_{0};
  std::shared_ptr<std::atomic<bool>> stopping_ = std::make_shared<std::atomic<bool>>(false);
  int port_ = 0;
};

}  // namespace vtr::console
