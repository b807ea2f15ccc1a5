// vtr console: the browser console on a session that lives as long as the process: the
// simulator robot in a world, maps in a folder, the page and its API served by vtr itself.
//   vtr console [--world paper-route] [--maps ./maps] [--port 8080] [--bind 127.0.0.1]
//               [--token T] [--read-only] [--pace 1] [--config FILE]
// SIGINT / SIGTERM stop a pass that runs (zero command) and end the console.
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "config_option.hpp"
#include "console/console_server.hpp"
#include "option_checks.hpp"
#include "vtr/geometry/rotations.hpp"
#include "vtr/sim/world.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::cli {
namespace {

struct ConsoleCliOptions {
  std::string world = "paper-route";
  std::string maps = "maps";
  std::string config;
  double pace = 1.0;
  console::ConsoleOptions server;
};

/// 16 random bytes as hex, from the kernel.
std::string randomToken() {
  unsigned char bytes[16] = {};
  const int fd = ::open("/dev/urandom", O_RDONLY | O_CLOEXEC);
  const bool ok = fd >= 0 && ::read(fd, bytes, sizeof bytes) == static_cast<ssize_t>(sizeof bytes);
  if (fd >= 0) ::close(fd);
  if (!ok) throw std::runtime_error("console: cannot read /dev/urandom for a token");
  std::string token;
  char hex[3];
  for (unsigned char b : bytes) {
    std::snprintf(hex, sizeof hex, "%02x", b);
    token += hex;
  }
  return token;
}

/// The world's route as a track: true errors of repeats whose route has no taught track.
std::vector<io::StampedPose> routeTrack(const sim::WorldSpec& world) {
  std::vector<io::StampedPose> track;
  const sim::Route route(world.route_waypoints);
  for (const sim::RoutePoint& p : route.points()) {
    const geometry::Mat3 C =
        Eigen::AngleAxisd(p.heading, geometry::Vec3::UnitZ()).toRotationMatrix();
    track.push_back({p.s, geometry::makeTransform(C, {p.x, p.y, 0.0})});
  }
  return track;
}

/// The session's runtime for a live simulator: every frame processed at its fixed period.
runtime::Config liveSim(runtime::Config config, double rate) {
  config.runtime.delivery = runtime::FrameDelivery::kEveryFrame;
  config.runtime.fixed_frame_dt_s = 1.0 / rate;
  config.runtime.watchdog_s = std::max(config.runtime.watchdog_s, 5.0);  // a loaded renderer
  return config;
}

void runConsole(ConsoleCliOptions opt, SignalStop& signals) {
  const std::shared_ptr<const runtime::StopRequest> stop = signals.arm();
  const sim::WorldSpec world = sim::loadWorld(opt.world);
  std::filesystem::create_directories(opt.maps);
  if (!console::isLoopback(opt.server.bind) && opt.server.token.empty())
    opt.server.token = randomToken();
  sources::SimRobotConfig robot_config;
  robot_config.pace = opt.pace;
  auto robot = std::make_shared<sources::SimRobot>(world, robot_config);
  session::SessionSetup setup;
  setup.maps = opt.maps;
  setup.config = liveSim(loadRunConfig(opt.config), robot_config.rate);
  const runtime::Config config = setup.config;
  session::Session session(robot, std::move(setup));
  console::ConsoleContext context;
  context.session = &session;
  context.robot = robot.get();
  context.world = world.name;
  context.config = config;
  console::ConsoleServer server(context, routeTrack(world), opt.server);
  const int port = server.start();
  const std::string host = opt.server.bind == "0.0.0.0" ? "HOST" : opt.server.bind;
  std::cout << "vtr console: http://" << host << ":" << port << "/"
            << (opt.server.token.empty() ? "" : "?token=" + opt.server.token) << "  (simulator "
            << world.name << ", maps " << opt.maps << (opt.server.read_only ? ", read-only" : "")
            << "); Ctrl-C ends it" << std::endl;
  while (!stop->requested()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  session.runtime().stop(stop->reason());
  server.stop();
  throw runtime::Interrupted("console ended; maps in " + opt.maps);
}

}  // namespace

void addConsoleCommand(CLI::App& app, SignalStop& signals) {
  auto* cmd = app.add_subcommand(
      "console", "Serve the browser console: teach and repeat the simulator robot from a page");
  auto opt = std::make_shared<ConsoleCliOptions>();
  cmd->add_option("--world", opt->world, "Simulator world of the robot")->capture_default_str();
  cmd->add_option("--maps", opt->maps, "Map folder (created if missing)")->capture_default_str();
  cmd->add_option("--port", opt->server.port, "TCP port (0: any free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--bind", opt->server.bind,
                  "Address to listen on; anything but loopback needs a token")
      ->capture_default_str();
  cmd->add_option("--token", opt->server.token,
                  "Token every API request must carry (generated and printed for a non-loopback "
                  "bind)");
  cmd->add_flag("--read-only", opt->server.read_only, "Refuse every command (watch only)");
  cmd->add_option("--pace", opt->pace,
                  "Simulated time against wall time (1: real time; 0: as fast as the CPU allows)")
      ->check(numberIn(0.0, 100.0))
      ->capture_default_str();
  addConfigOption(*cmd, opt->config);
  cmd->callback([opt, &signals] { runConsole(*opt, signals); });
}

}  // namespace vtr::cli
