#include "sonoservo/hardware/simulated_robot.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sonoservo::hardware {

std::string robotModeName(RobotMode mode) {
  switch (mode) {
    case RobotMode::Disabled: return "disabled";
    case RobotMode::Active: return "active";
    case RobotMode::WatchdogStop: return "watchdog_stop";
  }
  return "unknown";
}

void SimulatedRobotOptions::validate() const {
  auto positive = [](double value, const char* name) {
    if (!(std::isfinite(value) && value > 0)) throw std::invalid_argument(std::string(name) + " must be a finite number > 0");
  };
  positive(step, "step");
  positive(command_timeout, "command_timeout");
  positive(max_linear_velocity, "max_linear_velocity");
  positive(max_angular_velocity, "max_angular_velocity");
  positive(max_linear_acceleration, "max_linear_acceleration");
  positive(max_angular_acceleration, "max_angular_acceleration");
  if (!start_pose.allFinite()) throw std::invalid_argument("start_pose must be finite");
  if (!start_pose.rotation.isUnitary(1e-9)) throw std::invalid_argument("start_pose rotation is not a rotation");
}

namespace {
double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Scales the 3-vector `part` down to norm `limit` if it is longer.
Eigen::Vector3d clampNorm(const Eigen::Vector3d& part, double limit) {
  const double norm = part.norm();
  return norm > limit ? Eigen::Vector3d(part * (limit / norm)) : part;
}
}  // namespace

SimulatedRobot::SimulatedRobot(const SimulatedRobotOptions& options, Clock clock)
    : options_(options),
      clock_(clock ? std::move(clock) : Clock(steadySeconds)),
      pose_(options.start_pose),
      last_stop_time_(std::numeric_limits<double>::quiet_NaN()) {
  options_.validate();
  start_time_ = clock_();
}

void SimulatedRobot::enable() {
  advanceTo(clock_());
  enabled_ = true;
  has_command_ = false;  // a command from before a disable never resumes motion
  commanded_ = Twist::Zero();
}

void SimulatedRobot::disable() {
  advanceTo(clock_());
  enabled_ = false;
  has_command_ = false;
  commanded_ = Twist::Zero();
}

bool SimulatedRobot::writeCommand(const Twist& body_twist) {
  advanceTo(clock_());
  if (!enabled_ || !body_twist.allFinite()) return false;
  commanded_ = limitVelocity(body_twist);
  has_command_ = true;
  last_command_time_ = time();
  return true;
}

RobotState SimulatedRobot::read() {
  advanceTo(clock_());
  RobotState state;
  state.time = time();
  state.mode = mode();
  state.world_T_probe = pose_;
  state.twist = twist_;
  state.commanded = has_command_ ? commanded_ : Twist::Zero();
  state.at_rest = twist_.isZero(0.0);
  return state;
}

double SimulatedRobot::time() const { return start_time_ + static_cast<double>(steps_) * options_.step; }

bool SimulatedRobot::commandFresh() const {
  return has_command_ && time() - last_command_time_ <= options_.command_timeout;
}

RobotMode SimulatedRobot::mode() const {
  if (!enabled_) return RobotMode::Disabled;
  if (has_command_ && !commandFresh()) return RobotMode::WatchdogStop;
  return RobotMode::Active;
}

Twist SimulatedRobot::limitVelocity(const Twist& twist) const {
  Twist out;
  out.head<3>() = clampNorm(twist.head<3>(), options_.max_linear_velocity);
  out.tail<3>() = clampNorm(twist.tail<3>(), options_.max_angular_velocity);
  return out;
}

Twist SimulatedRobot::desiredTwist() const {
  return enabled_ && commandFresh() ? commanded_ : Twist::Zero();
}

void SimulatedRobot::advanceTo(double now) {
  const double slack = 1e-6 * options_.step;  // a clock reading of exactly k steps counts as k steps
  while (time() + options_.step <= now + slack) stepOnce();
}

// One step: move the twist towards the desired one within the acceleration limits (each of the
// linear and angular parts by at most a * step), then hold it for the step (METHOD 1.4). A
// constant twist therefore integrates exactly: exp(xi dt)^n = exp(xi n dt).
void SimulatedRobot::stepOnce() {
  const double dt = options_.step;
  const Twist change = desiredTwist() - twist_;
  const bool was_moving = !twist_.isZero(0.0);
  twist_.head<3>() += clampNorm(change.head<3>(), options_.max_linear_acceleration * dt);
  twist_.tail<3>() += clampNorm(change.tail<3>(), options_.max_angular_acceleration * dt);
  ++steps_;
  if (!twist_.isZero(0.0)) pose_ = applyBodyTwist(pose_, twist_, dt);
  else if (was_moving) last_stop_time_ = time();
}

}  // namespace sonoservo::hardware
