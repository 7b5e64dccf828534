#pragma once
// Fast DDS participant QoS of the project (loopback profile), shared by the transport and the tools.
#include <sonoservo/runtime/transport.hpp>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace sonoservo::runtime {

eprosima::fastdds::dds::DomainParticipantQos fastddsParticipantQos(const TransportOptions& options);

}  // namespace sonoservo::runtime
