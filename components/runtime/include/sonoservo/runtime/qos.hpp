#pragma once
// Vendor-neutral QoS profiles, one per kind of stream (see components/runtime/README.md, "QoS").
// Both transports translate a QosProfile into their own QoS; the same profile on both ends of a
// stream always matches, across vendors.
#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace sonoservo::runtime {

using Nanoseconds = std::chrono::nanoseconds;

struct QosProfile {
  enum class Reliability { BestEffort, Reliable };
  enum class Durability { Volatile, TransientLocal };

  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  int depth = 1;                               ///< KEEP_LAST depth (>= 1)
  std::optional<Nanoseconds> deadline;         ///< max period between samples (writer offers, reader requests)
  std::optional<Nanoseconds> lifespan;         ///< set on writer AND reader: Fast 2.9 readers ignore the writer's
  std::optional<Nanoseconds> livelinessLease;  ///< AUTOMATIC liveliness lease

  /// Throws std::invalid_argument naming the bad field (depth < 1, non-positive durations).
  void validate() const;
};

namespace qos {
/// rt/probe/image: large samples at 25 Hz; latest frame wins. Best effort, keep last 1, deadline.
QosProfile image(Nanoseconds deadline = std::chrono::milliseconds(200));
/// Latched state (geometry, target, status): reliable, transient local, keep last 1.
QosProfile latched();
/// Frame-rate streams (pose, contour, normals, features): reliable, volatile, keep last 5.
QosProfile stream();
/// rt/robot/cmd_twist: best effort, keep last 1, deadline = 5 periods, liveliness 500 ms, lifespan = deadline.
QosProfile command(double rateHz = 500.0);
/// rt/robot/state, rt/robot/probe_pose: best effort, keep last 1 at the robot rate.
QosProfile robotState();
}  // namespace qos

/// A named profile ("image", "latched", "stream", "command", "robot_state"); throws on unknown names.
QosProfile qosProfileByName(std::string_view name);

}  // namespace sonoservo::runtime
