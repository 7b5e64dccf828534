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

// Streamed straight into a YAML::Emitter (no YAML::Node tree): `topic echo` keeps up with 1 kHz
// state topics, and the CDR fuzz targets, which echo every decoded sample, run ~3x faster.
using E = YAML::Emitter;

template <class T>
void field(E& e, const char* key, const T& value) {
  e << YAML::Key << key << YAML::Value << value;
}
void field(E& e, const char* key, std::uint8_t value) { field(e, key, static_cast<int>(value)); }  // not a char

void flowSequence(E& e, const char* key, const std::vector<double>& values) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : values) e << v;
  e << YAML::EndSeq;
}

template <class M>
void sub(E& e, const char* key, const M& m);

void body(E& e, const bi::Time_& m) {
  field(e, "sec", m.sec());
  field(e, "nanosec", m.nanosec());
}
void body(E& e, const bi::Duration_& m) {
  field(e, "sec", m.sec());
  field(e, "nanosec", m.nanosec());
}
void body(E& e, const stdm::Header_& m) {
  sub(e, "stamp", m.stamp());
  field(e, "frame_id", m.frame_id());
}
void body(E& e, const gm::Vector3_& m) {
  field(e, "x", m.x());
  field(e, "y", m.y());
  field(e, "z", m.z());
}
void body(E& e, const gm::Point_& m) {
  field(e, "x", m.x());
  field(e, "y", m.y());
  field(e, "z", m.z());
}
void body(E& e, const gm::Quaternion_& m) {
  field(e, "x", m.x());
  field(e, "y", m.y());
  field(e, "z", m.z());
  field(e, "w", m.w());
}
void body(E& e, const gm::Pose_& m) {
  sub(e, "position", m.position());
  sub(e, "orientation", m.orientation());
}
void body(E& e, const gm::PoseStamped_& m) {
  sub(e, "header", m.header());
  sub(e, "pose", m.pose());
}
void body(E& e, const gm::Twist_& m) {
  sub(e, "linear", m.linear());
  sub(e, "angular", m.angular());
}
void body(E& e, const gm::TwistStamped_& m) {
  sub(e, "header", m.header());
  sub(e, "twist", m.twist());
}
void body(E& e, const gm::Wrench_& m) {
  sub(e, "force", m.force());
  sub(e, "torque", m.torque());
}
void body(E& e, const gm::WrenchStamped_& m) {
  sub(e, "header", m.header());
  sub(e, "wrench", m.wrench());
}
void body(E& e, const sm::Image_& m) {
  sub(e, "header", m.header());
  field(e, "height", m.height());
  field(e, "width", m.width());
  field(e, "encoding", m.encoding());
  field(e, "is_bigendian", m.is_bigendian());
  field(e, "step", m.step());
  std::ostringstream bytes;  // (string operator+ here trips GCC 12's false -Wrestrict)
  bytes << m.data().size() << " bytes:";
  for (std::size_t i = 0; i < std::min(kBytesShown, m.data().size()); ++i)
    bytes << ' ' << static_cast<int>(m.data()[i]);
  if (m.data().size() > kBytesShown) bytes << " ...";
  field(e, "data", bytes.str());
}
void body(E& e, const so::ImageGeometry_& m) {
  sub(e, "header", m.header());
  field(e, "width_px", m.width_px());
  field(e, "height_px", m.height_px());
  field(e, "spacing_x", m.spacing_x());
  field(e, "spacing_y", m.spacing_y());
  field(e, "origin_x", m.origin_x());
  field(e, "origin_y", m.origin_y());
  field(e, "width", m.width());
  field(e, "depth", m.depth());
  field(e, "probe_kind", m.probe_kind());
}
void body(E& e, const so::Point2_& m) {
  field(e, "x", m.x());
  field(e, "y", m.y());
}
/// A sequence of small maps, each on one line ({x: .., y: ..}).
template <class Item>
void flowMaps(E& e, const char* key, const std::vector<Item>& items) {
  e << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (const auto& item : items) {
    e << YAML::Flow << YAML::BeginMap;
    body(e, item);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}
void body(E& e, const so::Contour_& m) {
  sub(e, "header", m.header());
  field(e, "frame_sequence", m.frame_sequence());
  field(e, "section_id", m.section_id());
  flowMaps(e, "points", m.points());
  field(e, "quality", m.quality());
}
void body(E& e, const so::NormalField_& m) {
  sub(e, "header", m.header());
  field(e, "frame_sequence", m.frame_sequence());
  field(e, "section_id", m.section_id());
  flowMaps(e, "normals", m.normals());
  flowMaps(e, "points", m.points());
  field(e, "warming_up", m.warming_up());
}
void body(E& e, const so::ServoTarget_& m) {
  sub(e, "header", m.header());
  field(e, "target_id", m.target_id());
  field(e, "feature_set", m.feature_set());
  flowSequence(e, "s_star", m.s_star());
  field(e, "has_pose", m.has_pose());
  sub(e, "pose", m.pose());
  field(e, "tolerance", m.tolerance());
}
void body(E& e, const so::ServoFeatures_& m) {
  sub(e, "header", m.header());
  field(e, "frame_sequence", m.frame_sequence());
  field(e, "target_id", m.target_id());
  e << YAML::Key << "names" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& name : m.names()) e << name;
  e << YAML::EndSeq;
  flowSequence(e, "s", m.s());
  flowSequence(e, "s_star", m.s_star());
  flowSequence(e, "error", m.error());
  field(e, "rows", m.rows());
  field(e, "cols", m.cols());
  flowSequence(e, "interaction_matrix", m.interaction_matrix());
}
void body(E& e, const so::ServoStatus_& m) {
  sub(e, "header", m.header());
  field(e, "state", m.state());
  field(e, "target_id", m.target_id());
  field(e, "iteration", m.iteration());
  field(e, "error_norm", m.error_norm());
  field(e, "fault_reason", m.fault_reason());
}
void body(E& e, const so::RobotState_& m) {
  sub(e, "header", m.header());
  field(e, "mode", m.mode());
  sub(e, "probe_pose", m.probe_pose());
  sub(e, "probe_twist", m.probe_twist());
  sub(e, "commanded_twist", m.commanded_twist());
  sub(e, "last_command_stamp", m.last_command_stamp());
  sub(e, "wrench", m.wrench());
}
void body(E& e, const so::ForceStatus_& m) {
  sub(e, "header", m.header());
  field(e, "phase", m.phase());
  field(e, "axis", m.axis());
  field(e, "force", m.force());
  field(e, "desired", m.desired());
  field(e, "vision_paused", m.vision_paused());
  field(e, "fault", m.fault());
}

template <class M>
void sub(E& e, const char* key, const M& m) {
  e << YAML::Key << key << YAML::Value << YAML::BeginMap;
  body(e, m);
  e << YAML::EndMap;
}

template <class M>
std::string emitDocument(const M& m) {
  E e;
  e.SetDoublePrecision(17);  // round-trips every double, as YAML::Node's conversion did
  e << YAML::BeginMap;
  body(e, m);
  e << YAML::EndMap;
  if (!e.good()) throw std::logic_error("formatMessage: " + e.GetLastError());
  return e.c_str();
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
          text = emitDocument(*static_cast<const T*>(sample));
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
  return transport.createReader(
      topic, type, observerQos(),
      [&type, print = std::move(print)](void* sample, const SampleMeta&) { print(formatMessage(type, sample)); });
}

}  // namespace sonoservo::runtime
