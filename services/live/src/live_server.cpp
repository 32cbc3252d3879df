// The Foxglove WebSocket protocol, server side (foxglove.websocket.v1,
// https://github.com/foxglove/ws-protocol): text messages serverInfo, advertise and status out,
// subscribe and unsubscribe in; binary MessageData out (opcode 1, uint32 subscription id,
// uint64 timestamp [ns], payload; little-endian). The WebSocket itself is ws_endpoint's.
#include "rovercosim/live/live_server.hpp"

#include <arpa/inet.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ws_endpoint.hpp"

namespace rovercosim::live {
namespace {

using Clock = std::chrono::steady_clock;
using detail::ClientId;
constexpr const char* kSubprotocol = "foxglove.websocket.v1";
/// A viewer with more than this waiting in its send buffer misses messages until it catches up.
constexpr std::size_t kMaxBufferedBytes = 4u << 20;
/// Frames handed to the server thread and not sent yet, at most.
constexpr int kMaxPendingFrames = 4;
/// Channel ids: 1 + the index in logger::telemetryChannels(true).
constexpr std::uint32_t kHeaderChannel = 1, kFirstStepChannel = 2, kSceneChannel = 6, kTransformsChannel = 7;

/// One frame: the messages of one step, by channel id.
struct Frame {
  std::uint64_t time_ns = 0;
  std::vector<std::pair<std::uint32_t, std::string>> messages;
};

std::string messageData(std::uint32_t subscription, std::uint64_t time_ns, const std::string& payload) {
  std::string out(1 + 4 + 8, '\0');
  out[0] = 0x01;
  for (int i = 0; i < 4; ++i) out[1 + i] = static_cast<char>((subscription >> (8 * i)) & 0xffu);
  for (int i = 0; i < 8; ++i) out[5 + i] = static_cast<char>((time_ns >> (8 * i)) & 0xffu);
  out += payload;
  return out;
}

}  // namespace

LiveOptions parseLiveAddress(const std::string& text, const std::string& option) {
  LiveOptions o;
  if (text.empty()) return o;
  const auto colon = text.rfind(':');
  const std::string host = colon == std::string::npos ? "" : text.substr(0, colon);
  const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
  std::size_t used = 0;
  long value = -1;
  try {
    value = std::stol(port, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (port.empty() || used != port.size() || value < 0 || value > 65535) {
    throw std::invalid_argument(option + " " + text + ": expected HOST:PORT or PORT, PORT in [0, 65535] (0: any free)");
  }
  if (!host.empty()) {
    unsigned char address[16];
    const std::string bare = host.size() > 2 && host.front() == '[' && host.back() == ']' ? host.substr(1, host.size() - 2) : host;
    if (::inet_pton(AF_INET, bare.c_str(), address) != 1 && ::inet_pton(AF_INET6, bare.c_str(), address) != 1) {
      throw std::invalid_argument(option + " " + text + ": HOST must be an IP address of this machine (127.0.0.1: this "
                                  "host only, 0.0.0.0: every interface)");
    }
    o.host = bare;
  }
  o.port = static_cast<std::uint16_t>(value);
  return o;
}

class LiveServer::Impl {
 public:
  Impl(const LiveOptions& o, const logger::RunHeaderInfo& header, const logger::SceneGeometry& scene)
      : scene_(scene), channels_(logger::telemetryChannels(true)), header_payload_(logger::encodeRunHeader(header)),
        name_("rovercosim " + header.scenario_name), session_(std::to_string(header.run_id)) {
    if (!(o.rate_hz > 0.0 && o.rate_hz <= 1000.0)) {
      throw std::invalid_argument("live rate " + std::to_string(o.rate_hz) + " Hz: must be in (0, 1000]");
    }
    period_ = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate_hz));
    detail::WsHandlers h;
    h.opened = [this](ClientId c) { opened(c); };
    h.closed = [this](ClientId c) { subscriptions_.erase(c); };
    h.text = [this](ClientId c, const std::string& text) { received(c, text); };
    try {
      ws_ = std::make_unique<detail::WsEndpoint>(o.host, o.port, kSubprotocol, std::move(h));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string("live: ") + e.what() + " (port 0 takes a free one)");
    }
  }

  ~Impl() { close(); }

  std::uint16_t port() const { return ws_->port(); }

  void onStep(const logger::StepRecord& r) {
    if (closed_) return;
    const auto now = Clock::now();
    if (now < next_due_) return;
    next_due_ = now + period_;
    ++frames_;
    if (pending_.load() >= kMaxPendingFrames) {
      ++frames_dropped_;
      return;
    }
    auto frame = std::make_shared<Frame>();
    frame->time_ns = static_cast<std::uint64_t>(std::llround(std::max(0.0, r.kinematics.time_s) * 1e9));
    logger::encodeStep(r, payloads_);
    for (std::uint32_t i = 0; i < 4; ++i) frame->messages.emplace_back(kFirstStepChannel + i, payloads_[i]);
    frame->messages.emplace_back(kSceneChannel, scene_.sceneUpdate(r));
    frame->messages.emplace_back(kTransformsChannel, scene_.frameTransforms(r));
    ++pending_;
    ws_->post([this, frame] {
      --pending_;
      broadcast(*frame);
    });
  }

