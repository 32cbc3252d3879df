// websocketpp 0.8 on standalone asio, compiled as C++17 (see ws_endpoint.hpp).
#define ASIO_STANDALONE
#include "ws_endpoint.hpp"

#include <websocketpp/base64/base64.hpp>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <atomic>
#include <map>
#include <stdexcept>
#include <thread>

namespace rovercosim::live::detail {

using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

struct WsEndpoint::Impl {
  Server server;
  std::thread thread;
  std::uint16_t port = 0;
  std::string subprotocol;
  WsHandlers handlers;
  // Server thread only.
  std::map<ClientId, Hdl> clients;
  std::map<Hdl, ClientId, std::owner_less<Hdl>> ids;
  ClientId next_id = 1;
  std::atomic<std::size_t> open{0};
  bool stopped = false;

  void forget(Hdl h) {
    const auto it = ids.find(h);
    if (it == ids.end()) return;
    const ClientId id = it->second;
    clients.erase(id);
    ids.erase(it);
    --open;
    if (handlers.closed) handlers.closed(id);
  }
};

WsEndpoint::WsEndpoint(const std::string& host, std::uint16_t port, const std::string& subprotocol, WsHandlers handlers)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.subprotocol = subprotocol;
  d.handlers = std::move(handlers);
  d.server.clear_access_channels(websocketpp::log::alevel::all);
  d.server.clear_error_channels(websocketpp::log::elevel::all);
  d.server.init_asio();
  d.server.set_reuse_addr(true);
  d.server.set_validate_handler([&d](Hdl h) {
    const auto con = d.server.get_con_from_hdl(h);
    for (const std::string& p : con->get_requested_subprotocols()) {
      if (p == d.subprotocol) {
        con->select_subprotocol(p);
        return true;
      }
    }
    return false;
  });
  d.server.set_open_handler([&d](Hdl h) {
    const ClientId id = d.next_id++;
    d.clients[id] = h;
    d.ids[h] = id;
    ++d.open;
    if (d.handlers.opened) d.handlers.opened(id);
  });
  d.server.set_close_handler([&d](Hdl h) { d.forget(h); });
  d.server.set_fail_handler([&d](Hdl h) { d.forget(h); });
  d.server.set_message_handler([&d](Hdl h, Server::message_ptr m) {
    const auto it = d.ids.find(h);
    if (it != d.ids.end() && m->get_opcode() == websocketpp::frame::opcode::text && d.handlers.text) {
      d.handlers.text(it->second, m->get_payload());
    }
  });
  asio::error_code ec;
  const auto address = asio::ip::make_address(host, ec);
  if (!ec) d.server.listen(asio::ip::tcp::endpoint(address, port), ec);
  if (!ec) d.server.start_accept(ec);
  if (ec) throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port) + ": " + ec.message());
  d.port = d.server.get_local_endpoint(ec).port();
  d.thread = std::thread([&d] { d.server.run(); });
}

WsEndpoint::~WsEndpoint() { stop(); }

std::uint16_t WsEndpoint::port() const { return impl_->port; }

void WsEndpoint::post(std::function<void()> fn) { asio::post(impl_->server.get_io_service(), std::move(fn)); }

std::size_t WsEndpoint::openClients() const { return impl_->open.load(); }

void WsEndpoint::stop() {
  Impl& d = *impl_;
  if (d.stopped) return;
  d.stopped = true;
  d.server.stop();
  if (d.thread.joinable()) d.thread.join();
}

void WsEndpoint::sendText(ClientId client, const std::string& text) {
  const auto it = impl_->clients.find(client);
  if (it == impl_->clients.end()) return;
  asio::error_code ec;
  impl_->server.send(it->second, text, websocketpp::frame::opcode::text, ec);
}

bool WsEndpoint::sendBinary(ClientId client, const std::string& bytes, std::size_t max_buffered) {
  const auto it = impl_->clients.find(client);
  if (it == impl_->clients.end()) return false;
  asio::error_code ec;
  const auto con = impl_->server.get_con_from_hdl(it->second, ec);
  if (ec || con->get_buffered_amount() > max_buffered) return false;
  ec = con->send(bytes.data(), bytes.size(), websocketpp::frame::opcode::binary);
  return !ec;
}

void WsEndpoint::closeAll(const std::string& reason) {
  asio::error_code ec;
  impl_->server.stop_listening(ec);
  for (const auto& [id, h] : impl_->clients) impl_->server.close(h, websocketpp::close::status::normal, reason, ec);
}

std::string base64(const std::string& bytes) { return websocketpp::base64_encode(bytes); }

}  // namespace rovercosim::live::detail
