#pragma once
// Base class of every component. A component is constructed from ComponentOptions (its name, its
// parameters, its context) and knows nothing of the process or vendor it runs in. Lifecycle as
// ROS 2 managed nodes:
//
//   Unconfigured --configure--> Inactive --activate--> Active
//   Active --deactivate--> Inactive --cleanup--> Unconfigured;  any --shutdown--> Finalized
//
// Transitions run on the component's executor thread (the container arranges it), so hooks and
// callbacks never run concurrently. A hook that throws leaves the state unchanged and the error
// propagates to whoever asked for the transition (the container reports it with the component name).
#include <sonoservo/runtime/component_context.hpp>
#include <sonoservo/runtime/parameters.hpp>

#include <stdexcept>
#include <string>

namespace sonoservo::runtime {

enum class LifecycleState { Unconfigured, Inactive, Active, Finalized };
std::string_view lifecycleStateName(LifecycleState state);

class LifecycleError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

struct ComponentOptions {
  std::string name;
  Parameters& parameters;
  ComponentContext& context;
};

class Component {
 public:
  explicit Component(const ComponentOptions& options) : name_(options.name), context_(options.context) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  LifecycleState state() const { return state_; }

  void configure();
  void activate();
  void deactivate();
  void cleanup();
  void shutdown();  ///< from any state but Finalized; deactivates first if Active

 protected:
  virtual void onConfigure() {}
  virtual void onActivate() {}
  virtual void onDeactivate() {}
  virtual void onCleanup() {}
  virtual void onShutdown() {}

  ComponentContext& context() { return context_; }
  Logger& logger() { return context_.logger(); }
  bool isActive() const { return state_ == LifecycleState::Active; }

 private:
  void require(LifecycleState expected, const char* transition) const;

  std::string name_;
  ComponentContext& context_;
  LifecycleState state_ = LifecycleState::Unconfigured;
};

}  // namespace sonoservo::runtime
