#include "sonoservo/hardware/simulated/simulated_robot.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace sonoservo::hardware::simulated {

void SimulatedRobotOptions::validate() const {
  auto positive = [](double value, const char* name) {
    if (!(std::isfinite(value) && value > 0))
      throw std::invalid_argument(std::string(name) + " must be a finite number > 0");
  };
  positive(step, "step");
  positive(max_linear_velocity, "max_linear_velocity");
  positive(max_angular_velocity, "max_angular_velocity");
  positive(max_linear_acceleration, "max_linear_acceleration");
  positive(max_angular_acceleration, "max_angular_acceleration");
  if (!start_pose.allFinite()) throw std::invalid_argument("start_pose must be finite");
  if (!start_pose.rotation.isUnitary(1e-9)) throw std::invalid_argument("start_pose rotation is not a rotation");
  if (!flange_T_probe.allFinite() || !flange_T_probe.rotation.isUnitary(1e-9))
    throw std::invalid_argument("flange_T_probe must be a finite rigid transform");
  if (flange_T_probe_estimate &&
      (!flange_T_probe_estimate->allFinite() || !flange_T_probe_estimate->rotation.isUnitary(1e-9)))
    throw std::invalid_argument("flange_T_probe_estimate must be a finite rigid transform");
  if (contact) {  // config::ConfigError is an std::invalid_argument naming the key
    contact->validate();
    force_sensor.validate();
  }
}

namespace {
/// Scales the 3-vector `part` down to norm `limit` if it is longer.
Eigen::Vector3d clampNorm(const Eigen::Vector3d& part, double limit) {
  const double norm = part.norm();
  return norm > limit ? Eigen::Vector3d(part * (limit / norm)) : part;
}
}  // namespace

SimulatedRobot::SimulatedRobot(const SimulatedRobotOptions& options)
    : last_stop_time_(std::numeric_limits<double>::quiet_NaN()) {
  applyOptions(options);
  onConfigure();
}

void SimulatedRobot::applyOptions(const SimulatedRobotOptions& options) {
  options.validate();
  options_ = options;
  contact_.reset();
  sensor_.reset();
  if (options_.contact) {
    contact_.emplace(*options_.contact);
    sensor_.emplace(options_.force_sensor);
  }
}

void SimulatedRobot::setWorld(const std::optional<config::ContactSettings>& contact,
                              const config::ForceSensorSettings& sensor, const Pose& flange_T_probe,
                              const std::optional<Pose>& flange_T_probe_estimate) {
  SimulatedRobotOptions options = options_;
  options.contact = contact;
  options.force_sensor = sensor;
  options.flange_T_probe = flange_T_probe;
  options.flange_T_probe_estimate = flange_T_probe_estimate;
  applyOptions(options);
}

void SimulatedRobot::setStartPose(const Pose& world_T_probe) {
  SimulatedRobotOptions options = options_;
  options.start_pose = world_T_probe;
  options.validate();
  options_ = options;
}

Status SimulatedRobot::onConfigure() {
  started_ = false;
  steps_ = 0;
  world_T_flange_ = options_.start_pose * options_.flange_T_probe.inverse();
  twist_ = target_ = Twist::Zero();
  clearCommand();
  updateReading();
  return {};
}

Status SimulatedRobot::onActivate() {
  clearCommand();
  target_ = Twist::Zero();
  return {};
}

Status SimulatedRobot::onDeactivate() {
  clearCommand();
  target_ = Twist::Zero();
  return {};
}

void SimulatedRobot::onError() {
  clearCommand();
  target_ = Twist::Zero();
}

Status SimulatedRobot::read(double time, double /*period*/) {
  if (!std::isfinite(time)) return Status::failure("simulated robot: read at a non-finite time");
  advanceTo(time);
  updateReading();
  reading_.time = time;
  if (reading_.wrench) reading_.wrench_time = time;  // sampled in this read
  return {};
}

Status SimulatedRobot::write(double time, double /*period*/) {
  if (!std::isfinite(time)) return Status::failure("simulated robot: write at a non-finite time");
  advanceTo(time);
  target_ = active() ? limitVelocity(command()) : Twist::Zero();
  return {};
}

double SimulatedRobot::simulatedTime() const { return start_time_ + static_cast<double>(steps_) * options_.step; }

Twist SimulatedRobot::limitVelocity(const Twist& twist) const {
  Twist out;
  out.head<3>() = clampNorm(twist.head<3>(), options_.max_linear_velocity);
  out.tail<3>() = clampNorm(twist.tail<3>(), options_.max_angular_velocity);
  return out;
}

void SimulatedRobot::advanceTo(double time) {
  if (!started_) {
    started_ = true;
    start_time_ = time;
    return;
  }
  const double slack = 1e-6 * options_.step;  // a time of exactly k steps counts as k steps
  while (simulatedTime() + options_.step <= time + slack) stepOnce();
}

// One step: move the probe twist towards the target within the acceleration limits (each of the
// linear and angular parts by at most a * step), then hold it for the step (METHOD 1.4). The
// flange moves by the same motion seen from the flange frame (the adjoint of flange_T_probe),
// so world_T_probe = world_T_flange * flange_T_probe follows exp(xi dt) exactly: a constant twist
// integrates exactly, exp(xi dt)^n = exp(xi n dt).
void SimulatedRobot::stepOnce() {
  const double dt = options_.step;
  const Twist change = target_ - twist_;
  const bool was_moving = !twist_.isZero(0.0);
  twist_.head<3>() += clampNorm(change.head<3>(), options_.max_linear_acceleration * dt);
  twist_.tail<3>() += clampNorm(change.tail<3>(), options_.max_angular_acceleration * dt);
  ++steps_;
  if (!twist_.isZero(0.0))  // the twist is the believed probe's: the driver moves the flange by its estimate
    world_T_flange_ = applyBodyTwist(world_T_flange_, transformBodyTwist(believed(), twist_), dt);
  else if (was_moving)
    last_stop_time_ = simulatedTime();
}

// The reported pose and twist are the believed probe's (what a real driver computes from its
// kinematics and its hand-eye estimate); the body is touched by the true probe.
void SimulatedRobot::updateReading() {
  const Pose believed_probe = believed();
  reading_.world_T_probe = world_T_flange_ * believed_probe;
  reading_.twist = twist_;
  reading_.at_rest = twist_.isZero(0.0);
  reading_.wrench.reset();
  reading_.wrench_saturated = false;
  if (!contact_) return;
  const Twist true_twist = transformBodyTwist(options_.flange_T_probe.inverse() * believed_probe, twist_);
  // The sensor's sample of this step (its index counts steps since the start).
  reading_.wrench = sensor_->sample(contact_->at(truePose(), true_twist).wrench,
                                    sensor_->sampleIndex(static_cast<double>(steps_) * options_.step));
  reading_.wrench_saturated = sensor_->saturated(*reading_.wrench);
}

}  // namespace sonoservo::hardware::simulated
