// The console under load during a real repeat: 50 requests a second for 30 s (the state, the
// routes, the passes, refused and malformed commands) while the simulator robot repeats a
// taught route closed loop. Every request is answered, and the pass is not disturbed: it
// completes within the closed-loop bounds of the other repeat tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "console/testing/console_fixture.hpp"
#include "vtr/passes/sim_passes.hpp"

namespace vtr::console {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::ConsoleHarness;

TEST(ConsoleLoad, FiftyRequestsASecondFor30SecondsDuringARepeat) {
  const fs::path maps = testing::testFolder("load");
  passes::SimTeachOptions teach;
  teach.max_length_m = 14.0;
  teach.progress = false;
  const passes::SimTeachResult taught =
      passes::teachInSim(sim::loadWorld("paper-route"), maps / "load.vtrmap", teach);
  io::writeTrajectory(maps / "load.teach_gt.tum", taught.gt, io::TrajectoryFormat::kTum);

  ConsoleHarness c(maps, nullptr, {}, 0.7);  // the real pipelines; 14 m take ~40 s
  ASSERT_EQ(c.post({{"command", "reset"}, {"lateral_m", 0.2}, {"heading_deg", 3}}).status, 200);
  const auto started = c.post({{"command", "repeat"}, {"route", "load"}});
  ASSERT_EQ(started.status, 200) << started.body.dump();
  const std::uint64_t pass = started.body["pass_id"];
  const std::vector<std::pair<std::string, int>> requests = {
      {"/api/state", 200},
      {"/api/routes", 200},
      {"/api/passes", 200},
      {"/api/routes/load", 200},
      {"/api/passes/" + std::to_string(pass) + "/track?from=100", 200}};
  std::vector<double> latency_ms;
  int wrong = 0, sent = 0;
  const auto begin = std::chrono::steady_clock::now();
  for (int k = 0; k < 50 * 30; ++k) {
    std::this_thread::sleep_until(begin + k * 20ms);
    const auto t0 = std::chrono::steady_clock::now();
    int status = 0, expected = 0;
    if (k % 10 == 9) {  // a command that must be refused, or a malformed one
      status = (k % 20 == 9) ? c.post({{"command", "teach"}, {"route", "x"}}).status
                             : c.postText("{not json").status;
      expected = (k % 20 == 9) ? 409 : 400;
    } else {
      const auto& [path, code] = requests[static_cast<std::size_t>(k) % requests.size()];
      status = c.get(path).status;
      expected = code;
    }
    latency_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ++sent;
    wrong += status != expected;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::sort(latency_ms.begin(), latency_ms.end());
  std::printf("%d requests in %.1f s (%.1f/s), latency median %.1f ms, p99 %.1f ms, max %.1f ms\n",
              sent, seconds, sent / seconds, latency_ms[latency_ms.size() / 2],
              latency_ms[latency_ms.size() * 99 / 100], latency_ms.back());
  EXPECT_EQ(wrong, 0) << "every request answered as it should be";
  EXPECT_GE(sent / seconds, 45.0);
  EXPECT_EQ(c.session->runtime().mode(), runtime::Mode::kRepeating) << "still repeating after 30 s";
  ASSERT_TRUE(c.waitMode(runtime::Mode::kIdle, 90.0)) << c.get("/api/state").body.dump();
  const auto state = c.get("/api/state").body;
  EXPECT_EQ(state["last_outcome"]["kind"], "completed") << state["last_outcome"].dump();
  const auto track = c.get("/api/passes/" + std::to_string(pass) + "/track").body;
  double sum2 = 0.0, worst = 0.0;
  std::size_t n = 0;
  for (const auto& p : track["points"]) {
    if (p["true_lat"].is_null() || p["d"].get<double>() < 3.0) continue;  // after the start
    const double lat = p["true_lat"].get<double>();
    sum2 += lat * lat;
    worst = std::max(worst, std::abs(lat));
    ++n;
  }
  ASSERT_GT(n, 100u);
  const double rms = std::sqrt(sum2 / double(n));
  std::printf("the repeat under load: true lateral RMS %.3f m, max %.3f m after 3 m\n", rms, worst);
  EXPECT_LT(rms, 0.10);
  EXPECT_LT(worst, 0.40);
  fs::remove_all(maps);
}

}  // namespace
}  // namespace vtr::console
