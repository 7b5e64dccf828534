#pragma once
// The lifecycle every device driver shares, as a ros2_control hardware component has it:
//
//   Unconfigured --configure--> Inactive --activate--> Active
//   Active --deactivate--> Inactive --cleanup--> Unconfigured
//   any --fail(why)--> onError() --> Unconfigured (configure again to recover)
//
// configure connects (a real device) or sets up (a simulated one); only an active device moves or
// streams. A hook that fails leaves the state unchanged and the failure is returned, never thrown:
// the loop that owns the device decides what a failure means (the robot component faults and stops).
// Not thread-safe: one loop owns a device.
#include <string>

namespace sonoservo::hardware {

enum class DeviceState { Unconfigured, Inactive, Active };
std::string deviceStateName(DeviceState state);

/// Outcome of a transition, a read or a write: ok, or an error saying what failed.
struct Status {
  std::string error;  ///< empty: ok
  bool ok() const { return error.empty(); }
  static Status success() { return {}; }
  static Status failure(std::string what);  ///< an empty `what` becomes "unspecified device error"
};

class Device {
 public:
  virtual ~Device() = default;

  Status configure();   ///< Unconfigured -> Inactive
  Status activate();    ///< Inactive -> Active
  Status deactivate();  ///< Active -> Inactive
  Status cleanup();     ///< Inactive -> Unconfigured
  /// A read, write or acquisition failed: onError() brings the device to a safe state (at rest)
  /// and it is Unconfigured until configured again. `why` is kept for lastError().
  void fail(const std::string& why);

  DeviceState deviceState() const { return state_; }
  bool active() const { return state_ == DeviceState::Active; }
  bool configured() const { return state_ != DeviceState::Unconfigured; }
  const std::string& lastError() const { return last_error_; }
  virtual std::string name() const = 0;

 protected:
  virtual Status onConfigure() { return {}; }
  virtual Status onActivate() { return {}; }
  virtual Status onDeactivate() { return {}; }
  virtual Status onCleanup() { return {}; }
  virtual void onError() {}

 private:
  Status transition(DeviceState from, DeviceState to, Status (Device::*hook)(), const char* verb);

  DeviceState state_ = DeviceState::Unconfigured;
  std::string last_error_;
};

}  // namespace sonoservo::hardware
