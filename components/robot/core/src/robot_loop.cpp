#include "sonoservo/robot/robot_loop.hpp"

#include <cmath>
#include <stdexcept>

namespace sonoservo::robot {

std::string robotModeName(RobotMode mode) {
  switch (mode) {
    case RobotMode::Disabled: return "disabled";
    case RobotMode::Active: return "active";
    case RobotMode::WatchdogStop: return "watchdog_stop";
    case RobotMode::Fault: return "fault";
  }
  return "unknown";
}

void RobotLoopSettings::validate() const {
  if (!(std::isfinite(command_timeout) && command_timeout > 0))
    throw std::invalid_argument("command_timeout must be a finite number > 0");
  if (force) force->validate();
  if (!(std::isfinite(max_wrench_age) && max_wrench_age > 0))
    throw std::invalid_argument("max_wrench_age must be a finite number > 0");
}

RobotLoop::RobotLoop(std::unique_ptr<hardware::RobotDriver> driver, RobotLoopSettings settings)
    : driver_(std::move(driver)), settings_(settings) {
  if (!driver_) throw std::invalid_argument("robot loop: no robot driver");
  settings_.validate();
  state_.reading = driver_->reading();
}

void RobotLoop::setForceControl(const std::optional<ForceLoopParameters>& force) {
  RobotLoopSettings settings = settings_;
  settings.force = force;
  settings.validate();
  settings_ = settings;
}

hardware::Status RobotLoop::configure() {
  if (settings_.force && !driver_->description().has_force_sensor)
    return hardware::Status::failure("force control needs a robot with a force/torque sensor");
  const hardware::Status s = driver_->configure();
  if (s.ok()) {
    state_ = {};
    state_.reading = driver_->reading();
    force_.reset();
    if (settings_.force) force_.emplace(*settings_.force);
  }
  return s;
}

// A new activation starts a new contact: the approach again (the probe may have been moved away).
hardware::Status RobotLoop::activate() {
  has_command_ = false;
  command_ = Twist::Zero();
  if (settings_.force) force_.emplace(*settings_.force);
  return driver_->activate();
}

// A driver that is not active (after a fault it is already unconfigured and at rest) has nothing
// to deactivate or clean up, so the component can go down and be configured again.
hardware::Status RobotLoop::deactivate() {
  has_command_ = false;
  if (!driver_->active()) return {};
  return driver_->deactivate();
}

hardware::Status RobotLoop::cleanup() {
  if (!driver_->configured()) return {};
  return driver_->cleanup();
}

bool RobotLoop::submit(const Twist& body_twist, double now) {
  if (!driver_->active() || !body_twist.allFinite()) return false;
  command_ = body_twist;
  has_command_ = true;
  command_time_ = now;
  return true;
}

// What may move: the command only while active and fresh; everything else is rest.
Twist RobotLoop::shape(double time) {
  if (!driver_->active()) {
    state_.mode = RobotMode::Disabled;
    return Twist::Zero();
  }
  if (has_command_ && time - command_time_ > settings_.command_timeout) {
    state_.mode = RobotMode::WatchdogStop;
    return Twist::Zero();
  }
  state_.mode = RobotMode::Active;
  return has_command_ ? command_ : Twist::Zero();
}

const RobotLoopState& RobotLoop::cycle(double time, double period) {
  if (!driver_->configured()) {  // faulted (or never configured): nothing to read or move
    state_.commanded = Twist::Zero();
    if (state_.mode != RobotMode::Fault) state_.mode = RobotMode::Disabled;
    return state_;
  }
  if (const hardware::Status r = driver_->read(time, period); !r.ok()) {
    fault("read failed: " + r.error);
    return state_;
  }
  state_.reading = driver_->reading();
  Twist command = shape(time);
  if (force_) command = forceStep(command, time, period);
  if (state_.mode == RobotMode::Fault) return state_;  // forceStep found no reading
  driver_->setCommand(command);                        // finite by construction (submit refuses the rest)
  if (const hardware::Status w = driver_->write(time, period); !w.ok()) {
    fault("write failed: " + w.error);
    return state_;
  }
  state_.commanded = command;
  state_.fault.clear();
  return state_;
}

// The force loop between read and write: it steps only on a fresh command (anything else is rest,
// its phase kept). Without a reading there is no force law: a driver fault.
Twist RobotLoop::forceStep(const Twist& vision, double time, double period) {
  if (state_.mode != RobotMode::Active || !has_command_ || !(std::isfinite(period) && period > 0)) {
    if (state_.force) state_.force->twist = Twist::Zero();
    return Twist::Zero();
  }
  const hardware::RobotReading& r = state_.reading;
  if (!r.wrench) {
    fault("no force/torque reading under force control");
    return Twist::Zero();
  }
  if (const double age = time - r.wrench_time; age > settings_.max_wrench_age)  // NaN: not stamped, not checked
    force_->abort("stale force reading (" + std::to_string(std::lround(age * 1e3)) + " ms old)");
  state_.force = force_->step(vision, *r.wrench, r.wrench_saturated, period);
  state_.force_fault = force_->fault();
  return state_.force->twist;
}

void RobotLoop::fault(const std::string& why) {
  driver_->fail(why);
  has_command_ = false;
  state_.mode = RobotMode::Fault;
  state_.commanded = Twist::Zero();
  state_.fault = driver_->name() + " robot: " + why;
}

}  // namespace sonoservo::robot
