#pragma once
// Conversions between the core's types (Pose, Twist, Contour) and the ROS 2 / sonoservo_msgs
// message classes, plus the header conventions of the graph: stamps are wall-clock time
// (std::chrono::system_clock since the Unix epoch, as ROS 2), and an image's frame sequence
// number travels in its header.frame_id as "probe#<seq>" (sensor_msgs/Image has no seq field).
#include <sonoservo/runtime/messages.hpp>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/pose.hpp"

namespace sonoservo::graph {

namespace bi = builtin_interfaces::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;

using WallClock = std::chrono::system_clock;

bi::Time_ toTimeMsg(WallClock::time_point time);
WallClock::time_point fromTimeMsg(const bi::Time_& time);
bi::Time_ nowMsg();
/// b - a in seconds.
double secondsBetween(const bi::Time_& a, const bi::Time_& b);
/// Age of a stamp against the wall clock now, in seconds (negative for a stamp in the future).
double ageOf(const bi::Time_& stamp);
bool sameStamp(const bi::Time_& a, const bi::Time_& b);
/// sec * 1e9 + nanosec: the key of a stamp (e.g. pipeline::PoseCache); exact for every int32 sec.
std::int64_t stampNanoseconds(const bi::Time_& stamp);
/// The inverse of stampNanoseconds for a stamp whose nanosec is in [0, 1e9).
bi::Time_ stampFromNanoseconds(std::int64_t ns);
/// Why a received stamp cannot be used, or nothing: older than `max_age` s, more than `max_future`
/// s ahead of this host's clock (a future stamp would otherwise always look fresh), or nanosec out
/// of range. Every component that judges freshness uses this one rule.
/// Default of the components' `max_future_stamp` (s): the clock skew tolerated between hosts
/// (NTP/PTP keep a lab's hosts within a few ms; 50 ms is two frames' worth of margin below 25 Hz).
inline constexpr double kDefaultMaxFutureStamp = 0.05;
std::optional<std::string> stampProblem(const bi::Time_& stamp, double max_age, double max_future);

/// Pose_ (position + unit quaternion) <-> Pose. fromPoseMsg throws std::invalid_argument for a
/// non-finite pose or a quaternion whose norm is far from 1 (a malformed message).
gm::Pose_ toPoseMsg(const Pose& pose);
Pose fromPoseMsg(const gm::Pose_& pose);

/// Twist_ (linear, angular) <-> body-frame Twist (vx, vy, vz, wx, wy, wz). No checks: callers
/// test allFinite() on the result.
gm::Twist_ toTwistMsg(const Twist& twist);
Twist fromTwistMsg(const gm::Twist_& twist);

/// Wrench_ (force, torque) <-> (fx, fy, fz, tx, ty, tz), N and N m. No checks, as for twists.
gm::Wrench_ toWrenchMsg(const Vector6d& wrench);
Vector6d fromWrenchMsg(const gm::Wrench_& wrench);

/// ImageGeometry_ -> ImageGeometry, not validated (the caller decides what a bad geometry costs).
ImageGeometry fromImageGeometryMsg(const so::ImageGeometry_& msg);

/// Contour_ points <-> core points (m, probe frame).
std::vector<Eigen::Vector2d> fromPointMsgs(const std::vector<so::Point2_>& points);
std::vector<so::Point2_> toPointMsgs(const std::vector<Eigen::Vector2d>& points);
std::vector<Eigen::Vector3d> fromVectorMsgs(const std::vector<gm::Vector3_>& vectors);
std::vector<gm::Vector3_> toVectorMsgs(const std::vector<Eigen::Vector3d>& vectors);

/// "probe#<seq>": the image's frame id with its frame sequence number.
std::string frameIdWithSequence(std::uint32_t sequence);
/// The sequence number of a frame id written by frameIdWithSequence, or nothing.
std::optional<std::uint32_t> parseFrameSequence(const std::string& frame_id);

}  // namespace sonoservo::graph
