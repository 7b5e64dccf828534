#pragma once
// The robot component's DDS-free core: one fixed-rate loop that owns a RobotDriver and runs, every
// control period, read -> shape -> write (like a ros2_control controller manager's update). Shaping
// here is what protects the patient whatever the robot: only an active, healthy robot with a fresh
// command moves; a command older than command_timeout (the stream stopped: servo, network or a
// process gone) is replaced by rest (WatchdogStop). A failed read or write faults the driver
// (Device::fail brings it to rest) and the loop reports Fault until it is configured again.
// Times are seconds on one monotonic clock, the caller's.
#include <memory>
#include <optional>
#include <string>

#include "sonoservo/core/force_loop.hpp"
#include "sonoservo/hardware/robot_driver.hpp"

namespace sonoservo::robot {

enum class RobotMode {
  Disabled,      ///< not active: motion refused, a moving probe is brought to rest
  Active,        ///< following the command (rest until the first one)
  WatchdogStop,  ///< the command went stale: brought to rest until a fresh one arrives
  Fault,         ///< the driver failed: at rest, configure again to recover
};
std::string robotModeName(RobotMode mode);

struct RobotLoopSettings {
  double command_timeout = 0.02;  ///< s without a command before the watchdog stops the robot
  /// Hybrid force/vision control on one probe axis (needs a driver with a force/torque sensor).
  std::optional<ForceLoopParameters> force;
  /// s, under force control: a reading whose wrench_time is older than this ends force control at
  /// rest ("stale force reading"); 10 ms = 5 periods at 500 Hz.
  double max_wrench_age = 0.01;
  /// Throws std::invalid_argument naming the bad setting.
  void validate() const;
};

/// What one cycle left: the reading, the mode and what was sent.
struct RobotLoopState {
  hardware::RobotReading reading;
  RobotMode mode = RobotMode::Disabled;
  Twist commanded = Twist::Zero();  ///< twist written this cycle (zero unless moving on a fresh command)
  std::string fault;                ///< the driver's error, in Fault
  std::optional<ForceStep> force;   ///< the force loop's last step (empty: no force control)
  std::string force_fault;          ///< why the force loop left approach/tracking (empty: none)
};

class RobotLoop {
 public:
  /// Throws std::invalid_argument for a null driver or bad settings.
  RobotLoop(std::unique_ptr<hardware::RobotDriver> driver, RobotLoopSettings settings);

  /// Lifecycle of the driver (its hooks bring it to rest on deactivate). Activation forgets any
  /// command from before, so an old command never resumes motion. After a fault, deactivate and
  /// cleanup succeed with nothing to do (the driver is already unconfigured and at rest).
  hardware::Status configure();
  hardware::Status activate();
  hardware::Status deactivate();
  hardware::Status cleanup();

  /// A new probe body-frame twist command received at `now`. Refused (false) when the robot is not
  /// active or the twist is not finite.
  bool submit(const Twist& body_twist, double now);
  /// One control period ending at `time`: read, shape, write.
  const RobotLoopState& cycle(double time, double period);

  const RobotLoopState& state() const { return state_; }
  const hardware::RobotDriver& driver() const { return *driver_; }
  /// For the concrete component's configuration before configure() (e.g. a start pose).
  hardware::RobotDriver& driver() { return *driver_; }
  /// Force control from the next configure on (a scenario read at configure time). Throws
  /// std::invalid_argument for bad parameters.
  void setForceControl(const std::optional<ForceLoopParameters>& force);
  const RobotLoopSettings& settings() const { return settings_; }

 private:
  Twist shape(double time);
  Twist forceStep(const Twist& vision, double time, double period);
  void fault(const std::string& why);

  std::unique_ptr<hardware::RobotDriver> driver_;
  RobotLoopSettings settings_;
  Twist command_ = Twist::Zero();
  bool has_command_ = false;
  double command_time_ = 0.0;
  RobotLoopState state_;
  std::optional<ForceLoop> force_;  ///< a fresh one (Approach) at every configure and activate
};

}  // namespace sonoservo::robot
