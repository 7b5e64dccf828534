#pragma once
// How a recording names and describes what crossed the wire, the way `ros2 bag record` writes MCAP:
// channel topics are ROS 2 names ("/robot/cmd_twist" for DDS "rt/robot/cmd_twist"), schemas are
// ROS 2 type names with `ros2msg` definitions, messages are `cdr`, and each channel carries the
// writer's QoS as rosbag2's `offered_qos_profiles` YAML.
#include <sonoservo/runtime/qos.hpp>

#include <string>

namespace sonoservo::recording {

inline constexpr const char* kProfile = "ros2";
inline constexpr const char* kSchemaEncoding = "ros2msg";
inline constexpr const char* kMessageEncoding = "cdr";
inline constexpr const char* kQosKey = "offered_qos_profiles";

/// "rt/robot/cmd_twist" -> "/robot/cmd_twist" (ROS 2 topic of a DDS topic).
std::string ros2TopicName(const std::string& ddsTopic);
/// "/robot/cmd_twist", "robot/cmd_twist" or "rt/robot/cmd_twist" -> "rt/robot/cmd_twist".
std::string ddsTopicName(const std::string& topic);

/// rosbag2's offered_qos_profiles YAML (a list with one profile, the humble field layout: enum
/// numbers for history 1 = keep last, reliability 1 reliable / 2 best effort, durability 1 transient
/// local / 2 volatile, liveliness 1 automatic; durations as sec/nsec, "infinite" as 2147483647 / 4294967295).
std::string offeredQosYaml(const runtime::QosProfile& qos);

/// The first profile of such a YAML; throws std::invalid_argument naming what is wrong.
runtime::QosProfile qosFromOfferedYaml(const std::string& yaml);

}  // namespace sonoservo::recording
