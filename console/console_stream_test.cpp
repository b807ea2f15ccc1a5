// The console's live stream (server-sent events): 20 clients at once each get the state at
// 5 Hz or more and camera frames at 2 Hz or more, and a client that never reads is dropped
// without slowing navigation. On the simulator robot in real time with fake passes.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <thread>

#include "console/testing/console_fixture.hpp"
#include "vtr/runtime/testing/fake_passes.hpp"

namespace vtr::console {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::ConsoleHarness;

struct StreamCount {
  int states = 0, frames = 0;
};

/// Reads /api/stream for `seconds` and counts its events.
StreamCount readStream(int port, double seconds) {
  StreamCount n;
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(5, 0);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::string pending;
  c.Get("/api/stream", [&](const char* data, std::size_t size) {
    pending.append(data, size);
    for (std::size_t at; (at = pending.find("\n\n")) != std::string::npos;) {
      const std::string event = pending.substr(0, at);
      pending.erase(0, at + 2);
      if (event.find("event: state") != std::string::npos) ++n.states;
      if (event.find("event: frame") != std::string::npos) ++n.frames;
    }
    return std::chrono::steady_clock::now() < until;  // false ends the stream
  });
  return n;
}

/// A connected socket that asks for the stream and then never reads a byte.
int neverReadingClient(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  int small = 4096;  // a small window: the server's writes block at once
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) return -1;
  const std::string request = "GET /api/stream HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  if (::send(fd, request.data(), request.size(), 0) < 0) return -1;
  return fd;
}

TEST(ConsoleStream, TwentyClientsAtOnceEachGetTheStateAndTheCamera) {
  const fs::path maps = testing::testFolder("clients");
  ConsoleHarness c(maps, std::make_shared<runtime::testing::FakeFactory>());
  std::vector<StreamCount> counts(20);
  std::vector<std::thread> clients;
  constexpr double kSeconds = 4.0;
  const std::uint64_t frames_before = c.robot->status().frames;
  for (std::size_t i = 0; i < counts.size(); ++i)
    clients.emplace_back([&, i] { counts[i] = readStream(c.port, kSeconds); });
  for (int i = 0; i < 20; ++i) {  // and the API answers meanwhile
    EXPECT_EQ(c.get("/api/state").status, 200);
    std::this_thread::sleep_for(100ms);
  }
  for (auto& t : clients) t.join();
  const double camera_hz = double(c.robot->status().frames - frames_before) / kSeconds;
  int least_states = 1 << 30, least_frames = 1 << 30;
  for (const StreamCount& n : counts) {
    least_states = std::min(least_states, n.states);
    least_frames = std::min(least_frames, n.frames);
  }
  std::printf(
      "20 clients, %.0f s: at least %d states and %d frames each (the robot rendered "
      "%.1f frames a second)\n",
      kSeconds, least_states, least_frames, camera_hz);
  EXPECT_GE(least_states, static_cast<int>(5 * (kSeconds - 1))) << ">= 5 Hz of state";
  // >= 2 Hz of camera, or all there were when the loaded robot renders slower than that.
  const double camera_limit = std::min(2.0, 0.8 * camera_hz);
  EXPECT_GE(least_frames, static_cast<int>(camera_limit * (kSeconds - 1))) << "the camera";
  fs::remove_all(maps);
}

TEST(ConsoleStream, AClientThatNeverReadsIsDroppedWithoutSlowingNavigation) {
  const fs::path maps = testing::testFolder("never");
  ConsoleHarness c(maps, std::make_shared<runtime::testing::FakeFactory>());
  ASSERT_EQ(c.post({{"command", "teach"}, {"route", "r"}}).status, 200);
  std::this_thread::sleep_for(1s);
  const auto frames = [&] { return c.session->runtime().latest()->counters.processed; };
  const std::uint64_t before = frames();
  std::this_thread::sleep_for(3s);
  const double alone = double(frames() - before) / 3.0;
  const int fd = neverReadingClient(c.port);
  ASSERT_GE(fd, 0);
  const std::uint64_t start = frames();
  std::this_thread::sleep_for(6s);  // the server's buffer fills (~1 s), then its write times out
  const double with_it = double(frames() - start) / 6.0;
  std::printf("frames per second: %.1f alone, %.1f with a client that never reads\n", alone,
              with_it);
  EXPECT_GT(with_it, 0.8 * alone) << "navigation goes on at its pace";
  // The server gave up on it after its write timeout (2 s): reading now ends in EOF.
  timeval wait{10, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
  char buffer[65536];
  ssize_t got = 1;
  std::size_t total = 0;
  while ((got = ::recv(fd, buffer, sizeof buffer, 0)) > 0) total += static_cast<std::size_t>(got);
  const int error = errno;
  ::close(fd);
  EXPECT_TRUE(got == 0 || (got < 0 && error == ECONNRESET))
      << "the server closed it (" << total << " bytes were buffered; errno " << error << ")";
  EXPECT_EQ(c.get("/api/state").body["mode"], "teaching");
  fs::remove_all(maps);
}

}  // namespace
}  // namespace vtr::console
