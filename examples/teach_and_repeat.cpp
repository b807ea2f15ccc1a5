// vtr in under 100 lines: teach the first 20 m of the simulated paper-route, then repeat it
// from a 0.3 m offset, through the runtime's public API alone. The simulator plays the robot:
// it is the frame source, and it drives the commands the runtime sends to the sink.
//   example_teach_and_repeat [MAP_FOLDER]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>

#include "vtr/runtime/runtime.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sim/world_file.hpp"

using namespace vtr;

// The rover's motor driver: keeps the last command the runtime sent.
struct Motors : runtime::CommandSink {
  void send(const control::VelocityCommand& c, double) override {
    std::lock_guard lock(mutex);
    command = c;
  }
  std::mutex mutex;
  control::VelocityCommand command;
};

// One camera frame into the runtime; every frame is processed (a deterministic source).
void push(runtime::Runtime& rt, const sim::StepResult& r) {
  runtime::StereoInput in;
  in.pair.left = r.pair.left;
  in.pair.right = r.pair.right;
  in.pair.stamp = r.pair.stamp;
  rt.push(std::move(in));
  rt.flush();
}

int main(int argc, char** argv) {
  const std::filesystem::path maps = argc > 1 ? argv[1] : std::filesystem::temp_directory_path();
  const sim::WorldSpec world = sim::loadWorld("paper-route");
  sim::Simulator sim(world);
  auto motors = std::make_shared<Motors>();
  runtime::RuntimeSetup setup;
  setup.maps = maps;
  setup.rig = sim.camera().rig;
  setup.T_v_c = sim.camera().T_v_c;
  setup.config.runtime.delivery = runtime::FrameDelivery::kEveryFrame;
  setup.config.runtime.watchdog_s = 10.0;  // simulated time: frames come when rendered
  setup.sink = motors;
  runtime::Runtime rt(setup);

  // Teach: the simulator's pilot drives 20 m, the runtime builds the map.
  runtime::TeachRequest teach;
  teach.route = "example";
  teach.replace = true;
  if (auto r = rt.startTeach(teach); !r) return std::fprintf(stderr, "%s\n", r.reason.c_str()), 1;
  sim::TeachPilot pilot(sim.route());
  while (pilot.progress() < 20.0) {
    push(rt, sim.render());
    for (int k = 0; k < 5; ++k) {
      const sim::PilotCommand c = pilot.command(sim.state(), 0.02);
      sim.advance(c.v, c.omega, 0.02);
    }
  }
  const runtime::CommandResult taught = rt.endTeach();
  std::printf("teach: %s\n", taught.reason.c_str());

  // Repeat: from 0.3 m left of the start, the runtime's commands drive the rover.
  sim.placeAtStart({0.0, 0.3, 0.0});
  runtime::RepeatRequest repeat;
  repeat.route = "example";
  if (auto r = rt.startRepeat(repeat); !r) return std::fprintf(stderr, "%s\n", r.reason.c_str()), 1;
  double sum2 = 0.0;
  int frames = 0;
  while (rt.mode() == runtime::Mode::kRepeating && frames < 1000) {
    push(rt, sim.render());
    const runtime::SnapshotPtr s = rt.latest();
    if (s->repeat && !s->repeat->starting) {
      sum2 += s->repeat->lateral_error * s->repeat->lateral_error;
      if (++frames % 50 == 0)
        std::printf("%6.1f m along, submap %lld, lateral error %+.3f m, %s\n",
                    s->repeat->route_distance, static_cast<long long>(s->repeat->submap.value),
                    s->repeat->lateral_error, s->repeat->localized ? "localized" : "VO only");
    }
    std::lock_guard lock(motors->mutex);
    for (int k = 0; k < 5; ++k) sim.advance(motors->command.v, motors->command.omega, 0.02);
  }
  // Every pass ends with a typed outcome: a kind and a code for a machine, a reason for people.
  const runtime::SnapshotPtr end = rt.latest();
  const bool completed =
      end->last_outcome && end->last_outcome->outcome == runtime::OutcomeKind::kCompleted;
  std::printf("repeat: %s (%s); lateral error RMS %.3f m (estimated) over %d frames\n",
              end->last_outcome ? end->last_outcome->reason.c_str() : "no outcome",
              end->last_outcome ? runtime::toString(end->last_outcome->code).data() : "-",
              std::sqrt(sum2 / std::max(frames, 1)), frames);
  return completed ? 0 : 1;
}
