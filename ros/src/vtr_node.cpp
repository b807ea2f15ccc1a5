#include "vtr_node.hpp"

namespace vtr::ros_edge {

VtrNode::VtrNode() : params_(readParams(pnh_)) {
  std::filesystem::create_directories(params_.maps);
  const runtime::Config config = runtimeConfig(params_);
  const Camera cam = findCamera(nh_, params_);
  ROS_INFO("vtr: rig %.1f px, baseline %.3f m, %d x %d (%s); mount from %s", cam.rig.fx,
           cam.rig.baseline, cam.rig.width, cam.rig.height, cam.rig_source.c_str(),
           cam.mount_source.c_str());
  source_ = std::make_shared<StereoTopicsSource>(nh_, params_.topics, cam.rig, cam.T_v_c);
  sink_ = std::make_shared<CmdVelSink>(nh_, params_.cmd_vel_stamped, params_.frames.base);
  session::SessionSetup setup;
  setup.maps = params_.maps;
  setup.config = config;
  setup.sink = sink_;
  session_ = std::make_unique<session::Session>(source_, std::move(setup));
  runtime::Runtime& rt = session_->runtime();
  rt.addObserver(std::make_shared<RosOutputs>(nh_, pnh_, params_.frames));
  auto paths = std::make_shared<PathPublisher>(pnh_, params_.maps, params_.frames.submap);
  paths->publishRoutes();
  rt.addObserver(paths);
  board_ = std::make_shared<OutcomeBoard>();
  rt.addObserver(board_);
  actions_ = std::make_unique<PassActions>(pnh_, rt, board_);
  if (params_.console_port >= 0) {
    console::ConsoleContext context;
    context.session = session_.get();
    context.config = config;
    console::ConsoleOptions options;
    options.port = params_.console_port;
    options.bind = params_.console_bind;
    options.token = params_.console_token;
    console_ =
        std::make_unique<console::ConsoleServer>(context, std::vector<io::StampedPose>{}, options);
    const int port = console_->start();
    ROS_INFO("vtr: console on http://%s:%d/", params_.console_bind.c_str(), port);
    pnh_.setParam("console_url",
                  "http://" + params_.console_bind + ":" + std::to_string(port) + "/");
  }
  ROS_INFO("vtr: ready, maps in %s, %zu routes", params_.maps.c_str(), rt.routes().size());
}

void VtrNode::shutdown(const std::string& why) {
  if (shut_down_) return;
  shut_down_ = true;
  const runtime::Mode mode = session_->runtime().mode();
  if (mode == runtime::Mode::kTeaching || mode == runtime::Mode::kRepeating ||
      mode == runtime::Mode::kPaused)
    session_->runtime().stop(why, runtime::StopCode::kShutdown);
  sink_->zero();
  if (console_) console_->stop();
  actions_.reset();
}

VtrNode::~VtrNode() {
  shutdown("the node is ending");
  console_.reset();
  session_.reset();  // before the source's subscribers go
}

}  // namespace vtr::ros_edge
