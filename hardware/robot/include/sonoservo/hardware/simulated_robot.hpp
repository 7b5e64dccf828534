#pragma once
// A simulated robot holding the probe: integrates the commanded body-frame twist with a fixed
// internal step (METHOD 1.4, exact exponential map per step) under velocity and acceleration
// limits, with a command watchdog. The simulation advances lazily to the driver clock's "now" on
// every read and write, in whole steps, so it is deterministic for a given sequence of calls.
#include <functional>

#include "sonoservo/hardware/robot_driver.hpp"

namespace sonoservo::hardware {

struct SimulatedRobotOptions {
  Pose start_pose;
  double step = 1e-3;                     ///< s, internal integration step (1 kHz)
  double command_timeout = 0.02;          ///< s without an accepted command before the watchdog stops
  double max_linear_velocity = 0.2;       ///< m/s, norm of (vx, vy, vz)
  double max_angular_velocity = 2.0;      ///< rad/s, norm of (wx, wy, wz)
  double max_linear_acceleration = 10.0;  ///< m/s^2
  double max_angular_acceleration = 100.0;///< rad/s^2
  /// Throws std::invalid_argument naming the bad option (non-positive, non-finite pose, ...).
  void validate() const;
};

class SimulatedRobot : public RobotDriver {
 public:
  /// Seconds on a monotonic clock; the default is std::chrono::steady_clock.
  using Clock = std::function<double()>;

  explicit SimulatedRobot(const SimulatedRobotOptions& options, Clock clock = {});

  void enable() override;
  void disable() override;
  bool enabled() const override { return enabled_; }
  bool writeCommand(const Twist& body_twist) override;
  RobotState read() override;
  std::string name() const override { return "simulated"; }

  const SimulatedRobotOptions& options() const { return options_; }
  /// Time (driver clock) at which the probe last came to rest after moving; NaN if never.
  double lastStopTime() const { return last_stop_time_; }

 private:
  void advanceTo(double now);
  void stepOnce();
  Twist desiredTwist() const;
  Twist limitVelocity(const Twist& twist) const;
  RobotMode mode() const;
  bool commandFresh() const;
  double time() const;  ///< simulation time: a whole number of steps past the start

  SimulatedRobotOptions options_;
  Clock clock_;
  double start_time_ = 0.0;
  long long steps_ = 0;
  Pose pose_;
  Twist twist_ = Twist::Zero();
  Twist commanded_ = Twist::Zero();
  bool enabled_ = false;
  bool has_command_ = false;
  double last_command_time_ = 0.0;
  double last_stop_time_;
};

}  // namespace sonoservo::hardware
