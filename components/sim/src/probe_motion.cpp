#include "probe_motion.hpp"

#include <algorithm>

namespace sonoservo::sim {

ProbeMotion::ProbeMotion(const config::Scenario& scenario)
    : period_(scenario.servo.control.period),
      pose_(scenario.world.start_pose),
      probe_T_believed_(scenario.world.flange_T_probe.inverse() * scenario.servo.flange_T_probe) {
  exact_hand_eye_ = probe_T_believed_.toVector() == Vector6d::Zero();
  if (scenario.world.contact) {
    contact_.emplace(*scenario.world.contact);
    sensor_.emplace(scenario.world.force_sensor);
    if (scenario.servo.force) force_.emplace(*scenario.servo.force);
  }
}

int ProbeMotion::robotSteps() const {
  return std::max(1, static_cast<int>(std::lround(period_ * sensor_->settings().rate)));
}

std::optional<Vector6d> ProbeMotion::reading(double time) const {
  if (!contact_) return std::nullopt;
  return sensor_->sample(contact_->at(pose_, twist_).wrench, sensor_->sampleIndex(time));
}

Twist ProbeMotion::advance(const Twist& vision, double time, bool servo) {
  if (!contact_) {
    twist_ = trueTwist(vision);
    pose_ = applyBodyTwist(pose_, twist_, period_);
    return vision;
  }
  const int steps = robotSteps();
  const double dt = period_ / steps;
  Twist first = vision;
  for (int i = 0; i < steps; ++i) {
    const Vector6d sample = *reading(time + i * dt);
    stats_.addMagnitude(sample.head<3>().norm());
    Twist twist = vision;
    if (force_) {
      const ForceStep step = force_->step(vision, sample, sensor_->saturated(sample), dt);
      twist = step.twist;
      if (servo && step.phase == ForcePhase::Track) stats_.addTracking(step.force, force_->parameters().desired);
    }
    if (i == 0) first = twist;
    twist_ = trueTwist(twist);
    pose_ = applyBodyTwist(pose_, twist_, dt);
  }
  return first;
}

ForceStats ProbeMotion::takeStats() {
  ForceStats out = stats_;
  stats_ = ForceStats{};
  return out;
}

}  // namespace sonoservo::sim
