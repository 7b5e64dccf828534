#pragma once
// `sonoservo bridge`: a Foxglove WebSocket server (foxglove.websocket.v1) in front of a live graph,
// so Foxglove or Lichtblick connect to it, and the live page it serves on the same port (the probe
// image with the current and desired contours, feature errors and velocities, the servo status).
// Read-only: clients subscribe to the graph's topics (found in discovery, either vendor); the bridge
// forwards each sample's CDR bytes as received, with its ros2msg schema (the recording layout).
//
// Threads: the WebSocket thread handles clients; DDS listener threads forward samples. A client
// that cannot keep up loses messages (counted), never slows the graph.
// Error policy: bad options throw std::invalid_argument; a bad client request gets a status message.
#include <sonoservo/runtime/transport.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace sonoservo::bridge {

struct BridgeOptions {
  runtime::TransportOptions transport;
  std::string address = "127.0.0.1";                        ///< where the server listens (loopback by default)
  int port = 8765;                                          ///< Foxglove's default; 0 = any free port
  std::size_t maxClientBufferBytes = std::size_t{8} << 20;  ///< unsent bytes per client before dropping
  void validate() const;                                    ///< throws std::invalid_argument
};

struct BridgeStats {
  std::size_t clients = 0;
  std::size_t channels = 0;     ///< advertised
  std::uint64_t forwarded = 0;  ///< message frames sent
  std::uint64_t dropped = 0;    ///< not sent: a client's buffer was full
};

class Bridge {
 public:
  explicit Bridge(BridgeOptions options);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  int port() const;
  /// Advertises topics discovered since the last call to every client.
  void poll();
  BridgeStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sonoservo::bridge
