// Lookups over the generated table (ros2_schema.hpp).
#include <sonoservo/msgs/ros2_schema.hpp>

#include <string>

namespace sonoservo::msgs {

const Ros2Schema* findRos2SchemaByDdsType(std::string_view ddsTypeName) {
  for (const auto& schema : ros2Schemas())
    if (schema.ddsTypeName == ddsTypeName) return &schema;
  return nullptr;
}

const Ros2Schema* findRos2SchemaByName(std::string_view ros2Name) {
  for (const auto& schema : ros2Schemas()) {
    if (schema.name == ros2Name) return &schema;
    // "pkg/Name" (ROS 1 style, also accepted by ROS 2 tools) for "pkg/msg/Name"
    const auto slash = schema.name.find("/msg/");
    if (std::string(schema.name.substr(0, slash)) + "/" + std::string(schema.name.substr(slash + 5)) == ros2Name)
      return &schema;
  }
  return nullptr;
}

}  // namespace sonoservo::msgs
