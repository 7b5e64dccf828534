#include "cyclone_descriptors.hpp"

#include <sonoservo/msgs/cyclone/builtin_interfaces.h>
#include <sonoservo/msgs/cyclone/geometry_msgs.h>
#include <sonoservo/msgs/cyclone/sensor_msgs.h>
#include <sonoservo/msgs/cyclone/sonoservo_msgs.h>
#include <sonoservo/msgs/cyclone/std_msgs.h>

#include <sonoservo/runtime/message_list.hpp>

#include <stdexcept>
#include <string>

namespace sonoservo::runtime {

namespace {
// idlc names a descriptor <module>_<module>_..._<Type>_desc; the DDS type name is inside it.
#define SONOSERVO_CYCLONE_DESCRIPTOR(module, Name, limit) &module##_msg_dds__##Name##_desc,
const dds_topic_descriptor_t* const kDescriptors[] = {SONOSERVO_FOR_EACH_MESSAGE(SONOSERVO_CYCLONE_DESCRIPTOR)};
#undef SONOSERVO_CYCLONE_DESCRIPTOR
}  // namespace

const dds_topic_descriptor_t& cycloneDescriptor(std::string_view ddsTypeName) {
  for (const auto* descriptor : kDescriptors)
    if (ddsTypeName == descriptor->m_typename) return *descriptor;
  throw std::invalid_argument("no Cyclone descriptor for type '" + std::string(ddsTypeName) +
                              "' (is it in idl/ and in runtime/message_list.hpp?)");
}

}  // namespace sonoservo::runtime
