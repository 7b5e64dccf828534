#pragma once
// The ROS 2 name and .msg definition of every struct in idl/, generated at build time from the IDL
// (idl/idl_to_ros2msg.py), so a recording names and describes its types the way rosbag2 does:
// schema name `geometry_msgs/msg/TwistStamped`, encoding `ros2msg`, the definition followed by its
// dependencies (a line of 80 '=', `MSG: pkg/Name`, that type's definition).
#include <string_view>
#include <vector>

namespace sonoservo::msgs {

struct Ros2Schema {
  std::string_view ddsTypeName;  ///< "geometry_msgs::msg::dds_::TwistStamped_"
  std::string_view name;         ///< "geometry_msgs/msg/TwistStamped"
  std::string_view definition;   ///< concatenated .msg text
};

/// Every struct of idl/, sorted by DDS type name.
const std::vector<Ros2Schema>& ros2Schemas();

/// By DDS type name or by ROS 2 name (either "pkg/msg/Name" or "pkg/Name"); nullptr if unknown.
const Ros2Schema* findRos2SchemaByDdsType(std::string_view ddsTypeName);
const Ros2Schema* findRos2SchemaByName(std::string_view ros2Name);

}  // namespace sonoservo::msgs
