// Built as C++17 (websocketpp 0.8.2 does not compile as C++20): see websocket_server.hpp.
#define ASIO_STANDALONE
#include <sonoservo/bridge/websocket_server.hpp>

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <atomic>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace sonoservo::bridge {

using Server = websocketpp::server<websocketpp::config::asio>;

struct WebSocketServer::Impl {
  Server server;
  std::string subprotocol;
  std::size_t maxBuffered;
  WebSocketHandlers handlers;
  std::mutex mutex;  // guards connections / ids
  std::map<std::uint64_t, websocketpp::connection_hdl> connections;
  std::map<const void*, std::uint64_t> ids;
  std::uint64_t nextId = 1;
  std::atomic<std::uint64_t> droppedCount{0};
  std::thread thread;

  std::uint64_t idOf(const websocketpp::connection_hdl& hdl) {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = ids.find(hdl.lock().get());
    return it == ids.end() ? 0 : it->second;
  }

  /// Hands the message to the asio thread: the buffered amount is read, and the frame queued, there.
  bool send(std::uint64_t id, std::string payload, websocketpp::frame::opcode::value op) {
    websocketpp::connection_hdl hdl;
    {
      std::lock_guard<std::mutex> lock(mutex);
      const auto it = connections.find(id);
      if (it == connections.end()) return false;
      hdl = it->second;
    }
    asio::post(server.get_io_service(), [this, hdl, op, payload = std::move(payload)] {
      websocketpp::lib::error_code ec;
      Server::connection_ptr con = server.get_con_from_hdl(hdl, ec);
      if (ec || !con || con->get_state() != websocketpp::session::state::open) return;
      if (con->get_buffered_amount() > maxBuffered) {
        ++droppedCount;
        return;
      }
      con->send(payload, op);
    });
    return true;
  }
};

WebSocketServer::WebSocketServer(const std::string& address, int port, const std::string& subprotocol,
                                 std::size_t maxBufferedBytes, WebSocketHandlers handlers)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.subprotocol = subprotocol;
  m.maxBuffered = maxBufferedBytes;
  m.handlers = std::move(handlers);
  m.server.clear_access_channels(websocketpp::log::alevel::all);
  m.server.clear_error_channels(websocketpp::log::elevel::all);
  m.server.set_error_channels(websocketpp::log::elevel::fatal);
  m.server.init_asio();
  m.server.set_reuse_addr(true);
  // The client must offer the protocol's subprotocol; it is selected, others are refused.
  m.server.set_validate_handler([&m](websocketpp::connection_hdl hdl) {
    Server::connection_ptr con = m.server.get_con_from_hdl(hdl);
    for (const auto& p : con->get_requested_subprotocols())
      if (p == m.subprotocol) {
        con->select_subprotocol(p);
        return true;
      }
    con->set_status(websocketpp::http::status_code::bad_request, "subprotocol " + m.subprotocol + " required");
    return false;
  });
  m.server.set_open_handler([&m](websocketpp::connection_hdl hdl) {
    std::uint64_t id;
    {
      std::lock_guard<std::mutex> lock(m.mutex);
      id = m.nextId++;
      m.connections[id] = hdl;
      m.ids[hdl.lock().get()] = id;
    }
    if (m.handlers.onOpen) m.handlers.onOpen(id);
  });
  m.server.set_close_handler([&m](websocketpp::connection_hdl hdl) {
    const std::uint64_t id = m.idOf(hdl);
    {
      std::lock_guard<std::mutex> lock(m.mutex);
      m.connections.erase(id);
      m.ids.erase(hdl.lock().get());
    }
    if (id && m.handlers.onClose) m.handlers.onClose(id);
  });
  m.server.set_fail_handler([&m](websocketpp::connection_hdl hdl) {
    std::lock_guard<std::mutex> lock(m.mutex);
    m.ids.erase(hdl.lock().get());
  });
  m.server.set_message_handler([&m](websocketpp::connection_hdl hdl, Server::message_ptr msg) {
    if (msg->get_opcode() != websocketpp::frame::opcode::text) return;  // no client binary ops supported
    const std::uint64_t id = m.idOf(hdl);
    if (id && m.handlers.onText) m.handlers.onText(id, msg->get_payload());
  });
  m.server.set_http_handler([&m](websocketpp::connection_hdl hdl) {
    Server::connection_ptr con = m.server.get_con_from_hdl(hdl);
    HttpResponse r;
    if (m.handlers.onHttp) r = m.handlers.onHttp(con->get_resource());
    con->set_status(static_cast<websocketpp::http::status_code::value>(r.status));
    con->replace_header("Content-Type", r.contentType);
    con->replace_header("Cache-Control", "no-store");
    con->set_body(r.body);
  });
  // Incoming messages are bounded before websocketpp buffers them.
  m.server.set_max_message_size(1 << 20);
  websocketpp::lib::error_code ec;
  m.server.listen(asio::ip::tcp::endpoint(asio::ip::make_address(address, ec), static_cast<unsigned short>(port)), ec);
  if (ec)
    throw std::runtime_error("bridge: cannot listen on " + address + ":" + std::to_string(port) + ": " + ec.message());
  m.server.start_accept(ec);
  if (ec)
    throw std::runtime_error("bridge: cannot accept on " + address + ":" + std::to_string(port) + ": " + ec.message());
}

void WebSocketServer::start() {
  Impl& m = *impl_;
  if (!m.thread.joinable()) m.thread = std::thread([&m] { m.server.run(); });
}

WebSocketServer::~WebSocketServer() {
  Impl& m = *impl_;
  websocketpp::lib::error_code ec;
  m.server.stop_listening(ec);
  std::map<std::uint64_t, websocketpp::connection_hdl> open;
  {
    std::lock_guard<std::mutex> lock(m.mutex);
    open = m.connections;
  }
  for (auto& entry : open) m.server.close(entry.second, websocketpp::close::status::going_away, "bridge stopping", ec);
  m.server.stop();
  if (m.thread.joinable()) m.thread.join();
}

int WebSocketServer::port() const {
  websocketpp::lib::error_code ec;
  return impl_->server.get_local_endpoint(ec).port();
}

bool WebSocketServer::sendText(std::uint64_t connection, const std::string& text) {
  return impl_->send(connection, text, websocketpp::frame::opcode::text);
}

bool WebSocketServer::sendBinary(std::uint64_t connection, std::vector<std::uint8_t> bytes) {
  return impl_->send(connection, std::string(bytes.begin(), bytes.end()), websocketpp::frame::opcode::binary);
}

std::uint64_t WebSocketServer::dropped() const { return impl_->droppedCount.load(); }

}  // namespace sonoservo::bridge
