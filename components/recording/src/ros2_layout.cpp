#include <sonoservo/recording/ros2_layout.hpp>

#include <yaml-cpp/yaml.h>

#include <sstream>
#include <stdexcept>

namespace sonoservo::recording {

using runtime::Nanoseconds;
using runtime::QosProfile;

namespace {

constexpr std::int64_t kInfiniteSec = 2147483647;
constexpr std::int64_t kInfiniteNsec = 4294967295;

void duration(std::ostream& out, const char* key, const std::optional<Nanoseconds>& d) {
  const std::int64_t sec = d ? d->count() / 1'000'000'000 : kInfiniteSec;
  const std::int64_t nsec = d ? d->count() % 1'000'000'000 : kInfiniteNsec;
  out << "  " << key << ":\n    sec: " << sec << "\n    nsec: " << nsec << "\n";
}

std::optional<Nanoseconds> durationOf(const YAML::Node& node, const char* key) {
  if (!node[key]) return std::nullopt;
  const auto sec = node[key]["sec"].as<std::int64_t>();
  const auto nsec = node[key]["nsec"].as<std::int64_t>();
  if (sec >= kInfiniteSec || (sec == 0 && nsec == 0)) return std::nullopt;  // infinite / unset
  if (sec < 0 || nsec < 0 || nsec >= 1'000'000'000)
    throw std::invalid_argument(std::string("offered_qos_profiles: bad duration '") + key + "'");
  return Nanoseconds(sec * 1'000'000'000 + nsec);
}

}  // namespace

std::string ros2TopicName(const std::string& ddsTopic) {
  if (ddsTopic.starts_with("rt/")) return ddsTopic.substr(2);
  return ddsTopic.starts_with("/") ? ddsTopic : "/" + ddsTopic;
}

std::string ddsTopicName(const std::string& topic) {
  if (topic.starts_with("rt/")) return topic;
  return "rt/" + (topic.starts_with("/") ? topic.substr(1) : topic);
}

std::string offeredQosYaml(const QosProfile& qos) {
  std::ostringstream out;
  out << "- history: 1\n  depth: " << qos.depth
      << "\n  reliability: " << (qos.reliability == QosProfile::Reliability::Reliable ? 1 : 2)
      << "\n  durability: " << (qos.durability == QosProfile::Durability::TransientLocal ? 1 : 2) << "\n";
  duration(out, "deadline", qos.deadline);
  duration(out, "lifespan", qos.lifespan);
  out << "  liveliness: 1\n";
  duration(out, "liveliness_lease_duration", qos.livelinessLease);
  out << "  avoid_ros_namespace_conventions: false\n";
  return out.str();
}

QosProfile qosFromOfferedYaml(const std::string& yaml) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(std::string("offered_qos_profiles is not YAML: ") + e.what());
  }
  if (!root.IsSequence() || root.size() == 0 || !root[0].IsMap())
    throw std::invalid_argument("offered_qos_profiles: expected a list of profiles");
  const YAML::Node p = root[0];
  QosProfile qos;
  try {
    const int reliability = p["reliability"] ? p["reliability"].as<int>() : 1;
    const int durability = p["durability"] ? p["durability"].as<int>() : 2;
    qos.reliability = reliability == 2 ? QosProfile::Reliability::BestEffort : QosProfile::Reliability::Reliable;
    qos.durability = durability == 1 ? QosProfile::Durability::TransientLocal : QosProfile::Durability::Volatile;
    qos.depth = p["depth"] ? std::max(1, p["depth"].as<int>()) : 1;  // rosbag2 records depth 0 = unknown
    qos.deadline = durationOf(p, "deadline");
    qos.lifespan = durationOf(p, "lifespan");
    qos.livelinessLease = durationOf(p, "liveliness_lease_duration");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(std::string("offered_qos_profiles: ") + e.what());
  }
  if (qos.depth > 10000) throw std::invalid_argument("offered_qos_profiles: depth above 10000");
  qos.validate();
  return qos;
}

}  // namespace sonoservo::recording
