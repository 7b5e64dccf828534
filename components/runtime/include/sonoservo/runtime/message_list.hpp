#pragma once
// The one list of the message types generated from idl/: messages.hpp declares them to the runtime
// (payload limits, PubSubTypes, AllMessages) and cyclone_descriptors.cpp finds their idlc
// descriptors from it. A new type in idl/ is added here, and nowhere else in the runtime
// (`sonoservo topic echo` also needs its printer in message_format.cpp: the build says so).
//
// X(module, Type, payload limit): the type is module::msg::dds_::Type (fastddsgen) and
// module_msg_dds__Type_desc (idlc); the limit is a constant of sonoservo::runtime.
#define SONOSERVO_FOR_EACH_MESSAGE(X)                 \
  X(builtin_interfaces, Time_, kMaxPayloadBytes)      \
  X(builtin_interfaces, Duration_, kMaxPayloadBytes)  \
  X(std_msgs, Header_, kMaxPayloadBytes)              \
  X(geometry_msgs, Vector3_, kMaxPayloadBytes)        \
  X(geometry_msgs, Point_, kMaxPayloadBytes)          \
  X(geometry_msgs, Quaternion_, kMaxPayloadBytes)     \
  X(geometry_msgs, Pose_, kMaxPayloadBytes)           \
  X(geometry_msgs, PoseStamped_, kMaxPayloadBytes)    \
  X(geometry_msgs, Twist_, kMaxPayloadBytes)          \
  X(geometry_msgs, TwistStamped_, kMaxPayloadBytes)   \
  X(geometry_msgs, Wrench_, kMaxPayloadBytes)         \
  X(geometry_msgs, WrenchStamped_, kMaxPayloadBytes)  \
  X(sensor_msgs, Image_, kMaxImagePayloadBytes)       \
  X(sonoservo_msgs, ImageGeometry_, kMaxPayloadBytes) \
  X(sonoservo_msgs, Point2_, kMaxPayloadBytes)        \
  X(sonoservo_msgs, Contour_, kMaxPayloadBytes)       \
  X(sonoservo_msgs, NormalField_, kMaxPayloadBytes)   \
  X(sonoservo_msgs, ServoTarget_, kMaxPayloadBytes)   \
  X(sonoservo_msgs, ServoFeatures_, kMaxPayloadBytes) \
  X(sonoservo_msgs, ServoStatus_, kMaxPayloadBytes)   \
  X(sonoservo_msgs, RobotState_, kMaxPayloadBytes)    \
  X(sonoservo_msgs, ForceStatus_, kMaxPayloadBytes)
