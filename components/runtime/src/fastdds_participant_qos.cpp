#include "fastdds_participant_qos.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

namespace sonoservo::runtime {

namespace dds = eprosima::fastdds::dds;

namespace {

// Large images need socket buffers bigger than one frame: with the OS defaults Fast UDP loses
// 59-96 % of 300 KB - 1 MiB samples (research §3). 4 MiB = net.core.rmem_max on this host.
constexpr uint32_t kSocketBufferBytes = 4 * 1024 * 1024;
// Participants probed at each initial peer (default 4): graphs + tools exceed that on one host.
constexpr uint32_t kInitialPeersRange = 32;

eprosima::fastrtps::rtps::Locator_t udpLocator(const std::string& address) {
  eprosima::fastrtps::rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, address);
  return locator;
}

}  // namespace

// One interface (127.0.0.1 by default), unicast discovery through the peers, no multicast
// (research §0), built in code so no XML file has to be found at run time;
// bringup/dds/fastdds_loopback.xml is the default profile for external tools.
dds::DomainParticipantQos fastddsParticipantQos(const TransportOptions& options) {
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name(options.participantName);
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->sendBufferSize = kSocketBufferBytes;
  udp->receiveBufferSize = kSocketBufferBytes;
  udp->maxInitialPeersRange = kInitialPeersRange;
  const std::string& address = options.network.interfaceAddress;
  udp->interfaceWhiteList.push_back(address);
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(udpLocator(address));
  qos.wire_protocol().default_unicast_locator_list.push_back(udpLocator(address));
  for (const auto& peer : options.network.discoveryPeers())
    qos.wire_protocol().builtin.initialPeersList.push_back(udpLocator(peer));
  // Discovery that recovers quickly from a missed first announcement (default: one per 3 s), which
  // made Fast -> Cyclone matches take ~3 s when Cyclone came up a moment later. Cheap on loopback.
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.initial_announcements.count = 10;
  discovery.initial_announcements.period = eprosima::fastrtps::Duration_t(0, 100000000);
  discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(1, 0);
  qos.transport().user_transports.push_back(udp);
  qos.transport().use_builtin_transports = false;
  return qos;
}

}  // namespace sonoservo::runtime
