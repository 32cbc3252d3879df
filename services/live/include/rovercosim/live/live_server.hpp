// A live view of a run for Foxglove and Lichtblick: a WebSocket server speaking the Foxglove
// WebSocket protocol (foxglove.websocket.v1, server side, read-only) on its own thread. It
// advertises the run's telemetry channels with their protobuf schemas (the recording's: the four
// step topics, the run header, the 3D scene and its transforms) and streams them decimated to a
// rate a viewer can take. It never slows the run: a step hands a frame over only when one is
// due, and a viewer that reads too slowly (or not at all) misses frames.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "rovercosim/logger/step_record.hpp"
#include "rovercosim/logger/telemetry.hpp"

namespace rovercosim::live {

/// Where the server listens and how often it sends.
struct LiveOptions {
  std::string host = "127.0.0.1";  ///< an address of this host (0.0.0.0: every interface)
  std::uint16_t port = 8765;       ///< 0: any free port (port() says which)
  double rate_hz = 30.0;           ///< frames per second of wall time at most, (0, 1000]
};

/// "HOST:PORT", "PORT" or "" (the defaults) into LiveOptions; std::invalid_argument naming
/// `option` otherwise.
LiveOptions parseLiveAddress(const std::string& text, const std::string& option);

/// What the server sent and dropped so far.
struct LiveCounters {
  std::uint64_t frames = 0;          ///< frames handed over by the run
  std::uint64_t messages_sent = 0;   ///< messages queued to viewers
  std::uint64_t messages_dropped = 0;  ///< not sent: the viewer's send buffer was full
  std::uint64_t frames_dropped = 0;  ///< not handed over: the server thread was behind
};

/// The live server as a sink of the run's step records (the monolithic runner's logger, or the
/// logger node of a distributed run).
class LiveServer final : public logger::StepSink {
 public:
  /// Listens at once; throws std::runtime_error naming the address when it cannot.
  LiveServer(const LiveOptions& options, const logger::RunHeaderInfo& header, const logger::SceneGeometry& scene);
  ~LiveServer() override;
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  /// The port the server listens on.
  std::uint16_t port() const;
  /// Hands the step over when a frame is due (rate_hz of wall time); returns at once otherwise.
  void onStep(const logger::StepRecord& record) override;
  /// Sends the last frame, tells the viewers the run ended, closes them and stops. Idempotent.
  void close() override;
  LiveCounters counters() const;

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace rovercosim::live
