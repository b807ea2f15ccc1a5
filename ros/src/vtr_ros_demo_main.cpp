// vtr_ros_demo: teach paper-route and repeat it forward and in reverse, over ROS only
// (demo_client.hpp). Usage: vtr_ros_demo --out DIR [--teach-length M] [--no-reverse]
//                           [--timeout S] [--route NAME] [--vtr-pid PID]
#include <ros/ros.h>

#include <iostream>
#include <string>

#include "demo_client.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "vtr_ros_demo", ros::init_options::AnonymousName);
  vtr::ros_edge::DemoClientOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--out")
        o.out = value();
      else if (a == "--route")
        o.route = value();
      else if (a == "--teach-length")
        o.teach_length_m = std::stod(value());
      else if (a == "--timeout")
        o.timeout_s = std::stod(value());
      else if (a == "--no-reverse")
        o.reverse = false;
      else if (a == "--vtr-pid")
        o.vtr_pid = std::stoi(value());
      else
        throw std::invalid_argument("unknown argument " + a);
    } catch (const std::exception& e) {
      std::cerr << "vtr_ros_demo: " << e.what() << "\n";
      return 2;
    }
  }
  ros::AsyncSpinner spinner(2);
  spinner.start();
  try {
    const int incomplete = vtr::ros_edge::runDemoClient(o);
    return incomplete == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << std::endl;
    return 1;
  }
}
