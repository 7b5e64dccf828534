#include "cyclone_descriptors.hpp"

#include <sonoservo/msgs/cyclone/builtin_interfaces.h>
#include <sonoservo/msgs/cyclone/geometry_msgs.h>
#include <sonoservo/msgs/cyclone/sensor_msgs.h>
#include <sonoservo/msgs/cyclone/sonoservo_msgs.h>
#include <sonoservo/msgs/cyclone/std_msgs.h>

#include <stdexcept>
#include <string>

namespace sonoservo::runtime {

namespace {
// idlc names a descriptor <module>_<module>_..._<Type>_desc; the DDS type name is inside it.
const dds_topic_descriptor_t* const kDescriptors[] = {
    &builtin_interfaces_msg_dds__Time__desc,        &builtin_interfaces_msg_dds__Duration__desc,
    &std_msgs_msg_dds__Header__desc,                &geometry_msgs_msg_dds__Vector3__desc,
    &geometry_msgs_msg_dds__Point__desc,            &geometry_msgs_msg_dds__Quaternion__desc,
    &geometry_msgs_msg_dds__Pose__desc,             &geometry_msgs_msg_dds__PoseStamped__desc,
    &geometry_msgs_msg_dds__Twist__desc,            &geometry_msgs_msg_dds__TwistStamped__desc,
    &geometry_msgs_msg_dds__Wrench__desc,           &geometry_msgs_msg_dds__WrenchStamped__desc,
    &sensor_msgs_msg_dds__Image__desc,              &sonoservo_msgs_msg_dds__ImageGeometry__desc,
    &sonoservo_msgs_msg_dds__Point2__desc,          &sonoservo_msgs_msg_dds__Contour__desc,
    &sonoservo_msgs_msg_dds__NormalField__desc,     &sonoservo_msgs_msg_dds__ServoTarget__desc,
    &sonoservo_msgs_msg_dds__ServoFeatures__desc,   &sonoservo_msgs_msg_dds__ServoStatus__desc,
    &sonoservo_msgs_msg_dds__RobotState__desc,
};
}  // namespace

const dds_topic_descriptor_t& cycloneDescriptor(std::string_view ddsTypeName) {
  for (const auto* descriptor : kDescriptors)
    if (ddsTypeName == descriptor->m_typename) return *descriptor;
  throw std::invalid_argument("no Cyclone descriptor for type '" + std::string(ddsTypeName) +
                              "' (is it in idl/ and in cyclone_descriptors.cpp?)");
}

}  // namespace sonoservo::runtime
