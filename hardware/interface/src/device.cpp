#include "sonoservo/hardware/device.hpp"

namespace sonoservo::hardware {

std::string deviceStateName(DeviceState state) {
  switch (state) {
    case DeviceState::Unconfigured: return "unconfigured";
    case DeviceState::Inactive: return "inactive";
    case DeviceState::Active: return "active";
  }
  return "unknown";
}

Status Status::failure(std::string what) { return {what.empty() ? "unspecified device error" : std::move(what)}; }

Status Device::configure() {
  return transition(DeviceState::Unconfigured, DeviceState::Inactive, &Device::onConfigure, "configure");
}
Status Device::activate() {
  return transition(DeviceState::Inactive, DeviceState::Active, &Device::onActivate, "activate");
}
Status Device::deactivate() {
  return transition(DeviceState::Active, DeviceState::Inactive, &Device::onDeactivate, "deactivate");
}
Status Device::cleanup() {
  return transition(DeviceState::Inactive, DeviceState::Unconfigured, &Device::onCleanup, "clean up");
}

void Device::fail(const std::string& why) {
  last_error_ = why.empty() ? "unspecified device error" : why;
  onError();
  state_ = DeviceState::Unconfigured;
}

Status Device::transition(DeviceState from, DeviceState to, Status (Device::*hook)(), const char* verb) {
  if (state_ != from)
    return Status::failure(name() + ": cannot " + verb + " a device that is " + deviceStateName(state_) +
                           " (it must be " + deviceStateName(from) + ")");
  Status status = (this->*hook)();
  if (!status.ok()) {
    last_error_ = status.error;
    return status;
  }
  state_ = to;
  return status;
}

}  // namespace sonoservo::hardware
