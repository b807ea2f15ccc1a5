#include "console/live_feed.hpp"

#include <opencv2/imgcodecs.hpp>

#include "vtr/serialize/json.hpp"

namespace vtr::console {
namespace {

using Clock = std::chrono::steady_clock;

bool due(Clock::time_point& last, double hz) {
  const auto now = Clock::now();
  if (hz <= 0.0 || now - last < std::chrono::duration<double>(1.0 / hz)) return false;
  last = now;
  return true;
}

/// The features of the frame as [u, v, inlier] rows, and what they were matched to.
serialize::Json features(const runtime::Snapshot& s) {
  const std::vector<localization::MatchedFeature>* list = nullptr;
  if (s.repeat) list = &s.repeat->features;
  if (s.teach) list = &s.teach->features;
  serialize::Json rows = serialize::Json::array();
  if (list)
    for (const auto& f : *list)
      rows.push_back({static_cast<int>(f.u + 0.5f), static_cast<int>(f.v + 0.5f), f.inlier});
  return rows;
}

}  // namespace

std::string base64(const std::string& bytes) {
  static constexpr char kTable[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 18; k >= 0; k -= 6) out += kTable[(n >> k) & 63];
  }
  if (i < bytes.size()) {
    unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kTable[(n >> 18) & 63];
    out += kTable[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kTable[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

LiveFeed::LiveFeed(LiveFeedConfig config,
                   std::function<std::string(const runtime::Snapshot&)> describe)
    : config_(config), describe_(std::move(describe)) {}

void LiveFeed::add(std::string event, std::string data) {
  {
    const std::lock_guard lock(mutex_);
    ring_.push_back({++seq_, std::move(event), std::move(data)});
    while (ring_.size() > config_.ring) ring_.pop_front();
  }
  changed_.notify_all();
}

void LiveFeed::onSnapshot(const runtime::SnapshotPtr& s) {
  // Changes of mode always go out; frames at the configured rates.
  if (!s->frame || due(last_state_, config_.state_hz)) add("state", describe_(*s));
  if (!s->frame || !s->view || s->view->left.empty() || !due(last_frame_, config_.frame_hz)) return;
  std::vector<unsigned char> buffer;
  if (!cv::imencode(".jpg", s->view->left, buffer,
                    {cv::IMWRITE_JPEG_QUALITY, config_.jpeg_quality}))
    return;
  std::string jpeg(buffer.begin(), buffer.end());
  const serialize::Json frame = {{"sequence", s->sequence},
                                 {"stamp", serialize::rounded(s->stamp, 3)},
                                 {"width", s->view->left.cols},
                                 {"height", s->view->left.rows},
                                 {"kind", s->repeat  ? "repeat"
                                          : s->teach ? "teach"
                                                     : "idle"},
                                 {"features", features(*s)},
                                 {"jpeg", base64(jpeg)}};
  {
    const std::lock_guard lock(mutex_);
    jpeg_ = std::move(jpeg);
  }
  add("frame", frame.dump());
}

void LiveFeed::onOutcome(const runtime::PassOutcome& outcome) {
  add("outcome", serialize::toJson(outcome).dump());
}

std::vector<FeedMessage> LiveFeed::newer(std::uint64_t after,
                                         std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return seq_ > after; });
  std::vector<FeedMessage> out;
  if (ring_.empty() || seq_ <= after) return out;
  if (ring_.front().seq > after + 1) {  // fell behind the ring: the newest of each kind
    for (const char* kind : {"outcome", "state", "frame"})
      for (auto it = ring_.rbegin(); it != ring_.rend(); ++it)
        if (it->event == kind) {
          out.push_back(*it);
          break;
        }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.seq < b.seq; });
    return out;
  }
  for (const FeedMessage& m : ring_)
    if (m.seq > after) out.push_back(m);
  return out;
}

std::string LiveFeed::jpeg() const {
  const std::lock_guard lock(mutex_);
  return jpeg_;
}

FeedMessage LiveFeed::latestState() const {
  const std::lock_guard lock(mutex_);
  for (auto it = ring_.rbegin(); it != ring_.rend(); ++it)
    if (it->event == "state") return *it;
  return {};
}

void LiveFeed::wakeAll() { changed_.notify_all(); }

}  // namespace vtr::console
