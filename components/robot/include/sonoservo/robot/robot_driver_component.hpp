#pragma once
// The robot in the graph: a thin wrapper that moves data between DDS and a hardware::RobotDriver
// (it only sees the interface). Registered as `sim_robot` with the simulated robot.
//
// Subscribes robot/cmd_twist (TwistStamped, probe body frame, qos::command(command_rate)).
// Publishes  robot/state (RobotState) and robot/probe_pose (PoseStamped, world frame), both
//            qos::robotState() at state_rate, in every lifecycle state once configured
//            (PublishWhen::Always): inactive = MODE_INACTIVE, motion refused.
// A command whose stamp is older than command_timeout (or in the future by more), or with a
// non-finite field, is rejected and counted. The stop when commands cease comes from the
// driver's command-freshness watchdog; DDS deadline misses are only counted (diagnostics).
#include <sonoservo/runtime/component.hpp>
#include <sonoservo/runtime/messages.hpp>

#include <atomic>
#include <memory>

#include "sonoservo/hardware/robot_driver.hpp"

namespace sonoservo::robot {

struct RobotComponentSettings {
  double command_rate = 500.0;    ///< Hz, of the command stream (sets its QoS deadline)
  double state_rate = 500.0;      ///< Hz
  double command_timeout = 0.02;  ///< s, max command age accepted
};

/// What a concrete robot component hands to RobotDriverComponent.
struct RobotDriverSetup {
  RobotComponentSettings settings;
  std::unique_ptr<hardware::RobotDriver> driver;
};

class RobotDriverComponent : public runtime::Component {
 public:
  RobotDriverComponent(const runtime::ComponentOptions& options, RobotDriverSetup setup);
  ~RobotDriverComponent() override;

  std::uint64_t commandsAccepted() const { return accepted_.load(); }
  std::uint64_t staleCommands() const { return stale_.load(); }        ///< stamp older than the timeout
  std::uint64_t invalidCommands() const { return invalid_.load(); }    ///< NaN / infinite fields
  std::uint64_t refusedCommands() const { return refused_.load(); }    ///< driver refused (disabled)
  std::uint64_t deadlineMisses() const { return deadline_misses_.load(); }
  std::uint64_t statesPublished() const { return states_.load(); }

 protected:
  void onConfigure() override;
  void onActivate() override;
  void onDeactivate() override;
  void onCleanup() override;
  void onShutdown() override;

 private:
  void onCommand(const geometry_msgs::msg::dds_::TwistStamped_& command);
  void publishState();
  void stopStateTimer();

  RobotComponentSettings settings_;
  std::unique_ptr<hardware::RobotDriver> driver_;
  builtin_interfaces::msg::dds_::Time_ last_command_stamp_;
  std::uint64_t state_timer_ = 0;  ///< executor timer id (0: none); runs in every state
  std::atomic<std::uint64_t> accepted_{0}, stale_{0}, invalid_{0}, refused_{0}, deadline_misses_{0}, states_{0};
  runtime::Publisher<sonoservo_msgs::msg::dds_::RobotState_> state_;
  runtime::Publisher<geometry_msgs::msg::dds_::PoseStamped_> probe_pose_;
  runtime::Subscription<geometry_msgs::msg::dds_::TwistStamped_> command_;
};

/// `sim_robot`: RobotDriverComponent over hardware::SimulatedRobot, parameters: scenario (its
/// probe.start_pose) or start_pose, command_rate, state_rate, command_timeout, max_linear_velocity,
/// max_angular_velocity, max_linear_acceleration, max_angular_acceleration.
class SimRobotComponent : public RobotDriverComponent {
 public:
  explicit SimRobotComponent(const runtime::ComponentOptions& options);
};

}  // namespace sonoservo::robot
