// sonoservo bridge: a Foxglove WebSocket server and the live page in front of a running graph
// (components/bridge/bridge.hpp).
#include <sonoservo/bridge/bridge.hpp>

#include <chrono>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "graph_host.hpp"

namespace sonoservo::cli {
namespace {

struct BridgeCommandOptions {
  std::string vendor = "fastdds", interfaceAddress, address = "127.0.0.1";
  std::vector<std::string> peers;
  int domain = 0, port = 8765;
  double duration = 0.0;
};

void runBridge(const BridgeCommandOptions& o) {
  installStopSignals();
  bridge::BridgeOptions options;
  options.transport =
      transportFor(o.vendor, o.domain, "sonoservo/bridge",
                   o.interfaceAddress.empty() ? std::nullopt : std::optional(o.interfaceAddress), o.peers);
  options.address = o.address;
  options.port = o.port;
  bridge::Bridge server(options);
  std::cout << "bridge: foxglove.websocket.v1 on ws://" << o.address << ":" << server.port()
            << " (Foxglove / Lichtblick: open a Foxglove WebSocket connection)\n"
            << "bridge: live page on http://" << o.address << ":" << server.port() << "/" << std::endl;
  const auto start = std::chrono::steady_clock::now();
  while (!stopRequested().load()) {
    server.poll();
    if (o.duration > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(o.duration)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  const auto s = server.stats();
  std::cout << "bridge: " << s.channels << " channels, " << s.forwarded << " messages forwarded, " << s.dropped
            << " dropped for slow clients" << std::endl;
}

}  // namespace

void addBridgeCommand(CLI::App& app) {
  auto o = std::make_shared<BridgeCommandOptions>();
  auto* cmd = app.add_subcommand("bridge", "Foxglove WebSocket server and live page for a running graph.");
  cmd->add_option("--port", o->port, "TCP port (0: any free port)");
  cmd->add_option("--address", o->address, "IPv4 address to listen on (default 127.0.0.1: this host only)");
  cmd->add_option("--vendor", o->vendor, "fastdds | cyclonedds (either sees a mixed graph)");
  cmd->add_option("--domain", o->domain, "DDS domain (0..232)");
  cmd->add_option("--interface", o->interfaceAddress, "IPv4 address of the DDS interface (default 127.0.0.1)");
  cmd->add_option("--peer", o->peers, "IPv4 address of another DDS host (repeatable)");
  cmd->add_option("--duration", o->duration, "stop after S seconds (default: until Ctrl-C)");
  cmd->callback([o] { runBridge(*o); });
}

}  // namespace sonoservo::cli
