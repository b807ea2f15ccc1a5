#pragma once
// A console on the simulator robot for the API tests: a map folder of its own, a free
// loopback port, an HTTP client, and JSON in and out.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "console/console_server.hpp"
#include "vtr/sim/world_file.hpp"

// After Eigen (in the headers above): httplib.h brings <resolv.h>, whose macro _res breaks
// Eigen's headers when they come later.
#include <httplib.h>

namespace vtr::console::testing {

struct Reply {
  int status = 0;
  serialize::Json body;
};

/// A session on the simulator robot with a console on it.
class ConsoleHarness {
 public:
  /// factory: fake passes (null: the real pipelines); pace of the robot (0: as fast as it can).
  ConsoleHarness(const std::filesystem::path& maps, std::shared_ptr<runtime::PassFactory> factory,
                 ConsoleOptions options = {}, double pace = 1.0) {
    std::filesystem::create_directories(maps);
    const sim::WorldSpec world = sim::loadWorld("paper-route");
    sources::SimRobotConfig robot_config;
    robot_config.pace = pace;
    robot = std::make_shared<sources::SimRobot>(world, robot_config);
    session::SessionSetup setup;
    setup.maps = maps;
    setup.config.runtime.delivery = runtime::FrameDelivery::kEveryFrame;
    setup.config.runtime.fixed_frame_dt_s = 0.1;
    setup.config.runtime.watchdog_s = 10.0;
    setup.factory = std::move(factory);
    config = setup.config;
    session = std::make_unique<session::Session>(robot, std::move(setup));
    ConsoleContext context;
    context.session = session.get();
    context.robot = robot.get();
    context.world = world.name;
    context.config = config;
    options.port = 0;
    server = std::make_unique<ConsoleServer>(context, std::vector<io::StampedPose>{}, options);
    port = server->start();
    // The robot's first frame builds its world: wait for it, so every test starts live.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (robot->status().frames == 0 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ~ConsoleHarness() {
    server.reset();
    session.reset();
  }

  httplib::Client client(const std::string& token = "") const {
    httplib::Client c("127.0.0.1", port);
    c.set_read_timeout(10, 0);
    if (!token.empty()) c.set_bearer_token_auth(token.c_str());
    return c;
  }
  Reply get(const std::string& path, const std::string& token = "") const {
    auto c = client(token);
    const auto r = c.Get(path.c_str());
    if (!r) return {-1, {}};
    return {r->status, serialize::Json::parse(r->body, nullptr, false)};
  }
  Reply post(const serialize::Json& body, const std::string& token = "") const {
    return postText(body.dump(), token);
  }
  Reply postText(const std::string& text, const std::string& token = "") const {
    auto c = client(token);
    const auto r = c.Post("/api/command", text, "application/json");
    if (!r) return {-1, {}};
    return {r->status, serialize::Json::parse(r->body, nullptr, false)};
  }
  /// Waits until the runtime's mode is `mode` (at most `seconds`).
  bool waitMode(runtime::Mode mode, double seconds = 20.0) const {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      if (session->runtime().mode() == mode) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  runtime::Config config;
  std::shared_ptr<sources::SimRobot> robot;
  std::unique_ptr<session::Session> session;
  std::unique_ptr<ConsoleServer> server;
  int port = 0;
};

/// A map folder per test, removed after it.
inline std::filesystem::path testFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("vtr_console_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace vtr::console::testing
