#pragma once
// Cyclone DDS domain configuration (XML text) and the process-wide domain registry.
#include <dds/dds.h>

#include <string>

#include <sonoservo/runtime/transport.hpp>

namespace sonoservo::runtime {

/// One interface, no multicast, unicast discovery through the peers, auto participant index
/// (research §0). With the default NetworkOptions this is bringup/dds/cyclonedds_loopback.xml.
std::string cycloneConfig(const NetworkOptions& network);

/// Creates the Cyclone domain once per process (Cyclone allows one configuration per domain id per
/// process; the first transport on a domain configures it) and returns its handle.
/// A second configuration for a domain already created in this process is an error (naming both).
dds_entity_t ensureCycloneDomain(int domain, const NetworkOptions& network);

}  // namespace sonoservo::runtime
