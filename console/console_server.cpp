#include "console/console_server.hpp"

#include <httplib.h>

#include <cstdio>
#include <stdexcept>

#include "console/web_assets.hpp"

namespace vtr::console {
namespace {

using serialize::Json;

void reply(httplib::Response& res, const ApiReply& r) {
  res.status = r.status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(r.body.dump(), "application/json");
}

/// Compares in time independent of where they differ (a token is a secret).
bool sameText(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

}  // namespace

bool isLoopback(const std::string& address) {
  return address == "localhost" || address == "::1" || address.rfind("127.", 0) == 0;
}

ConsoleServer::ConsoleServer(ConsoleContext context, std::vector<io::StampedPose> world_track,
                             ConsoleOptions options)
    : options_(std::move(options)) {
  if (!isLoopback(options_.bind) && options_.token.empty())
    throw std::invalid_argument("console: binding " + options_.bind +
                                " (not loopback) needs a token (--token)");
  context.read_only = options_.read_only;
  context.token_required = !options_.token.empty();
  runtime_ = &context.session->runtime();
  history_ = std::make_shared<PassHistory>(runtime_->maps(), std::move(world_track));
  api_ = std::make_unique<ConsoleApi>(std::move(context), history_);
  const ConsoleApi* api = api_.get();
  feed_ = std::make_shared<LiveFeed>(
      options_.feed, [api](const runtime::Snapshot& s) { return api->state(s).dump(); });
  observers_.push_back(runtime_->addObserver(history_));
  observers_.push_back(runtime_->addObserver(feed_));
  server_ = std::make_unique<httplib::Server>();
  routes();
}

ConsoleServer::~ConsoleServer() {
  stop();
  for (const runtime::ObserverId id : observers_) runtime_->removeObserver(id);
}

bool ConsoleServer::authorized(const std::string& header, const std::string& query_token) const {
  if (options_.token.empty()) return true;
  if (header.rfind("Bearer ", 0) == 0 && sameText(header.substr(7), options_.token)) return true;
  return !query_token.empty() && sameText(query_token, options_.token);
}

void ConsoleServer::routes() {
  httplib::Server& s = *server_;
  const int threads = options_.threads;
  s.new_task_queue = [threads] {
    return new httplib::ThreadPool(static_cast<std::size_t>(threads));
  };
  s.set_payload_max_length(options_.max_body_bytes);
  const auto write_us = static_cast<time_t>(options_.write_timeout_s * 1e6);
  s.set_write_timeout(write_us / 1000000, write_us % 1000000);
  s.set_read_timeout(5, 0);
  const int send_buffer = options_.send_buffer_bytes;
  s.set_socket_options([send_buffer](socket_t sock) {
    // SO_REUSEADDR (a restart need not wait for TIME_WAIT), not httplib's SO_REUSEPORT: a
    // second console on the same port must fail to bind, not share it.
    const int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    ::setsockopt(sock, SOL_SOCKET, SO_SNDBUF, &send_buffer, sizeof send_buffer);
  });
  s.set_keep_alive_timeout(5);
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const bool guarded = req.path.rfind("/api/", 0) == 0 || req.path.rfind("/reports/", 0) == 0;
    if (!guarded || authorized(req.get_header_value("Authorization"), req.get_param_value("token")))
      return httplib::Server::HandlerResponse::Unhandled;
    reply(res, {401, Json{{"accepted", false},
                          {"code", "unauthorized"},
                          {"reason", "a token is needed (Authorization: Bearer TOKEN)"}}});
    return httplib::Server::HandlerResponse::Handled;
  });
  s.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr e) {
        std::string what = "internal error";
        try {
          if (e) std::rethrow_exception(e);
        } catch (const std::exception& x) {
          what = x.what();
        } catch (...) {
        }
        reply(res, {500, Json{{"code", "internal"}, {"reason", what}}});
      });
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    const std::string why = res.status == 413   ? "the request body is too large"
                            : res.status == 404 ? "no such page: " + req.path.substr(0, 80)
                                                : "bad request";
    reply(res, {res.status, Json{{"code", "http_" + std::to_string(res.status)}, {"reason", why}}});
  });
  for (const WebAsset& a : webAssets())
    s.Get(a.path, [a](const httplib::Request&, httplib::Response& res) {
      res.set_content(std::string(a.content), a.mime);
    });
  s.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
    reply(res, {200, api_->state(*runtime_->latest())});
  });
  s.Get("/api/routes",
        [this](const httplib::Request&, httplib::Response& res) { reply(res, api_->routes()); });
  s.Get(R"(/api/routes/([^/]+))", [this](const httplib::Request& req, httplib::Response& res) {
    reply(res, api_->route(req.matches[1]));
  });
  s.Get("/api/passes",
        [this](const httplib::Request&, httplib::Response& res) { reply(res, api_->passes()); });
  s.Get(R"(/api/passes/([^/]+)/track)",
        [this](const httplib::Request& req, httplib::Response& res) {
          std::size_t from = 0;
          try {
            if (req.has_param("from")) from = std::stoul(req.get_param_value("from"));
          } catch (const std::exception&) {
            return reply(res, badRequest("bad_request", "from must be a whole number"));
          }
          reply(res, api_->track(req.matches[1], from));
        });
  s.Get("/api/frame.jpg", [this](const httplib::Request&, httplib::Response& res) {
    const std::string jpeg = feed_->jpeg();
    if (jpeg.empty())
      return reply(res, {404, Json{{"code", "no_frame"}, {"reason", "no frame yet"}}});
    res.set_content(jpeg, "image/jpeg");
  });
  s.Post("/api/command", [this](const httplib::Request& req, httplib::Response& res) {
    reply(res, api_->command(req.body));
  });
  const std::filesystem::path reports = runtime_->maps() / "reports";
  std::filesystem::create_directories(reports);
  s.set_mount_point("/reports", reports.string());
  streamRoute();
}

