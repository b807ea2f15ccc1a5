#pragma once
// What the console streams (server-sent events, console_server.hpp): the state at up to
// state_hz, the left image as JPEG with the features matched to the map at up to frame_hz,
// and every pass outcome. It is a kLatest observer with images: it runs on a thread of its own
// and takes the newest snapshot when it is ready, so a slow encoder or a slow client never
// slows navigation. Messages wait in a short ring with sequence numbers; a client that falls
// behind it gets the newest state and frame instead of a backlog.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "vtr/runtime/observer.hpp"

namespace vtr::console {

struct LiveFeedConfig {
  double state_hz = 10.0;
  double frame_hz = 5.0;
  int jpeg_quality = 70;
  std::size_t ring = 64;  ///< messages kept for clients
};

struct FeedMessage {
  std::uint64_t seq = 0;
  std::string event;  ///< "state", "frame", "outcome"
  std::string data;   ///< JSON text
};

class LiveFeed final : public runtime::Observer {
 public:
  /// describe: the state as JSON text for a snapshot (the same as GET /api/state).
  LiveFeed(LiveFeedConfig config, std::function<std::string(const runtime::Snapshot&)> describe);

  void onSnapshot(const runtime::SnapshotPtr& snapshot) override;
  void onOutcome(const runtime::PassOutcome& outcome) override;
  runtime::ObserverDelivery delivery() const override { return runtime::ObserverDelivery::kLatest; }
  bool wantsImages() const override { return true; }

  /// The messages after `after` (waits up to `timeout` for one); a client further behind than
  /// the ring gets the newest of each kind.
  std::vector<FeedMessage> newer(std::uint64_t after, std::chrono::milliseconds timeout) const;
  /// The newest left image as JPEG (empty before the first frame).
  std::string jpeg() const;
  /// The newest state message (seq 0 before the first snapshot).
  FeedMessage latestState() const;
  /// Wakes every waiting client (the server is stopping).
  void wakeAll();

 private:
  void add(std::string event, std::string data);

  LiveFeedConfig config_;
  std::function<std::string(const runtime::Snapshot&)> describe_;
  std::chrono::steady_clock::time_point last_state_{}, last_frame_{};
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::deque<FeedMessage> ring_;
  std::uint64_t seq_ = 0;
  std::string jpeg_;
};

/// Base64 of `bytes` (RFC 4648, with padding), for images inside JSON.
std::string base64(const std::string& bytes);

}  // namespace vtr::console
