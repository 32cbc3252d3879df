// The WebSocket side of the live server: websocketpp on standalone asio behind plain C++ types.
// ws_endpoint.cpp is the one file compiled as C++17 (websocketpp 0.8 does not compile as C++20);
// nothing of websocketpp or asio leaks out of it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace rovercosim::live::detail {

using ClientId = std::uint64_t;

/// Called on the server thread.
struct WsHandlers {
  std::function<void(ClientId)> opened;
  std::function<void(ClientId)> closed;
  std::function<void(ClientId, const std::string&)> text;  ///< a text message from the client
};

/// A WebSocket server on its own thread, accepting clients that ask for `subprotocol`.
class WsEndpoint {
 public:
  /// Listens on host:port (0: any free port) and starts the thread; std::runtime_error naming
  /// the address when it cannot.
  WsEndpoint(const std::string& host, std::uint16_t port, const std::string& subprotocol, WsHandlers handlers);
  ~WsEndpoint();
  WsEndpoint(const WsEndpoint&) = delete;
  WsEndpoint& operator=(const WsEndpoint&) = delete;

  std::uint16_t port() const;
  /// Runs `fn` on the server thread.
  void post(std::function<void()> fn);
  /// Clients connected now (any thread).
  std::size_t openClients() const;
  /// Stops accepting, ends every connection and joins the thread (any thread but the server's).
  void stop();

  // Server thread only:
  void sendText(ClientId client, const std::string& text);
  /// Queues a binary message; false (not sent) when the client's send buffer holds more than
  /// `max_buffered` bytes already, or the client is gone.
  bool sendBinary(ClientId client, const std::string& bytes, std::size_t max_buffered);
  /// Starts the closing handshake with every client and stops accepting new ones.
  void closeAll(const std::string& reason);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Base64 (RFC 4648, with padding).
std::string base64(const std::string& bytes);

}  // namespace rovercosim::live::detail
