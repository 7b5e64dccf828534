#include "sonoservo/pipeline/command_shaper.hpp"

#include <algorithm>
#include <stdexcept>

namespace sonoservo::pipeline {

void ShaperSettings::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(std::string(name) + " must be a finite number > 0");
  };
  positive(max_linear_acceleration, "max_linear_acceleration");
  positive(max_angular_acceleration, "max_angular_acceleration");
  positive(timeout, "timeout");
}

CommandShaper::CommandShaper(ShaperSettings settings) : settings_(settings) { settings_.validate(); }

void CommandShaper::setCommand(const Twist& command, double now) {
  if (command.allFinite()) {
    held_ = command;
  } else {
    held_ = Twist::Zero();
    ++rejected_;
  }
  last_command_ = now;
}

bool CommandShaper::stale(double now) const { return now - last_command_ > settings_.timeout; }

Twist CommandShaper::step(double now) {
  const double dt = std::isfinite(last_step_) ? std::max(0.0, now - last_step_) : 0.0;
  last_step_ = now;
  const Twist goal = stale(now) ? Twist::Zero() : held_;
  const Twist change = goal - output_;
  const double linear = change.head<3>().norm(), angular = change.tail<3>().norm();
  double scale = 1.0;
  if (linear > settings_.max_linear_acceleration * dt)
    scale = std::min(scale, settings_.max_linear_acceleration * dt / linear);
  if (angular > settings_.max_angular_acceleration * dt)
    scale = std::min(scale, settings_.max_angular_acceleration * dt / angular);
  output_ += scale * change;
  return output_;
}

}  // namespace sonoservo::pipeline
