#pragma once
// The robot in the graph: a thin wrapper that moves data between DDS and a RobotLoop over a
// hardware::RobotDriver (it only sees the interface). Registered as `sim_robot` with the
// simulated robot.
//
// Subscribes robot/cmd_twist (TwistStamped, probe body frame, qos::command(command_rate)).
// Publishes  robot/state (RobotState) and robot/probe_pose (PoseStamped, world frame), both
//            qos::robotState(), once per control period (state_rate), in every lifecycle state
//            once configured (PublishWhen::Always): inactive = MODE_INACTIVE, motion refused.
//            With a force/torque sensor also robot/wrench (WrenchStamped, probe frame), and
//            under force control robot/force_status (ForceStatus), same QoS and rate.
// One fixed-rate loop at state_rate runs the RobotLoop's read -> shape -> write; a command waits
// for the next period. A command whose stamp is older than command_timeout (or in the future by
// more), or with a non-finite field, is rejected and counted. The stop when commands cease comes
// from the loop's watchdog (command_timeout); DDS deadline misses are only counted (diagnostics).
// A failed read or write faults the robot (MODE_FAULT, at rest) until it is configured again.
// Force control (RobotLoop): the force loop runs inside the control period, between read and write.
#include <sonoservo/runtime/component.hpp>
#include <sonoservo/runtime/messages.hpp>

#include <atomic>
#include <memory>

#include "sonoservo/robot/robot_loop.hpp"

namespace sonoservo::hardware::simulated {
class SimulatedRobot;
}

namespace sonoservo::robot {

struct RobotComponentSettings {
  double command_rate = 500.0;    ///< Hz, of the command stream (sets its QoS deadline)
  double state_rate = 500.0;      ///< Hz, of the control loop (read -> shape -> write) and the state
  double command_timeout = 0.02;  ///< s, max command age accepted, and the watchdog's timeout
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
  std::uint64_t staleCommands() const { return stale_.load(); }      ///< stamp older than the timeout
  std::uint64_t invalidCommands() const { return invalid_.load(); }  ///< NaN / infinite fields
  std::uint64_t refusedCommands() const { return refused_.load(); }  ///< driver refused (disabled)
  std::uint64_t deadlineMisses() const { return deadline_misses_.load(); }
  std::uint64_t statesPublished() const { return states_.load(); }
  std::uint64_t faults() const { return faults_.load(); }  ///< driver read/write failures

 protected:
  void onConfigure() override;
  void onActivate() override;
  void onDeactivate() override;
  void onCleanup() override;
  void onShutdown() override;
  hardware::RobotDriver& driver() { return loop_.driver(); }
  RobotLoop& loop() { return loop_; }
  /// After each control period's messages, with the same stamp (a simulator's ground truth).
  virtual void afterCycle(const builtin_interfaces::msg::dds_::Time_& /*stamp*/) {}

 private:
  void onCommand(const geometry_msgs::msg::dds_::TwistStamped_& command);
  void controlCycle();  ///< one period: loop cycle, then the state
  void publishState(const RobotLoopState& s);
  void publishForce(const RobotLoopState& s, const builtin_interfaces::msg::dds_::Time_& stamp);
  void stopStateTimer();
  void require(const hardware::Status& status, const char* transition);

  RobotComponentSettings settings_;
  RobotLoop loop_;
  double last_cycle_ = 0.0;  ///< s, steady clock of the last cycle (0: none yet)
  builtin_interfaces::msg::dds_::Time_ last_command_stamp_;
  std::uint64_t state_timer_ = 0;  ///< executor timer id (0: none); runs in every state
  std::atomic<std::uint64_t> accepted_{0}, stale_{0}, invalid_{0}, refused_{0}, deadline_misses_{0}, states_{0},
      faults_{0};
  runtime::Publisher<sonoservo_msgs::msg::dds_::RobotState_> state_;
  runtime::Publisher<geometry_msgs::msg::dds_::PoseStamped_> probe_pose_;
  runtime::Publisher<geometry_msgs::msg::dds_::WrenchStamped_> wrench_;
  runtime::Publisher<sonoservo_msgs::msg::dds_::ForceStatus_> force_status_;
  std::string force_fault_;  ///< the force fault last logged
  runtime::Subscription<geometry_msgs::msg::dds_::TwistStamped_> command_;
};

/// `sim_robot`: RobotDriverComponent over hardware::SimulatedRobot, parameters: scenario (its
/// probe.start_pose, contact:, force_sensor:, hand_eye: and force:, read at configure),
/// start_pose (replaces the scenario's), flange_T_probe (not with a scenario's hand_eye:),
/// command_rate, state_rate, command_timeout, max_linear_velocity, max_angular_velocity,
/// max_linear_acceleration, max_angular_acceleration.
struct SimRobotParameters;

class SimRobotComponent : public RobotDriverComponent {
 public:
  explicit SimRobotComponent(const runtime::ComponentOptions& options);

 protected:
  /// Reads the scenario's world (start pose unless start_pose is given), then configures the robot.
  void onConfigure() override;
  /// With a hand-eye error, the probe's true pose on sim/probe_pose (where the simulated scanner
  /// images; robot/probe_pose is what the robot reports through its estimate).
  void afterCycle(const builtin_interfaces::msg::dds_::Time_& stamp) override;

 private:
  SimRobotComponent(const runtime::ComponentOptions& options, const SimRobotParameters& parameters);
  hardware::simulated::SimulatedRobot* robot_;  ///< the driver, typed once (not cast per cycle)
  std::string scenario_path_;                   ///< empty: no scenario
  bool start_pose_given_ = false;
  bool flange_given_ = false;
  runtime::Publisher<geometry_msgs::msg::dds_::PoseStamped_> true_pose_;
};

}  // namespace sonoservo::robot
