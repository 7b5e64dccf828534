#pragma once
// The command streamer's DDS-free core: turns the frame-rate servo command (25 Hz) into the robot
// rate stream (500 Hz - 1 kHz). It holds the latest command, moves toward it within acceleration
// limits (a step of the frame-rate command would be an infinite acceleration), and ramps to zero
// when no command arrived for `timeout` (frames stopped, servo gone).
#include <cmath>
#include <string>

#include "sonoservo/core/pose.hpp"

namespace sonoservo::pipeline {

struct ShaperSettings {
  double max_linear_acceleration = 1.0;    ///< m/s^2
  double max_angular_acceleration = 10.0;  ///< rad/s^2
  double timeout = 0.1;                    ///< s without a command before ramping to zero
  /// Throws std::invalid_argument naming the bad setting.
  void validate() const;
};

class CommandShaper {
 public:
  explicit CommandShaper(ShaperSettings settings);

  /// The latest servo command, received at `now` (s, any monotonic clock). A non-finite twist is
  /// replaced by zero (and counted): the robot must never see NaN.
  void setCommand(const Twist& command, double now);
  /// The twist to send at `now`: one step toward the held command (or zero once stale), limited so
  /// that |dv| <= a_max dt for the linear and angular parts (one common scale keeps the direction).
  Twist step(double now);

  bool stale(double now) const;
  const Twist& output() const { return output_; }
  int rejectedCommands() const { return rejected_; }

 private:
  ShaperSettings settings_;
  Twist held_ = Twist::Zero();
  Twist output_ = Twist::Zero();
  double last_command_ = -1e300;
  double last_step_ = std::nan("");
  int rejected_ = 0;
};

}  // namespace sonoservo::pipeline