  void close() {
    if (closed_.exchange(true)) return;
    ws_->post([this] {
      for (const auto& [client, subs] : subscriptions_) {
        ws_->sendText(client, nlohmann::json{{"op", "status"}, {"level", 0}, {"message", "run ended"}}.dump());
      }
      ws_->closeAll("run ended");
    });
    // Viewers that read answer the close within milliseconds; one that does not (stalled,
    // stopped) is not waited for: the run's end is not the viewer's to delay.
    const auto deadline = Clock::now() + std::chrono::milliseconds(100);
    while (Clock::now() < deadline && ws_->openClients() > 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ws_->stop();
  }

  LiveCounters counters() const {
    return {frames_.load(), sent_.load(), dropped_.load(), frames_dropped_.load()};
  }

 private:
  void opened(ClientId c) {
    subscriptions_[c] = {};
    ws_->sendText(c, nlohmann::json{{"op", "serverInfo"},
                                    {"name", name_},
                                    {"capabilities", nlohmann::json::array()},
                                    {"supportedEncodings", nlohmann::json::array()},
                                    {"metadata", nlohmann::json::object()},
                                    {"sessionId", session_}}
                         .dump());
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      const logger::TelemetryChannel& ch = channels_[i];
      list.push_back({{"id", i + 1},
                      {"topic", ch.topic},
                      {"encoding", "protobuf"},
                      {"schemaName", ch.schema.name},
                      {"schema", detail::base64(ch.schema.descriptor_set)},
                      {"schemaEncoding", "protobuf"}});
    }
    ws_->sendText(c, nlohmann::json{{"op", "advertise"}, {"channels", list}}.dump());
  }

  void received(ClientId c, const std::string& text) {
    const auto it = subscriptions_.find(c);
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (it == subscriptions_.end() || !j.is_object()) return;
    const std::string op = j.value("op", std::string());
    if (op == "subscribe") {
      for (const auto& s : j.value("subscriptions", nlohmann::json::array())) {
        if (!s.is_object()) continue;
        const auto sub = s.value("id", 0u), channel = s.value("channelId", 0u);
        if (channel < 1 || channel > channels_.size()) continue;
        it->second[sub] = channel;
        // The run header is written once, at the start: a viewer subscribing later gets it now.
        if (channel == kHeaderChannel) send(c, messageData(sub, 0, header_payload_));
      }
    } else if (op == "unsubscribe") {
      for (const auto& id : j.value("subscriptionIds", nlohmann::json::array())) {
        if (id.is_number_unsigned()) it->second.erase(id.get<std::uint32_t>());
      }
    }
  }

  void broadcast(const Frame& frame) {
    for (const auto& [client, subs] : subscriptions_) {
      for (const auto& [sub, channel] : subs) {
        for (const auto& [ch, payload] : frame.messages) {
          if (ch == channel) send(client, messageData(sub, frame.time_ns, payload));
        }
      }
    }
  }

  void send(ClientId c, const std::string& bytes) { ws_->sendBinary(c, bytes, kMaxBufferedBytes) ? ++sent_ : ++dropped_; }

  logger::SceneBuilder scene_;
  std::vector<logger::TelemetryChannel> channels_;
  std::string header_payload_, name_, session_;
  std::unique_ptr<detail::WsEndpoint> ws_;
  // Server thread only: per viewer, subscription id -> channel id.
  std::map<ClientId, std::map<std::uint32_t, std::uint32_t>> subscriptions_;
  // Run thread only.
  Clock::duration period_{};
  Clock::time_point next_due_{};
  std::array<std::string, 4> payloads_;
  // Both.
  std::atomic<int> pending_{0};
  std::atomic<std::uint64_t> frames_{0}, sent_{0}, dropped_{0}, frames_dropped_{0};
  std::atomic<bool> closed_{false};
};

LiveServer::LiveServer(const LiveOptions& options, const logger::RunHeaderInfo& header,
                       const logger::SceneGeometry& scene)
    : impl_(std::make_unique<Impl>(options, header, scene)) {}
LiveServer::~LiveServer() = default;
std::uint16_t LiveServer::port() const { return impl_->port(); }
void LiveServer::onStep(const logger::StepRecord& record) { impl_->onStep(record); }
void LiveServer::close() { impl_->close(); }
LiveCounters LiveServer::counters() const { return impl_->counters(); }

}  // namespace rovercosim::live
