#include <sonoservo/runtime/message_format.hpp>
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/runtime/topic_tools.hpp>

#include <yaml-cpp/yaml.h>

#include <sstream>
#include <stdexcept>

namespace sonoservo::runtime {

namespace {

namespace bi = builtin_interfaces::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace sm = sensor_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;
namespace stdm = std_msgs::msg::dds_;

constexpr std::size_t kBytesShown = 16;

YAML::Node flowSequence(const std::vector<double>& values) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (double v : values) node.push_back(v);
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

YAML::Node toYaml(const bi::Time_& m) { YAML::Node n; n["sec"] = m.sec(); n["nanosec"] = m.nanosec(); return n; }
YAML::Node toYaml(const bi::Duration_& m) { YAML::Node n; n["sec"] = m.sec(); n["nanosec"] = m.nanosec(); return n; }
YAML::Node toYaml(const stdm::Header_& m) { YAML::Node n; n["stamp"] = toYaml(m.stamp()); n["frame_id"] = m.frame_id(); return n; }
YAML::Node toYaml(const gm::Vector3_& m) { YAML::Node n; n["x"] = m.x(); n["y"] = m.y(); n["z"] = m.z(); return n; }
YAML::Node toYaml(const gm::Point_& m) { YAML::Node n; n["x"] = m.x(); n["y"] = m.y(); n["z"] = m.z(); return n; }
YAML::Node toYaml(const gm::Quaternion_& m) {
  YAML::Node n; n["x"] = m.x(); n["y"] = m.y(); n["z"] = m.z(); n["w"] = m.w(); return n;
}
YAML::Node toYaml(const gm::Pose_& m) { YAML::Node n; n["position"] = toYaml(m.position()); n["orientation"] = toYaml(m.orientation()); return n; }
YAML::Node toYaml(const gm::PoseStamped_& m) { YAML::Node n; n["header"] = toYaml(m.header()); n["pose"] = toYaml(m.pose()); return n; }
YAML::Node toYaml(const gm::Twist_& m) { YAML::Node n; n["linear"] = toYaml(m.linear()); n["angular"] = toYaml(m.angular()); return n; }
YAML::Node toYaml(const gm::TwistStamped_& m) { YAML::Node n; n["header"] = toYaml(m.header()); n["twist"] = toYaml(m.twist()); return n; }
YAML::Node toYaml(const gm::Wrench_& m) { YAML::Node n; n["force"] = toYaml(m.force()); n["torque"] = toYaml(m.torque()); return n; }
YAML::Node toYaml(const gm::WrenchStamped_& m) { YAML::Node n; n["header"] = toYaml(m.header()); n["wrench"] = toYaml(m.wrench()); return n; }
YAML::Node toYaml(const sm::Image_& m) {
  YAML::Node n;
  n["header"] = toYaml(m.header());
  n["height"] = m.height();
  n["width"] = m.width();
  n["encoding"] = m.encoding();
  n["is_bigendian"] = static_cast<int>(m.is_bigendian());  // uint8: not a character
  n["step"] = m.step();
  std::ostringstream bytes;  // (string operator+ here trips GCC 12's false -Wrestrict)
  bytes << m.data().size() << " bytes:";
  for (std::size_t i = 0; i < std::min(kBytesShown, m.data().size()); ++i) bytes << ' ' << static_cast<int>(m.data()[i]);
  if (m.data().size() > kBytesShown) bytes << " ...";
  n["data"] = bytes.str();
  return n;
}
YAML::Node toYaml(const so::ImageGeometry_& m) {
  YAML::Node n;
  n["header"] = toYaml(m.header());
  n["width_px"] = m.width_px(); n["height_px"] = m.height_px();
  n["spacing_x"] = m.spacing_x(); n["spacing_y"] = m.spacing_y();
  n["origin_x"] = m.origin_x(); n["origin_y"] = m.origin_y();
  n["width"] = m.width(); n["depth"] = m.depth();
  n["probe_kind"] = static_cast<int>(m.probe_kind());
  return n;
}
YAML::Node toYaml(const so::Point2_& m) { YAML::Node n; n["x"] = m.x(); n["y"] = m.y(); n.SetStyle(YAML::EmitterStyle::Flow); return n; }
YAML::Node toYaml(const so::Contour_& m) {
  YAML::Node n;
  n["header"] = toYaml(m.header());
  n["frame_sequence"] = m.frame_sequence(); n["section_id"] = m.section_id();
  n["points"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& p : m.points()) n["points"].push_back(toYaml(p));
  n["quality"] = m.quality();
  return n;
}
YAML::Node toYaml(const so::NormalField_& m) {
  YAML::Node n;
  n["header"] = toYaml(m.header());
  n["frame_sequence"] = m.frame_sequence(); n["section_id"] = m.section_id();
  n["normals"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& v : m.normals()) {
    YAML::Node normal = toYaml(v);
    normal.SetStyle(YAML::EmitterStyle::Flow);
    n["normals"].push_back(normal);
  }
  n["points"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& p : m.points()) n["points"].push_back(toYaml(p));
  return n;
}
YAML::Node toYaml(const so::ServoTarget_& m) {
  YAML::Node n;
  n["header"] = toYaml(m.header());
  n["target_id"] = m.target_id(); n["feature_set"] = m.feature_set(); n["s_star"] = flowSequence(m.s_star());
  n["has_pose"] = m.has_pose(); n["pose"] = toYaml(m.pose()); n["tolerance"] = m.tolerance();
  return n;
}
YAML::Node toYaml(const so::ServoFeatures_& m) {
  YAML::Node n;
  n["header"] = toYaml(m.header());
  n["frame_sequence"] = m.frame_sequence(); n["target_id"] = m.target_id();
  YAML::Node names(YAML::NodeType::Sequence);
  for (const auto& name : m.names()) names.push_back(name);
  names.SetStyle(YAML::EmitterStyle::Flow);
  n["names"] = names;
  n["s"] = flowSequence(m.s()); n["s_star"] = flowSequence(m.s_star()); n["error"] = flowSequence(m.error());
  n["rows"] = m.rows(); n["cols"] = m.cols();
  n["interaction_matrix"] = flowSequence(m.interaction_matrix());
  return n;
}
YAML::Node toYaml(const so::ServoStatus_& m) {
  YAML::Node n;
  n["header"] = toYaml(m.header());
  n["state"] = static_cast<int>(m.state()); n["target_id"] = m.target_id(); n["iteration"] = m.iteration();
  n["error_norm"] = m.error_norm(); n["fault_reason"] = m.fault_reason();
  return n;
}
YAML::Node toYaml(const so::RobotState_& m) {
  YAML::Node n;
  n["header"] = toYaml(m.header());
  n["mode"] = static_cast<int>(m.mode());
  n["probe_pose"] = toYaml(m.probe_pose()); n["probe_twist"] = toYaml(m.probe_twist());
  n["commanded_twist"] = toYaml(m.commanded_twist()); n["last_command_stamp"] = toYaml(m.last_command_stamp());
  n["wrench"] = toYaml(m.wrench());
  return n;
}

}  // namespace

std::string formatMessage(const MessageType& type, const void* sample) {
  if (!sample) throw std::invalid_argument("formatMessage: null sample");
  std::string text;
  const bool known = std::apply(
      [&](auto... messages) {
        auto tryFormat = [&](auto message) {
          using T = decltype(message);
          if (type.ddsTypeName != messageType<T>().ddsTypeName) return false;
          text = YAML::Dump(toYaml(*static_cast<const T*>(sample)));
          return true;
        };
        return (tryFormat(messages) || ...);
      },
      AllMessages{});
  if (!known) throw std::invalid_argument("formatMessage: unknown type '" + type.ddsTypeName + "'");
  return text;
}

std::unique_ptr<RawReader> echoTopic(Transport& transport, const std::string& topic, const MessageType& type,
                                     std::function<void(const std::string& yaml)> print) {
  if (!print) throw std::invalid_argument("echoTopic needs a print function");
  return transport.createReader(topic, type, observerQos(),
                                [&type, print = std::move(print)](void* sample, const SampleMeta&) {
                                  print(formatMessage(type, sample));
                                });
}

}  // namespace sonoservo::runtime
