#pragma once
// A WebSocket + HTTP server on one port (Debian's websocketpp on standalone asio), with connections
// named by integer ids so nothing of websocketpp leaks out. It accepts only clients that offer the
// `foxglove.websocket.v1` subprotocol; plain HTTP GETs go to the HTTP handler (the live page).
// This header is C++17: websocketpp 0.8 does not compile as C++20, so its one source file is built
// as C++17 and the rest of the bridge talks to it through this interface.
//
// Threads: one asio thread runs the server and calls every handler. send*() may be called from any
// thread: the message is handed to the asio thread, which drops it (counted) when the connection's
// unsent bytes exceed `maxBufferedBytes` (websocketpp's buffer count is only safe to read there).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sonoservo::bridge {

struct HttpResponse {
  int status = 404;
  std::string contentType = "text/plain";
  std::string body = "not found";
};

struct WebSocketHandlers {
  std::function<void(std::uint64_t connection)> onOpen;
  std::function<void(std::uint64_t connection)> onClose;
  std::function<void(std::uint64_t connection, const std::string& text)> onText;
  std::function<HttpResponse(const std::string& path)> onHttp;
};

class WebSocketServer {
 public:
  /// Listens on address:port (port 0: any free port, see port()); throws std::runtime_error.
  /// Nothing is accepted before start(), so the handlers may use whoever owns this server.
  WebSocketServer(const std::string& address, int port, const std::string& subprotocol, std::size_t maxBufferedBytes,
                  WebSocketHandlers handlers);
  /// Starts the asio thread (accepting clients, calling the handlers).
  void start();
  ~WebSocketServer();  ///< closes every connection and joins the asio thread
  WebSocketServer(const WebSocketServer&) = delete;
  WebSocketServer& operator=(const WebSocketServer&) = delete;

  int port() const;
  /// False when the connection is gone or its buffer is full (the message is dropped).
  bool sendText(std::uint64_t connection, const std::string& text);
  bool sendBinary(std::uint64_t connection, std::vector<std::uint8_t> bytes);
  std::uint64_t dropped() const;  ///< messages dropped for full buffers, all connections

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sonoservo::bridge
