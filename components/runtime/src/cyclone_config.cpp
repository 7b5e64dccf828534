#include "cyclone_config.hpp"

#include <map>
#include <mutex>
#include <stdexcept>

namespace sonoservo::runtime {

std::string cycloneConfig(const NetworkOptions& network) {
  std::string peers;
  for (const auto& peer : network.discoveryPeers()) peers += "<Peer address=\"" + peer + "\"/>";
  return R"(<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any">
  <General>
    <Interfaces><NetworkInterface address=")" +
         network.interfaceAddress + R"("/></Interfaces>
    <AllowMulticast>false</AllowMulticast>
  </General>
  <Discovery>
    <ParticipantIndex>auto</ParticipantIndex>
    <MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>
    <Peers>)" +
         peers + R"(</Peers>
  </Discovery>
</Domain></CycloneDDS>)";
}

dds_entity_t ensureCycloneDomain(int domain, const NetworkOptions& network) {
  static std::mutex mutex;
  static std::map<int, std::pair<dds_entity_t, std::string>> domains;
  std::lock_guard lock(mutex);
  const std::string config = cycloneConfig(network);
  if (auto found = domains.find(domain); found != domains.end()) {
    if (found->second.second != config)
      throw std::invalid_argument("Cyclone DDS domain " + std::to_string(domain) +
                                  " already runs in this process with another network configuration (interface " +
                                  "and peers must be the same for every participant of a process on one domain)");
    return found->second.first;
  }
  const dds_entity_t handle = dds_create_domain(static_cast<dds_domainid_t>(domain), config.c_str());
  // Already created outside the runtime: use it as it is.
  if (handle == DDS_RETCODE_PRECONDITION_NOT_MET) {
    domains[domain] = {0, config};
    return 0;
  }
  if (handle < 0)
    throw std::runtime_error("Cyclone DDS could not create domain " + std::to_string(domain) + ": " +
                             dds_strretcode(handle));
  domains[domain] = {handle, config};
  return handle;
}

}  // namespace sonoservo::runtime