void ConsoleServer::streamRoute() {
  server_->Get("/api/stream", [this](const httplib::Request&, httplib::Response& res) {
    if (streams_.fetch_add(1) >= options_.max_streams) {
      streams_.fetch_sub(1);
      return reply(res, {503, Json{{"code", "too_many_streams"},
                                   {"reason", "at most " + std::to_string(options_.max_streams) +
                                                  " live streams at once"}}});
    }
    res.set_header("Cache-Control", "no-store");
    auto last = std::make_shared<std::uint64_t>(0);
    auto feed = feed_;
    auto stopping = stopping_;
    res.set_chunked_content_provider(
        "text/event-stream",
        [feed, last, stopping](std::size_t, httplib::DataSink& sink) {
          if (stopping->load()) return false;
          auto messages = feed->newer(*last, std::chrono::milliseconds(200));
          if (messages.empty()) {
            // Frames slower than 5 a second (a loaded simulator): the state again, so the page
            // stays live at 5 Hz and a client that has gone is found.
            const FeedMessage state = feed->latestState();
            if (state.seq == 0) return sink.write(": ping\n\n", 8);
            const std::string text = "event: state\ndata: " + state.data + "\n\n";
            return sink.write(text.data(), text.size());
          }
          for (const FeedMessage& m : messages) {
            const std::string text = "id: " + std::to_string(m.seq) + "\nevent: " + m.event +
                                     "\ndata: " + m.data + "\n\n";
            if (!sink.write(text.data(), text.size())) return false;  // gone, or never reads
            *last = m.seq;
          }
          return true;
        },
        [this](bool) { streams_.fetch_sub(1); });
  });
}

int ConsoleServer::start() {
  const int port = options_.port == 0
                       ? server_->bind_to_any_port(options_.bind)
                       : (server_->bind_to_port(options_.bind, options_.port) ? options_.port : -1);
  if (port <= 0)
    throw std::runtime_error("console: cannot listen on " + options_.bind + ":" +
                             std::to_string(options_.port) + " (in use, or not an address here)");
  port_ = port;
  httplib::Server* server = server_.get();
  thread_.emplace("vtr-console", [server] { server->listen_after_bind(); });
  return port_;
}

void ConsoleServer::stop() {
  if (!thread_) return;
  stopping_->store(true);
  feed_->wakeAll();
  server_->stop();
  if (!thread_->joinFor(std::chrono::seconds(5)))
    std::fprintf(stderr, "vtr console: the web server did not stop within 5 s\n");
  thread_.reset();
}

}  // namespace vtr::console
