#include "message_conversion.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace sonoservo::control {

builtin_interfaces::msg::dds_::Time_ toStamp(std::chrono::system_clock::time_point t) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
  builtin_interfaces::msg::dds_::Time_ stamp;
  stamp.sec(static_cast<std::int32_t>(ns / 1000000000));
  stamp.nanosec(static_cast<std::uint32_t>(ns % 1000000000));
  return stamp;
}

std::chrono::system_clock::time_point fromStamp(const builtin_interfaces::msg::dds_::Time_& stamp) {
  return std::chrono::system_clock::time_point(std::chrono::duration_cast<std::chrono::system_clock::duration>(
      std::chrono::seconds(stamp.sec()) + std::chrono::nanoseconds(stamp.nanosec())));
}

builtin_interfaces::msg::dds_::Time_ nowStamp() { return toStamp(std::chrono::system_clock::now()); }

Contour contourOf(const msgs::NormalField_& field) {
  Contour c;
  if constexpr (requires { field.points(); }) {
    for (const auto& p : field.points()) c.points.emplace_back(p.x(), p.y());
  } else {
    throw std::invalid_argument("this build's NormalField_ carries no contour points");
  }
  for (const auto& n : field.normals()) c.normals.emplace_back(n.x(), n.y(), n.z());
  if (c.points.empty()) throw std::invalid_argument("normal field without contour points");
  if (c.points.size() != c.normals.size())
    throw std::invalid_argument("normal field has " + std::to_string(c.points.size()) + " points but " +
                                std::to_string(c.normals.size()) + " normals");
  return c;  // finiteness, orientation and self-intersection are checked by computeSectionFeatures
}

geometry::Twist_ toTwistMessage(const Twist& v) {
  geometry::Twist_ t;
  t.linear().x(v[0]);
  t.linear().y(v[1]);
  t.linear().z(v[2]);
  t.angular().x(v[3]);
  t.angular().y(v[4]);
  t.angular().z(v[5]);
  return t;
}

Twist fromTwistMessage(const geometry::Twist_& t) {
  Twist v;
  v << t.linear().x(), t.linear().y(), t.linear().z(), t.angular().x(), t.angular().y(), t.angular().z();
  return v;
}

Pose fromPoseMessage(const geometry::Pose_& m) {
  Pose p;
  p.translation = Eigen::Vector3d(m.position().x(), m.position().y(), m.position().z());
  Eigen::Quaterniond q(m.orientation().w(), m.orientation().x(), m.orientation().y(), m.orientation().z());
  if (!(q.norm() > 1e-9) || !std::isfinite(q.norm())) throw std::invalid_argument("pose has an invalid quaternion");
  p.rotation = q.normalized().toRotationMatrix();
  return p;
}

geometry::Pose_ toPoseMessage(const Pose& p) {
  geometry::Pose_ m;
  m.position().x(p.translation.x());
  m.position().y(p.translation.y());
  m.position().z(p.translation.z());
  const Eigen::Quaterniond q(p.rotation);
  m.orientation().x(q.x());
  m.orientation().y(q.y());
  m.orientation().z(q.z());
  m.orientation().w(q.w());
  return m;
}

namespace {
std::vector<double> values(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
}  // namespace

msgs::ServoFeatures_ toFeaturesMessage(const ServoStep& step, const std::vector<std::string>& labels,
                                       std::uint32_t frame_sequence, const builtin_interfaces::msg::dds_::Time_& stamp) {
  msgs::ServoFeatures_ m;
  m.header().stamp(stamp);
  m.header().frame_id("probe");
  m.frame_sequence(frame_sequence);
  m.target_id(step.target_id < 0 ? 0u : static_cast<std::uint32_t>(step.target_id));
  m.names(labels);
  m.s(values(step.s));
  m.s_star(values(step.s_star));
  m.error(values(step.error));
  m.rows(static_cast<std::uint32_t>(step.interaction.rows()));
  m.cols(static_cast<std::uint32_t>(step.interaction.cols()));
  std::vector<double> matrix;
  for (int r = 0; r < step.interaction.rows(); ++r)
    for (int c = 0; c < step.interaction.cols(); ++c) matrix.push_back(step.interaction(r, c));
  m.interaction_matrix(matrix);
  return m;
}

msgs::ServoStatus_ toStatusMessage(const ServoStep& step) {
  msgs::ServoStatus_ m;
  m.header().stamp(nowStamp());
  m.header().frame_id("probe");
  m.state(static_cast<std::uint8_t>(step.state));
  m.target_id(step.target_id < 0 ? 0u : static_cast<std::uint32_t>(step.target_id));
  m.iteration(static_cast<std::uint32_t>(step.iteration));
  m.error_norm(std::isfinite(step.error_norm) ? step.error_norm : -1.0);
  m.fault_reason(step.reason);
  return m;
}

}  // namespace sonoservo::control
