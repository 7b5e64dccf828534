#pragma once
// The robot holding the probe, as the robot component sees it (like a ros2_control hardware
// interface): read the state, write a probe body-frame twist command, enable / disable. The
// component never knows whether the robot is simulated.
#include <string>

#include "sonoservo/core/pose.hpp"

namespace sonoservo::hardware {

enum class RobotMode {
  Disabled,      ///< motion refused; a moving probe is brought to rest
  Active,        ///< following the commanded twist
  WatchdogStop,  ///< commands went stale: brought to rest until a fresh one arrives
};
std::string robotModeName(RobotMode mode);

struct RobotState {
  double time = 0.0;                      ///< s, the driver's clock
  RobotMode mode = RobotMode::Disabled;
  Pose world_T_probe;                     ///< probe frame in the world
  Twist twist = Twist::Zero();            ///< current probe body-frame twist
  Twist commanded = Twist::Zero();        ///< last accepted command (zero when none)
  bool at_rest = true;                    ///< twist exactly zero
};

class RobotDriver {
 public:
  virtual ~RobotDriver() = default;
  /// Allows motion. Commands written before enable() are refused.
  virtual void enable() = 0;
  /// Refuses motion from now on and brings the probe to rest.
  virtual void disable() = 0;
  virtual bool enabled() const = 0;
  /// A new body-frame twist command (vx, vy, vz, wx, wy, wz; m/s, rad/s). Returns false (and
  /// ignores it) when disabled or when the twist is not finite. The twist is clamped to the
  /// driver's velocity limits and reached within its acceleration limits.
  virtual bool writeCommand(const Twist& body_twist) = 0;
  /// The state now.
  virtual RobotState read() = 0;
  virtual std::string name() const = 0;
};

}  // namespace sonoservo::hardware
