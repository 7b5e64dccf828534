#include "cyclone_config.hpp"

#include <map>
#include <mutex>
#include <stdexcept>

namespace sonoservo::runtime {

std::string cycloneLoopbackConfig() {
  return R"(<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any">
  <General>
    <Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces>
    <AllowMulticast>false</AllowMulticast>
  </General>
  <Discovery>
    <ParticipantIndex>auto</ParticipantIndex>
    <MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>
    <Peers><Peer address="127.0.0.1"/></Peers>
  </Discovery>
</Domain></CycloneDDS>)";
}

dds_entity_t ensureCycloneDomain(int domain, bool loopbackOnly) {
  static std::mutex mutex;
  static std::map<int, dds_entity_t> domains;
  std::lock_guard lock(mutex);
  if (auto found = domains.find(domain); found != domains.end()) return found->second;
  const std::string config = loopbackOnly ? cycloneLoopbackConfig() : std::string();
  const dds_entity_t handle = dds_create_domain(static_cast<dds_domainid_t>(domain), config.c_str());
  // Already created outside the runtime: use it as it is.
  if (handle == DDS_RETCODE_PRECONDITION_NOT_MET) return domains[domain] = 0;
  if (handle < 0)
    throw std::runtime_error("Cyclone DDS could not create domain " + std::to_string(domain) + ": " +
                             dds_strretcode(handle));
  domains[domain] = handle;
  return handle;
}

}  // namespace sonoservo::runtime
