#pragma once
// Cyclone DDS domain configuration (XML text) and the process-wide domain registry.
#include <dds/dds.h>

#include <string>

namespace sonoservo::runtime {

/// Loopback only (research §0): 127.0.0.1, no multicast, unicast peer 127.0.0.1, auto participant index.
/// bringup/dds/cyclonedds_loopback.xml is the same configuration for external tools.
std::string cycloneLoopbackConfig();

/// Creates the Cyclone domain once per process (Cyclone allows one configuration per domain id per
/// process; the first transport on a domain configures it) and returns its handle.
dds_entity_t ensureCycloneDomain(int domain, bool loopbackOnly);

}  // namespace sonoservo::runtime
