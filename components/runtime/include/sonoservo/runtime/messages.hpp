#pragma once
// Every message class generated from idl/, declared to the runtime. Components include this and use
// the generated classes directly (e.g. sensor_msgs::msg::dds_::Image_).
#include <sonoservo/msgs/fastdds/builtin_interfacesPubSubTypes.h>
#include <sonoservo/msgs/fastdds/geometry_msgsPubSubTypes.h>
#include <sonoservo/msgs/fastdds/sensor_msgsPubSubTypes.h>
#include <sonoservo/msgs/fastdds/sonoservo_msgsPubSubTypes.h>
#include <sonoservo/msgs/fastdds/std_msgsPubSubTypes.h>

#include <sonoservo/runtime/message_type.hpp>

#include <tuple>

SONOSERVO_DECLARE_MESSAGE(builtin_interfaces::msg::dds_, Time_);
SONOSERVO_DECLARE_MESSAGE(builtin_interfaces::msg::dds_, Duration_);
SONOSERVO_DECLARE_MESSAGE(std_msgs::msg::dds_, Header_);
SONOSERVO_DECLARE_MESSAGE(geometry_msgs::msg::dds_, Vector3_);
SONOSERVO_DECLARE_MESSAGE(geometry_msgs::msg::dds_, Point_);
SONOSERVO_DECLARE_MESSAGE(geometry_msgs::msg::dds_, Quaternion_);
SONOSERVO_DECLARE_MESSAGE(geometry_msgs::msg::dds_, Pose_);
SONOSERVO_DECLARE_MESSAGE(geometry_msgs::msg::dds_, PoseStamped_);
SONOSERVO_DECLARE_MESSAGE(geometry_msgs::msg::dds_, Twist_);
SONOSERVO_DECLARE_MESSAGE(geometry_msgs::msg::dds_, TwistStamped_);
SONOSERVO_DECLARE_MESSAGE(geometry_msgs::msg::dds_, Wrench_);
SONOSERVO_DECLARE_MESSAGE(geometry_msgs::msg::dds_, WrenchStamped_);
SONOSERVO_DECLARE_MESSAGE_MAX(sensor_msgs::msg::dds_, Image_, sonoservo::runtime::kMaxImagePayloadBytes);
SONOSERVO_DECLARE_MESSAGE(sonoservo_msgs::msg::dds_, ImageGeometry_);
SONOSERVO_DECLARE_MESSAGE(sonoservo_msgs::msg::dds_, Point2_);
SONOSERVO_DECLARE_MESSAGE(sonoservo_msgs::msg::dds_, Contour_);
SONOSERVO_DECLARE_MESSAGE(sonoservo_msgs::msg::dds_, NormalField_);
SONOSERVO_DECLARE_MESSAGE(sonoservo_msgs::msg::dds_, ServoTarget_);
SONOSERVO_DECLARE_MESSAGE(sonoservo_msgs::msg::dds_, ServoFeatures_);
SONOSERVO_DECLARE_MESSAGE(sonoservo_msgs::msg::dds_, ServoStatus_);
SONOSERVO_DECLARE_MESSAGE(sonoservo_msgs::msg::dds_, RobotState_);

namespace sonoservo::runtime {

/// Every declared message, for tests and tools that iterate over all types.
using AllMessages = std::tuple<
    builtin_interfaces::msg::dds_::Time_, builtin_interfaces::msg::dds_::Duration_, std_msgs::msg::dds_::Header_,
    geometry_msgs::msg::dds_::Vector3_, geometry_msgs::msg::dds_::Point_, geometry_msgs::msg::dds_::Quaternion_,
    geometry_msgs::msg::dds_::Pose_, geometry_msgs::msg::dds_::PoseStamped_, geometry_msgs::msg::dds_::Twist_,
    geometry_msgs::msg::dds_::TwistStamped_, geometry_msgs::msg::dds_::Wrench_,
    geometry_msgs::msg::dds_::WrenchStamped_, sensor_msgs::msg::dds_::Image_,
    sonoservo_msgs::msg::dds_::ImageGeometry_, sonoservo_msgs::msg::dds_::Point2_,
    sonoservo_msgs::msg::dds_::Contour_, sonoservo_msgs::msg::dds_::NormalField_,
    sonoservo_msgs::msg::dds_::ServoTarget_, sonoservo_msgs::msg::dds_::ServoFeatures_,
    sonoservo_msgs::msg::dds_::ServoStatus_, sonoservo_msgs::msg::dds_::RobotState_>;

}  // namespace sonoservo::runtime
