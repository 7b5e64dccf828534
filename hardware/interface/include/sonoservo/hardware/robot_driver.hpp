#pragma once
// The robot holding the probe, as the robot component's loop sees it (like a ros2_control system
// interface): a Device with read(time, period) and write(time, period) called once per control
// period by one fixed-rate loop, which owns what lies between them (watchdog, shaping). The loop
// never knows whether the robot is simulated.
//
// Commands and readings are in the probe frame {Rs}: the driver holds the flange-to-probe
// (hand-eye) transform of its configuration and converts to and from its flange.
#include <limits>
#include <optional>
#include <string>

#include "sonoservo/core/pose.hpp"
#include "sonoservo/hardware/device.hpp"

namespace sonoservo::hardware {

/// (fx, fy, fz, tx, ty, tz): force in N and torque in N m on the probe, in the probe frame.
using Wrench = Vector6d;

/// What read() measured.
struct RobotReading {
  double time = 0.0;              ///< s, the loop's clock at the read
  Pose world_T_probe;             ///< probe frame in the world (world_T_flange * flange_T_probe)
  Twist twist = Twist::Zero();    ///< probe body-frame twist (m/s, rad/s)
  std::optional<Wrench> wrench;   ///< force/torque sensor, probe frame; empty: no sensor
  bool wrench_saturated = false;  ///< the sensor clipped an axis of `wrench` (it is not the force)
  /// s, the loop's clock when `wrench` was sampled (NaN: the driver does not say); a driver whose
  /// sensor stream stalls keeps the old sample and its time.
  double wrench_time = std::numeric_limits<double>::quiet_NaN();
  bool at_rest = true;  ///< twist exactly zero
};

/// What the loop may know of the driver's configuration.
struct RobotDescription {
  Pose flange_T_probe;  ///< hand-eye transform the driver uses (its estimate; identity: probe at the flange)
  bool has_force_sensor = false;
};

class RobotDriver : public Device {
 public:
  /// Reads the robot's state at `time` (s, the loop's monotonic clock), `period` s after the last
  /// read. Allowed once configured; an error means the state below is not current.
  virtual Status read(double time, double period) = 0;
  /// The state of the last successful read.
  virtual const RobotReading& reading() const = 0;

  /// The probe body-frame twist (vx, vy, vz, wx, wy, wz; m/s, rad/s) the next write() sends.
  /// Refused (false, command unchanged) when not finite.
  bool setCommand(const Twist& body_twist);
  const Twist& command() const { return command_; }
  /// Sends command() to the robot. Only an active robot moves: an inactive one is sent to rest.
  virtual Status write(double time, double period) = 0;

  virtual RobotDescription description() const = 0;

 protected:
  void clearCommand() { command_ = Twist::Zero(); }

 private:
  Twist command_ = Twist::Zero();
};

}  // namespace sonoservo::hardware
