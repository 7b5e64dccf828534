#include "graph_host.hpp"

#include <sonoservo/runtime/component_registry.hpp>

#include <csignal>
#include <iostream>

namespace sonoservo::cli {

std::vector<std::string> knownComponentTypes() { return runtime::ComponentRegistry::instance().typeNames(); }

runtime::TransportOptions transportFor(const std::string& vendor, int domain, const std::string& participant,
                                       const std::optional<std::string>& interfaceAddress,
                                       const std::vector<std::string>& peers) {
  runtime::TransportOptions t;
  t.vendor = runtime::parseVendor(vendor);
  t.domain = domain;
  t.participantName = participant;
  if (interfaceAddress) t.network.interfaceAddress = *interfaceAddress;
  t.network.peers = peers;
  t.validate();
  return t;
}

std::unique_ptr<runtime::Container> startContainer(const launch::ContainerEntry& entry, int domain,
                                                   const NetworkOverride& network) {
  const auto& address = network.interfaceAddress ? network.interfaceAddress : entry.interfaceAddress;
  const auto& peers = network.peers.empty() ? entry.peers : network.peers;
  runtime::ContainerOptions options{entry.name,
                                    transportFor(entry.vendor, domain, "sonoservo/" + entry.name, address, peers)};
  auto container = std::make_unique<runtime::Container>(options);
  for (const auto& c : entry.components) container->load({c.type, c.name, c.parameters, c.realtime, c.faults});
  container->configureAll();
  container->activateAll();
  return container;
}

namespace {
std::atomic<bool> stop_flag{false};
extern "C" void onStopSignal(int) { stop_flag.store(true); }
}  // namespace

std::atomic<bool>& stopRequested() { return stop_flag; }

void installStopSignals() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace sonoservo::cli
