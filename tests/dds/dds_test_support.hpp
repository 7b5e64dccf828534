#pragma once
// Shared helpers for the DDS tests: per-test domain ids, bounded waits, and deterministic,
// non-trivial sample values for every message type (so a field dropped or misaligned on the wire
// shows up as an inequality).
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/test/test_domain.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>

namespace sonoservo::test {

namespace bi = builtin_interfaces::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace sm = sensor_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;
namespace stdm = std_msgs::msg::dds_;

// Each test uses its own domain: testDomain(0..39) (sonoservo/test/test_domain.hpp).

/// Polls until `done` or the timeout (generous: discovery on a loaded 2-core VM can take seconds).
inline bool waitFor(const std::function<bool()>& done, std::chrono::milliseconds timeout = std::chrono::seconds(15)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

inline double value(int seed, int field) { return seed * 1.25 + field * 0.001 - 3.0; }

template <class T>
T makeSample(int seed);

template <>
inline bi::Time_ makeSample(int seed) {
  bi::Time_ m;
  m.sec(-seed - 7);
  m.nanosec(999999000u - seed);
  return m;
}
template <>
inline bi::Duration_ makeSample(int seed) {
  bi::Duration_ m;
  m.sec(seed + 3);
  m.nanosec(17u + seed);
  return m;
}
template <>
inline stdm::Header_ makeSample(int seed) {
  stdm::Header_ m;
  m.stamp(makeSample<bi::Time_>(seed));
  m.frame_id("probe_" + std::to_string(seed));
  return m;
}
template <>
inline gm::Vector3_ makeSample(int seed) {
  gm::Vector3_ m;
  m.x(value(seed, 1));
  m.y(value(seed, 2));
  m.z(value(seed, 3));
  return m;
}
template <>
inline gm::Point_ makeSample(int seed) {
  gm::Point_ m;
  m.x(value(seed, 4));
  m.y(value(seed, 5));
  m.z(value(seed, 6));
  return m;
}
template <>
inline gm::Quaternion_ makeSample(int seed) {
  gm::Quaternion_ m;
  m.x(value(seed, 7));
  m.y(value(seed, 8));
  m.z(value(seed, 9));
  m.w(value(seed, 10));
  return m;
}
template <>
inline gm::Pose_ makeSample(int seed) {
  gm::Pose_ m;
  m.position(makeSample<gm::Point_>(seed));
  m.orientation(makeSample<gm::Quaternion_>(seed + 1));
  return m;
}
template <>
inline gm::PoseStamped_ makeSample(int seed) {
  gm::PoseStamped_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.pose(makeSample<gm::Pose_>(seed + 2));
  return m;
}
template <>
inline gm::Twist_ makeSample(int seed) {
  gm::Twist_ m;
  m.linear(makeSample<gm::Vector3_>(seed));
  m.angular(makeSample<gm::Vector3_>(seed + 5));
  return m;
}
template <>
inline gm::TwistStamped_ makeSample(int seed) {
  gm::TwistStamped_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.twist(makeSample<gm::Twist_>(seed + 1));
  return m;
}
template <>
inline gm::Wrench_ makeSample(int seed) {
  gm::Wrench_ m;
  m.force(makeSample<gm::Vector3_>(seed + 2));
  m.torque(makeSample<gm::Vector3_>(seed + 3));
  return m;
}
template <>
inline gm::WrenchStamped_ makeSample(int seed) {
  gm::WrenchStamped_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.wrench(makeSample<gm::Wrench_>(seed));
  return m;
}
/// A 640x480 mono8 frame by default: large enough to be fragmented on UDP.
inline sm::Image_ makeImage(int seed, uint32_t width, uint32_t height) {
  sm::Image_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.width(width);
  m.height(height);
  m.step(width);
  m.encoding("mono8");
  m.is_bigendian(0);
  std::vector<uint8_t> data(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>((i * 31u + seed) % 251u);
  m.data(std::move(data));
  return m;
}
template <>
inline sm::Image_ makeSample(int seed) {
  return makeImage(seed, 640, 480);
}
template <>
inline so::ImageGeometry_ makeSample(int seed) {
  so::ImageGeometry_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.width_px(640);
  m.height_px(480 + seed);
  m.spacing_x(1e-4);
  m.spacing_y(1.5e-4);
  m.origin_x(-0.032);
  m.origin_y(0.001 * seed);
  m.width(0.064);
  m.depth(0.072);
  m.probe_kind(sonoservo_msgs::msg::ImageGeometry_Constants::PROBE_CONVEX);
  return m;
}
template <>
inline so::Point2_ makeSample(int seed) {
  so::Point2_ m;
  m.x(value(seed, 11));
  m.y(value(seed, 12));
  return m;
}
template <>
inline so::Contour_ makeSample(int seed) {
  so::Contour_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.frame_sequence(1000u + seed);
  m.section_id(2);
  for (int i = 0; i < 37; ++i) m.points().push_back(makeSample<so::Point2_>(seed + i));
  m.quality(0.875);
  return m;
}
template <>
inline so::NormalField_ makeSample(int seed) {
  so::NormalField_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.frame_sequence(77u + seed);
  m.section_id(1);
  for (int i = 0; i < 37; ++i) m.normals().push_back(makeSample<gm::Vector3_>(seed * 3 + i));
  for (int i = 0; i < 37; ++i) m.points().push_back(makeSample<so::Point2_>(seed * 5 + i));
  return m;
}
template <>
inline so::ServoTarget_ makeSample(int seed) {
  so::ServoTarget_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.target_id(5u + seed);
  m.feature_set("S5a");
  m.s_star({0.01, -0.02, 0.3, 0.015 * seed, 0.04});
  m.has_pose(true);
  m.pose(makeSample<gm::Pose_>(seed));
  m.tolerance(1e-4);
  return m;
}
template <>
inline so::ServoFeatures_ makeSample(int seed) {
  so::ServoFeatures_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.frame_sequence(9u + seed);
  m.target_id(3);
  m.names({"xg", "yg", "alpha", "sqrt_a", "l1"});
  m.s({1, 2, 3, 4, 5.5});
  m.s_star({1.5, 2, 3, 4, 5});
  m.error({-0.5, 0, 0, 0, 0.5});
  m.rows(5);
  m.cols(6);
  std::vector<double> matrix(30);
  for (int i = 0; i < 30; ++i) matrix[i] = value(seed, 20 + i);
  m.interaction_matrix(matrix);
  return m;
}
template <>
inline so::ServoStatus_ makeSample(int seed) {
  so::ServoStatus_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.state(sonoservo_msgs::msg::ServoStatus_Constants::STATE_FAULT);
  m.target_id(2);
  m.iteration(4000u + seed);
  m.error_norm(0.125);
  m.fault_reason("contour lost");
  return m;
}
template <>
inline so::RobotState_ makeSample(int seed) {
  so::RobotState_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.mode(sonoservo_msgs::msg::RobotState_Constants::MODE_WATCHDOG_STOP);
  m.probe_pose(makeSample<gm::Pose_>(seed));
  m.probe_twist(makeSample<gm::Twist_>(seed + 1));
  m.commanded_twist(makeSample<gm::Twist_>(seed + 2));
  m.last_command_stamp(makeSample<bi::Time_>(seed + 3));
  m.wrench(makeSample<gm::Wrench_>(seed + 4));
  return m;
}
template <>
inline so::ForceStatus_ makeSample(int seed) {
  so::ForceStatus_ m;
  m.header(makeSample<stdm::Header_>(seed));
  m.phase(sonoservo_msgs::msg::ForceStatus_Constants::PHASE_RETRACT);
  m.axis(1);
  m.force(6.25 + seed);
  m.desired(2.0);
  m.vision_paused(true);
  m.fault("force 6.25 N above max 6 N: retracting");
  return m;
}

}  // namespace sonoservo::test
