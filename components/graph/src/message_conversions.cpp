#include "sonoservo/graph/message_conversions.hpp"

#include <cmath>
#include <stdexcept>

namespace sonoservo::graph {

namespace {
constexpr const char* kSequencePrefix = "probe#";
}

bi::Time_ toTimeMsg(WallClock::time_point time) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(time.time_since_epoch()).count();
  bi::Time_ msg;
  msg.sec(static_cast<int32_t>(ns / 1'000'000'000));
  msg.nanosec(static_cast<uint32_t>(ns % 1'000'000'000));
  return msg;
}

WallClock::time_point fromTimeMsg(const bi::Time_& time) {
  const auto ns = std::chrono::nanoseconds(static_cast<int64_t>(time.sec()) * 1'000'000'000 + time.nanosec());
  return WallClock::time_point(std::chrono::duration_cast<WallClock::duration>(ns));
}

bi::Time_ nowMsg() { return toTimeMsg(WallClock::now()); }

double secondsBetween(const bi::Time_& a, const bi::Time_& b) {
  // Widen before subtracting: int32 seconds from outside can be anything, and their difference
  // overflows int32 (undefined behaviour) for stamps far apart.
  const std::int64_t seconds = static_cast<std::int64_t>(b.sec()) - static_cast<std::int64_t>(a.sec());
  const std::int64_t nanos = static_cast<std::int64_t>(b.nanosec()) - static_cast<std::int64_t>(a.nanosec());
  return static_cast<double>(seconds) + static_cast<double>(nanos) * 1e-9;
}

std::optional<std::string> stampProblem(const bi::Time_& stamp, double max_age, double max_future) {
  if (stamp.nanosec() >= 1'000'000'000u)
    return "malformed stamp (nanosec " + std::to_string(stamp.nanosec()) + " >= 1e9)";
  const double age = ageOf(stamp);
  if (age > max_age) return "stale stamp (" + std::to_string(age) + " s old, limit " + std::to_string(max_age) + " s)";
  if (age < -max_future)
    return "stamp in the future (" + std::to_string(-age) + " s ahead, limit " + std::to_string(max_future) +
           " s: clocks not synchronised?)";
  return std::nullopt;
}

double ageOf(const bi::Time_& stamp) { return secondsBetween(stamp, nowMsg()); }

bool sameStamp(const bi::Time_& a, const bi::Time_& b) { return a.sec() == b.sec() && a.nanosec() == b.nanosec(); }

std::int64_t stampNanoseconds(const bi::Time_& stamp) {
  return static_cast<std::int64_t>(stamp.sec()) * 1'000'000'000 + static_cast<std::int64_t>(stamp.nanosec());
}

bi::Time_ stampFromNanoseconds(std::int64_t ns) {
  std::int64_t sec = ns / 1'000'000'000, nanosec = ns % 1'000'000'000;
  if (nanosec < 0) {  // floor division: nanosec stays in [0, 1e9)
    nanosec += 1'000'000'000;
    --sec;
  }
  bi::Time_ msg;
  msg.sec(static_cast<std::int32_t>(sec));
  msg.nanosec(static_cast<std::uint32_t>(nanosec));
  return msg;
}

gm::Pose_ toPoseMsg(const Pose& pose) {
  const Eigen::Quaterniond q(pose.rotation);
  gm::Pose_ msg;
  msg.position().x(pose.translation.x());
  msg.position().y(pose.translation.y());
  msg.position().z(pose.translation.z());
  msg.orientation().x(q.x());
  msg.orientation().y(q.y());
  msg.orientation().z(q.z());
  msg.orientation().w(q.w());
  return msg;
}

Pose fromPoseMsg(const gm::Pose_& msg) {
  const Eigen::Quaterniond q(msg.orientation().w(), msg.orientation().x(), msg.orientation().y(),
                             msg.orientation().z());
  const Eigen::Vector3d t(msg.position().x(), msg.position().y(), msg.position().z());
  if (!t.allFinite() || !q.coeffs().allFinite()) throw std::invalid_argument("pose message is not finite");
  if (std::abs(q.norm() - 1.0) > 1e-3) throw std::invalid_argument("pose message: quaternion is not unit");
  Pose pose;
  pose.rotation = q.normalized().toRotationMatrix();
  pose.translation = t;
  return pose;
}

gm::Twist_ toTwistMsg(const Twist& twist) {
  gm::Twist_ msg;
  msg.linear().x(twist(0));
  msg.linear().y(twist(1));
  msg.linear().z(twist(2));
  msg.angular().x(twist(3));
  msg.angular().y(twist(4));
  msg.angular().z(twist(5));
  return msg;
}

Twist fromTwistMsg(const gm::Twist_& msg) {
  Twist t;
  t << msg.linear().x(), msg.linear().y(), msg.linear().z(), msg.angular().x(), msg.angular().y(), msg.angular().z();
  return t;
}

gm::Wrench_ toWrenchMsg(const Vector6d& wrench) {
  gm::Wrench_ msg;
  msg.force().x(wrench(0));
  msg.force().y(wrench(1));
  msg.force().z(wrench(2));
  msg.torque().x(wrench(3));
  msg.torque().y(wrench(4));
  msg.torque().z(wrench(5));
  return msg;
}

Vector6d fromWrenchMsg(const gm::Wrench_& msg) {
  Vector6d w;
  w << msg.force().x(), msg.force().y(), msg.force().z(), msg.torque().x(), msg.torque().y(), msg.torque().z();
  return w;
}

ImageGeometry fromImageGeometryMsg(const so::ImageGeometry_& m) {
  ImageGeometry g;
  g.width_px = static_cast<int>(m.width_px());
  g.height_px = static_cast<int>(m.height_px());
  g.spacing_x = m.spacing_x();
  g.spacing_y = m.spacing_y();
  g.origin = {m.origin_x(), m.origin_y()};
  g.kind = m.probe_kind() == sonoservo_msgs::msg::ImageGeometry_Constants::PROBE_CONVEX ? ProbeKind::Convex
                                                                                        : ProbeKind::Linear;
  return g;
}

std::vector<Eigen::Vector2d> fromPointMsgs(const std::vector<so::Point2_>& points) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const auto& p : points) out.emplace_back(p.x(), p.y());
  return out;
}

std::vector<so::Point2_> toPointMsgs(const std::vector<Eigen::Vector2d>& points) {
  std::vector<so::Point2_> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    out[i].x(points[i].x());
    out[i].y(points[i].y());
  }
  return out;
}

std::vector<Eigen::Vector3d> fromVectorMsgs(const std::vector<gm::Vector3_>& vectors) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(vectors.size());
  for (const auto& v : vectors) out.emplace_back(v.x(), v.y(), v.z());
  return out;
}

std::vector<gm::Vector3_> toVectorMsgs(const std::vector<Eigen::Vector3d>& vectors) {
  std::vector<gm::Vector3_> out(vectors.size());
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    out[i].x(vectors[i].x());
    out[i].y(vectors[i].y());
    out[i].z(vectors[i].z());
  }
  return out;
}

std::string frameIdWithSequence(std::uint32_t sequence) { return kSequencePrefix + std::to_string(sequence); }

std::optional<std::uint32_t> parseFrameSequence(const std::string& frame_id) {
  const std::string prefix = kSequencePrefix;
  if (frame_id.size() <= prefix.size() || frame_id.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const std::string digits = frame_id.substr(prefix.size());
  if (digits.size() > 10 || digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const unsigned long long value = std::stoull(digits);
  if (value > 0xffffffffULL) return std::nullopt;
  return static_cast<std::uint32_t>(value);
}

}  // namespace sonoservo::graph
