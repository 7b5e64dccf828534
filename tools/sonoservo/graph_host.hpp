#pragma once
// Shared by `sonoservo launch` and `sonoservo container`: builds a container of a launch file and
// waits for termination signals.
#include <sonoservo/runtime/container.hpp>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sonoservo/launch/launch_file.hpp"

namespace sonoservo::cli {

/// --interface / --peer given on the command line replace a container's own settings.
struct NetworkOverride {
  std::optional<std::string> interfaceAddress;
  std::vector<std::string> peers;
};

/// The component types this executable knows (for launch-file validation).
std::vector<std::string> knownComponentTypes();

/// Creates, loads, configures and activates one container. Errors name the container.
std::unique_ptr<runtime::Container> startContainer(const launch::ContainerEntry& entry, int domain,
                                                   const NetworkOverride& network);

runtime::TransportOptions transportFor(const std::string& vendor, int domain, const std::string& participant,
                                       const std::optional<std::string>& interfaceAddress,
                                       const std::vector<std::string>& peers);

/// SIGINT/SIGTERM set this flag instead of killing the process (installed by installStopSignals).
std::atomic<bool>& stopRequested();
void installStopSignals();

}  // namespace sonoservo::cli
