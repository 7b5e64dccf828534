#include <sonoservo/runtime/component.hpp>

namespace sonoservo::runtime {

std::string_view lifecycleStateName(LifecycleState state) {
  switch (state) {
    case LifecycleState::Unconfigured: return "unconfigured";
    case LifecycleState::Inactive: return "inactive";
    case LifecycleState::Active: return "active";
    case LifecycleState::Finalized: return "finalized";
  }
  return "unknown";
}

void Component::require(LifecycleState expected, const char* transition) const {
  if (state_ != expected)
    throw LifecycleError("component '" + name_ + "': cannot " + transition + " from state " +
                         std::string(lifecycleStateName(state_)) + " (needs " +
                         std::string(lifecycleStateName(expected)) + ")");
}

void Component::configure() {
  require(LifecycleState::Unconfigured, "configure");
  onConfigure();
  state_ = LifecycleState::Inactive;
}

void Component::activate() {
  require(LifecycleState::Inactive, "activate");
  onActivate();
  state_ = LifecycleState::Active;
  context_.setActive(true);  // opens the gates after onActivate() has prepared the component
}

void Component::deactivate() {
  require(LifecycleState::Active, "deactivate");
  context_.setActive(false);  // close the gates first: no callback after onDeactivate()
  onDeactivate();
  state_ = LifecycleState::Inactive;
}

void Component::cleanup() {
  require(LifecycleState::Inactive, "clean up");
  onCleanup();
  state_ = LifecycleState::Unconfigured;
}

void Component::shutdown() {
  if (state_ == LifecycleState::Finalized) return;
  if (state_ == LifecycleState::Active) deactivate();
  onShutdown();
  state_ = LifecycleState::Finalized;
}

}  // namespace sonoservo::runtime
