#pragma once
// The idlc topic descriptor of every type in idl/, looked up by DDS type name.
#include <dds/dds.h>

#include <string_view>

namespace sonoservo::runtime {

/// Throws std::invalid_argument if idl/ has no type of that name.
const dds_topic_descriptor_t& cycloneDescriptor(std::string_view ddsTypeName);

}  // namespace sonoservo::runtime
